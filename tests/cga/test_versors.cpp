// Rotors, translators, motors: against Eigen, exp/log edge cases,
// orthogonalisation, interpolation, non-normalised versors, printing.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "horopter/cga/eigen.hpp"
#include "random.hpp"

using namespace horopter::cga;
using horopter::cga::test::max_diff;
using horopter::cga::test::motion_diff;
using horopter::cga::test::Rng;

TEST(Motors, ApplicationEqualsEigenIsometry) {
  Rng<double> rng(31);
  for (int k = 0; k < 200; ++k) {
    const Vec3d axis = rng.unit3();
    const double angle = rng.uniform(-3.1, 3.1);
    const Vec3d t = rng.vec3(5);
    Eigen::Isometry3d iso = Eigen::Isometry3d::Identity();
    iso.linear() = Eigen::AngleAxisd(angle, to_eigen(axis)).toRotationMatrix();
    iso.translation() = to_eigen(t);
    const Motor<double> m(rotor(axis, angle), t);
    const Vec3d x = rng.vec3(4);
    const Eigen::Vector3d ref = iso * to_eigen(x);
    EXPECT_LE(max_diff(apply(m, point(x)).euclidean(), to_vec3(ref)), 1e-12);  // generic sandwich
    EXPECT_LE(max_diff(m.transform(x), to_vec3(ref)), 1e-12);                   // dedicated formula
    EXPECT_LE(max_diff(MotorMatrix<double>(m)(x), to_vec3(ref)), 1e-12);        // batch form
    EXPECT_LE(max_diff(m.translation(), t), 1e-12);
    EXPECT_LE(m.unit_error(), 1e-15);
    // Eigen conversions both ways
    const Eigen::Matrix4d dm = to_isometry(m).matrix() - iso.matrix();
    for (int i = 0; i < 16; ++i) EXPECT_LE(std::fabs(dm.data()[i]), 1e-12);
    EXPECT_LE(max_diff(motor(iso).transform(x), to_vec3(ref)), 1e-12);
    EXPECT_LE(max_diff(Motor<double>::from_matrix(m.rotation_matrix(), t).transform(x), to_vec3(ref)), 1e-12);
    // composition equals the Isometry product
    const Motor<double> m2(rng.rotor_(), rng.vec3(3));
    EXPECT_LE(max_diff((m * m2).transform(x), to_vec3(to_isometry(m) * to_isometry(m2) * to_eigen(x))), 1e-12);
    EXPECT_LE(max_diff((m * m.inverse()).transform(x), x), 1e-12);
  }
}

TEST(Motors, BatchFormEqualsPointByPoint) {
  Rng<double> rng(36);
  std::vector<Point<double>> in, out(37);
  for (int i = 0; i < 37; ++i) in.push_back(point(rng.vec3(4)));
  const auto m = rng.motor_(3);
  transform_points(m, in.data(), out.data(), in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    const Point<double> ref = apply(m, in[i]);
    EXPECT_LE(max_diff(out[i], ref), 1e-12) << i;
    EXPECT_EQ(out[i].weight(), 1.0);
    EXPECT_NEAR(out[i].get<blades::einf>(), 0.5 * squared_norm(out[i].euclidean()), 1e-12);
  }
  std::vector<Point<float>> inf(5, point(1.0f, 2.0f, 3.0f)), outf(5);
  transform_points(Motor<float>(rotor(Vec3f{0, 0, 1}, 0.5f), Vec3f{1, 0, 0}), inf.data(), outf.data(), 5);
  EXPECT_NEAR(outf[4].euclidean().x, 1.0f + std::cos(0.5f) - 2.0f * std::sin(0.5f), 1e-5f);
}

