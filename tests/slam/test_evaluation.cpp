// Trajectory evaluation (slam/evaluation.hpp) on hand-made trajectories whose
// errors are known in closed form: a rigid offset of the world, a scaled
// estimate, a constant rotation-rate error, a per-metre scale error, and the
// head angles of a head on a fixed base.
#include "horopter/slam/evaluation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

using namespace horopter::slam;

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

horopter::cga::Motord pose(const Vec3& t, const Mat3& R = Mat3::Identity()) {
  return horopter::camera::motor_from_rotation<double>(R, t);
}
Mat3 rz(double a) { return Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix(); }

/// A curved, turning path (so that no alignment is degenerate), 10 Hz.
std::vector<TimedPose> curve(int n = 60) {
  std::vector<TimedPose> out;
  for (int i = 0; i < n; ++i) {
    const double s = 0.1 * i;
    out.push_back({s, pose(Vec3(2 * std::cos(0.5 * s), 3 * std::sin(0.4 * s), 0.2 * s), rz(0.3 * s))});
  }
  return out;
}

/// world' = A world: every pose premultiplied by A (scale s on the positions).
std::vector<TimedPose> transformed(const std::vector<TimedPose>& t, const horopter::cga::Motord& A, double s = 1.0) {
  std::vector<TimedPose> out = t;
  for (TimedPose& p : out)
    p.world_T_head = pose(s * (rotation_of(A) * translation_of(p.world_T_head)) + translation_of(A),
                          rotation_of(A) * rotation_of(p.world_T_head));
  return out;
}

}  // namespace

TEST(SlamEvaluation, IdenticalTrajectoriesHaveNoError) {
  const auto t = curve();
  const TrajectoryErrors e = evaluate_trajectory(t, t);
  EXPECT_EQ(e.poses, 60u);
  EXPECT_NEAR(e.ate_rmse, 0, 1e-15);
  EXPECT_NEAR(e.ate_se3_rmse, 0, 1e-12);
  EXPECT_NEAR(e.ate_sim3_rmse, 0, 1e-12);
  EXPECT_NEAR(e.sim3_scale, 1, 1e-12);
  EXPECT_NEAR(e.rotation_rmse_deg, 0, 1e-12);
  EXPECT_GT(e.rpe_1m.pairs, 0u);
  EXPECT_NEAR(e.rpe_1m.translation_rmse, 0, 1e-12);
  EXPECT_EQ(e.rpe_1s.pairs, 50u);  // frames 0..49 have a frame 1 s later
  EXPECT_NEAR(e.rpe_1s.rotation_rmse_deg, 0, 1e-9);
}

TEST(SlamEvaluation, ARigidOffsetOfTheWorldIsRemovedBySe3AlignmentAndInvisibleToRpe) {
  // Estimate = truth in a world turned by 10 deg about z and shifted by c.
  const auto truth = curve();
  const Vec3 c(0.3, -0.2, 0.1);
  const horopter::cga::Motord A = pose(c, rz(10 / kDeg));
  const auto est = transformed(truth, A);
  // Without alignment: the RMS of |A p - p| over the path, computed directly.
  double se = 0;
  for (const TimedPose& p : truth) se += (apply(A, translation_of(p.world_T_head)) - translation_of(p.world_T_head)).squaredNorm();
  const double expected = std::sqrt(se / static_cast<double>(truth.size()));
  EXPECT_NEAR(ate_rmse(est, truth), expected, 1e-12);
  EXPECT_GT(expected, 0.3);
  EXPECT_NEAR(ate_rmse(est, truth, Alignment::SE3), 0, 1e-9);
  double s = 0;
  EXPECT_NEAR(ate_rmse(est, truth, Alignment::Sim3, &s), 0, 1e-9);
  EXPECT_NEAR(s, 1, 1e-9);
  const RelativeErrors r = rpe_by_distance(est, truth, 1.0);
  EXPECT_NEAR(r.translation_rmse, 0, 1e-12);
  EXPECT_NEAR(r.rotation_rmse_deg, 0, 1e-6);
  // The rotation error of every pose is the world's 10 deg.
  EXPECT_NEAR(evaluate_trajectory(est, truth).rotation_rmse_deg, 10, 1e-9);
}

