// What the API promises beyond the algebra: result types that hold the
// result (compile-time), round-or-flat spheres and circles, the plain
// cga::fast constructions against the checked ones, the order of every
// point pair, the float distance beyond which a radius is lost, and the
// debug assertions of the unit formulas.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <type_traits>

#include "random.hpp"

using namespace horopter::cga;
using horopter::cga::test::max_diff;
using horopter::cga::test::Rng;

namespace {
constexpr double eps = std::numeric_limits<double>::epsilon();
using S = Sphere<double>;
using P = Plane<double>;
using M = Motor<double>;
template <class V, class X>
using Img = decltype(apply(std::declval<const V&>(), std::declval<const X&>()));

// Inversions change the kind of entity; motors and reflections in planes do not.
static_assert(std::is_same_v<decltype(invert(std::declval<S>(), std::declval<P>())), S>);
static_assert(std::is_same_v<decltype(invert(std::declval<S>(), std::declval<Line<double>>())), Circle<double>>);
static_assert(std::is_same_v<decltype(invert(std::declval<S>(), std::declval<FlatPoint<double>>())), PointPair<double>>);
static_assert(std::is_same_v<decltype(invert(std::declval<S>(), std::declval<Circle<double>>())), Circle<double>>);
static_assert(std::is_same_v<decltype(invert(std::declval<S>(), std::declval<S>())), S>);
static_assert(std::is_same_v<decltype(invert(std::declval<S>(), std::declval<Point<double>>())), std::optional<Point<double>>>);
static_assert(std::is_same_v<Img<M, P>, P>);
static_assert(std::is_same_v<Img<M, Line<double>>, Line<double>>);
static_assert(std::is_same_v<Img<M, FlatPoint<double>>, FlatPoint<double>>);
static_assert(std::is_same_v<Img<M, Point<double>>, Point<double>>);
static_assert(std::is_same_v<Img<Rotor<double>, S>, S>);
static_assert(std::is_same_v<Img<P, Line<double>>, Line<double>>);
static_assert(std::is_same_v<Img<P, P>, P>);
static_assert(std::is_same_v<Img<Mv<double, blades::transversor>, P>, S>);  // a transversor bends planes
}  // namespace

TEST(RoundOrFlat, InversionThroughTheCentreGivesPlanesAndLines) {
  const auto unit = sphere(Vec3d{0, 0, 0}, 1.0);
  // a plane through the centre stays a plane: a flat Sphere
  const S img = invert(unit, plane(Vec3d{0, 1, 1}, 0.0));
  EXPECT_TRUE(img.is_plane());
  const auto pl = img.plane();
  ASSERT_TRUE(pl.has_value());
  EXPECT_NEAR(std::fabs(dot(pl->normal(), normalized(Vec3d{0, 1, 1}))), 1.0, 1e-15);
  EXPECT_NEAR(pl->distance(), 0.0, 1e-15);
  // a plane not through it becomes a round sphere through the centre
  const S round = invert(unit, plane(Vec3d{0, 0, 1}, 2.0));
  EXPECT_FALSE(round.is_plane());
  EXPECT_FALSE(round.plane().has_value());
  EXPECT_NEAR(round.signed_power(point(0.0, 0.0, 0.0)), 0.0, 1e-15);
  // a sphere through the centre becomes a plane: z = 2 again
  const S back = invert(unit, round);
  ASSERT_TRUE(back.plane().has_value());
  EXPECT_LE(max_diff(back.plane()->normal(), Vec3d{0, 0, 1}), 1e-15);
  EXPECT_NEAR(back.plane()->distance(), 2.0, 1e-14);
  // a circle through the centre becomes a line, a line a circle through the centre
  const auto z = circle_through(point(0.0, 0.0, 0.0), point(1.0, 0.0, 0.0), point(0.0, 1.0, 0.0));
  ASSERT_TRUE(z.has_value());
  EXPECT_FALSE(z->is_line());
  const Circle<double> flat = invert(unit, *z);
  EXPECT_TRUE(flat.is_line());
  const Circle<double> round_again = invert(unit, line(Vec3d{0, 0, 2}, Vec3d{1, 0, 0}));
  EXPECT_FALSE(round_again.is_line());
  EXPECT_LE(max_diff(round_again.centre(), Vec3d{0, 0, 0.25}), 1e-15);
  // a plane is a Sphere of weight 0 by construction too
  EXPECT_TRUE(S(plane(Vec3d{1, 0, 0}, 3.0)).is_plane());
  EXPECT_FALSE(sphere(Vec3d{1e6, 0, 0}, 1.0).is_plane());
}

