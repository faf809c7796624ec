#pragma once
/// @file
/// Viola–Jones landmarks in the EKF (paper Secs. 4.4–4.5): the measurement
/// of a labelled landmark's centre of gravity and plane normal in the head
/// frame, its model h(x, landmark) with analytic Jacobians, and the
/// landmark's world state made from a first sighting.
///
/// Landmark state (5 covariance coordinates, in the filter's state vector):
///   centre c_w (3, world, additive error) and unit normal n_w carried by an
///   orthonormal frame Q = [e1 e2 n_w]; the normal's error is the tangent
///   vector delta (2) with n_true = Exp(n_w x (Q_12 delta)) n_w, Q_12 = [e1 e2].
///   The frame is carried along by every correction (Q <- Exp(.) Q), so the
///   tangent coordinates of the covariance never jump.
///
/// Measurement: z = (centre c_z, unit normal n_z) in the head frame with a
/// 6 x 6 covariance Sigma of (centre, normal) whose normal block has rank 2
/// (a unit vector varies only in its tangent plane). The residual has 5 rows:
///   nu_c = c_z - R^T (c_w - t)                       (3)
///   nu_n = - B_z^T R^T n_w,  B_z = tangent_basis(n_z)  (2)
/// i.e. the predicted normal expressed in the tangent plane of the measured
/// one, where Sigma's normal block lives: nu_n = B_z^T eps_n for n_z = n + eps_n.
/// Its noise covariance is R = T Sigma T^T, T = diag(I_3, B_z^T) (5 x 6).
/// Jacobians (head coordinates through head_inverse_map, Eq. 8's state):
///   d nu_c / d head = -J_inv(c_w, s = 1),  d nu_c / d c_w = -R^T,
///   d nu_n / d head = -B_z^T J_inv(n_w, s = 0),  d nu_n / d delta = -B_z^T R^T Q_12.
/// (LandmarkPrediction holds H = -d nu / d x, the Jacobian of h.)

#include "horopter/slam/head_model.hpp"

#include <Eigen/Core>

#include <string>

namespace horopter::slam {

/// Covariance coordinates of one landmark in the state.
inline constexpr int kLandmarkDim = 5;

using Mat6 = Eigen::Matrix<double, 6, 6>;
using Mat32 = Eigen::Matrix<double, 3, 2>;

/// A labelled landmark seen from the head: centre of gravity and unit plane
/// normal in the head frame (x right, y down, z forward), covariance of
/// (centre, normal), 6 x 6 with a rank-2 normal block.
struct LandmarkObservation {
  std::string label;
  Vec3 centre = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();
  Mat6 covariance = Mat6::Zero();
};

/// A landmark of the map: world centre and normal frame (see the file comment).
struct MapLandmark {
  int id = -1;
  std::string label;
  int offset = 0;  ///< first of its kLandmarkDim rows in the covariance
  Vec3 centre = Vec3::Zero();       ///< world
  Mat3 frame = Mat3::Identity();    ///< [e1 e2 n], world; orthonormal, det +1
  int times_matched = 0;            ///< accepted measurements after the first sighting
  long last_matched = -1;           ///< frame of the last sighting (first or accepted)
  [[nodiscard]] Vec3 normal() const { return frame.col(2); }
};

/// Orthonormal basis [e1 e2] of the plane orthogonal to unit n with
/// e1 x e2 = n (a fixed smooth choice away from n = -x; any choice serves a
/// single measurement).
Mat32 tangent_basis(const Vec3& n);
/// Frame [tangent_basis(n) n].
Mat3 normal_frame(const Vec3& n);
/// The frame after the tangent correction delta: Exp(n x (Q_12 delta)) Q.
Mat3 retract_frame(const Mat3& frame, const Eigen::Vector2d& delta);
/// Whether a stored landmark frame is finite and a rotation (QᵀQ = I within
/// 1e-9 per entry, det Q > 0), as the map file and a snapshot must hold it.
bool is_landmark_frame(const Mat3& frame);

/// The linearised landmark measurement.
struct LandmarkLinearisation {
  Eigen::Matrix<double, 5, 1> nu = Eigen::Matrix<double, 5, 1>::Zero();  ///< residual z - h
  Eigen::Matrix<double, 5, Eigen::Dynamic> H_head;                       ///< d h / d head (5 x head_dim)
  Eigen::Matrix<double, 5, 5> H_lmk = Eigen::Matrix<double, 5, 5>::Zero();  ///< d h / d (c_w, delta)
  Eigen::Matrix<double, 5, 5> R = Eigen::Matrix<double, 5, 5>::Zero();      ///< T Sigma T^T
  Vec3 centre_head = Vec3::Zero();  ///< predicted R^T (c_w - t)
  Vec3 normal_head = Vec3::UnitZ(); ///< predicted R^T n_w
};

/// Residual, Jacobians and noise of observation z of landmark (c_w, frame)
/// from head parameters x (see the file comment). No checks on z.
LandmarkLinearisation linearise_landmark(Variant var, const VecX& head_x, const Vec3& centre_world,
                                         const Mat3& frame_world, const LandmarkObservation& z);

/// World state of a first sighting: c_w = R c_z + t, frame = normal_frame(R n_z),
/// with J_y_head (5 x head_dim) and J_y_z (5 x 6) such that
/// P_yy = J_y_head P_hh J_y_head^T + J_y_z Sigma J_y_z^T and P_y* = J_y_head P_h*.
void landmark_from_observation(Variant var, const VecX& head_x, const LandmarkObservation& z, Vec3& centre_world,
                               Mat3& frame_world, Eigen::Matrix<double, 5, Eigen::Dynamic>* J_y_head = nullptr,
                               Eigen::Matrix<double, 5, 6>* J_y_z = nullptr);

/// Checks one observation: finite centre, normal and covariance, |n| = 1
/// within 1e-6, centre in front of the head (z > 0), symmetric covariance
/// whose 5 x 5 projection T Sigma T^T is positive definite, non-empty label.
/// @throws horopter::InvalidArgument naming `function` and what is wrong.
void validate_landmark_observation(const LandmarkObservation& z, const char* function);

}  // namespace horopter::slam