TEST(SlamEvaluation, AScaledLineIsRemovedOnlyBySim3Alignment) {
  // Truth x_i = i - 24.5 along x (unit steps, i = 0..49), estimate 2 x_i.
  // SE(3): the best rigid alignment is the identity (same line, same
  // centroid), residual |x_i|: RMSE sqrt((n^2 - 1) / 12). Sim(3): 0, scale 1/2.
  const int n = 50;
  std::vector<TimedPose> truth, est;
  for (int i = 0; i < n; ++i) {
    const double x = i - 24.5;
    truth.push_back({0.1 * i, pose(Vec3(x, 0, 0))});
    est.push_back({0.1 * i, pose(Vec3(2 * x, 0, 0))});
  }
  const double rms_x = std::sqrt((n * n - 1) / 12.0);
  EXPECT_NEAR(ate_rmse(est, truth), rms_x, 1e-12);  // |2x - x| = |x|
  EXPECT_NEAR(ate_rmse(est, truth, Alignment::SE3), rms_x, 1e-9);
  double s = 0;
  EXPECT_NEAR(ate_rmse(est, truth, Alignment::Sim3, &s), 0, 1e-9);
  EXPECT_NEAR(s, 0.5, 1e-12);
  // RPE per metre: the truth moves 1 m per frame, the estimate 2 m: error 1 m for each of the 49 pairs.
  const RelativeErrors r = rpe_by_distance(est, truth, 1.0);
  EXPECT_EQ(r.pairs, static_cast<std::size_t>(n - 1));
  EXPECT_NEAR(r.translation_rmse, 1.0, 1e-12);
  EXPECT_NEAR(r.rotation_rmse_deg, 0, 1e-12);
}

TEST(SlamEvaluation, RpePairsEndWhereThePathFirstReachesTheDistance) {
  // Truth: 0.3 m per frame along y; the path since frame i first reaches 1 m
  // at i + 4 (1.2 m). The estimate moves 0.33 m per frame: over 4 frames
  // 1.32 m against 1.2 m, an error of 0.12 m for every pair (n - 4 pairs).
  const int n = 30;
  std::vector<TimedPose> truth, est;
  for (int i = 0; i < n; ++i) {
    truth.push_back({0.05 * i, pose(Vec3(0, 0.3 * i, 0))});
    est.push_back({0.05 * i, pose(Vec3(0, 0.33 * i, 0))});
  }
  const RelativeErrors r = rpe_by_distance(est, truth, 1.0);
  EXPECT_EQ(r.pairs, static_cast<std::size_t>(n - 4));
  EXPECT_NEAR(r.translation_rmse, 0.12, 1e-12);
  // The same by time: 1 s is 20 frames (6 m true, 6.6 m estimated).
  const RelativeErrors t = rpe_by_time(est, truth, 1.0);
  EXPECT_EQ(t.pairs, static_cast<std::size_t>(n - 20));
  EXPECT_NEAR(t.translation_rmse, 0.6, 1e-12);
  // A head that never moves 1 m has no pair.
  std::vector<TimedPose> still(n, {0, pose(Vec3::Zero())});
  for (int i = 0; i < n; ++i) still[static_cast<std::size_t>(i)].time = 0.05 * i;
  EXPECT_EQ(rpe_by_distance(still, still, 1.0).pairs, 0u);
}

