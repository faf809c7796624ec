// The world frame's translation gauge and the two additive variants
// (docs/slam.md, "Motor and quaternion variants: the same filter, measured"),
// on simulated point observations (support/slam_point_sim.hpp): the whole
// world (start, landmarks) translated, the same noise draws.
//  - Every variant's estimate is the same in a world translated by 100 m, to
//    rounding: the motor's t = 2 <R' R~>_1 is bilinear in its halves, but a
//    world translation acts on the motor coefficients linearly (M -> T M), the
//    EKF is invariant under a linear change of its state coordinates and the
//    orthogonalisation commutes with T. (A linearisation error growing with
//    the distance from the origin would show here; it does not.)
//  - The motor and quaternion variants, the same EKF up to the
//    parameterisation, stay close (their corrections differ at second order,
//    |dt| |dtheta| per update: measured at most 8.0 mm apart over 10 seeds x
//    300 frames, where either's position error is 7.3 cm RMS) and neither is
//    more accurate (RMSE 0.0735 / 0.0725 m, 1.4 % apart).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "slam_point_sim.hpp"

using namespace slamtest;

namespace {
#if defined(__SANITIZE_ADDRESS__)
constexpr unsigned kSeeds = 2;  // keep the sanitizer build quick
#else
constexpr unsigned kSeeds = 10;
#endif
// The motor/quaternion comparison is a statement about these 10 seeds (the
// RMSEs 1.4 % apart); a subset is another statement (seeds 1000-1001 alone,
// in the sanitizer build: 3.3 % apart), so every build runs all of them.
constexpr unsigned kCompareSeeds = 10;
}  // namespace

TEST(SlamVariants, EveryVariantIsTranslationEquivariant) {
  SimConfig far;
  far.world_offset = Vec3(100.0, -50.0, 30.0);
  for (Variant v : {Variant::Quaternion, Variant::Motor, Variant::ErrorState}) {
    double worst = 0, nees_diff = 0;
    for (unsigned s = 0; s < kSeeds; ++s) {
      const auto a = run_point_sim(v, SimConfig{}, 1000 + s), b = run_point_sim(v, far, 1000 + s);
      ASSERT_EQ(a.size(), b.size());
      for (std::size_t k = 0; k < a.size(); ++k) {
        ASSERT_TRUE(std::isfinite(a[k].pos_err2) && std::isfinite(b[k].pos_err2));
        worst = std::max(worst, (b[k].t_est - far.world_offset - a[k].t_est).norm());
        nees_diff = std::max(nees_diff, std::abs(b[k].nees - a[k].nees) / a[k].nees);
      }
    }
    std::printf("[variants] %s: world at 100 m, max |t - t(origin)| %.3g m, max relative NEES change %.3g\n",
                to_string(v), worst, nees_diff);
    EXPECT_LE(worst, 1e-8) << to_string(v);
    EXPECT_LE(nees_diff, 1e-6) << to_string(v);
  }
}

TEST(SlamVariants, MotorFollowsTheQuaternionVariant) {
  double worst = 0, err_q = 0, err_m = 0;
  for (unsigned s = 0; s < kCompareSeeds; ++s) {
    const auto q = run_point_sim(Variant::Quaternion, SimConfig{}, 1000 + s);
    const auto m = run_point_sim(Variant::Motor, SimConfig{}, 1000 + s);
    ASSERT_EQ(q.size(), m.size());
    for (std::size_t k = 0; k < q.size(); ++k) {
      ASSERT_TRUE(q[k].t_est.allFinite() && m[k].t_est.allFinite());
      worst = std::max(worst, (q[k].t_est - m[k].t_est).norm());
      err_q += q[k].pos_err2;
      err_m += m[k].pos_err2;
    }
  }
  std::printf("[variants] motor vs quaternion: max |t_motor - t_quaternion| %.3g m; position RMSE %.5f / %.5f m\n",
              worst, std::sqrt(err_m / (kCompareSeeds * 300.0)), std::sqrt(err_q / (kCompareSeeds * 300.0)));
  EXPECT_LE(worst, 0.02);
  EXPECT_NEAR(std::sqrt(err_m), std::sqrt(err_q), 0.03 * std::sqrt(err_q));
}