TEST(FastPaths, AgreeWithTheCheckedConstructionsNearTheOrigin) {
  Rng<double> rng(201);
  for (int k = 0; k < 30; ++k) {
    const auto a = point(rng.vec3(2)), b = point(rng.vec3(2)), c = point(rng.vec3(2)), d = point(rng.vec3(2));
    const auto s = sphere_through(a, b, c, d);
    ASSERT_TRUE(s.has_value());
    const S sf = fast::sphere_through(a, b, c, d);
    EXPECT_LE(max_diff(sf.normalized(), *s), 1e-9);
    const auto pl = plane_through(a, b, c);
    const P pf = fast::plane_through(a, b, c);
    EXPECT_LE(max_diff(pf.normalized_plane(), *pl), 1e-12);  // orientation included
    const auto z = circle_through(a, b, c);
    const Circle<double> zf = fast::circle_through(a, b, c);
    EXPECT_LE(max_diff(zf.normal(), z->normal()), 1e-10);
    EXPECT_LE(max_diff(zf.centre(), z->centre()), 1e-9);
    EXPECT_NEAR(zf.radius(), z->radius(), 1e-9);
    const S s1 = sphere(rng.vec3(1), 1.0), s2 = sphere(rng.vec3(1), 1.2);
    const auto m = meet(s1, s2);
    const Circle<double> mf = fast::meet(s1, s2);
    EXPECT_LE(max_diff(mf.normal(), m->normal()), 1e-12);
    EXPECT_LE(max_diff(mf.centre(), m->centre()), 1e-12);
    EXPECT_NEAR(mf.radius_squared(), m->radius_squared(), 1e-12);
    const P p1 = plane(rng.unit3(), 0.5), p2 = plane(rng.unit3(), -0.3);
    EXPECT_LE(max_diff(fast::meet(p1, p2).direction(), meet(p1, p2)->direction()), 1e-12);
    EXPECT_LE(max_diff(fast::meet(p1, s1).normal(), meet(p1, s1).normal()), 1e-12);
    EXPECT_LE(max_diff(fast::meet(p1, s1).centre(), meet(p1, s1).centre()), 1e-12);
  }
}

TEST(FastPaths, ThePlainWedgeLosesDigitsFarFromTheOriginAndTheLocalOneDoesNot) {
  // a unit sphere through four points 10 km away, in double
  Rng<double> rng(203);
  const Vec3d c = normalized(Vec3d{1, 0.7, -0.4}) * 1e4;
  double worst_fast = 0, worst_local = 0, worst_plain = 0;
  using B = Point<double>::Base;
  for (int k = 0; k < 50; ++k) {
    Point<double> p[4];
    for (auto& q : p) q = point(c + rng.unit3());
    const auto sl = sphere_through(p[0], p[1], p[2], p[3]);
    if (!sl) continue;  // a badly shaped draw
    const Vec3d truth = sl->centre();
    worst_local = std::max(worst_local, norm(truth - c));
    worst_fast = std::max(worst_fast, norm(fast::sphere_through(p[0], p[1], p[2], p[3]).normalized().centre() - c));
    const S plain(dual(((B(p[0]) ^ B(p[1])) ^ B(p[2])) ^ B(p[3])).template project<blades::vector>());
    worst_plain = std::max(worst_plain, norm(plain.normalized().centre() - c));
  }
  EXPECT_LT(worst_local, 1e-9);  // 32 ε (|c| + ρ) = 7e-11 for a good shape
  EXPECT_GT(worst_plain, 1e-4);   // centimetres: the term-by-term wedge cancels |x|⁴-sized terms
  // fast::sphere_through wedges the differences to the first point: it loses
  // ε |c|²/ρ (2e-8 here), still far more than the local construction
  EXPECT_LT(worst_fast, 64 * eps * 1e8);
  EXPECT_GT(worst_fast, 10 * worst_local);
}

