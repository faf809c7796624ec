// The C++ side of test_against_cxx.py: computes the operations that
// horopter.cga binds on fixed, deterministic inputs through the library and
// prints them as JSON, {"cases": [{"op", "args", "result"}, ...]}. An op
// "f" is horopter.cga.f(*args), "Type.m" the method m of the first argument.
// Entities are {"type", "coeffs"} (null basis, storage order), vectors and
// matrices nested lists, std::nullopt null.
#include <cstdint>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cxx_reference.hpp"
#include "horopter/cga.hpp"

using namespace horopter::cga;
using nlohmann::json;
using horopter::pytest_reference::add_module_cases;

namespace {

using namespace horopter::pytest_reference;  // NOLINT(google-build-using-namespace)

/// Deterministic inputs: a 64-bit LCG, uniform in [lo, hi).
struct Rng {
  std::uint64_t s = 0x9E3779B97F4A7C15ull;
  double uniform(double lo, double hi) {
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    return lo + (hi - lo) * static_cast<double>(s >> 11) * 0x1.0p-53;
  }
  Vec3d vec(double lo = -2, double hi = 2) { return {uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)}; }
};

json cases = json::array();
void add(const std::string& op, json args, json result) {
  horopter::pytest_reference::add(cases, op, std::move(args), std::move(result));
}

template <class V>
void versor_cases(const V& v) {
  Rng r;
  const Point<double> a = point(r.vec()), b = point(r.vec()), c = point(r.vec()), d = point(r.vec());
  add("apply", {J(v), J(a)}, J(apply(v, a)));
  add("apply", {J(v), J(*sphere_through(a, b, c, d))}, J(apply(v, *sphere_through(a, b, c, d))));
  add("apply", {J(v), J(*plane_through(a, b, c))}, J(apply(v, *plane_through(a, b, c))));
  add("apply", {J(v), J(line_through(a, b))}, J(apply(v, line_through(a, b))));
  add("apply", {J(v), J(*circle_through(a, b, c))}, J(apply(v, *circle_through(a, b, c))));
  add("apply", {J(v), J(point_pair(a, b))}, J(apply(v, point_pair(a, b))));
  add("apply", {J(v), J(flat_point(Vec3d{0.5, -1, 2}))}, J(apply(v, flat_point(Vec3d{0.5, -1, 2}))));
}

}  // namespace

