// horopter.cga: meets, inversion in a sphere, reflection in a plane,
// projection onto a plane or sphere.
#include "cga_bind.hpp"

namespace horopter::python {

namespace {

/// invert(s, X) and reflect(p, X) for one entity type X.
template <class X>
void bind_odd(py::module_& m) {
  m.def(
      "invert", [](const Sphere<double>& s, const X& x) { return invert(s, x); }, py::arg("sphere"), py::arg("x"),
      "Inversion of X in the sphere (the sphere as an odd versor).");
  m.def(
      "reflect", [](const Plane<double>& p, const X& x) { return reflect(p, x); }, py::arg("plane"), py::arg("x"),
      "Reflection of X in the plane.");
}

}  // namespace

void bind_cga_meets(py::module_& m) {
  // The first overload carries the docstring pybind11 shows for all of them.
  m.def("meet", [](const Sphere<double>& a, const Sphere<double>& b) { return meet(a, b); }, py::arg("a"),
        py::arg("b"),
        "Intersection, typed as in C++ (docs/conventions.md, Orientation):\n"
        "  meet(Sphere, Sphere) -> Circle or None (concentric), normal from c1 toward c2\n"
        "  meet(Plane, Sphere), meet(Sphere, Plane) -> Circle, normal = the plane's\n"
        "  meet(Plane, Plane) -> Line or None (parallel), direction n1 × n2\n"
        "  meet(Line, Plane) -> FlatPoint or None (parallel)\n"
        "  meet(Line, Sphere) -> PointPair (entry, exit)\n"
        "  meet(Circle, Sphere), meet(Circle, Plane) -> PointPair\n"
        "  meet(Sphere, Sphere, Sphere) -> PointPair\n"
        "An empty intersection is imaginary (radius_squared() < 0).");
  m.def("meet", [](const Plane<double>& a, const Sphere<double>& b) { return meet(a, b); }, py::arg("a"),
        py::arg("b"));
  m.def("meet", [](const Sphere<double>& a, const Plane<double>& b) { return meet(a, b); }, py::arg("a"),
        py::arg("b"));
  m.def("meet", [](const Plane<double>& a, const Plane<double>& b) { return meet(a, b); }, py::arg("a"),
        py::arg("b"));
  m.def("meet", [](const Line<double>& a, const Plane<double>& b) { return meet(a, b); }, py::arg("a"),
        py::arg("b"));
  m.def("meet", [](const Line<double>& a, const Sphere<double>& b) { return meet(a, b); }, py::arg("a"),
        py::arg("b"));
  m.def("meet", [](const Circle<double>& a, const Sphere<double>& b) { return meet(a, b); }, py::arg("a"),
        py::arg("b"));
  m.def("meet", [](const Circle<double>& a, const Plane<double>& b) { return meet(a, b); }, py::arg("a"),
        py::arg("b"));
  m.def("meet",
        [](const Sphere<double>& a, const Sphere<double>& b, const Sphere<double>& c) { return meet(a, b, c); },
        py::arg("a"), py::arg("b"), py::arg("c"));

  m.def(
      "invert",
      [](const Sphere<double>& s, const Point<double>& x) {
        if (s.is_plane()) throw InvalidArgument("invert: the sphere is flat (a plane); use reflect()");
        return invert(s, x);
      },
      py::arg("sphere"), py::arg("x"),
      "Inversion in a sphere (distance r from the centre goes to ρ²/r): a Point (None for the centre), Plane -> "
      "Sphere, Line -> Circle, FlatPoint -> PointPair, Sphere/Circle/PointPair keep their type (a sphere or circle "
      "through the centre comes back flat: is_plane(), is_line()).");
  bind_odd<Sphere<double>>(m);
  bind_odd<Plane<double>>(m);
  bind_odd<Line<double>>(m);
  bind_odd<Circle<double>>(m);
  bind_odd<PointPair<double>>(m);
  bind_odd<FlatPoint<double>>(m);
  m.def(
      "reflect", [](const Plane<double>& p, const Point<double>& x) { return reflect(p, x); }, py::arg("plane"),
      py::arg("x"), "Reflection in a plane (the plane as an odd versor); keeps the type.");

  m.def(
      "project", [](const Point<double>& x, const Plane<double>& p) { return project(x, p); }, py::arg("x"),
      py::arg("onto"), "Orthogonal projection of a point onto a Plane, or onto a Sphere (the nearer point).");
  m.def(
      "project",
      [](const Point<double>& x, const Sphere<double>& s) {
        if (s.is_plane()) throw InvalidArgument("project: the sphere is flat (a plane); use its plane()");
        return project(x, s);
      },
      py::arg("x"), py::arg("onto"));
}

}  // namespace horopter::python
