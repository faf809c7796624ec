#pragma once
/// @file
/// Map features and the stereo measurement model (Sec. 4.1, 4.4).
///
/// Both feature kinds are written as a world vector b and a weight s such that
/// the head-frame point is a positive multiple of h = R^T (b - s t):
///  - FeatureType::Xyz:          y = X (3);            b = X, s = 1.
///  - FeatureType::InverseDepth: y = (x0, theta, phi, rho) (6), Civera et al.:
///    X = x0 + m(theta, phi) / rho, m = (cos phi sin theta, -sin phi, cos phi cos theta);
///    b = rho x0 + m, s = rho (homogeneous: valid for points at infinity, rho -> 0).
/// A camera c with head_T_c = (Rc, tc) sees p_c = Rc^T (h - s tc), projected
/// by the camera module's model (camera::PinholeCamerad::project).

#include "horopter/slam/camera.hpp"
#include "horopter/slam/head_model.hpp"

namespace horopter::slam {

enum class FeatureType { Xyz, InverseDepth };

inline int feature_dim(FeatureType t) { return t == FeatureType::Xyz ? 3 : 6; }

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat3X = Eigen::Matrix<double, 3, Eigen::Dynamic>;

/// b, s of a feature and their Jacobians with respect to y.
void feature_homogeneous(FeatureType type, const Vec6& y, Vec3& b, double& s, Mat3X* J_b_y = nullptr,
                         Eigen::RowVectorXd* J_s_y = nullptr);

/// Euclidean world position of a feature (inverse depth: x0 + m / rho).
Vec3 feature_position(FeatureType type, const Vec6& y, Mat3X* J_X_y = nullptr);

/// True when the feature's error is carried by the head's rotation error
/// (Variant::ErrorState with an Xyz feature: X = Exp(theta) X_est + xi_X).
inline bool feature_is_invariant(Variant var, FeatureType type) {
  return var == Variant::ErrorState && type == FeatureType::Xyz;
}
/// d y / d theta at fixed feature error, -[X]x for invariant features (else 0).
inline Mat3 feature_rotation_coupling(const Vec6& y) { return -skew(y.head<3>()); }

/// Predicted stereo measurement of one feature: z = (u_l, v_l, u_r, v_r).
struct StereoPrediction {
  Eigen::Vector4d z = Eigen::Vector4d::Zero();
  bool front[2] = {false, false};    ///< point in front of camera (left, right)
  bool in_image[2] = {false, false};  ///< projection inside the image
  Eigen::Matrix<double, 4, Eigen::Dynamic> H_head;  ///< 4 x head_dim
  Eigen::Matrix<double, 4, Eigen::Dynamic> H_feat;  ///< 4 x feature_dim
};

/// Measurement model of both cameras with analytic Jacobians.
/// Rows of a camera whose point is behind it (z <= min_depth) are zero.
StereoPrediction predict_stereo(Variant var, const VecX& head_x, const StereoView& rig, FeatureType type,
                                const Vec6& y, bool jacobians = true, double min_depth = 1e-6);

/// New feature parameters from a head-frame point p (e.g. triangulated) and
/// the Jacobians with respect to the head covariance coordinates and to p,
/// so that P_yy = Jh P_hh Jh^T + Jp Sigma_p Jp^T and P_y* = Jh P_h*.
/// For inverse depth the anchor x0 is the left optical centre (head_T_left.t).
Vec6 feature_from_head_point(Variant var, const VecX& head_x, const Vec3& p, FeatureType type,
                             const Vec3& anchor_head, Eigen::Matrix<double, 6, Eigen::Dynamic>* J_y_head = nullptr,
                             Eigen::Matrix<double, 6, 3>* J_y_p = nullptr);

}  // namespace horopter::slam
