#pragma once
/// @file
/// The head state of the stereo EKF (paper Eq. 8) in its three selectable
/// parameterisations, the constant-velocity motion model with Gaussian
/// velocity impulses (Eq. 13) and every Jacobian the filter needs.
///
/// Nominal parameters x (head_params) and covariance coordinates (head_dim):
///  - Variant::Quaternion  x = [t(3) q(4) v(3) w(3)], covariance on x (13);
///    q is renormalised after each update (MonoSLAM).
///  - Variant::ErrorState  x = [t q v w] as nominal; covariance on the
///    right-invariant error d = [xi_t(3) theta(3) xi_v(3) dw(3)] (12) of the
///    group SE_{2+K}(3) that holds the motor (R, t), v and the K Xyz features
///    (Barrau & Bonnabel's invariant EKF-SLAM): the truth is the estimate
///    perturbed through the exponential from the left,
///    R = Exp(theta) R_est, t = Exp(theta) t_est + J_l(theta) xi_t,
///    v = Exp(theta) v_est + J_l(theta) xi_v, w = w_est + dw, and every Xyz
///    feature X = Exp(theta) X_est + J_l(theta) xi_X. A global rotation or
///    translation of the world is then the constant error direction
///    (theta, 0, ...) / (xi_t = xi_X = tau), independent of the estimate,
///    which is what keeps the filter consistent under its unobservable gauge
///    (Julier & Uhlmann's counter-example breaks the other two variants).
///    The price: the angular-velocity error moves theta and so every Xyz
///    feature's error in the prediction (a rank-6 update of the feature
///    block, see StereoEkf::predict).
///  - Variant::Motor       x = [M(8) v(3) w(3)] with M in the coefficient order
///    of motor.hpp, covariance on x (14); M is orthogonalised after each update
///    (Eqs. 10-12) and P projected through the correction's Jacobian.
/// v is the linear velocity in the world frame, w the angular velocity in the
/// head frame (MonoSLAM's omega^R); t, R are world_T_head (HeadState::world_T_head).
/// Eq. 13: t+ = t + (v + V) dt, R+ = R q((w + W) dt), v+ = v + V, w+ = w + W,
/// with impulses V = a dt, W = alpha dt, a ~ N(0, sa^2 I), alpha ~ N(0, sw^2 I).

#include "horopter/slam/motor.hpp"

#include <Eigen/Core>

#include <array>
#include <utility>

namespace horopter::slam {

enum class Variant { Quaternion, ErrorState, Motor };

/// Names of the variants in option files, on command lines and in output.
inline const std::array<std::pair<Variant, const char*>, 3>& enum_names(Variant) {
  static const std::array<std::pair<Variant, const char*>, 3> names = {
      {{Variant::ErrorState, "error_state"}, {Variant::Quaternion, "quaternion"}, {Variant::Motor, "motor"}}};
  return names;
}

inline const char* to_string(Variant v) {
  for (const auto& [e, name] : enum_names(v))
    if (e == v) return name;
  return "?";
}

using MatX = Eigen::MatrixXd;
using VecX = Eigen::VectorXd;

/// Number of nominal head parameters.
inline int head_params(Variant v) { return v == Variant::Motor ? 14 : 13; }
/// Size of the head block of the covariance.
inline int head_dim(Variant v) {
  switch (v) {
    case Variant::Quaternion: return 13;
    case Variant::ErrorState: return 12;
    case Variant::Motor: return 14;
  }
  return 0;
}
/// Offsets of v and w inside the covariance head block.
inline int velocity_offset(Variant v) { return head_dim(v) - 6; }

/// Head state in plain form: the pose as the core's motor, and the velocities.
struct HeadState {
  cga::Motord world_T_head;   ///< the head pose (a unit motor)
  Vec3 v = Vec3::Zero();      ///< world-frame linear velocity
  Vec3 w = Vec3::Zero();      ///< head-frame angular velocity
};

/// Nominal parameter vector of a head state: the Motor variant stores the
/// motor's coefficients, the other two t = world_T_head.translation() and the
/// rotor's (w,x,y,z) coefficients (cga::Rotor::quaternion).
VecX head_to_params(Variant var, const HeadState& s);

/// Head state from nominal parameters: the Motor variant's coefficients as
/// they are, the others' motor from t and q / |q| (the Quaternion variant's q
/// is free between its renormalisations).
HeadState params_to_head(Variant var, const VecX& x);

/// Variant::ErrorState: the rotation error moves by B (dw + W) in a step,
/// B = R_est+ J_r(w dt) dt (world frame), so every Xyz feature's error moves by
/// [X]x B (dw + W).
Mat3 rotation_error_rate(const Vec4& q_next, const Vec3& w, double dt);

/// Constant-velocity prediction of the nominal head parameters (Eq. 13 with
/// zero impulses) and, optionally, the Jacobians of the covariance
/// coordinates with respect to the head covariance coordinates (F) and to the
/// impulses n = (V, W) (G, head_dim x 6).
VecX head_predict(Variant var, const VecX& x, double dt, MatX* F = nullptr, MatX* G = nullptr);

/// Covariance of the impulses n = (V, W) for a step dt.
Eigen::Matrix<double, 6, 6> impulse_covariance(double dt, double sigma_accel, double sigma_alpha);

/// Rotation (quadratic formula) and translation of world_T_head from the nominal parameters.
void head_pose(Variant var, const VecX& x, Mat3& R, Vec3& t);

/// For a head-frame vector a, the Jacobians with respect to the head
/// covariance coordinates (3 x head_dim, velocity columns zero) of
///   rot = R a            (J_rot)      and
///   h   = R^T (b - s t)  (J_inv, b a world vector held fixed, s a scalar weight),
/// the two forms every measurement / initialisation Jacobian is built from.
/// For J_inv, pass h (= R^T (b - s t)), b and s.
void head_rotate_jacobian(Variant var, const VecX& x, const Vec3& a, Eigen::Matrix<double, 3, Eigen::Dynamic>& J);

/// Jacobian of the world translation t with respect to the head covariance coordinates (3 x head_dim).
void head_translation_jacobian(Variant var, const VecX& x, Eigen::Matrix<double, 3, Eigen::Dynamic>& J);

/// h = R^T (b - s t) and its Jacobian with respect to the head covariance coordinates.
Vec3 head_inverse_map(Variant var, const VecX& x, const Vec3& b, double s,
                      Eigen::Matrix<double, 3, Eigen::Dynamic>* J = nullptr);

/// Applies a correction dx (head_dim) to the nominal parameters (additive,
/// or through the exponential for the error state) and then renormalises
/// (quaternion) / orthogonalises (motor). J_out_dx receives the Jacobian of
/// the whole map at dx = 0 composed with the normalisation at the corrected
/// point, i.e. the matrix P must be projected with (head_dim x head_dim;
/// identity for the error state, whose reset Jacobian is I to first order).
VecX head_correct(Variant var, const VecX& x, const VecX& dx, MatX* J_norm = nullptr);

/// Jacobian (6 x head_dim) of the pose error e = (log(R_true^T R_est)
/// as a head-frame rotation vector, t_est - t_true) with respect to the
/// estimate's covariance coordinates, at the estimate.
Eigen::Matrix<double, 6, Eigen::Dynamic> pose_error_jacobian(Variant var, const VecX& x);

/// Map T (head_dim x 12) from a perturbation (theta_head, dt_world, dv, dw)
/// of the head to the covariance coordinates, used to express an initial
/// covariance given in those physical coordinates.
MatX head_perturbation_map(Variant var, const VecX& x);

}  // namespace horopter::slam
