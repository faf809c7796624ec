#pragma once
/// @file
/// Internal: the primary pair of a rig as the matrices the detector and the
/// landmark step use (left camera frame: x_r = R x_l + t).

#include <Eigen/Core>
#include <Eigen/LU>

#include "horopter/camera/convert.hpp"
#include "horopter/camera/epipolar.hpp"
#include "horopter/camera/rig.hpp"
#include "horopter/cga/eigen.hpp"

namespace horopter::recognition::detail {

struct PairGeometry {
  Eigen::Matrix3d Kl, Kr, Kl_inv, R, F;  ///< F: x_rᵀ F x_l = 0 (undistorted pixels)
  Eigen::Vector3d t;
  Eigen::Matrix<double, 3, 4> Pl, Pr;    ///< Kl [I | 0], Kr [R | t]
  Eigen::Matrix3d head_R_left;           ///< the left camera in H
  Eigen::Vector3d head_t_left;

  explicit PairGeometry(const camera::Rigd& rig) {
    const cga::Motord right_T_left = rig.right_T_left();
    Kl = rig.left().model.K();
    Kr = rig.right().model.K();
    Kl_inv = Kl.inverse();
    R = camera::rotation_matrix(right_T_left);
    t = cga::to_eigen(right_T_left.translation());
    F = camera::fundamental_matrix(rig.left().model, rig.right().model, right_T_left);
    Pl << Kl, Eigen::Vector3d::Zero();
    Pr << Kr * R, Kr * t;
    head_R_left = camera::rotation_matrix(rig.left().head_T_camera);
    head_t_left = cga::to_eigen(rig.left().head_T_camera.translation());
  }
};

}  // namespace horopter::recognition::detail