// dual(a ∧ b) and undual(a ∧ b) with the dual folded into the wedge's table:
// the same sums, each term's sign flipped instead of the sum's.
TEST(FastPaths, DualOfTheWedgeIsOneProduct) {
  Rng<double> rng(204);
  using All = Mv<double, blades::all>;
  for (int k = 0; k < 20; ++k) {
    const auto v1 = rng.mv<blades::vector>(), v2 = rng.mv<blades::vector>();
    const auto b = rng.mv<blades::bivector>();
    const auto t = rng.mv<blades::trivector>();
    EXPECT_LE(max_diff(All(dual_outer(v1, v2)), All(dual(v1 ^ v2))), 1e-15);
    EXPECT_LE(max_diff(All(undual_outer(v1, v2)), All(undual(v1 ^ v2))), 1e-15);
    EXPECT_LE(max_diff(All(dual_outer(b, v1)), All(dual(b ^ v1))), 1e-15);
    EXPECT_LE(max_diff(All(undual_outer(t, v2)), All(undual(t ^ v2))), 1e-15);
    EXPECT_LE(max_diff(All(dual_outer(t, b)), All(dual(t ^ b))), 1e-15);
    // Circle::from_ipns writes dual(K) slot by slot
    const Vec3d bm = rng.vec3(2), N = rng.vec3(2), M = rng.vec3(2);
    const double D = rng.uniform(-2, 2);
    const Mv<double, blades::bivector> K({bm.z, -bm.y, bm.x, -N.x, -N.y, -N.z, M.x, M.y, M.z, D});
    EXPECT_EQ(max_diff(All(Circle<double>::from_ipns(bm, N, M, D)), All(dual(K))), 0.0);
  }
  // a NaN input stays NaN in every slot it reaches
  auto v = rng.mv<blades::vector>();
  const auto w = rng.mv<blades::vector>();
  v[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(max_diff(All(dual_outer(v, w)), All(dual(v ^ w)))));
}

// fast::sphere_through takes differences for unit-weight points and the
// term-by-term wedge otherwise: the same sphere up to the positive scale of
// the weights, and the plain dual(a∧b∧c∧d) near the origin.
TEST(FastPaths, SphereThroughPointsOfAnyWeight) {
  Rng<double> rng(205);
  using B = Point<double>::Base;
  for (int k = 0; k < 30; ++k) {
    const auto a = point(rng.vec3(2)), b = point(rng.vec3(2)), c = point(rng.vec3(2)), d = point(rng.vec3(2));
    const S unit = fast::sphere_through(a, b, c, d);
    const S plain(dual(((B(a) ^ B(b)) ^ B(c)) ^ B(d)).template project<blades::vector>());
    EXPECT_LE(max_diff(unit, plain), 1e-12 * (1 + max_abs(unit)));
    const Point<double> a2(B(a) * 2.0), c2(B(c) * 0.25);
    const S weighted = fast::sphere_through(a2, b, c2, d);
    EXPECT_LE(max_diff(weighted.normalized(), unit.normalized()), 1e-9);
    EXPECT_GT(weighted.weight() * unit.weight(), 0.0);  // same orientation
  }
  // in float: the same sphere as the double construction from the same points
  Rng<float> rf(208);
  using Bf = Point<float>::Base;
  for (int k = 0; k < 30; ++k) {
    const Vec3<float> x[4] = {rf.vec3(2), rf.vec3(2), rf.vec3(2), rf.vec3(2)};
    const auto sd = sphere_through(point(Vec3d{x[0].x, x[0].y, x[0].z}), point(Vec3d{x[1].x, x[1].y, x[1].z}),
                                   point(Vec3d{x[2].x, x[2].y, x[2].z}), point(Vec3d{x[3].x, x[3].y, x[3].z}));
    if (!sd || sd->radius() > 20) continue;  // a badly shaped draw
    const Sphere<float> sf = fast::sphere_through(point(x[0]), point(x[1]), point(x[2]), point(x[3]));
    const Sphere<float> sp(dual(((Bf(point(x[0])) ^ Bf(point(x[1]))) ^ Bf(point(x[2]))) ^ Bf(point(x[3])))
                               .template project<blades::vector>());
    const Vec3<float> cf = sf.normalized().centre(), cp = sp.normalized().centre();
    const Vec3d c = sd->centre();
    const double tol = 1e-4 * (1 + sd->radius() * sd->radius());
    EXPECT_LE(norm(Vec3d{cf.x, cf.y, cf.z} - c), tol) << k;
    EXPECT_LE(norm(Vec3d{cp.x, cp.y, cp.z} - c), tol) << k;
  }
}

