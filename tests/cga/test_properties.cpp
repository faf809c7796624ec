// Property tests where a robot goes: both signs of every motor, angles from
// 1e-9 to π, float against double, geometry 1 m to 10 km from the origin,
// degenerate shapes at every scale and offset, orientation signs, and NaN.
// The reference values are independent: long-double Euclidean formulas
// (circumcentres by Cramer's rule, the SE(3) V matrix solved by Gauss),
// not the library's own code paths.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <vector>

#include "horopter/error.hpp"
#include "random.hpp"

using namespace horopter::cga;
using horopter::cga::test::jacobian_error;
using horopter::cga::test::max_diff;
using horopter::cga::test::motion_diff;
using horopter::cga::test::Rng;

namespace {

using LD = long double;
struct V3L {
  LD x = 0, y = 0, z = 0;
};
V3L operator-(const V3L& a, const V3L& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V3L operator+(const V3L& a, const V3L& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
V3L operator*(const V3L& a, LD s) { return {a.x * s, a.y * s, a.z * s}; }
LD dotl(const V3L& a, const V3L& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V3L crossl(const V3L& a, const V3L& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
LD norml(const V3L& a) { return std::sqrt(dotl(a, a)); }
template <class T>
V3L L(const Vec3<T>& v) { return {v.x, v.y, v.z}; }
template <class T>
Vec3<T> rounded(const V3L& v) { return {static_cast<T>(v.x), static_cast<T>(v.y), static_cast<T>(v.z)}; }
template <class T>
LD distl(const Vec3<T>& a, const V3L& b) { return norml(L(a) - b); }

/// Circumsphere of four points, by Cramer's rule about the first one.
struct SphereL {
  V3L c;
  LD r = 0;
};
SphereL sphere4(const V3L& a, const V3L& b, const V3L& c, const V3L& d) {
  const V3L p = b - a, q = c - a, s = d - a;
  const LD det = dotl(p, crossl(q, s));
  const V3L x = (crossl(q, s) * dotl(p, p) + crossl(s, p) * dotl(q, q) + crossl(p, q) * dotl(s, s)) * (0.5L / det);
  return {a + x, norml(x)};
}
/// Circumcircle of three points.
struct CircleL {
  V3L c, n;
  LD r = 0;
};
CircleL circle3(const V3L& a, const V3L& b, const V3L& c) {
  const V3L p = b - a, q = c - a, n = crossl(p, q);
  const V3L x = (crossl(n, p) * dotl(q, q) + crossl(q, n) * dotl(p, p)) * (0.5L / dotl(n, n));
  return {a + x, n * (1 / norml(n)), norml(x)};
}

/// The analytic twist of Motor(rotor(axis, angle), t): the angle reduced to
/// (−π, π] (the shortest representative), ρ = V(ω)⁻¹ t with V = I + aW + bW²
/// in long double, solved by Gaussian elimination.
Twist<double> analytic_twist(const Vec3d& axis_in, double angle, const Vec3d& t) {
  const LD n = norml(L(axis_in));
  const V3L axis = L(axis_in) * (1 / n);
  LD th = angle - 2 * std::numbers::pi_v<LD> * std::round(static_cast<LD>(angle) / (2 * std::numbers::pi_v<LD>));
  const V3L w = axis * th;
  const LD a2 = th * th;
  LD a, b;
  if (std::fabs(th) < 1e-3L) {
    a = 0.5L - a2 / 24 + a2 * a2 / 720;
    b = 1.0L / 6 - a2 / 120 + a2 * a2 / 5040;
  } else {
    a = (1 - std::cos(th)) / a2;
    b = (th - std::sin(th)) / (a2 * th);
  }
  // V = I + a W + b W², W = hat(w)
  LD W[3][3] = {{0, -w.z, w.y}, {w.z, 0, -w.x}, {-w.y, w.x, 0}};
  LD V[3][4];
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      LD w2 = 0;
      for (int k = 0; k < 3; ++k) w2 += W[i][k] * W[k][j];
      V[i][j] = (i == j ? 1 : 0) + a * W[i][j] + b * w2;
    }
    V[i][3] = t[i];
  }
  for (int c = 0; c < 3; ++c) {
    int piv = c;
    for (int r = c + 1; r < 3; ++r)
      if (std::fabs(V[r][c]) > std::fabs(V[piv][c])) piv = r;
    for (int k = 0; k < 4; ++k) std::swap(V[c][k], V[piv][k]);
    for (int r = 0; r < 3; ++r) {
      if (r == c) continue;
      const LD f = V[r][c] / V[c][c];
      for (int k = 0; k < 4; ++k) V[r][k] -= f * V[c][k];
    }
  }
  Twist<double> xi;
  for (int i = 0; i < 3; ++i) xi.rho[i] = static_cast<double>(V[i][3] / V[i][i]);
  xi.omega = {static_cast<double>(w.x), static_cast<double>(w.y), static_cast<double>(w.z)};
  return xi;
}

template <class T>
Motor<T> negated(const Motor<T>& m) { return Motor<T>(-static_cast<const typename Motor<T>::Base&>(m)); }

template <class T>
bool all_finite(const Twist<T>& x) { return is_finite(x.rho) && is_finite(x.omega); }

/// Angles where log and exp change formula or lose digits, both signs, up to 2π − ε.
std::vector<double> hard_angles() {
  std::vector<double> a{0.0, 1e-9, 1e-8, 1e-7, 1e-6, 1e-5, 1e-4, 1.01e-4, 3e-4, 1e-3, 1.01e-3, 0.01, 0.1, 0.5, 1, 2, 3,
                        std::numbers::pi - 1e-6, std::numbers::pi - 1e-9, std::numbers::pi + 1e-6,
                        2 * std::numbers::pi - 1e-3, 2 * std::numbers::pi - 1e-6, 2 * std::numbers::pi - 1e-9};
  const std::size_t n = a.size();
  for (std::size_t i = 1; i < n; ++i) a.push_back(-a[i]);
  return a;
}

constexpr std::array<double, 4> kDistances{1.0, 1e2, 1e3, 1e4};

}  // namespace

// ---------------------------------------------------------------------------
// The comparison helpers themselves

TEST(ComparisonHelpers, FailOnNaN) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Vec3d a{1, 2, 3};
  Vec3d b = a;
  b.y = nan;
  EXPECT_FALSE(max_diff(a, b) <= 1.0);
  EXPECT_FALSE(max_diff(b, a) <= 1.0);
  Motor<double> m, mn;
  mn[7] = nan;
  EXPECT_FALSE(max_diff(m, mn) <= 1.0);
  EXPECT_FALSE(max_diff(to_dense(m), to_dense(mn)) <= 1.0);
  const Twist<double> x{}, xn{{0, nan, 0}, {}};
  EXPECT_FALSE(max_diff(x, xn) <= 1.0);
  Mat3<double> j1 = Mat3<double>::identity(), j2 = j1;
  j2(1, 2) = nan;
  EXPECT_FALSE(jacobian_error(j1, j2) <= 1.0);
  EXPECT_FALSE(jacobian_error(j2, j1) <= 1.0);
  EXPECT_FALSE(motion_diff(m, mn) <= 1.0);
  // and they do measure: a difference of 0.5 is 0.5
  b.y = 2.5;
  EXPECT_EQ(max_diff(a, b), 0.5);
}

TEST(ComparisonHelpers, LibraryMaxAbsAndUnitErrorDoNotHideNaN) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Mv<double, blades::vector> v;
  for (int i = 0; i < 5; ++i) v[i] = nan;
  EXPECT_TRUE(std::isnan(max_abs(v)));
  v[0] = 3;  // NaN after a number, and before one
  EXPECT_TRUE(std::isnan(max_abs(v)));
  v[4] = 1;
  v[1] = 1;
  v[2] = 1;
  v[3] = nan;
  EXPECT_TRUE(std::isnan(max_abs(v)));
  std::array<double, 32> c{};
  c[5] = nan;
  EXPECT_TRUE(std::isnan(Multivector<double>(c).max_abs()));
  Motor<double> m;
  m[6] = nan;  // only the e∞ part
  EXPECT_FALSE(m.unit_error() <= 1e-3);
}

