// Geometry of the Table 1 entities and their meets against analytic truth.
#include <gtest/gtest.h>

#include "random.hpp"

using namespace horopter::cga;
using horopter::cga::test::max_diff;
using horopter::cga::test::Rng;

namespace {
template <class X>
double on(const Point<double>& p, const X& x) {
  // a point lies on an OPNS entity X when p∧X = 0
  return max_abs(static_cast<const Point<double>::Base&>(p) ^ static_cast<const typename X::Base&>(x));
}
}  // namespace

TEST(Entities, PointsLieOnWhatIsBuiltThroughThem) {
  Rng<double> rng(21);
  for (int k = 0; k < 50; ++k) {
    const auto a = point(rng.vec3(3)), b = point(rng.vec3(3)), c = point(rng.vec3(3)), d = point(rng.vec3(3));
    const auto s = sphere_through(a, b, c, d);
    ASSERT_TRUE(s.has_value());
    for (const auto& p : {a, b, c, d}) EXPECT_NEAR(s->signed_power(p), 0.0, 1e-9);
    // centre is equidistant, radius is that distance
    for (const auto& p : {a, b, c, d}) EXPECT_NEAR(norm(p.euclidean() - s->centre()), s->radius(), 1e-9);
    const auto pl = plane_through(a, b, c);
    ASSERT_TRUE(pl.has_value());
    for (const auto& p : {a, b, c}) EXPECT_NEAR(pl->signed_distance(p.euclidean()), 0.0, 1e-12);
    const Vec3d n = normalized(cross(b.euclidean() - a.euclidean(), c.euclidean() - a.euclidean()));
    EXPECT_LE(max_diff(pl->normal(), n), 1e-12);
    const auto l = line_through(a, b);
    EXPECT_LE(on(a, l), 1e-12);
    EXPECT_LE(on(b, l), 1e-12);
    EXPECT_NEAR(l.distance(c.euclidean()), norm(cross(c.euclidean() - a.euclidean(), normalized(b.euclidean() - a.euclidean()))), 1e-12);
    EXPECT_LE(max_diff(l.direction(), normalized(b.euclidean() - a.euclidean())), 1e-12);
    EXPECT_LE(max_diff(l.moment(), cross(a.euclidean(), l.direction())), 1e-12);
    const auto ci = circle_through(a, b, c);
    ASSERT_TRUE(ci.has_value());
    for (const auto& p : {a, b, c}) {
      EXPECT_LE(on(p, *ci), 1e-9);
      EXPECT_NEAR(norm(p.euclidean() - ci->centre()), ci->radius(), 1e-9);
    }
    EXPECT_NEAR(std::fabs(dot(ci->normal(), n)), 1.0, 1e-12);
    const auto pp = point_pair(a, b);
    const auto pts = pp.points();
    ASSERT_TRUE(pts.has_value());
    EXPECT_LE(max_diff(pts->first.euclidean(), a.euclidean()), 1e-12);
    EXPECT_LE(max_diff(pts->second.euclidean(), b.euclidean()), 1e-12);
    EXPECT_NEAR(pp.radius(), 0.5 * norm(a.euclidean() - b.euclidean()), 1e-12);
    EXPECT_LE(max_diff(pp.centre(), (a.euclidean() + b.euclidean()) * 0.5), 1e-12);
  }
}

TEST(Entities, DegenerateConstructionsAreReported) {
  const auto a = point(0.0, 0.0, 0.0), b = point(1.0, 0.0, 0.0), c = point(2.0, 0.0, 0.0), d = point(0.0, 1.0, 0.0);
  EXPECT_FALSE(plane_through(a, b, c).has_value());            // collinear
  EXPECT_FALSE(circle_through(a, b, c).has_value());           // collinear
  EXPECT_FALSE(sphere_through(a, b, d, point(1.0, 1.0, 0.0)).has_value());  // coplanar
}

