// Camera model, OpenGL projection, head kinematics and trajectories against
// independent truth (cv::projectPoints, analytic geometry).
#include <algorithm>
#include <cmath>
#include <random>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include "horopter/camera/convert.hpp"
#include "horopter/sim.hpp"

using namespace horopter::sim;

namespace {
PinholeCamera distorted_camera() {
  return PinholeCamera(640, 480, {510.0, 505.0, 322.25, 236.75}, {-0.12, 0.035, 0.0011, -0.0007, -0.004});
}
/// max |a − b| over the 3x4 entries (a NaN gives +inf).
double pose_error(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  double m = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 4; ++j) {
      const double d = std::abs(a.matrix()(i, j) - b.matrix()(i, j));
      m = std::isnan(d) ? INFINITY : std::max(m, d);
      if (std::isinf(m)) return m;
    }
  return m;
}
}  // namespace

TEST(SimCamera, ProjectMatchesOpenCvProjectPoints) {
  const PinholeCamera c = distorted_camera();
  std::vector<cv::Point3d> X;
  for (int i = -3; i <= 3; ++i)
    for (int j = -2; j <= 2; ++j) X.emplace_back(0.21 * i, 0.17 * j, 1.3 + 0.05 * (i + j));
  cv::Mat K, D;
  horopter::camera::to_opencv(c, K, D);
  std::vector<cv::Point2d> p;
  cv::projectPoints(X, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K, D, p);
  for (std::size_t i = 0; i < X.size(); ++i) {
    const Eigen::Vector2d q = c.project({X[i].x, X[i].y, X[i].z});
    EXPECT_NEAR(q.x(), p[i].x, 1e-9);
    EXPECT_NEAR(q.y(), p[i].y, 1e-9);
  }
}

TEST(SimCamera, GlProjectionPutsPixelCentresAtHalfIntegerWindowCoordinates) {
  const double n = 0.1, f = 50;
  // with and without skew (the skew is linear in the camera coordinates, like the rest of A)
  for (const double skew : {0.0, 3.5}) {
    const PinholeCamera d = distorted_camera();
    const PinholeCamera c(d.width(), d.height(), {d.fx(), d.fy(), d.cx(), d.cy(), skew}, d.distortion());
    const Eigen::Matrix4d P = gl_projection(c, n, f);
    for (const Eigen::Vector3d& X : {Eigen::Vector3d(0.3, -0.2, 2.0), Eigen::Vector3d(-1.0, 0.7, 7.5)}) {
      const Eigen::Vector4d clip = P * X.homogeneous();
      const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
      const double wx = (ndc.x() + 1) * c.width() / 2, wy = (ndc.y() + 1) * c.height() / 2, d = (ndc.z() + 1) / 2;
      const double u = c.fx() * X.x() / X.z() + skew * X.y() / X.z() + c.cx();
      const double v = c.fy() * X.y() / X.z() + c.cy();
      EXPECT_NEAR(wx, u + 0.5, 1e-9);  // OpenGL samples pixel i at window coordinate i + 1/2
      EXPECT_NEAR(wy, v + 0.5, 1e-9);  // and buffer row v is image row v (no flip)
      EXPECT_NEAR(linearise_depth(d, n, f), X.z(), 1e-9 * X.z());
    }
  }
  EXPECT_NEAR(linearise_depth(0.0, n, f), n, 1e-12);
  EXPECT_NEAR(linearise_depth(1.0, n, f), f, 1e-9);
}

TEST(SimHead, FramesFollowDesignConventions) {
  HeadGeometry g;
  g.baseline = 0.14;
  JointAngles q;
  q.vergence_left = q.vergence_right = vergence_for_distance(g, 0.9);
  const Eigen::Isometry3d L = head_T_eye(g, Eye::Left, q), R = head_T_eye(g, Eye::Right, q);
  // LC and RC on the head x axis, egocentre halfway.
  EXPECT_NEAR((R.translation() - L.translation()).x(), 0.14, 1e-15);
  EXPECT_NEAR((R.translation() + L.translation()).norm(), 0, 1e-15);
  // Both optical axes pass through the fixation point (0, 0, 0.9) of H.
  for (const auto& T : {L, R}) {
    const Eigen::Vector3d axis = T.linear().col(2), c = T.translation();
    const Eigen::Vector3d to_f = Eigen::Vector3d(0, 0, 0.9) - c;
    EXPECT_NEAR(axis.cross(to_f).norm(), 0, 1e-12);
    EXPECT_GT(axis.dot(to_f), 0);
  }
  // z of H = part of (z_l + z_r) orthogonal to x, normalised.
  Eigen::Vector3d z = L.linear().col(2) + R.linear().col(2);
  z -= z.dot(Eigen::Vector3d::UnitX()) * Eigen::Vector3d::UnitX();
  EXPECT_NEAR((z.normalized() - Eigen::Vector3d::UnitZ()).norm(), 0, 1e-12);
  // Pan > 0 turns the head's z toward the base's +x (right), tilt > 0 toward -y (up).
  JointAngles p;
  p.pan = 0.3;
  EXPECT_GT(base_T_head(g, p).linear().col(2).x(), 0.29);
  JointAngles t;
  t.tilt = 0.3;
  EXPECT_LT(base_T_head(g, t).linear().col(2).y(), -0.29);
  // At yaw 0 the base looks along world +x with y down = world -z.
  const Eigen::Isometry3d B = world_T_base({1, 2, 3}, 0, 0, 0);
  EXPECT_NEAR((B.linear().col(2) - Eigen::Vector3d::UnitX()).norm(), 0, 1e-15);
  EXPECT_NEAR((B.linear().col(1) + Eigen::Vector3d::UnitZ()).norm(), 0, 1e-15);
  // Yaw +90 deg (counter-clockwise seen from above) looks along world +y.
  EXPECT_NEAR((world_T_base({0, 0, 0}, std::numbers::pi / 2, 0, 0).linear().col(2) - Eigen::Vector3d::UnitY()).norm(), 0, 1e-15);
}