int main() {
  Rng r;
  for (int k = 0; k < 8; ++k) {
    const Vec3d xa = r.vec(), xb = r.vec(), xc = r.vec(), xd = r.vec();
    const Point<double> a = point(xa), b = point(xb), c = point(xc), d = point(xd);
    const double rad = r.uniform(0.5, 2.0);
    add("point", {J(xa)}, J(a));
    add("Point.euclidean", {J(a)}, J(a.euclidean()));
    add("Point.squared_distance", {J(a), J(b)}, J(a.squared_distance(b)));
    add("sphere", {J(xa), J(rad)}, J(sphere(xa, rad)));
    add("sphere_r2", {J(xb), J(-rad)}, J(sphere_r2(xb, -rad)));
    const auto s4 = sphere_through(a, b, c, d);
    add("sphere_through", {J(a), J(b), J(c), J(d)}, J(s4));
    add("Sphere.centre", {J(*s4)}, J(s4->centre()));
    add("Sphere.radius", {J(*s4)}, J(s4->radius()));
    add("Sphere.signed_power", {J(*s4), J(point(xc * 0.5))}, J(s4->signed_power(point(xc * 0.5))));
    add("plane", {J(xc), J(rad)}, J(plane(xc, rad)));
    const auto p3 = plane_through(a, b, c);
    add("plane_through", {J(a), J(b), J(c)}, J(p3));
    add("Plane.normal", {J(*p3)}, J(p3->normal()));
    add("Plane.distance", {J(*p3)}, J(p3->distance()));
    add("Plane.signed_distance", {J(*p3), J(xd)}, J(p3->signed_distance(xd)));
    const Line<double> l = line_through(a, b);
    add("line_through", {J(a), J(b)}, J(l));
    add("line", {J(xa), J(xc)}, J(line(xa, xc)));
    add("Line.direction", {J(l)}, J(l.direction()));
    add("Line.moment", {J(l)}, J(l.moment()));
    add("Line.distance", {J(l), J(xd)}, J(l.distance(xd)));
    add("Line.closest_point", {J(l), J(xd)}, J(l.closest_point(xd)));
    const auto c3 = circle_through(a, b, c);
    add("circle_through", {J(a), J(b), J(c)}, J(c3));
    add("Circle.centre", {J(*c3)}, J(c3->centre()));
    add("Circle.radius", {J(*c3)}, J(c3->radius()));
    add("Circle.normal", {J(*c3)}, J(c3->normal()));
    add("Circle.carrier_plane", {J(*c3)}, J(c3->carrier_plane()));
    add("Circle.sphere", {J(*c3)}, J(c3->sphere()));
    add("Circle.from_centre_normal", {J(xa), J(xb), J(rad)}, J(Circle<double>::from_centre_normal(xa, xb, rad)));
    const PointPair<double> pp = point_pair(a, b);
    add("point_pair", {J(a), J(b)}, J(pp));
    add("PointPair.points", {J(pp)}, J(pp.points()));
    add("PointPair.centre", {J(pp)}, J(pp.centre()));
    add("PointPair.radius", {J(pp)}, J(pp.radius()));
    add("flat_point", {J(xd)}, J(flat_point(xd)));

    // meets
    const Sphere<double> s1 = sphere(xa, rad), s2 = sphere(xa + Vec3d{0.7, 0.2, -0.1}, 1.1), s3 = *s4;
    const Plane<double> pl = plane(xb, 0.3), pl2 = plane(xc, -0.4);
    add("meet", {J(s1), J(s2)}, J(meet(s1, s2)));
    add("meet", {J(pl), J(s1)}, J(meet(pl, s1)));
    add("meet", {J(s1), J(pl)}, J(meet(s1, pl)));
    add("meet", {J(pl), J(pl2)}, J(meet(pl, pl2)));
    add("meet", {J(l), J(pl)}, J(meet(l, pl)));
    add("meet", {J(l), J(s3)}, J(meet(l, s3)));
    add("meet", {J(*c3), J(s1)}, J(meet(*c3, s1)));
    add("meet", {J(*c3), J(pl)}, J(meet(*c3, pl)));
    add("meet", {J(s1), J(s2), J(s3)}, J(meet(s1, s2, s3)));
    // inversion and reflection
    add("invert", {J(s1), J(d)}, J(invert(s1, d)));
    add("invert", {J(s1), J(s2)}, J(invert(s1, s2)));
    add("invert", {J(s1), J(pl)}, J(invert(s1, pl)));
    add("invert", {J(s1), J(l)}, J(invert(s1, l)));
    add("invert", {J(s1), J(*c3)}, J(invert(s1, *c3)));
    add("invert", {J(s1), J(pp)}, J(invert(s1, pp)));
    add("invert", {J(s1), J(flat_point(xd))}, J(invert(s1, flat_point(xd))));
    add("reflect", {J(pl), J(d)}, J(reflect(pl, d)));
    add("reflect", {J(pl), J(l)}, J(reflect(pl, l)));
    add("project", {J(d), J(pl)}, J(project(d, pl)));
    add("project", {J(d), J(s1)}, J(project(d, s1)));

    // versors, Lie group, Jacobians
    const double angle = r.uniform(-3.1, 3.1);
    const Rotor<double> ro = rotor(xa, angle);
    add("rotor", {J(xa), J(angle)}, J(ro));
    add("rotor_between", {J(xa), J(xb)}, J(rotor_between(xa, xb)));
    add("Rotor.matrix", {J(ro)}, J(ro.matrix()));
    add("Rotor.rotate", {J(ro), J(xb)}, J(ro.rotate(xb)));
    add("Rotor.quaternion", {J(ro)}, J(ro.quaternion()));
    add("log", {J(ro)}, J(log(ro)));
    add("exp_rotor", {J(xc)}, J(exp_rotor(xc)));
    const Motor<double> mo(ro, xb), mo2(rotor(xc, 0.4), xd);
    add("motor", {J(ro), J(xb)}, J(mo));
    add("translator", {J(xc)}, J(translator(xc)));
    add("Motor.translation", {J(mo)}, J(mo.translation()));
    add("Motor.rotation_matrix", {J(mo)}, J(mo.rotation_matrix()));
    add("Motor.transform", {J(mo), J(xc)}, J(mo.transform(xc)));
    add("Motor.inverse", {J(mo)}, J(mo.inverse()));
    const Motor<double> neg(-static_cast<const Motor<double>::Base&>(mo));
    add("Motor.canonical", {J(neg)}, J(neg.canonical()));
    Mat6<double> Ja, Jb, Jl, Je, Ji;
    const Motor<double> cm = compose(mo, mo2, &Ja, &Jb);
    add("compose", {J(mo), J(mo2), true}, json::array({J(cm), J(Ja), J(Jb)}));
    const Motor<double> im = inverse(mo, &Ji);
    add("inverse", {J(mo), true}, json::array({J(im), J(Ji)}));
    const Twist<double> xi = log(mo, &Jl);
    add("log", {J(mo), true}, json::array({J(xi), J(Jl)}));
    const Twist<double> xi2{r.vec(), r.vec(-1.5, 1.5)};
    const Motor<double> em = exp(xi2, &Je);
    add("exp", {J(xi2), true}, json::array({J(em), J(Je)}));
    add("left_jacobian", {J(xi2)}, J(left_jacobian(xi2)));
    add("right_jacobian", {J(xi2)}, J(right_jacobian(xi2)));
    add("left_jacobian_inverse", {J(xi2)}, J(left_jacobian_inverse(xi2)));
    add("right_jacobian_inverse", {J(xi2)}, J(right_jacobian_inverse(xi2)));
    add("adjoint", {J(mo)}, J(adjoint(mo)));
    add("rplus", {J(mo), J(xi2)}, J(rplus(mo, xi2)));
    add("rminus", {J(mo), J(mo2)}, J(rminus(mo, mo2)));
    Mat3<double> Jyx;
    Mat<double, 3, 6> Jym;
    const Vec3d y = transform(mo, xd, &Jyx, &Jym);
    add("transform", {J(mo), J(xd), true}, json::array({J(y), J(Jyx), J(Jym)}));
    add("interpolate", {J(mo), J(mo2), J(0.3)}, J(interpolate(mo, mo2, 0.3)));
    Motor<double> pert = mo;
    for (int i = 0; i < 8; ++i) pert[i] += r.uniform(-1e-3, 1e-3);
    Mat<double, 8, 8> Jo;
    const Motor<double> om = orthogonalize(pert, &Jo);
    add("orthogonalize", {J(pert), true}, json::array({J(om), J(Jo)}));
    add("Motor.__mul__", {J(mo), J(mo2)}, J(mo * mo2));
    add("Rotor.__mul__", {J(ro), J(rotor(xc, 0.4))}, J(ro * rotor(xc, 0.4)));
    if (k == 0) {
      versor_cases(mo);
      versor_cases(ro);
      versor_cases(translator(xc));
    }
  }
  // batch: a motor applied to 50 points, against MotorMatrix point by point
  {
    const Motor<double> mo(rotor(Vec3d{0.3, -1, 0.2}, 2.0), Vec3d{10, -3, 0.5});
    json pts = json::array(), out = json::array();
    for (int i = 0; i < 50; ++i) {
      const Vec3d x = r.vec(-100, 100);
      pts.push_back(J(x));
      out.push_back(J(mo.transform(x)));
    }
    add("transform_points", {J(mo), pts}, out);
  }
  add_module_cases(cases);
  std::cout << json{{"cases", cases}}.dump() << "\n";
  return 0;
}