TEST(Entities, PointSphereAndPlaneBasics) {
  const auto p = point(1.0, 2.0, 2.0);
  EXPECT_EQ(p.weight(), 1.0);
  EXPECT_EQ(p.euclidean(), (Vec3d{1, 2, 2}));
  EXPECT_EQ(p.get<blades::einf>(), 4.5);
  auto scaled = p;
  scaled *= -3.0;
  EXPECT_LE(max_diff(scaled.normalized(), p), 1e-15);
  EXPECT_NEAR(p.squared_distance(point(0.0, 0.0, 0.0)), 9.0, 1e-12);
  const auto s = sphere(Vec3d{1, 1, 1}, 2.0);
  EXPECT_NEAR(s.radius(), 2.0, 1e-15);
  EXPECT_FALSE(s.is_imaginary());
  const auto si = sphere_r2(Vec3d{0, 0, 0}, -4.0);
  EXPECT_TRUE(si.is_imaginary());
  EXPECT_NEAR(si.radius(), -2.0, 1e-15);
  const auto pl = plane(Vec3d{0, 0, 2}, 6.0);
  EXPECT_LE(max_diff(pl.normal(), Vec3d{0, 0, 1}), 0.0);
  EXPECT_NEAR(pl.distance(), 3.0, 1e-15);
  EXPECT_NEAR(scalar_product(static_cast<const Point<double>::Base&>(point(5.0, -2.0, 3.0)),
                             static_cast<const Point<double>::Base&>(pl)),
              0.0, 1e-15);
}

TEST(Meets, SphereSphereIsTheAnalyticCircle) {
  Rng<double> rng(22);
  for (int k = 0; k < 50; ++k) {
    const Vec3d c1 = rng.vec3(2), u = rng.unit3();
    const double r1 = rng.uniform(1, 2), r2 = rng.uniform(1, 2), dist = rng.uniform(0.2, 0.9) * (r1 + r2);
    if (dist < std::fabs(r1 - r2)) continue;
    const Vec3d c2 = c1 + u * dist;
    const auto zo = meet(sphere(c1, r1), sphere(c2, r2));
    ASSERT_TRUE(zo.has_value());
    const Circle<double>& z = *zo;
    // analytic circle: centre along u at h from c1, radius √(r1² − h²)
    const double h = (dist * dist + r1 * r1 - r2 * r2) / (2 * dist);
    EXPECT_LE(max_diff(z.centre(), c1 + u * h), 1e-10);
    EXPECT_NEAR(z.radius(), std::sqrt(r1 * r1 - h * h), 1e-10);
    EXPECT_NEAR(dot(z.normal(), u), 1.0, 1e-10);  // from the first centre to the second
  }
  // disjoint spheres: an imaginary circle
  EXPECT_TRUE(meet(sphere(Vec3d{0, 0, 0}, 1.0), sphere(Vec3d{3, 0, 0}, 1.0))->is_imaginary());
  // concentric spheres meet in no circle
  EXPECT_FALSE(meet(sphere(Vec3d{1, 2, 3}, 1.0), sphere(Vec3d{1, 2, 3}, 2.0)).has_value());
  EXPECT_FALSE(meet(sphere(Vec3d{1, 2, 3}, 1.0), sphere(Vec3d{1, 2, 3}, 1.0)).has_value());
}