// meet(sphere, sphere) from the centre difference, against the analytic
// circle: spheres of radius 5 with centres 6 apart meet in the circle of
// radius 4 at 3 from the first centre, normal toward the second; at every
// offset, and for spheres of any weight (either sign).
TEST(MeetOfTwoSpheres, AnalyticCircleAtEveryOffsetAndWeight) {
  Rng<double> rng(206);
  for (const double off : {0.0, 1e2, 1e3, 1e4}) {
    for (int k = 0; k < 10; ++k) {
      const Vec3d c1 = rng.unit3() * off, u = rng.unit3();
      const S s1 = sphere(c1, 5.0), s2 = sphere(c1 + u * 6.0, 5.0);
      for (const double w : {1.0, 3.0, -0.5}) {
        const auto z = meet(S(S::Base(s1) * w), s2);
        ASSERT_TRUE(z.has_value());
        const double tol = 64 * eps * (1 + off * off / 4);
        EXPECT_LE(norm(z->centre() - (c1 + u * 3.0)), tol) << off << " " << w;
        EXPECT_NEAR(z->radius(), 4.0, tol) << off << " " << w;
        EXPECT_LE(max_diff(z->normal(), u), 1e-12) << off << " " << w;
      }
    }
  }
  EXPECT_FALSE(meet(sphere(Vec3d{1e4, 0, 0}, 1.0), sphere(Vec3d{1e4, 0, 0}, 2.0)).has_value());
  EXPECT_FALSE(meet(sphere(Vec3d{0, 0, 0}, 1.0), sphere(Vec3d{0, 0, 0}, 1.0)).has_value());
}

TEST(Orientation, OrderOfThePointPairsOfEveryMeet) {
  Rng<double> rng(202);
  int n = 0;
  for (int k = 0; k < 40; ++k) {
    // circle ∩ sphere and circle ∩ plane: (p − c) × (q − c) along the circle's normal
    const auto z = circle_through(point(rng.vec3(2)), point(rng.vec3(2)), point(rng.vec3(2)));
    ASSERT_TRUE(z.has_value());
    const Vec3d c = z->centre(), nz = z->normal();
    const Vec3d onz = c + normalized(cross(nz, rng.unit3())) * z->radius();  // a point of the circle
    const auto ps = meet(*z, sphere(onz, 0.5 * z->radius())).points();
    ASSERT_TRUE(ps.has_value());
    EXPECT_GT(dot(cross(ps->first.euclidean() - c, ps->second.euclidean() - c), nz), 0.0);
    const Vec3d mdir = normalized(cross(nz, rng.unit3()));
    const auto pp = meet(*z, plane(mdir, dot(mdir, c) + 0.3 * z->radius())).points();
    ASSERT_TRUE(pp.has_value());
    EXPECT_GT(dot(cross(pp->first.euclidean() - c, pp->second.euclidean() - c), nz), 0.0);
    ++n;
    // three spheres: q − p along (c2 − c1) × (c3 − c1)
    const Vec3d c1 = rng.vec3(1), c2 = rng.vec3(1), c3 = rng.vec3(1);
    const auto p3 = meet(sphere(c1, 1.5), sphere(c2, 1.5), sphere(c3, 1.5)).points();
    if (p3) {
      EXPECT_GT(dot(p3->second.euclidean() - p3->first.euclidean(), cross(c2 - c1, c3 - c1)), 0.0);
      ++n;
    }
  }
  EXPECT_GT(n, 20);
  // a circle lying on the sphere: the wedge is zero, and so no points
  const auto s = sphere(Vec3d{0, 0, 0}, 1.0);
  const auto on = meet(plane(Vec3d{0, 0, 1}, 0.5), s);
  EXPECT_FALSE(meet(on, s).points().has_value());
  EXPECT_FALSE(PointPair<double>().points().has_value());
}

TEST(FloatLimits, RadiusIsLostBeyondAboutThreeKilometres) {
  // ρ = 1 m: the stored ½(|c|² − ρ²) holds ρ while ρ² > ε|c|², |c| < 1/√ε = 2.9 km
  const Vec3f u = normalized(Vec3f{1, 0.5f, 0.25f});
  const Vec3f e1{1, 0, 0}, e2{0, 1, 0}, e3{0, 0, 1};
  for (float dist : {1.0f, 100.0f, 1000.0f, 2000.0f, 4000.0f, 1e4f}) {
    const Vec3f c = u * dist;
    const auto s = sphere_through(point(c + e1), point(c - e1), point(c + e2), point(c + e3));
    const auto z = circle_through(point(c + e1), point(c - e1), point(c + e2));
    const bool held = dist < 2900.0f;
    EXPECT_EQ(s.has_value(), held) << dist;
    EXPECT_EQ(z.has_value(), held) << dist;
    if (s) {
      EXPECT_NEAR(s->radius(), 1.0f, 32 * 1.19e-7f * (1 + dist * dist)) << dist;
    }
  }
  // double holds it to 6.7e7 m
  const Vec3d c{1e4, 2e4, -3e4};
  EXPECT_TRUE(sphere_through(point(c + Vec3d{1, 0, 0}), point(c - Vec3d{1, 0, 0}), point(c + Vec3d{0, 1, 0}),
                             point(c + Vec3d{0, 0, 1}))
                  .has_value());
}

