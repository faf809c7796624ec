#pragma once
// Random rigs and points for the binocular tests.
#include <random>
#include <vector>

#include "horopter/binocular/rig.hpp"
#include "horopter/cga/motor.hpp"

namespace horopter::binocular::test {

struct RandomRig {
  StereoRig rig;
  bool axes_meet;  // built from angles: the optical axes intersect at the fixation point
  double vergence; // the vergence angle given (when axes_meet)
};

inline cga::Motor<double> random_pose(std::mt19937_64& g, double tmax) {
  std::uniform_real_distribution<double> u(-1, 1);
  Vec3d axis{u(g), u(g), u(g)};
  if (cga::norm(axis) < 1e-3) axis = {0, 0, 1};
  return cga::Motor<double>(cga::rotor(axis, 3.0 * u(g)), Vec3d{tmax * u(g), tmax * u(g), tmax * u(g)});
}

/// Half the rigs come from baseline + angles, re-expressed in a random base
/// frame; the other half from a random cv::stereoCalibrate-like R, T.
inline std::vector<RandomRig> random_rigs(int n, unsigned seed = 7) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<RandomRig> out;
  for (int i = 0; i < n; ++i) {
    const double b = 0.03 + 0.5 * u(g);
    if (i % 2 == 0) {
      const double verg = 0.02 + 0.6 * u(g), vers = -0.3 + 0.6 * u(g), tilt = -0.6 + 1.2 * u(g);
      const StereoRig r0 = StereoRig::from_angles(b, verg, vers, tilt);
      const auto world_T_base = random_pose(g, 0.5);  // a base frame near the head (neck, torso)
      out.push_back({StereoRig::from_poses(world_T_base * r0.base_T_left(), world_T_base * r0.base_T_right()), true,
                     verg});
    } else {
      // right camera: turned inward a little about its y axis plus a small random rotation
      const double yaw = -(0.02 + 0.3 * u(g));
      const auto small = cga::rotor(Vec3d{u(g) - 0.5, u(g) - 0.5, u(g) - 0.5}, 0.1 * u(g));
      const auto left_R_right = small * cga::rotor(Vec3d{0, 1, 0}, yaw);
      const Vec3d rc{b, 0.01 * (u(g) - 0.5), 0.01 * (u(g) - 0.5)};  // RC in the left frame
      // X_l = left_R_right X_r + rc  =>  R = left_R_rightᵀ, T = −R rc
      const auto m = left_R_right.inverse().matrix();
      Eigen::Matrix3d R;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) R(r, c) = m(r, c);
      const Eigen::Vector3d T = -R * cga::to_eigen(rc);
      out.push_back({StereoRig::from_calibration(R, T), false, 0.0});
    }
  }
  return out;
}

/// Random base-frame points in front of a rig: head-frame z in [0.05, 5] m.
inline std::vector<Vec3d> random_points_in_front(const StereoRig& rig, int n, std::mt19937_64& g) {
  std::uniform_real_distribution<double> u(-1, 1), z(0.05, 5.0);
  std::vector<Vec3d> pts;
  for (int i = 0; i < n; ++i) {
    const double zz = z(g);
    pts.push_back(rig.base_from_head(Vec3d{1.5 * zz * u(g), zz * u(g), zz}));
  }
  return pts;
}

}  // namespace horopter::binocular::test
