// horopter.cga: the entities of Table 1 (Point, Sphere, Plane, Line, Circle,
// PointPair, FlatPoint) and their constructions.
#include "cga_bind.hpp"

namespace horopter::python {

namespace {

void require_round(const Sphere<double>& s, const char* what) {
  if (s.is_plane()) throw InvalidArgument(std::string(what) + ": a flat sphere (a plane) has none; see plane()");
}
void require_round(const Circle<double>& c, const char* what) {
  if (c.is_line()) throw InvalidArgument(std::string(what) + ": a flat circle (a line) has none");
}
void require_finite_point(const Point<double>& p, const char* what) {
  if (p.weight() == 0.0) throw InvalidArgument(std::string(what) + ": a point at infinity (weight 0)");
}

}  // namespace

void bind_cga_entities(py::module_& m) {
  bind_entity<Point<double>>(m, "Point",
                             "A conformal point X = x + ½|x|² einf + e0 (stored [e1, e2, e3, e0, einf]); Point() is the "
                             "origin. Made by point(x).")
      .def_property_readonly("weight", &Point<double>::weight, "w = −X·einf (1 for points made by point()).")
      .def(
          "euclidean",
          [](const Point<double>& p) {
            require_finite_point(p, "Point.euclidean");
            return to_array(p.euclidean());
          },
          "The Euclidean position x (divided by the weight), shape (3,).")
      .def("normalized", &Point<double>::normalized, "The same point with weight 1.")
      .def(
          "squared_distance",
          [](const Point<double>& a, const Point<double>& b) {
            require_finite_point(a, "Point.squared_distance");
            require_finite_point(b, "Point.squared_distance");
            return a.squared_distance(b);
          },
          py::arg("other"), "|x − y|², from the Euclidean parts.");
  m.def(
      "point", [](py::handle x) { return point(vec3(x, "point", "x")); }, py::arg("x"),
      "The conformal point of x (array-like of shape (3,)).");

  bind_entity<Sphere<double>>(m, "Sphere",
                              "An IPNS sphere s = c + ½(|c|² − ρ²) einf + e0 (stored [e1, e2, e3, e0, einf]); weight 0 "
                              "is a plane (is_plane). Made by sphere, sphere_r2, sphere_through.")
      .def_property_readonly("weight", &Sphere<double>::weight, "The e0 coefficient.")
      .def("is_plane", &Sphere<double>::is_plane, "True for a flat sphere (weight ~ 0): a plane.")
      .def("plane", &Sphere<double>::plane, "The Plane of a flat sphere, None for a round one.")
      .def(
          "centre",
          [](const Sphere<double>& s) {
            require_round(s, "Sphere.centre");
            return to_array(s.centre());
          },
          "The centre, shape (3,); InvalidArgument for a plane.")
      .def(
          "radius_squared",
          [](const Sphere<double>& s) {
            require_round(s, "Sphere.radius_squared");
            return s.radius_squared();
          },
          "ρ² (negative for an imaginary sphere).")
      .def(
          "radius",
          [](const Sphere<double>& s) {
            require_round(s, "Sphere.radius");
            return s.radius();
          },
          "Signed radius: √ρ², or −√|ρ²| for an imaginary sphere.")
      .def(
          "is_imaginary",
          [](const Sphere<double>& s) {
            require_round(s, "Sphere.is_imaginary");
            return s.is_imaginary();
          },
          "True when ρ² < 0.")
      .def(
          "normalized",
          [](const Sphere<double>& s) {
            require_round(s, "Sphere.normalized");
            return s.normalized();
          },
          "The same sphere with weight 1.")
      .def(
          "signed_power",
          [](const Sphere<double>& s, const Point<double>& x) {
            require_round(s, "Sphere.signed_power");
            require_finite_point(x, "Sphere.signed_power");
            return s.signed_power(x);
          },
          py::arg("x"), "|x − c|² − ρ²: zero on the sphere, negative inside.")
      .def_static(
          "from_plane", [](const Plane<double>& p) { return Sphere<double>(p); }, py::arg("plane"),
          "The plane as a flat sphere (weight 0).");
  m.def(
      "sphere", [](py::handle c, double r) { return sphere(vec3(c, "sphere", "centre"), r); }, py::arg("centre"),
      py::arg("radius"), "The sphere of centre c and radius ρ >= 0; InvalidArgument for ρ < 0 or non-finite input.");
  m.def(
      "sphere_r2", [](py::handle c, double r2) { return sphere_r2(vec3(c, "sphere_r2", "centre"), r2); },
      py::arg("centre"), py::arg("radius_squared"),
      "The sphere of centre c and squared radius ρ² (ρ² < 0: imaginary).");
  m.def("sphere_through", &sphere_through<double>, py::arg("a"), py::arg("b"), py::arg("c"), py::arg("d"),
        "The sphere through four points (normalised), None when they are coplanar (docs/conventions.md, the "
        "degeneracy rule).");

  bind_entity<Plane<double>>(m, "Plane",
                             "The IPNS plane π = n + d einf of n·x = d (stored [e1, e2, e3, einf]). Made by plane, "
                             "plane_through.")
      .def("normal", [](const Plane<double>& p) { return to_array(p.normal()); }, "Unit normal n, shape (3,).")
      .def("distance", &Plane<double>::distance, "d (n·x = d), along the unit normal.")
      .def(
          "signed_distance",
          [](const Plane<double>& p, py::handle x) { return p.signed_distance(vec3(x, "Plane.signed_distance", "x")); },
          py::arg("x"), "n·x − d.")
      .def("normalized_plane", &Plane<double>::normalized_plane, "The same plane with |n| = 1.");
  m.def(
      "plane", [](py::handle n, double d) { return plane(vec3(n, "plane", "normal"), d); }, py::arg("normal"),
      py::arg("d"), "The plane n·x = d (n normalised here); InvalidArgument for a zero or non-finite normal.");
  m.def("plane_through", &plane_through<double>, py::arg("a"), py::arg("b"), py::arg("c"),
        "The plane through three points, normal ∝ (b − a) × (c − a); None when collinear.");

  bind_entity<Line<double>>(m, "Line",
                            "The OPNS line L = a∧b∧einf (stored [e12inf, e13inf, e23inf, e10inf, e20inf, e30inf]). Made "
                            "by line_through, line, Line.from_plucker.")
      .def("direction_raw", [](const Line<double>& l) { return to_array(l.direction_raw()); },
           "Direction u (not normalised), shape (3,).")
      .def("direction", [](const Line<double>& l) { return to_array(l.direction()); }, "Unit direction, shape (3,).")
      .def("moment", [](const Line<double>& l) { return to_array(l.moment()); }, "Moment p × û, shape (3,).")
      .def("closest_point_to_origin", [](const Line<double>& l) { return to_array(l.closest_point_to_origin()); },
           "The point of the line closest to the origin.")
      .def(
          "closest_point",
          [](const Line<double>& l, py::handle x) {
            return to_array(l.closest_point(vec3(x, "Line.closest_point", "x")));
          },
          py::arg("x"), "The point of the line closest to x.")
      .def(
          "distance", [](const Line<double>& l, py::handle x) { return l.distance(vec3(x, "Line.distance", "x")); },
          py::arg("x"), "Distance from x to the line.")
      .def_static(
          "from_plucker",
          [](py::handle u, py::handle mo) {
            return Line<double>::from_plucker(vec3(u, "Line.from_plucker", "u"), vec3(mo, "Line.from_plucker", "m"));
          },
          py::arg("u"), py::arg("m"), "The line of direction u and moment m = p × u.");
  m.def("line_through", &line_through<double>, py::arg("a"), py::arg("b"), "L = a∧b∧einf, directed from a to b.");
  m.def(
      "line", [](py::handle p, py::handle u) { return line(vec3(p, "line", "p"), vec3(u, "line", "u")); },
      py::arg("p"), py::arg("u"), "The line through p with direction u.");

  bind_entity<Circle<double>>(m, "Circle",
                              "The OPNS circle C = a∧b∧c, a trivector (10 coefficients); is_line() for a flat one. Made "
                              "by circle_through, Circle.from_centre_normal and the meets.")
      .def_static(
          "from_centre_normal",
          [](py::handle c, py::handle n, double r2) {
            return Circle<double>::from_centre_normal(vec3(c, "Circle.from_centre_normal", "centre"),
                                                      vec3(n, "Circle.from_centre_normal", "normal"), r2);
          },
          py::arg("centre"), py::arg("normal"), py::arg("radius_squared"),
          "The circle of centre c, normal n (its orientation) and squared radius r2 (< 0: imaginary).")
      .def(
          "ipns", [](const Circle<double>& c) { return to_dense(c.ipns()); },
          "The IPNS form undual(C), a bivector, as a dense Multivector.")
      .def("is_line", &Circle<double>::is_line, "True for a flat circle (a line).")
      .def(
          "centre",
          [](const Circle<double>& c) {
            require_round(c, "Circle.centre");
            return to_array(c.centre());
          },
          "The centre, shape (3,).")
      .def(
          "radius_squared",
          [](const Circle<double>& c) {
            require_round(c, "Circle.radius_squared");
            return c.radius_squared();
          },
          "ρ² (negative for an imaginary circle).")
      .def(
          "radius",
          [](const Circle<double>& c) {
            require_round(c, "Circle.radius");
            return c.radius();
          },
          "Signed radius.")
      .def(
          "is_imaginary",
          [](const Circle<double>& c) {
            require_round(c, "Circle.is_imaginary");
            return c.is_imaginary();
          },
          "True when ρ² < 0.")
      .def("carrier_plane", &Circle<double>::carrier_plane, "The plane of the circle (normal = normal()).")
      .def("normal", [](const Circle<double>& c) { return to_array(c.normal()); },
           "Unit normal: the circle runs counter-clockwise seen from its tip.")
      .def(
          "sphere",
          [](const Circle<double>& c) {
            require_round(c, "Circle.sphere");
            return c.sphere();
          },
          "The sphere with the same centre and radius.");
  m.def("circle_through", &circle_through<double>, py::arg("a"), py::arg("b"), py::arg("c"),
        "The circle through three points, a → b → c; None when collinear or coincident.");

  bind_entity<PointPair<double>>(m, "PointPair",
                                 "The OPNS point pair P = a∧b, a bivector (10 coefficients). Made by point_pair and the "
                                 "meets.")
      .def("square", &PointPair<double>::square, "P²: > 0 real, 0 tangent, < 0 imaginary.")
      .def(
          "carrier", [](const PointPair<double>& p) { return to_dense(p.carrier()); },
          "einf⌋P (a − b for unit weights), as a dense Multivector.")
      .def("radius_squared", &PointPair<double>::radius_squared, "Half the distance of the points, squared.")
      .def("radius", &PointPair<double>::radius, "Signed half distance.")
      .def("is_imaginary", &PointPair<double>::is_imaginary, "True when P² < 0.")
      .def("centre", [](const PointPair<double>& p) { return to_array(p.centre()); }, "The midpoint, shape (3,).")
      .def("points", &PointPair<double>::points, py::arg("tangent_tol") = 0.0,
           "(a, b) with P = a∧b up to a positive scale, or None for an imaginary or zero pair; a tangent pair "
           "(within tangent_tol) gives its point twice.");
  m.def("point_pair", &point_pair<double>, py::arg("a"), py::arg("b"), "P = a∧b.");

  bind_entity<FlatPoint<double>>(m, "FlatPoint",
                                 "The OPNS flat point x∧einf (stored [e1inf, e2inf, e3inf, e0inf]): what a line meets "
                                 "a plane in.")
      .def_property_readonly("weight", &FlatPoint<double>::weight, "The e0inf coefficient (0: at infinity).")
      .def(
          "euclidean",
          [](const FlatPoint<double>& f) {
            if (f.weight() == 0.0) throw InvalidArgument("FlatPoint.euclidean: a point at infinity (weight 0)");
            return to_array(f.euclidean());
          },
          "The Euclidean position, shape (3,).");
  m.def(
      "flat_point", [](py::handle x) { return flat_point(vec3(x, "flat_point", "x")); }, py::arg("x"),
      "The flat point x∧einf.");
}

}  // namespace horopter::python
