// recognition::Landmark -> slam::LandmarkObservation: a landmark made from
// triangulated points on a known plane, given to the filter, lands where the
// recognition module's own transformed(world_T_head) puts it.
#include "horopter/recognition/landmark_observation.hpp"
#include "horopter/slam.hpp"

#include <gtest/gtest.h>

#include "poses.hpp"
#include "slam_point_sim.hpp"
#include "so3.hpp"

using namespace horopter;

TEST(SlamLandmarkObservation, RecognitionLandmarkEntersTheFilterInItsWorldPlace) {
  // 7 x 7 points on a plane 2.2 m ahead, tilted 20 degrees about y, in the head frame
  const slam::Mat3 Rp = slamtest::so3_exp(slam::Vec3(0, 0.35, 0));
  std::vector<Eigen::Vector3d> pts;
  std::vector<Eigen::Matrix3d> covs;
  for (int i = -3; i <= 3; ++i)
    for (int j = -3; j <= 3; ++j) {
      pts.push_back(Eigen::Vector3d(0.1, -0.05, 2.2) + Rp * Eigen::Vector3d(0.05 * i, 0.04 * j, 0));
      covs.push_back(1e-6 * Eigen::Matrix3d::Identity());
    }
  const recognition::Landmark head_lm = recognition::make_landmark("poster", recognition::landmark_from_points(pts, covs));
  const slam::LandmarkObservation z = recognition::to_observation(head_lm);
  EXPECT_EQ(z.label, "poster");
  EXPECT_LT((z.centre - head_lm.plane_centroid).norm(), 1e-15);
  EXPECT_NEAR(z.normal.norm(), 1.0, 1e-12);
  // the normal faces the head and is the plane's
  EXPECT_LT(z.normal.dot(z.centre), 0.0);
  EXPECT_NEAR(std::abs(z.normal.dot(Rp.col(2))), 1.0, 1e-9);
  EXPECT_NO_THROW(slam::validate_landmark_observation(z, "test"));

  slam::HeadState h;
  h.world_T_head = slamtest::pose_q(slam::qexp(slam::Vec3(0.1, -0.6, 0.05)), slam::Vec3(40, -25, 12));
  Eigen::Matrix<double, 12, 12> P0 = Eigen::Matrix<double, 12, 12>::Identity() * 1e-6;
  slam::StereoEkf ekf(slamtest::sim_rig(), slam::FilterOptions{}, h, P0);
  const std::optional<int> id = ekf.add_landmark(z);
  ASSERT_TRUE(id.has_value());
  const recognition::Landmark world_lm = head_lm.transformed(ekf.world_T_head());
  const slam::MapLandmark& m = *ekf.find_landmark(*id);
  EXPECT_LT((m.centre - world_lm.plane_centroid).norm(), 1e-12);
  EXPECT_LT((m.normal() - world_lm.normal()).norm(), 1e-12);
}