TEST(SlamEvaluation, ARotationRateErrorIsTheRotationalRpeOverOneSecond) {
  // A head turning on the spot at 0.5 rad/s, estimated at 0.52 rad/s: over
  // 1 s the relative rotation is off by 0.02 rad; no translation.
  const int n = 41;  // 4 s at 10 Hz
  std::vector<TimedPose> truth, est;
  for (int i = 0; i < n; ++i) {
    const double t = 0.1 * i;
    truth.push_back({t, pose(Vec3(1, 2, 0.5), rz(0.5 * t))});
    est.push_back({t, pose(Vec3(1, 2, 0.5), rz(0.52 * t))});
  }
  const RelativeErrors r = rpe_by_time(est, truth, 1.0);
  EXPECT_EQ(r.pairs, static_cast<std::size_t>(n - 10));
  EXPECT_NEAR(r.rotation_rmse_deg, 0.02 * kDeg, 1e-9);
  EXPECT_NEAR(r.translation_rmse, 0, 1e-12);
  // Absolute rotation error: 0.02 t rad at time t, RMS over t = 0, 0.1, ..., 4.
  double s = 0;
  for (int i = 0; i < n; ++i) s += std::pow(0.02 * 0.1 * i, 2);
  const TrajectoryErrors e = evaluate_trajectory(est, truth);
  EXPECT_NEAR(e.rotation_rmse_deg, std::sqrt(s / n) * kDeg, 1e-9);
  // The head stays at one point: no path, no pair per metre, and no Sim(3)
  // alignment (a scale of 0 would fit any estimate); the SE(3) one is the
  // estimate's spread about its mean, here 0.
  EXPECT_LT(e.path_length, 1e-13);  // t of a motor (t = 2 R' R~) to rounding
  EXPECT_EQ(e.rpe_1m.pairs, 0u);
  EXPECT_TRUE(std::isnan(e.ate_sim3_rmse) && std::isnan(e.sim3_scale));
  EXPECT_NEAR(e.ate_se3_rmse, 0, 1e-12);
  EXPECT_THROW((void)ate_rmse(est, truth, Alignment::Sim3), horopter::InvalidArgument);
  EXPECT_NE(to_json(e).find("\"ate_sim3_rmse_m\": null"), std::string::npos) << to_json(e);
}

TEST(SlamEvaluation, BadInputIsRefused) {
  const auto t = curve(10);
  EXPECT_THROW((void)evaluate_trajectory(t, curve(9)), horopter::InvalidArgument);
  EXPECT_THROW((void)evaluate_trajectory({}, {}), horopter::InvalidArgument);
  auto shifted = t;
  shifted[3].time += 0.01;
  EXPECT_THROW((void)evaluate_trajectory(shifted, t), horopter::InvalidArgument);
  auto nan = t;
  nan[2].world_T_head = horopter::cga::motor(Eigen::Quaterniond::Identity(), Vec3(std::nan(""), 0, 0));  // unchecked
  EXPECT_THROW((void)ate_rmse(nan, t), horopter::InvalidArgument);
  EXPECT_THROW((void)rpe_by_distance(t, t, 0.0), horopter::InvalidArgument);
  EXPECT_THROW((void)ate_rmse(curve(2), curve(2), Alignment::SE3), horopter::InvalidArgument);
}

TEST(SlamEvaluation, HeadAnglesOnAFixedBaseAgainstTheEncoders) {
  // Base turned by 30 deg about the world z axis; the head pans and tilts;
  // the estimate's pan is 1 deg too large on every frame, its tilt exact.
  const Mat3 world_R_base = rz(30 / kDeg) * (Mat3() << 0, 0, 1, -1, 0, 0, 0, -1, 0).finished();
  std::vector<TimedPose> truth, est;
  std::vector<JointSample> joints;
  for (int i = 0; i < 20; ++i) {
    JointSample j;
    j.frame = i;
    j.time = 0.05 * i;
    j.pan = 0.02 * i - 0.2;
    j.tilt = 0.3 - 0.01 * i;
    joints.push_back(j);
    auto head = [&](double pan) {
      return Mat3(Eigen::AngleAxisd(pan, Vec3::UnitY()) * Eigen::AngleAxisd(j.tilt, Vec3::UnitX()));
    };
    truth.push_back({j.time, pose(Vec3(1, 0, 1.5), world_R_base * head(j.pan))});
    est.push_back({j.time, pose(Vec3(1, 0, 1.5), world_R_base * head(j.pan + 1 / kDeg))});
  }
  const auto e = compare_with_encoders(est, truth, joints);
  ASSERT_TRUE(e);
  EXPECT_NEAR(e->pan_rms_deg, 1.0, 1e-9);
  EXPECT_NEAR(e->tilt_rms_deg, 0.0, 1e-9);
  // A base that turns: not reported, and the turn is said.
  truth[10].world_T_head = pose(translation_of(truth[10].world_T_head), rz(0.1) * rotation_of(truth[10].world_T_head));
  double turn = 0;
  EXPECT_FALSE(compare_with_encoders(est, truth, joints, &turn));
  EXPECT_NEAR(turn, 0.1 * kDeg, 1e-6);
}
