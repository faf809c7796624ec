// A translation unit that includes the umbrella header and uses every
// operation of the algebra core once: its compile time is recorded in
// docs/benchmarks.md (target < 15 s). Built as an object library by the
// default build (bench/CMakeLists.txt); it has no main().
#include "horopter/cga.hpp"

namespace horopter::cga {

double m_canonical(double s) { return Motor<double>(rotor(Vec3d{1, 0, 0}, s), Vec3d{0, 0, 1}).canonical()[0]; }

double all_ops_tu(double s) {
  const auto a = point(s, 2 * s, 3.0), b = point(-s, 0.5, 2.0), c = point(1.0, s, -1.0), d = point(0.3, -0.2, s);
  // products on the sparse types and the dense one
  const auto gp = static_cast<const Point<double>::Base&>(a) * static_cast<const Point<double>::Base&>(b);
  const auto op = static_cast<const Point<double>::Base&>(a) ^ static_cast<const Point<double>::Base&>(b);
  const auto lc1 = static_cast<const Point<double>::Base&>(a) | op;
  const auto rc1 = rc(op, static_cast<const Point<double>::Base&>(a));
  const double sp = scalar_product(op, op);
  const auto inv = involute(gp), cj = conjugate(gp), rv = ~gp;
  const auto du = undual(dual(op));
  const Multivector<double> m1(gp), m2(op);
  const auto dm = (m1 * m2) + (m1 ^ m2) + (m1 | m2) + rc(m1, m2) + ~m1 + involute(m1) + conjugate(m2) + dual(m1) +
                  undual(m2) + m1.grade(2) + m1.exp();
  const auto minv = m1.inverse();
  // entities and extractors
  const auto sph = sphere_through(a, b, c, d);
  const auto pl = plane_through(a, b, c);
  const auto ln = line_through(a, b);
  const auto ci = circle_through(a, b, c);
  const auto pp = point_pair(a, b);
  const auto fp = *meet(ln, *pl);
  const auto z1 = *meet(*sph, sphere(Vec3d{0, 0, 0}, 2.0));
  const auto z2 = meet(*pl, *sph);
  const auto p1 = meet(*ci, *sph);
  const auto p2 = meet(ln, *sph);
  const auto p3 = meet(*sph, sphere(Vec3d{1, 0, 0}, 2.0), sphere(Vec3d{0, 1, 0}, 2.0));
  const auto l2 = *meet(*pl, plane(Vec3d{0, 1, 0}, 1.0));
  const auto f1 = fast::sphere_through(a, b, c, d);
  const auto f2 = fast::plane_through(a, b, c);
  const auto f3 = fast::circle_through(a, b, c);
  const auto f4 = fast::meet(*sph, sphere(Vec3d{0, 0, 0}, 2.0));
  const auto f5 = fast::meet(*pl, plane(Vec3d{0, 1, 0}, 1.0));
  const auto f6 = fast::meet(*pl, *sph);
  const auto f7 = fast::meet(ln, *pl);
  const auto g = meet(op, rv);
  double acc = sp + max_abs(lc1) + max_abs(rc1) + norm(gp) + norm2(inv) + max_abs(cj) + max_abs(du) + dm.max_abs() + (minv ? (*minv)[0] : 0.0);
  acc += sph->radius() + sph->centre().x + pl->normal().y + pl->distance() + ln.direction().x + ln.moment().y +
         ln.distance(Vec3d{1, 1, 1}) + ci->radius() + ci->normal().z + pp.radius() + fp.euclidean().x +
         z1.radius_squared() + z2.centre().y + p1.square() + p2.square() + p3.square() + l2.direction().z + max_abs(g);
  acc += f1.weight() + f2.distance() + f3.radius() + f4.radius() + f5.direction().x + f6.radius() + f7.weight() +
         (sph->is_plane() ? 1.0 : 0.0) + (ci->is_line() ? 1.0 : 0.0) + m_canonical(s);
  if (const auto pts = pp.points()) acc += pts->first.euclidean().x;
  // versors
  const auto r = rotor(Vec3d{0, 0, 1}, s);
  const auto r2 = rotor_between(Vec3d{1, 0, 0}, Vec3d{0, 1, s});
  const Motor<double> m(r * r2, Vec3d{1, 2, 3});
  const auto mo = orthogonalize(m);
  Mat<double, 8, 8> Jo;
  orthogonalize(m, &Jo);
  Mat6<double> J1, J2, J3, J4;
  Mat3<double> Jx;
  Mat<double, 3, 6> JM;
  const auto xi = log(m, &J1);
  const auto me = exp(xi, &J2);
  const auto mc = compose(m, me, &J3, &J4);
  const auto y = transform(m, Vec3d{1, 2, 3}, &Jx, &JM);
  const auto mi = interpolate(m, mc, 0.5);
  const auto ad = adjoint(mi);
  const auto jl = left_jacobian(xi) * left_jacobian_inverse(xi) * right_jacobian(xi) * right_jacobian_inverse(xi);
  acc += mo[0] + Jo(0, 0) + J1(0, 0) + J2(1, 1) + J3(2, 2) + J4(3, 3) + y.x + Jx(0, 0) + JM(0, 0) + ad(5, 5) + jl(0, 0);
  acc += apply(m, *sph).radius() + apply(m, *pl).distance() + apply(m, ln).direction().x + apply(m, *ci).radius() +
         apply(m, pp).radius() + reflect(*pl, a).euclidean().x + invert(*sph, b)->euclidean().y +
         invert(*sph, *pl).weight() + invert(*sph, ln).radius() + invert(*sph, fp).square() +
         apply(dilator(Vec3d{1, 1, 1}, 2.0), c).euclidean().z + apply(transversor(Vec3d{0.1, 0, 0}), d).weight() +
         project(a, *pl).euclidean().x + project(a, *sph).euclidean().y + log(r).z + exp_rotor(Vec3d{0.1, 0.2, 0.3})[0];
  Point<double> out[2];
  transform_points(m, &a, out, 1);
  acc += out[0].euclidean().x + MotorMatrix<double>(m)(b).euclidean().y;
  acc += static_cast<double>(to_string(m).size() + to_string(dm).size());
  return acc;
}

}  // namespace horopter::cga