TEST(DebugAssertions, UnitFormulasRejectScaledVersorsInDebugBuilds) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  const M m(rotor(Vec3d{0, 0, 1}, 0.3), Vec3d{1, 0, 0});
  M m2 = m;
  m2 *= 2.0;  // the same motion, not unit: transform() assumes M M̃ = 1
  EXPECT_DEBUG_DEATH((void)m2.transform(Vec3d{0, 0, 0}), "unit");
  EXPECT_DEBUG_DEATH((void)m2.inverse(), "unit");
  Rotor<double> r = rotor(Vec3d{0, 1, 0}, 0.4);
  r *= 3.0;
  EXPECT_DEBUG_DEATH((void)r.matrix(), "unit");
  // apply() is right for scaled versors (it uses V⁻¹ = Ṽ/⟨VṼ⟩₀)
  EXPECT_LE(max_diff(apply(m2, point(0.0, 0.0, 0.0)).euclidean(), Vec3d{1, 0, 0}), 1e-15);
  EXPECT_LE(max_diff(orthogonalize(m2).transform(Vec3d{0, 0, 0}), Vec3d{1, 0, 0}), 1e-15);
}

// PointPair::centre() reads the coefficients (no product): the same point
// as the normalised P e∞ P for the real and the imaginary pairs that three
// spheres meet in.
TEST(PointPairPoints, CentreOfRealAndImaginaryPairsIsPeinfP) {
  Rng<double> rng(208);
  int imaginary = 0, real = 0;
  for (int k = 0; k < 400; ++k) {
    const auto s1 = sphere(rng.vec3(2), 0.5 + rng.uniform(0, 1));
    const auto s2 = sphere(rng.vec3(2), 0.5 + rng.uniform(0, 1));
    const auto s3 = sphere(rng.vec3(2), 0.5 + rng.uniform(0, 1));
    const PointPair<double> p = meet(s1, s2, s3);
    const PointPair<double>::Base& b = p;
    const Vec3d want = Point<double>(((b * einf<double>()) * b).project<blades::vector>()).euclidean();
    EXPECT_LE(max_diff(p.centre(), want), 1e-12 * (1 + norm(want))) << k;
    (p.is_imaginary() ? imaginary : real) += 1;
  }
  EXPECT_GT(imaginary, 10);
  EXPECT_GT(real, 10);
}

// PointPair::points() against the points it was made of: both in order,
// of weight exactly 1, for pairs of any (positive) scale, up to 100 m out.
// (points() works on the global-origin wedge a∧b, whose coefficients carry
// ½|x|² x: at 10 km it loses up to 9e-5 m for points 0.5 m apart, more than
// ε|x|²; not a local-origin construction yet.)
TEST(PointPairPoints, TheTwoPointsInOrderWithWeightOne) {
  Rng<double> rng(207);
  for (const double off : {0.0, 1.0, 1e2}) {
    for (int k = 0; k < 10; ++k) {
      const Vec3d x = rng.unit3() * off + rng.vec3(1), y = x + rng.unit3() * (0.5 + rng.uniform(0, 1));
      for (const double w : {1.0, 1e-3, 1e3}) {
        const PointPair<double> pp(PointPair<double>::Base(point_pair(point(x), point(y))) * w);
        const auto ps = pp.points();
        ASSERT_TRUE(ps.has_value());
        EXPECT_EQ(ps->first.weight(), 1.0);
        EXPECT_EQ(ps->second.weight(), 1.0);
        // a bar measured with and without FMA (2.4e-10 m at 100 m without),
        // not derived: the pair's coefficients grow like |x|³
        const double d2 = dot(y - x, y - x);
        const double tol = 512 * eps * (1 + off * off) / std::min(1.0, d2);
        EXPECT_LE(norm(ps->first.euclidean() - x), tol) << off << " " << w;
        EXPECT_LE(norm(ps->second.euclidean() - y), tol) << off << " " << w;
        EXPECT_NEAR(ps->first[4], 0.5 * dot(x, x), tol * (1 + off)) << off << " " << w;
      }
    }
  }
}