// ---------------------------------------------------------------------------
// 1. The double cover

TEST(DoubleCover, LogOfMAndMinusMAreTheSameShortestTwist) {
  Rng<double> rng(101);
  for (double angle : hard_angles()) {
    for (int k = 0; k < 6; ++k) {
      const Vec3d axis = rng.unit3();
      const Vec3d t = k == 0 ? Vec3d{1, 0, 0} : rng.vec3(2);
      const Motor<double> m(rotor(axis, angle), t);
      const Twist<double> want = analytic_twist(axis, angle, t);
      const double th = norm(want.omega);
      if (std::fabs(th - std::numbers::pi) < 1e-6) continue;  // ±axis are both shortest at θ = π
      for (const Motor<double>& mm : {m, negated(m)}) {
        const Twist<double> xi = log(mm);
        ASSERT_TRUE(all_finite(xi)) << "angle " << angle;
        EXPECT_LE(norm(xi.omega), std::numbers::pi + 1e-12) << "angle " << angle;
        // ρ is as well conditioned as V⁻¹: |V⁻¹| <= ~θ/2 near π
        EXPECT_LE(max_diff(xi, want), 2e-12 * (1 + norm(t))) << "angle " << angle << " sign " << mm[0] * m[0];
        EXPECT_LE(motion_diff(exp(xi), m), 1e-12 * (1 + norm(t))) << "angle " << angle;
      }
    }
  }
}