// The Euclidean batch forms (array of Vec3, and three coordinate arrays)
// against Eigen's Isometry3d and the sandwich, in place too, and in float.
TEST(Motors, EuclideanBatchFormsEqualTheIsometryAndTheSandwich) {
  Rng<double> rng(37);
  const auto m = rng.motor_(3);
  const Eigen::Isometry3d iso = to_isometry(m);
  std::vector<Vec3d> in, out(41);
  std::vector<double> x, y, z, ox(41), oy(41), oz(41);
  for (int i = 0; i < 41; ++i) {
    in.push_back(rng.vec3(4) * (i % 3 == 0 ? 1e3 : 1.0));
    x.push_back(in.back().x);
    y.push_back(in.back().y);
    z.push_back(in.back().z);
  }
  transform_points(m, in.data(), out.data(), in.size());
  transform_points(m, x.data(), y.data(), z.data(), ox.data(), oy.data(), oz.data(), x.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    const Vec3d ref = to_vec3(iso * to_eigen(in[i]));
    const double tol = 1e-14 * (1 + norm(in[i]));
    EXPECT_LE(max_diff(out[i], ref), tol) << i;
    EXPECT_LE(max_diff(out[i], apply(m, point(in[i])).euclidean()), 4 * tol) << i;
    EXPECT_LE(max_diff(Vec3d{ox[i], oy[i], oz[i]}, ref), tol) << i;
  }
  std::vector<Vec3d> same = in;  // in place
  transform_points(m, same.data(), same.data(), same.size());
  transform_points(m, x.data(), y.data(), z.data(), x.data(), y.data(), z.data(), x.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    EXPECT_EQ(max_diff(same[i], out[i]), 0.0) << i;
    EXPECT_EQ(max_diff(Vec3d{x[i], y[i], z[i]}, Vec3d{ox[i], oy[i], oz[i]}), 0.0) << i;
  }
  const Motor<float> mf(rotor(Vec3f{0, 0, 1}, 0.5f), Vec3f{1, 0, 0});
  std::vector<Vec3f> inf(3, Vec3f{1.0f, 2.0f, 3.0f}), outf(3);
  transform_points(mf, inf.data(), outf.data(), 3);
  EXPECT_NEAR(outf[2].x, 1.0f + std::cos(0.5f) - 2.0f * std::sin(0.5f), 1e-5f);
  EXPECT_NEAR(outf[2].z, 3.0f, 1e-6f);
  std::vector<Vec3d> none;  // n = 0 touches nothing
  transform_points(m, none.data(), none.data(), 0);
}

TEST(Motors, SplitMatchesTheGenericProduct) {
  // R′ = ½ t R computed by the generic product, vs dual_rotor()
  Rng<double> rng(32);
  for (int k = 0; k < 20; ++k) {
    const auto r = rng.rotor_();
    const Vec3d t = rng.vec3(3);
    const Motor<double> m(r, t);
    const Mv<double, blades::euclidean_vector> tv({t.x, t.y, t.z});
    const auto rp = (tv * static_cast<const Rotor<double>::Base&>(r)) * 0.5;  // vector + e123
    const auto split = m.dual_rotor();
    EXPECT_NEAR(split[0], rp.get<blades::e1>(), 1e-14);
    EXPECT_NEAR(split[1], rp.get<blades::e2>(), 1e-14);
    EXPECT_NEAR(split[2], rp.get<blades::e3>(), 1e-14);
    EXPECT_NEAR(split[3], rp.get<blades::e123>(), 1e-14);
    EXPECT_NEAR(m.trivector_defect(), 0.0, 1e-15);
    // M = R + e∞R′ as a product
    const auto rebuilt = static_cast<const Rotor<double>::Base&>(r) + einf<double>() * rp;
    EXPECT_LE(max_diff(rebuilt.project<blades::motor>(), static_cast<const Motor<double>::Base&>(m)), 1e-14);
  }
}

TEST(Motors, PaperPlusFormOfEq12IsTheTranslationNotZero) {
  // With our signs R R̃′ + R′ R̃ = 2⟨R′R̃⟩₁ = t, while R R̃′ − R′ R̃ = −2⟨R′R̃⟩₃ = 0.
  const Motor<double> m(rotor(Vec3d{1, 2, 3}, 0.9), Vec3d{0.5, -1, 2});
  const auto r = static_cast<const Rotor<double>::Base&>(m.rotor());
  const auto d = m.dual_rotor();
  Mv<double, blades::bit(blades::e1) | blades::bit(blades::e2) | blades::bit(blades::e3) | blades::bit(blades::e123)> Rp;
  Rp.ref<blades::e1>() = d[0];
  Rp.ref<blades::e2>() = d[1];
  Rp.ref<blades::e3>() = d[2];
  Rp.ref<blades::e123>() = d[3];
  const auto plus = r * ~Rp + Rp * ~r;
  const auto minus = r * ~Rp - Rp * ~r;
  EXPECT_NEAR(plus.get<blades::e1>(), 0.5, 1e-14);
  EXPECT_NEAR(plus.get<blades::e2>(), -1.0, 1e-14);
  EXPECT_NEAR(plus.get<blades::e3>(), 2.0, 1e-14);
  EXPECT_LE(max_abs(minus), 1e-14);
}