TEST(Meets, PlaneSphereCircleSphereLineSphere) {
  const auto s = sphere(Vec3d{0, 0, 0}, 2.0);
  const auto z = meet(plane(Vec3d{0, 0, 1}, 1.0), s);
  EXPECT_LE(max_diff(z.centre(), Vec3d{0, 0, 1}), 1e-12);
  EXPECT_NEAR(z.radius(), std::sqrt(3.0), 1e-12);
  // that circle met with the unit sphere about (√3, 0, 1): x = 5/(2√3), y = ±√(3 − x²), z = 1
  const auto pts = meet(z, sphere(Vec3d{std::sqrt(3.0), 0, 1}, 1.0)).points();
  ASSERT_TRUE(pts.has_value());
  const double xa = 5 / (2 * std::sqrt(3.0)), ya = std::sqrt(3 - xa * xa);
  EXPECT_LE(std::fmin(max_diff(pts->first.euclidean(), Vec3d{xa, -ya, 1}), max_diff(pts->first.euclidean(), Vec3d{xa, ya, 1})), 1e-12);
  EXPECT_NEAR(pts->first.euclidean().y + pts->second.euclidean().y, 0.0, 1e-12);
  EXPECT_NEAR(pts->first.euclidean().x, xa, 1e-12);
  EXPECT_NEAR(pts->second.euclidean().x, xa, 1e-12);
  // the unit sphere about (√3, 0, 0) only touches that circle: a tangent pair at (√3, 0, 1)
  const auto tangent = meet(z, sphere(Vec3d{std::sqrt(3.0), 0, 0}, 1.0));
  EXPECT_NEAR(tangent.square() / std::pow(scalar_product(tangent.carrier(), tangent.carrier()), 2), 0.0, 1e-12);
  const auto tp = tangent.points(1e-12);
  ASSERT_TRUE(tp.has_value());
  EXPECT_LE(max_diff(tp->first.euclidean(), Vec3d{std::sqrt(3.0), 0, 1}), 1e-6);
  // the circle x² + y² = 3, z = 1 meets the plane x = 1 at (1, ±√2, 1)
  const auto cp = meet(z, plane(Vec3d{1, 0, 0}, 1.0)).points();
  ASSERT_TRUE(cp.has_value());
  EXPECT_NEAR(std::fabs(cp->first.euclidean().y), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(cp->first.euclidean().y + cp->second.euclidean().y, 0.0, 1e-12);
  EXPECT_NEAR(cp->first.euclidean().x, 1.0, 1e-12);
  EXPECT_NEAR(cp->second.euclidean().z, 1.0, 1e-12);
  // line through the origin along x meets the radius-2 sphere at ±2
  const auto lp = meet(line(Vec3d{0, 0, 0}, Vec3d{1, 0, 0}), s).points();
  ASSERT_TRUE(lp.has_value());
  EXPECT_NEAR(std::fabs(lp->first.euclidean().x), 2.0, 1e-12);
  EXPECT_NEAR(lp->first.euclidean().x + lp->second.euclidean().x, 0.0, 1e-12);
  // a line that misses: imaginary pair
  EXPECT_FALSE(meet(line(Vec3d{0, 0, 3}, Vec3d{1, 0, 0}), s).points().has_value());
  // three spheres: the two points (0, ±√3... ) of unit-radius spheres at the corners of a triangle
  const auto p3 = meet(sphere(Vec3d{1, 0, 0}, 1.5), sphere(Vec3d{-1, 0, 0}, 1.5), sphere(Vec3d{0, 1, 0}, 1.5)).points();
  ASSERT_TRUE(p3.has_value());
  for (const auto& p : {p3->first, p3->second}) {
    EXPECT_NEAR(norm(p.euclidean() - Vec3d{1, 0, 0}), 1.5, 1e-12);
    EXPECT_NEAR(norm(p.euclidean() - Vec3d{-1, 0, 0}), 1.5, 1e-12);
    EXPECT_NEAR(norm(p.euclidean() - Vec3d{0, 1, 0}), 1.5, 1e-12);
  }
}

TEST(Meets, TangentSpheresGiveADegeneratePointPair) {
  // two spheres touching at (1,0,0) and a line through the touching point
  const auto s1 = sphere(Vec3d{0, 0, 0}, 1.0), s2 = sphere(Vec3d{2, 0, 0}, 1.0);
  const auto z = meet(s1, s2);
  ASSERT_TRUE(z.has_value());
  EXPECT_NEAR(z->radius_squared(), 0.0, 1e-15);
  EXPECT_LE(max_diff(z->centre(), Vec3d{1, 0, 0}), 1e-15);
  // tangent line: the meet is a point pair with P² = 0, points() gives the touching point twice
  const auto pp = meet(line(Vec3d{1, -1, 0}, Vec3d{0, 1, 0}), s1);
  EXPECT_NEAR(pp.square(), 0.0, 1e-14);
  const auto pts = pp.points(1e-12);
  ASSERT_TRUE(pts.has_value());
  EXPECT_FALSE(std::isnan(pts->first.euclidean().x));
  EXPECT_LE(max_diff(pts->first.euclidean(), Vec3d{1, 0, 0}), 1e-7);
  EXPECT_LE(max_diff(pts->second.euclidean(), Vec3d{1, 0, 0}), 1e-7);
}

TEST(Meets, PlanePlaneAndLinePlane) {
  Rng<double> rng(23);
  for (int k = 0; k < 50; ++k) {
    const Vec3d n1 = rng.unit3(), n2 = rng.unit3();
    const double d1 = rng.uniform(-2, 2), d2 = rng.uniform(-2, 2);
    const auto lo = meet(plane(n1, d1), plane(n2, d2));
    ASSERT_TRUE(lo.has_value());
    const Line<double>& l = *lo;
    EXPECT_NEAR(dot(l.direction(), normalized(cross(n1, n2))), 1.0, 1e-10);
    const Vec3d p = l.closest_point_to_origin();
    EXPECT_NEAR(dot(n1, p), d1, 1e-9);
    EXPECT_NEAR(dot(n2, p), d2, 1e-9);
    // that line meets a third plane in the point solving all three equations
    const Vec3d n3 = rng.unit3();
    const double d3 = rng.uniform(-2, 2);
    const auto f = meet(l, plane(n3, d3));
    ASSERT_TRUE(f.has_value());
    const Vec3d x = f->euclidean();
    EXPECT_NEAR(dot(n1, x), d1, 1e-8);
    EXPECT_NEAR(dot(n2, x), d2, 1e-8);
    EXPECT_NEAR(dot(n3, x), d3, 1e-8);
  }
  // parallel line and plane, parallel planes: no point, no line (the plain wedge: weight 0)
  EXPECT_FALSE(meet(line(Vec3d{0, 0, 1}, Vec3d{1, 0, 0}), plane(Vec3d{0, 0, 1}, 0.0)).has_value());
  EXPECT_EQ(fast::meet(line(Vec3d{0, 0, 1}, Vec3d{1, 0, 0}), plane(Vec3d{0, 0, 1}, 0.0)).weight(), 0.0);
  EXPECT_FALSE(meet(plane(Vec3d{0, 0, 1}, 0.0), plane(Vec3d{0, 0, 2}, 3.0)).has_value());
  EXPECT_FALSE(meet(plane(Vec3d{0, 0, 1}, 0.0), plane(Vec3d{0, 0, -1}, 3.0)).has_value());
}

TEST(Meets, GeneralMeetThroughDualsAgreesWithTheTypedOnes) {
  const auto s1 = sphere(Vec3d{0, 0, 0}, 1.0), s2 = sphere(Vec3d{1, 0.5, 0}, 1.2);
  const auto z = *meet(s1, s2);
  // OPNS spheres (undual of IPNS) through the general meet give the same circle up to scale
  const auto g = meet(undual(static_cast<const Sphere<double>::Base&>(s1)), undual(static_cast<const Sphere<double>::Base&>(s2)));
  const Circle<double> zg(g.project<blades::trivector>());
  EXPECT_LE(max_diff(zg.centre(), z.centre()), 1e-12);
  EXPECT_NEAR(zg.radius(), z.radius(), 1e-12);
}

TEST(Versors, InversionSendsDistanceRToOneOverR) {
  Rng<double> rng(24);
  const auto unit = sphere(Vec3d{0, 0, 0}, 1.0);
  for (int k = 0; k < 50; ++k) {
    const Vec3d u = rng.unit3();
    const double r = rng.uniform(0.1, 5);
    const auto q = invert(unit, point(u * r));
    ASSERT_TRUE(q.has_value());
    EXPECT_NEAR(q->weight(), 1.0, 1e-15);
    EXPECT_LE(max_diff(q->euclidean(), u * (1.0 / r)), 1e-12);
    // e+ is that reflection: e+ = −(unit sphere at the origin)
    const auto q2 = apply(eplus<double>(), point(u * r));
    EXPECT_LE(max_diff(q2.euclidean(), u * (1.0 / r)), 1e-12);
    // inversion in a sphere of radius k about c: |x' − c| = k²/|x − c|
    const Vec3d c = rng.vec3(2);
    const double kk = rng.uniform(0.5, 3);
    const auto q3 = invert(sphere(c, kk), point(c + u * r));
    EXPECT_LE(max_diff(q3->euclidean(), c + u * (kk * kk / r)), 1e-11);
  }
}

TEST(Versors, ReflectionsAreOddVersors) {
  Rng<double> rng(25);
  for (int k = 0; k < 50; ++k) {
    const Vec3d n = rng.unit3();
    const double d = rng.uniform(-2, 2);
    const auto pl = plane(n, d);
    const Vec3d x = rng.vec3(3);
    const auto q = reflect(pl, point(x));
    EXPECT_NEAR(q.weight(), 1.0, 1e-15);
    EXPECT_LE(max_diff(q.euclidean(), x - n * (2 * (dot(n, x) - d))), 1e-12);
    // a plane reflected in a plane is a plane with the mirrored normal
    const Vec3d m = rng.unit3();
    const double e = rng.uniform(-2, 2);
    const auto p2 = reflect(pl, plane(m, e));
    const Vec3d mr = m - n * (2 * dot(n, m));
    // odd versor: m ↦ −n m n⁻¹ = m − 2(n·m)n, the mirrored normal itself (not its negative)
    EXPECT_LE(max_diff(p2.normal(), mr), 1e-12);
    // a point of the mirrored plane: the reflection of a point of the original
    const Vec3d on = m * e;
    EXPECT_NEAR(p2.signed_distance(reflect(pl, point(on)).euclidean()), 0.0, 1e-11);
  }
}

TEST(Versors, DilationAndProjection) {
  const auto q = apply(dilator(Vec3d{1, 1, 1}, 3.0), point(2.0, 1.0, 0.0));
  EXPECT_LE(max_diff(q.euclidean(), Vec3d{4, 1, -2}), 1e-12);
  const auto pp = project(point(1.0, 2.0, 5.0), plane(Vec3d{0, 0, 1}, 1.0));
  EXPECT_LE(max_diff(pp.euclidean(), Vec3d{1, 2, 1}), 1e-15);
  const auto ps = project(point(0.0, 0.0, 5.0), sphere(Vec3d{0, 0, 1}, 2.0));
  EXPECT_LE(max_diff(ps.euclidean(), Vec3d{0, 0, 3}), 1e-15);
  // transversor: inversion ∘ translation ∘ inversion
  const Vec3d f{0.3, -0.2, 0.1}, x{0.5, 0.7, -0.4};
  const auto k = apply(transversor(f), point(x));
  const auto unit = sphere(Vec3d{0, 0, 0}, 1.0);
  const auto ref = invert(unit, apply(Translator<double>(-f), *invert(unit, point(x))));
  EXPECT_LE(max_diff(k.euclidean(), ref->euclidean()), 1e-12);
  // the centre goes to infinity: reported, not NaN
  EXPECT_FALSE(invert(unit, point(0.0, 0.0, 0.0)).has_value());
  EXPECT_FALSE(invert(sphere(Vec3d{1, 2, 3}, 2.0), point(1.0, 2.0, 3.0)).has_value());
}