// The sim's kinematic head frame is the camera module's head frame of the primary pair,
// for any pan, tilt and vergence (each eye verges about its own y axis), also with a neck
// offset; the rig keeps the scene's camera order (a wide and a narrow camera per eye).
TEST(SimHead, RigIsTheCameraModulesHeadFrame) {
  HeadGeometry g;
  g.baseline = 0.11;
  g.neck_offset = Eigen::Vector3d(0.01, -0.08, 0.03);
  std::vector<EyeCamera> cams(4);
  const char* names[] = {"left_narrow", "left", "right", "right_narrow"};
  const Eye eyes[] = {Eye::Left, Eye::Left, Eye::Right, Eye::Right};
  for (int i = 0; i < 4; ++i) {
    cams[static_cast<std::size_t>(i)].name = names[i];
    cams[static_cast<std::size_t>(i)].eye = eyes[i];
  }
  cams[0].eye_T_cam.translation() = Eigen::Vector3d(0, -0.03, 0);
  cams[3].eye_T_cam.translation() = Eigen::Vector3d(0, -0.03, 0);
  std::mt19937_64 gen(3);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  for (int k = 0; k < 50; ++k) {
    JointAngles q;
    q.pan = u(gen);
    q.tilt = u(gen);
    q.vergence_left = 0.2 * (u(gen) + 0.5);
    q.vergence_right = 0.2 * (u(gen) + 0.5);
    const horopter::camera::Rigd rig = head_rig(g, cams, q, 1, 2);
    EXPECT_EQ(rig.size(), 4u);
    EXPECT_EQ(rig.left().name, "left");
    EXPECT_EQ(rig.camera(0).name, "left_narrow");
    EXPECT_NEAR(rig.baseline(), 0.11, 1e-15);
    // canonical H in the sim's H: the identity
    EXPECT_LT(pose_error(Eigen::Isometry3d::Identity(), horopter::cga::to_isometry(rig.head_frame().base_T_head())),
              1e-15);
    // each camera's pose is the kinematics'
    for (std::size_t i = 0; i < 4; ++i)
      EXPECT_LT(pose_error(head_T_camera(g, cams[i], q), horopter::cga::to_isometry(rig.camera(i).head_T_camera)),
                1e-15);
  }
  // the first camera of each eye is the default primary pair
  EXPECT_EQ(head_rig(g, cams, {}).left().name, "left_narrow");
}

TEST(SimTrajectory, CubicInterpolatesKeyframesAndShakeIsSeeded) {
  std::vector<Keyframe> k(3);
  k[0].t = 0;
  k[1].t = 1;
  k[1].position = {1, 0, 0};
  k[1].joints.tilt = 0.2;
  k[2].t = 3;
  k[2].position = {2, 1, 0};
  const Trajectory tr(k, Interpolation::Cubic, Shake{}, 1);
  EXPECT_NEAR((tr.at(1.0).world_T_base.translation() - Eigen::Vector3d(1, 0, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR(tr.at(1.0).joints.tilt, 0.2, 1e-12);
  EXPECT_NEAR((tr.at(3.0).world_T_base.translation() - Eigen::Vector3d(2, 1, 0)).norm(), 0, 1e-12);
  // Zero velocity at the first keyframe (numerical derivative).
  EXPECT_NEAR((tr.at(1e-4).world_T_base.translation() - tr.at(0).world_T_base.translation()).norm() / 1e-4, 0, 1e-3);
  const std::vector<Keyframe> backwards{k[1], k[0]};
  EXPECT_THROW((Trajectory(backwards, Interpolation::Linear, Shake{}, 1)), horopter::InvalidArgument);

  Shake s;
  s.enabled = true;
  s.t_start = 0.5;
  s.t_end = 2.5;
  const Trajectory a(k, Interpolation::Cubic, s, 7), b(k, Interpolation::Cubic, s, 7), c(k, Interpolation::Cubic, s, 8);
  EXPECT_EQ(a.at(1.5).world_T_base.matrix(), b.at(1.5).world_T_base.matrix());
  EXPECT_GT((a.at(1.5).world_T_base.translation() - c.at(1.5).world_T_base.translation()).norm(), 1e-4);
  // Outside the shake window the shake adds nothing.
  EXPECT_EQ(a.at(0.25).world_T_base.matrix(), tr.at(0.25).world_T_base.matrix());
}