TEST(Motors, ExpLogRoundTripIncludingEdgeCases) {
  Rng<double> rng(33);
  // exp(log(M)) = ±M: the same motion (log takes the shortest twist, θ <= π)
  auto check = [](const Motor<double>& m, double tol) {
    const auto xi = log(m);
    EXPECT_FALSE(std::isnan(xi.rho.x) || std::isnan(xi.omega.x));
    EXPECT_LE(norm(xi.omega), std::numbers::pi);
    EXPECT_LE(motion_diff(exp(xi), m), tol);
    const auto e = exp(xi);
    EXPECT_LE(std::fmin(max_diff(e, m), max_diff(e, Motor<double>(-static_cast<const Motor<double>::Base&>(m)))), tol);
  };
  for (int k = 0; k < 100; ++k) check(rng.motor_(3), 1e-12);
  // pure translator (klein#14: NaN in log of a translator)
  check(Motor<double>(Translator<double>(Vec3d{1, -2, 3})), 1e-15);
  EXPECT_EQ(log(Motor<double>(Translator<double>(Vec3d{1, -2, 3}))).omega, (Vec3d{0, 0, 0}));
  check(Motor<double>(), 0.0);
  // tiny angles
  check(Motor<double>(rotor(Vec3d{0, 1, 0}, 1e-9), Vec3d{1, 2, 3}), 1e-14);
  // rotation angle near π and exactly π
  check(Motor<double>(rotor(Vec3d{1, 1, 0}, std::numbers::pi - 1e-9), Vec3d{1, 2, 3}), 1e-9);
  check(Motor<double>(rotor(Vec3d{1, 1, 0}, std::numbers::pi), Vec3d{1, 2, 3}), 1e-12);
  // rotor near −1 (θ → 2π): the same rotation as −ε, so log gives −ε and exp(log R) = −R
  for (double eps : {1e-3, 1e-6}) {
    const auto r = rotor(Vec3d{0, 0, 1}, 2 * std::numbers::pi - eps);
    EXPECT_NEAR(log(r).z, -eps, 1e-15);
    EXPECT_LE(max_diff(exp_rotor(log(r)), Rotor<double>(-static_cast<const Rotor<double>::Base&>(r))), 1e-15);
    check(Motor<double>(r, Vec3d{0, 0, 1}), 1e-12);  // translation along the axis
  }
  // rotor exactly −1, with a translation: the identity rotation, a pure translation
  const Motor<double> minus_one(Motor<double>::Base({-1, 0, 0, 0, 0, 0, 0, 0}));
  check(minus_one, 1e-12);
  const Motor<double> minus_t(Rotor<double>(Rotor<double>::Base({-1, 0, 0, 0})), Vec3d{0.3, 0.4, 0});
  check(minus_t, 1e-12);
  // exp of bivectors: the closed form equals the dense series exponential
  for (int k = 0; k < 20; ++k) {
    const Twist<double> xi{rng.vec3(2), rng.vec3(2)};
    const auto lambda = bivector(xi);
    const auto dense = to_dense(lambda).exp();
    EXPECT_LE(max_diff(to_dense(exp(lambda)), dense), 1e-12);
    EXPECT_LE(max_diff(to_dense(exp(xi)), dense), 1e-12);
    const auto back = twist(lambda);
    EXPECT_LE(max_diff(back.rho, xi.rho) + max_diff(back.omega, xi.omega), 0.0);
  }
  // dilator and transversor closed forms against the series
  EXPECT_LE(max_diff(to_dense(dilator(2.5)), (to_dense(blade<blades::e0inf>(0.5 * std::log(2.5))).exp())), 1e-12);
  EXPECT_LE(max_diff(to_dense(transversor(Vec3d{0.3, -0.1, 0.2})),
                     to_dense(Mv<double, blades::transversor & blades::bivector>({0.3, -0.1, 0.2})).exp()),
            1e-12);
}

TEST(Motors, OrthogonalisationRestoresUnitAndKeepsUnitMotors) {
  Rng<double> rng(34);
  for (int k = 0; k < 100; ++k) {
    const auto m = rng.motor_(3);
    EXPECT_LE(max_diff(orthogonalize(m), m), 1e-15);
    Motor<double> p = m;
    for (int i = 0; i < 8; ++i) p[i] += rng.uniform(-0.05, 0.05);
    EXPECT_GT(p.unit_error(), 1e-4);
    const auto o = orthogonalize(p);
    EXPECT_LE(o.unit_error(), 1e-15);
    EXPECT_NEAR(o.trivector_defect(), 0.0, 1e-15);
    // t = 2⟨R′R̃⟩₁ is kept by the projection onto the motor manifold
    EXPECT_LE(max_diff(o.translation(), p.translation()), 1e-12);
  }
}