TEST(DoubleCover, ReviewCasesAreFiniteAndShortest) {
  // log(−M), M a 1e-8 rad rotation with t = (1, 0, 0)
  const Motor<double> m(rotor(Vec3d{0, 0, 1}, 1e-8), Vec3d{1, 0, 0});
  const auto xi = log(negated(m));
  EXPECT_LE(max_diff(xi, log(m)), 1e-15);
  EXPECT_NEAR(xi.rho.x, 1.0, 1e-15);
  // from_quaternion with w < 0
  const Motor<double> q(Rotor<double>::from_quaternion(-1, 1e-9, 0, 0), Vec3d{0, 1, 0});
  const auto xq = log(q);
  ASSERT_TRUE(all_finite(xq));
  EXPECT_NEAR(xq.rho.y, 1.0, 1e-15);
  EXPECT_NEAR(norm(xq.omega), 2e-9, 1e-20);
  // a rotor of 2π − 1e-6 with t = (1, 0, 0): the same motion as a −1e-6 rotation
  const Motor<double> big(rotor(Vec3d{0, 0, 1}, 2 * std::numbers::pi - 1e-6), Vec3d{1, 0, 0});
  const auto xb = log(big);
  EXPECT_NEAR(norm(xb.rho), 1.0, 1e-9);
  EXPECT_NEAR(xb.omega.z, -1e-6, 1e-15);
  EXPECT_LE(motion_diff(exp(xb), big), 1e-14);
  // rminus of a motor and its negative is zero
  Rng<double> rng(102);
  for (int k = 0; k < 20; ++k) {
    const auto a = rng.motor_(3);
    EXPECT_LE(max_diff(rminus(a, negated(a)), Twist<double>{}), 1e-15);
    EXPECT_LE(max_diff(rminus(negated(a), a), Twist<double>{}), 1e-15);
  }
  // 170° twice is 340° = −20°: the shortest twist, and a tame Jacobian
  const auto r170 = rotor(Vec3d{0, 0, 1}, 170.0 * std::numbers::pi / 180);
  const Motor<double> m340(r170 * r170, Vec3d{0.5, 0, 0});
  Mat6<double> J;
  const auto x340 = log(m340, &J);
  EXPECT_NEAR(x340.omega.z, -20.0 * std::numbers::pi / 180, 1e-14);
  EXPECT_LE(horopter::cga::test::max_entry(J), 1.1);
  // from_matrix of a −3 rad rotation: the representative with a non-negative scalar part
  const Motor<double> fm = Motor<double>::from_matrix(rotor(Vec3d{1, 2, 3}, -3.0).matrix(), Vec3d{1, 1, 1});
  EXPECT_GE(fm[0], 0.0);
  EXPECT_LE(motion_diff(fm, Motor<double>(rotor(Vec3d{1, 2, 3}, -3.0), Vec3d{1, 1, 1})), 1e-14);
}

TEST(DoubleCover, InterpolationAndJacobiansFollowTheRepresentative) {
  Rng<double> rng(103);
  for (int k = 0; k < 30; ++k) {
    const auto a = rng.motor_(2), b = rng.motor_(2);
    for (double alpha : {0.0, 0.3, 0.5, 1.0}) {
      const auto i1 = interpolate(a, b, alpha), i2 = interpolate(a, negated(b), alpha);
      const auto i3 = interpolate(negated(a), b, alpha);
      EXPECT_LE(motion_diff(i1, i2), 1e-12);
      EXPECT_LE(motion_diff(i1, i3), 1e-12);
    }
    EXPECT_LE(motion_diff(interpolate(a, b, 1.0), b), 1e-12);
    // the interpolant turns by α θ with θ <= π
    const double th = norm(log(Motor<double>(a.inverse() * b)).omega);
    EXPECT_LE(th, std::numbers::pi);
    EXPECT_NEAR(norm(log(Motor<double>(a.inverse() * interpolate(a, b, 0.25))).omega), 0.25 * th, 1e-12);
    // the log Jacobian is the same for M and −M, and equals central differences of log at −M
    const auto m = rng.motor_(2);
    Mat6<double> J1, J2;
    log(m, &J1);
    log(negated(m), &J2);
    EXPECT_LE(max_diff(J1, J2), 1e-14);
    Mat6<double> N;
    const double h = 1e-6;
    for (int c = 0; c < 6; ++c) {
      Twist<double> d;
      d[c] = h;
      const auto p = log(rplus(negated(m), d)), q = log(rplus(negated(m), d * -1.0));
      for (int r = 0; r < 6; ++r) N(r, c) = (p[r] - q[r]) / (2 * h);
    }
    if (norm(log(m).omega) < 3.0) {
      EXPECT_LE(jacobian_error(J2, N), 1e-6);
    }
  }
}

