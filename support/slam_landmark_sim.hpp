#pragma once
// Simulated landmark observations with known truth (no images) for the
// landmark tests and bench_slam: the true head follows the filter's own
// constant-velocity model (Eq. 13 with sampled Gaussian impulses); a
// landmark (world centre c, unit normal n) is seen as c_z = R^T (c - t) +
// N(0, sc^2 I) and n_z = Exp(n_h x B e) n_h, e ~ N(0, sn^2 I_2), B =
// tangent_basis(n_h), with covariance diag(sc^2 I_3, sn^2 B B^T).
#include "horopter/slam/camera.hpp"
#include "horopter/slam/head_model.hpp"
#include "horopter/slam/landmark_model.hpp"
#include "horopter/slam/rotation.hpp"
#include "so3.hpp"

#include <random>
#include <string>

namespace slamtest {

struct TrueLandmark {
  std::string label;
  Eigen::Vector3d centre;  // world
  Eigen::Vector3d normal;  // world, unit
};

/// Noisy observation of landmark l from the true head (t, world_R_head = R).
inline horopter::slam::LandmarkObservation observe_landmark(const TrueLandmark& l, const Eigen::Matrix3d& R,
                                                            const Eigen::Vector3d& t, double sigma_centre,
                                                            double sigma_normal, std::mt19937& g) {
  using namespace horopter::slam;
  std::normal_distribution<double> N(0, 1);
  LandmarkObservation z;
  z.label = l.label;
  const Vec3 nh = R.transpose() * l.normal;
  const Mat32 B = tangent_basis(nh);
  const Eigen::Vector2d e(sigma_normal * N(g), sigma_normal * N(g));
  z.centre = R.transpose() * (l.centre - t) + sigma_centre * Vec3(N(g), N(g), N(g));
  z.normal = (slamtest::so3_exp(nh.cross(B * e)) * nh).normalized();
  z.covariance.setZero();
  z.covariance.topLeftCorner<3, 3>() = sigma_centre * sigma_centre * Mat3::Identity();
  z.covariance.bottomRightCorner<3, 3>() = sigma_normal * sigma_normal * B * B.transpose();
  return z;
}

/// One step of the true head: Eq. 13 with impulses V = sa dt N, W = sw dt N.
inline void step_true_head(horopter::slam::HeadState& h, double dt, double sigma_accel, double sigma_alpha,
                           std::mt19937& g) {
  using namespace horopter::slam;
  std::normal_distribution<double> N(0, 1);
  const Vec3 V = sigma_accel * dt * Vec3(N(g), N(g), N(g));
  const Vec3 W = sigma_alpha * dt * Vec3(N(g), N(g), N(g));
  const Vec3 t = translation_of(h.world_T_head) + (h.v + V) * dt;
  const Vec4 q = qmul(quaternion_of(h.world_T_head.rotor()), qexp((h.w + W) * dt)).normalized();
  h.world_T_head = horopter::cga::Motord(rotor_of(q), horopter::cga::to_vec3(t));
  h.v += V;
  h.w += W;
}

/// 6-DoF pose error (head-frame rotation log(R_true^T R_est), t_est - t_true)
/// in the coordinates of StereoEkf::pose_covariance().
inline Eigen::Matrix<double, 6, 1> pose_error(const horopter::slam::HeadState& est,
                                              const horopter::slam::HeadState& tru) {
  using namespace horopter::slam;
  Eigen::Matrix<double, 6, 1> e;
  e.head<3>() = horopter::cga::to_eigen(
      horopter::cga::log(tru.world_T_head.rotor().inverse() * est.world_T_head.rotor()));
  e.tail<3>() = translation_of(est.world_T_head) - translation_of(tru.world_T_head);
  return e;
}

}  // namespace slamtest