TEST(Motors, InterpolationFollowsTheScrew) {
  const Motor<double> m0(rotor(Vec3d{0, 0, 1}, 0.2), Vec3d{1, 0, 0});
  const Motor<double> m1(rotor(Vec3d{0, 0, 1}, 1.4), Vec3d{1, 2, 0.5});
  EXPECT_LE(max_diff(interpolate(m0, m1, 0.0), m0), 1e-15);
  EXPECT_LE(motion_diff(interpolate(m0, m1, 1.0), m1), 1e-12);
  const auto half = interpolate(m0, m1, 0.5);
  EXPECT_NEAR(2 * std::atan2(-half[1], half[0]), 0.8, 1e-12);  // angle midway about z
  EXPECT_NEAR(half.translation().z, 0.25, 1e-12);               // screw: axial part linear
  // the other sign of the same motion interpolates the same way (shorter path)
  const Motor<double> m1n(-static_cast<const Motor<double>::Base&>(m1));
  EXPECT_LE(max_diff(interpolate(m0, m1n, 0.5).transform(Vec3d{1, 1, 1}), half.transform(Vec3d{1, 1, 1})), 1e-12);
}

TEST(Versors, NonNormalisedVersorsActCorrectly) {
  // galgebra#462: a sandwich with R̃ instead of R⁻¹ scales by |R|²; apply() uses the inverse.
  const auto r = rotor(Vec3d{0, 0, 1}, std::numbers::pi / 2);
  Rotor<double> r3 = r;
  r3 *= 3.0;
  const auto p = apply(r3, point(1.0, 0.0, 0.0));
  EXPECT_LE(max_diff(p.euclidean(), Vec3d{0, 1, 0}), 1e-15);
  const Motor<double> m(rotor(Vec3d{1, 0, 0}, 0.3), Vec3d{1, 2, 3});
  Motor<double> m5 = m;
  m5 *= -5.0;
  EXPECT_LE(max_diff(apply(m5, point(0.5, 0.5, 0.5)).euclidean(), m.transform(Vec3d{0.5, 0.5, 0.5})), 1e-14);
  // spheres and planes under motors keep their radius / move their distance
  const auto s = apply(m, sphere(Vec3d{1, 0, 0}, 2.0));
  EXPECT_NEAR(s.normalized().radius(), 2.0, 1e-12);
  EXPECT_LE(max_diff(s.normalized().centre(), m.transform(Vec3d{1, 0, 0})), 1e-12);
  const auto pl = apply(m, plane(Vec3d{0, 0, 1}, 1.0));
  EXPECT_NEAR(pl.signed_distance(m.transform(Vec3d{0.3, -2, 1})), 0.0, 1e-12);
  // rotor between two vectors
  const Vec3d u{1, 2, 3}, v{-2, 0.5, 1};
  EXPECT_LE(max_diff(rotor_between(u, v).rotate(normalized(u)), normalized(v)), 1e-15);
  EXPECT_LE(max_diff(rotor_between(u, -u).rotate(normalized(u)), -normalized(u)), 1e-15);
}

TEST(Printing, BladeNamesInBothBases) {
  EXPECT_EQ(to_string(point(1.0, 0.0, 2.0)), "1*e1 + 2*e3 + 1*e0 + 2.5*einf");
  EXPECT_EQ(to_string(einf<double>(), Basis::pm), "1*e+ + 1*e-");
  EXPECT_EQ(to_string(Multivector<double>::basis_blade(31, -2.0)), "-2*e123+-");
  EXPECT_EQ(to_string(Translator<double>(Vec3d{2, 0, 0})), "1 - 1*e1inf");
}

TEST(Float, MotorsAndMeetsInSinglePrecision) {
  Rng<float> rng(35);
  for (int k = 0; k < 50; ++k) {
    const auto m = rng.motor_(2.0f);
    const Vec3f x = rng.vec3(2.0f);
    const Vec3f a = apply(m, point(x)).euclidean(), b = m.transform(x);
    EXPECT_LE(max_diff(a, b), 1e-5f);
    EXPECT_LE(motion_diff(exp(log(m)), m), 1e-5f);
    EXPECT_LE(orthogonalize(m).unit_error(), 1e-6f);
  }
  const auto z = meet(sphere(Vec3f{0, 0, 0}, 1.0f), sphere(Vec3f{1, 0, 0}, 1.0f));
  ASSERT_TRUE(z.has_value());
  EXPECT_NEAR(z->radius(), std::sqrt(0.75f), 1e-6f);
}