// ---------------------------------------------------------------------------
// 2. Float and small angles: float within 32 ε_f max(1, |d|) of double, both
// computed from the same float-rounded input.

TEST(FloatVsDouble, LogAndExpOverAllAngles) {
  const double tol = 32 * std::numeric_limits<float>::epsilon();
  auto close = [&](double f, double d) { return std::fabs(f - d) <= tol * std::fmax(1.0, std::fabs(d)); };
  Rng<double> rng(104);
  int checked = 0;
  for (double angle : hard_angles()) {
    for (int k = 0; k < 4; ++k) {
      const Vec3d axis = rng.unit3(), t = rng.vec3(2);
      // log: a float-rounded motor
      const Motor<double> md(rotor(axis, angle), t);
      const Motor<float> mf(md.cast<float>());
      const Twist<float> lf = log(mf);
      const Twist<double> ld = log(Motor<double>(mf.cast<double>()));
      for (int i = 0; i < 6; ++i) EXPECT_TRUE(close(lf[i], ld[i])) << "log angle " << angle << " i " << i << ": " << lf[i] << " vs " << ld[i];
      // exp: a float-rounded twist with |ω| = |angle|
      const Vec3f wf{static_cast<float>(axis.x * angle), static_cast<float>(axis.y * angle), static_cast<float>(axis.z * angle)};
      const Vec3f rf{static_cast<float>(t.x), static_cast<float>(t.y), static_cast<float>(t.z)};
      const Motor<float> ef = exp(Twist<float>{rf, wf});
      const Motor<double> ed = exp(Twist<double>{{rf.x, rf.y, rf.z}, {wf.x, wf.y, wf.z}});
      for (int i = 0; i < 8; ++i) EXPECT_TRUE(close(ef[i], ed[i])) << "exp angle " << angle << " i " << i << ": " << ef[i] << " vs " << ed[i];
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
}

// ---------------------------------------------------------------------------
// 3. Far from the origin. Bounds (docs/conventions.md, k = 32):
// centre error <= k ε (|c| + r), radius error <= k ε (r + |c|²/r). The
// reference is the long-double construction from the same rounded inputs.

template <class T>
class FarFromOrigin : public ::testing::Test {};
using Scalars = ::testing::Types<double, float>;
TYPED_TEST_SUITE(FarFromOrigin, Scalars);

namespace {
constexpr double kBound = 32;
template <class T>
double eps() { return std::numeric_limits<T>::epsilon(); }
/// Points on the unit sphere about D·u, rounded to T.
template <class T>
std::vector<Vec3<T>> points_on_sphere(Rng<double>& rng, double dist, int n) {
  const Vec3d u = normalized(Vec3d{1, 0.7, -0.4});
  std::vector<Vec3<T>> p;
  for (int i = 0; i < n; ++i) {
    const Vec3d d = rng.unit3();
    p.push_back(rounded<T>(L(u * dist) + L(d)));
  }
  return p;
}
/// The accuracy bounds for a round result (sphere or circle) against the
/// reference centre and radius, or std::nullopt where the stored form cannot
/// hold the radius.
template <class T, class R>
void expect_round_within_bounds(const std::optional<R>& got, const V3L& want_c, LD want_r, double dist) {
  const double c = static_cast<double>(norml(want_c)), r = static_cast<double>(want_r);
  if (r * r <= eps<T>() * c * c) {  // the stored ½(|c|² − ρ²) cannot hold ρ
    EXPECT_FALSE(got.has_value()) << dist;
    return;
  }
  ASSERT_TRUE(got.has_value()) << dist;
  EXPECT_LE(static_cast<double>(distl(got->centre(), want_c)), kBound * eps<T>() * (c + r)) << dist;
  EXPECT_LE(std::fabs(static_cast<double>(got->radius()) - r), kBound * eps<T>() * (r + c * c / r)) << dist;
}
}  // namespace

TYPED_TEST(FarFromOrigin, SphereThroughFourPoints) {
  using T = TypeParam;
  Rng<double> rng(105);
  for (double dist : kDistances) {
    for (int k = 0; k < 20; ++k) {
      const auto p = points_on_sphere<T>(rng, dist, 4);
      const SphereL want = sphere4(L(p[0]), L(p[1]), L(p[2]), L(p[3]));
      if (std::fabs(dotl(L(p[1]) - L(p[0]), crossl(L(p[2]) - L(p[0]), L(p[3]) - L(p[0])))) < 0.05L) continue;  // keep well-shaped sets
      expect_round_within_bounds<T>(sphere_through(point(p[0]), point(p[1]), point(p[2]), point(p[3])), want.c, want.r,
                                    dist);
    }
  }
}

TYPED_TEST(FarFromOrigin, CircleThroughThreePoints) {
  using T = TypeParam;
  Rng<double> rng(106);
  for (double dist : kDistances) {
    for (int k = 0; k < 20; ++k) {
      const auto p = points_on_sphere<T>(rng, dist, 3);
      const CircleL want = circle3(L(p[0]), L(p[1]), L(p[2]));
      const auto z = circle_through(point(p[0]), point(p[1]), point(p[2]));
      if (want.r > 1.5L) continue;  // a thin triangle: ill-conditioned by itself
      expect_round_within_bounds<T>(z, want.c, want.r, dist);
      // orientation: the right-hand normal of a → b → c, sign included
      if (z) {
        EXPECT_GT(static_cast<double>(dotl(L(z->normal()), want.n)), 1 - 1e-3) << dist;
      }
    }
  }
}

TYPED_TEST(FarFromOrigin, PlaneThroughThreePointsAndSquaredDistance) {
  using T = TypeParam;
  Rng<double> rng(107);
  for (double dist : kDistances) {
    for (int k = 0; k < 20; ++k) {
      const auto p = points_on_sphere<T>(rng, dist, 3);
      const V3L n = crossl(L(p[1]) - L(p[0]), L(p[2]) - L(p[0]));
      const V3L nu = n * (1 / norml(n));
      const auto pl = plane_through(point(p[0]), point(p[1]), point(p[2]));
      ASSERT_TRUE(pl.has_value()) << dist;
      EXPECT_LE(static_cast<double>(distl(pl->normal(), nu)), kBound * eps<T>() * 8) << dist;
      const LD d = dotl(nu, L(p[0]));
      EXPECT_LE(std::fabs(static_cast<double>(pl->distance() - d)), kBound * eps<T>() * 8 * dist) << dist;
      // squared distance of two points 1 m apart: relative to the distance, not to |x|²
      const LD d2 = dotl(L(p[0]) - L(p[1]), L(p[0]) - L(p[1]));
      EXPECT_LE(std::fabs(static_cast<double>(point(p[0]).squared_distance(point(p[1])) - d2)),
                kBound * eps<T>() * static_cast<double>(d2))
          << dist;
    }
  }
}

TYPED_TEST(FarFromOrigin, MeetOfTwoSpheres) {
  using T = TypeParam;
  Rng<double> rng(108);
  for (double dist : kDistances) {
    for (int k = 0; k < 20; ++k) {
      const Vec3d u = rng.unit3();
      const Vec3<T> c1 = rounded<T>(L(rng.unit3() * dist)), c2 = rounded<T>(L(c1) + L(u * 1.2));
      const auto s1 = sphere(c1, T(1)), s2 = sphere(c2, T(0.9));
      // the reference: the spheres as stored (centre and ρ² = |c|² − 2σ read back in long double)
      auto read = [](const Sphere<T>& s) {
        const V3L c{s[0], s[1], s[2]};
        return std::pair<V3L, LD>(c, dotl(c, c) - 2 * static_cast<LD>(s[4]));
      };
      const auto [a1, q1] = read(s1);
      const auto [a2, q2] = read(s2);
      const V3L du = a2 - a1;
      const LD dd = norml(du), h = (dd * dd + q1 - q2) / (2 * dd);
      const V3L want_c = a1 + du * (h / dd);
      const LD want_r2 = q1 - h * h;
      const double c = static_cast<double>(norml(want_c)), r = std::sqrt(static_cast<double>(want_r2));
      const auto zo = meet(s1, s2);
      ASSERT_TRUE(zo.has_value());
      const Circle<T>& z = *zo;
      if (!(r * r > eps<T>() * c * c)) continue;  // the stored spheres do not hold the radius either
      const double cerr = static_cast<double>(distl(z.centre(), want_c));
      EXPECT_LE(cerr, kBound * eps<T>() * (c + r)) << dist;
      EXPECT_LE(std::fabs(static_cast<double>(z.radius()) - r), kBound * eps<T>() * (r + c * c / r)) << dist;
      // orientation: the normal points from the first centre toward the second
      EXPECT_GT(static_cast<double>(dotl(L(z.normal()), du)) / static_cast<double>(dd), 1 - 1e-3) << dist;
    }
  }
}

// PointPair::points() of point_pair(a, b), points 0.5 m apart. The centre
// is read about itself: error <= k ε (|c| + ρ). The half-distance ρ is held
// by the pair only as the part of m·D beyond |c|²|D|² (point_pair.hpp), so ρ²
// is fixed to δ = 8 ε (|c|² + ρ²) and ρ to min(δ/ρ, √δ): that part of the
// bound grows with |c|² for any evaluation (2.8e-6 m at 10 km in double; in
// float the pair cannot hold ρ = 0.25 m beyond ~1 km, and may be imaginary
// there: std::nullopt is accepted only where ρ² <= δ). The global-origin
// reading lost 9e-5 m at 10 km in double.
TYPED_TEST(FarFromOrigin, PointPairPoints) {
  using T = TypeParam;
  Rng<double> rng(110);
  int resolved = 0;
  for (double dist : kDistances) {
    for (int k = 0; k < 50; ++k) {
      const Vec3<T> x = rounded<T>(L(rng.unit3() * dist) + L(rng.vec3(1)));
      const Vec3<T> y = rounded<T>(L(x) + L(rng.unit3() * 0.5));
      const V3L X = L(x), Y = L(y), mid = (X + Y) * 0.5L;
      const double rho = static_cast<double>(norml(Y - X) / 2), c = static_cast<double>(norml(mid));
      const PointPair<T> pp = point_pair(point(x), point(y));
      EXPECT_LE(static_cast<double>(distl(pp.centre(), mid)), kBound * eps<T>() * (c + rho)) << dist;
      const double delta = 8 * eps<T>() * (c * c + rho * rho);
      const double tol = kBound * eps<T>() * (c + rho) + std::min(delta / rho, std::sqrt(delta));
      for (const T scale : {T(1), T(-2)}) {  // a negative scale swaps the order
        const auto ps = PointPair<T>(typename PointPair<T>::Base(pp) * scale).points();
        if (!ps) {
          EXPECT_LE(rho * rho, delta) << dist << ": only a pair that cannot hold its separation may be imaginary";
          continue;
        }
        const V3L& first = scale > T(0) ? X : Y;
        const V3L& second = scale > T(0) ? Y : X;
        EXPECT_LE(static_cast<double>(distl(ps->first.euclidean(), first)), tol) << dist;
        EXPECT_LE(static_cast<double>(distl(ps->second.euclidean(), second)), tol) << dist;
        EXPECT_EQ(ps->first.weight(), T(1));
        EXPECT_EQ(ps->second.weight(), T(1));
        const Vec3<T> a = ps->first.euclidean();
        EXPECT_NEAR(static_cast<double>(ps->first[4]), 0.5 * static_cast<double>(dot(a, a)),
                    4 * eps<T>() * static_cast<double>(dot(a, a)));
        if (rho * rho > delta) ++resolved;
      }
    }
  }
  EXPECT_GE(resolved, 200);  // double: every distance; float: 1 and 100 m
}

// ---------------------------------------------------------------------------
// 4. Degeneracy decided relative to the points' spread

TEST(Degeneracy, SameDecisionAtEveryScaleAndOffset) {
  Rng<double> rng(109);
  const Vec3d u = normalized(Vec3d{0.3, -0.5, 0.8}), v = normalized(cross(u, Vec3d{1, 0, 0})), w = cross(u, v);
  for (double spread : {1e-3, 1.0, 1e3}) {
    for (double offset : {0.0, 1.0, 1e2, 1e3, 1e4}) {
      if (offset > 0 && offset / spread > 1e7) continue;  // below the resolution of a double position
      const Vec3d o = rng.unit3() * offset;
      auto P = [&](double a, double b, double c) { return point(o + (u * a + v * b + w * c) * spread); };
      // collinear: no plane, no circle
      EXPECT_FALSE(plane_through(P(0, 0, 0), P(1, 0, 0), P(2.5, 0, 0)).has_value()) << spread << " " << offset;
      EXPECT_FALSE(circle_through(P(0, 0, 0), P(1, 0, 0), P(2.5, 0, 0)).has_value()) << spread << " " << offset;
      EXPECT_FALSE(circle_through(P(0, 0, 0), P(1, 0, 0), P(1, 0, 0)).has_value()) << spread << " " << offset;
      // coplanar: no sphere
      EXPECT_FALSE(sphere_through(P(0, 0, 0), P(1, 0, 0), P(0, 1, 0), P(1, 1.3, 0)).has_value()) << spread << " " << offset;
      // well-shaped, and mildly flat (1e-3 of the spread), shapes are kept at every scale
      for (double flat : {1.0, 1e-3}) {
        EXPECT_TRUE(plane_through(P(0, 0, 0), P(1, 0, 0), P(0, flat, 0)).has_value()) << spread << " " << offset;
        const auto z = circle_through(P(0, 0, 0), P(1, 0, 0), P(0.5, flat, 0));
        ASSERT_TRUE(z.has_value()) << spread << " " << offset;
        const double r = (0.25 + flat * flat) / (2 * flat) * spread;  // circumradius of that isoceles triangle
        EXPECT_NEAR(z->radius() / r, 1.0, 1e-6 * (1 + offset / spread)) << spread << " " << offset;
        const auto s = sphere_through(P(0, 0, 0), P(1, 0, 0), P(0, 1, 0), P(0, 0, flat));
        ASSERT_TRUE(s.has_value()) << spread << " " << offset;
      }
    }
  }
}

// ---------------------------------------------------------------------------
// 6. Orientation: one right-handed rule, tested by sign

TEST(Orientation, SignsOfEveryOrientedEntityAndMeet) {
  Rng<double> rng(110);
  for (int k = 0; k < 30; ++k) {
    const Vec3d a = rng.vec3(3), b = rng.vec3(3), c = rng.vec3(3);
    const Vec3d n = normalized(cross(b - a, c - a));
    const auto pl = plane_through(point(a), point(b), point(c));
    const auto ci = circle_through(point(a), point(b), point(c));
    ASSERT_TRUE(pl.has_value() && ci.has_value());
    EXPECT_LE(max_diff(pl->normal(), n), 1e-10);
    EXPECT_LE(max_diff(ci->normal(), n), 1e-10);
    EXPECT_LE(max_diff(line_through(point(a), point(b)).direction(), normalized(b - a)), 1e-12);
    const auto pp = point_pair(point(a), point(b)).points();
    ASSERT_TRUE(pp.has_value());
    EXPECT_LE(max_diff(pp->first.euclidean(), a), 1e-10);
    EXPECT_LE(max_diff(pp->second.euclidean(), b), 1e-10);
  }
  const Vec3d ex{1, 0, 0}, ey{0, 1, 0}, ez{0, 0, 1};
  // plane ∩ sphere: the circle's normal is the plane's
  EXPECT_LE(max_diff(meet(plane(ez, 0.5), sphere(Vec3d{0, 0, 0}, 1.0)).normal(), ez), 1e-15);
  EXPECT_LE(max_diff(meet(plane(-ez, 0.5), sphere(Vec3d{0, 0, 0}, 1.0)).normal(), -ez), 1e-15);
  // plane ∩ plane: the line's direction is n1 × n2
  EXPECT_LE(max_diff(meet(plane(ex, 0.0), plane(ey, 0.0))->direction(), ez), 1e-15);
  EXPECT_LE(max_diff(meet(plane(ey, 1.0), plane(ex, 2.0))->direction(), -ez), 1e-15);
  // sphere ∩ sphere: the circle's normal points from the first centre to the second
  EXPECT_LE(max_diff(meet(sphere(Vec3d{0, 0, 0}, 1.0), sphere(Vec3d{1, 0, 0}, 1.0))->normal(), ex), 1e-15);
  EXPECT_LE(max_diff(meet(sphere(Vec3d{1, 0, 0}, 1.0), sphere(Vec3d{0, 0, 0}, 1.0))->normal(), -ex), 1e-15);
  // line ∩ sphere: the entry point first, along the line's direction
  for (const Vec3d& dir : {ex, -ex, ey}) {
    const auto pts = meet(line(Vec3d{0, 0, 0.5}, dir), sphere(Vec3d{0, 0, 0}, 1.0)).points();
    ASSERT_TRUE(pts.has_value());
    EXPECT_LT(dot(pts->first.euclidean(), dir), dot(pts->second.euclidean(), dir));
  }
}

// ---------------------------------------------------------------------------
// 5. Versor images keep every blade; 7. what used to be silent NaN or wrong

TEST(VersorImages, InversionOfAPlaneIsASphereThroughTheCentre) {
  const auto unit = sphere(Vec3d{0, 0, 0}, 1.0);
  const auto img = invert(unit, plane(Vec3d{0, 0, 1}, 2.0));
  using B = typename std::remove_cvref_t<decltype(img)>::Base;
  // every point of the plane goes to a point of the image
  Rng<double> rng(111);
  for (int k = 0; k < 20; ++k) {
    const Vec3d x{rng.uniform(-5, 5), rng.uniform(-5, 5), 2.0};
    const Vec3d y = x * (1.0 / squared_norm(x));
    EXPECT_NEAR(scalar_product(static_cast<const Point<double>::Base&>(point(y)), static_cast<const B&>(img)), 0.0, 1e-12);
  }
  // the truth: centre (0, 0, 0.25), radius 0.25 (through the origin)
  const auto v = static_cast<const B&>(img);
  const Mv<double, blades::vector> s(v);
  const Sphere<double> as_sphere(s);
  EXPECT_LE(max_diff(as_sphere.centre(), Vec3d{0, 0, 0.25}), 1e-15);
  EXPECT_NEAR(as_sphere.radius(), 0.25, 1e-15);
}

TEST(VersorImages, InversionOfALineIsACircleThroughTheCentre) {
  const auto unit = sphere(Vec3d{0, 0, 0}, 1.0);
  const auto img = invert(unit, line(Vec3d{0, 0, 2}, Vec3d{1, 0, 0}));
  using B = typename std::remove_cvref_t<decltype(img)>::Base;
  Rng<double> rng(112);
  for (int k = 0; k < 20; ++k) {
    const Vec3d x{rng.uniform(-5, 5), 0.0, 2.0};
    const Vec3d y = x * (1.0 / squared_norm(x));
    const auto w = static_cast<const Point<double>::Base&>(point(y)) ^ static_cast<const B&>(img);
    EXPECT_LE(max_abs(w), 1e-12) << x.x;
  }
  const Mv<double, blades::trivector> t(static_cast<const B&>(img));
  const Circle<double> c(t);
  EXPECT_LE(max_diff(c.centre(), Vec3d{0, 0, 0.25}), 1e-15);
  EXPECT_NEAR(c.radius(), 0.25, 1e-15);
}

TEST(Contracts, ParametersThatDescribeNothingThrow) {
  using horopter::InvalidArgument;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW((void)rotor(Vec3d{0, 0, 0}, 1.0), InvalidArgument);
  EXPECT_THROW((void)rotor(Vec3d{nan, 0, 1}, 1.0), InvalidArgument);
  EXPECT_THROW((void)rotor_between(Vec3d{0, 0, 0}, Vec3d{1, 0, 0}), InvalidArgument);
  EXPECT_THROW((void)rotor_between(Vec3d{1, 0, 0}, Vec3d{0, 0, 0}), InvalidArgument);
  EXPECT_THROW((void)plane(Vec3d{0, 0, 0}, 1.0), InvalidArgument);
  EXPECT_THROW((void)sphere(Vec3d{0, 0, 0}, -2.0), InvalidArgument);
  EXPECT_THROW((void)sphere(Vec3d{0, 0, 0}, nan), InvalidArgument);
}

TEST(Contracts, PowerOfAPointIsWhatItsNameSays) {
  // power of x with respect to a sphere: |x − c|² − ρ² (negative inside)
  const auto s = sphere(Vec3d{1, 2, 3}, 2.0);
  EXPECT_NEAR(s.signed_power(point(Vec3d{1, 2, 3})), -4.0, 1e-14);
  EXPECT_NEAR(s.signed_power(point(Vec3d{4, 2, 3})), 5.0, 1e-14);
}

TEST(Contracts, TransformOfAWeightedPoint) {
  const Motor<double> m(rotor(Vec3d{0, 1, 1}, 0.7), Vec3d{1, -2, 0.5});
  Point<double> x = point(Vec3d{0.3, 0.2, -1});
  x *= 3.0;  // the same point with weight 3
  const Point<double> y = m.transform(x);
  EXPECT_LE(max_diff(y.euclidean(), m.transform(Vec3d{0.3, 0.2, -1})), 1e-14);
  const auto& yb = static_cast<const Point<double>::Base&>(y);
  EXPECT_NEAR(scalar_product(yb, yb), 0.0, 1e-12 * y.weight() * y.weight());  // still a null vector
}
