// The landmark measurement model (declared and documented in
// horopter/slam/landmark_model.hpp).
#include "horopter/slam/landmark_model.hpp"

#include "horopter/error.hpp"
#include "horopter/slam/rotation.hpp"

#include <Eigen/Cholesky>

#include <cmath>
#include <string>

namespace horopter::slam {

namespace {

// Columns (R b1, R b2) of the minimal rotation R taking a to n (|a| = |n| = 1,
// a . n > -1): R = I + [v]x + [v]x^2 / (1 + c), v = a x n, c = a . n.
Mat32 rotated_pair(const Vec3& a, const Vec3& n, const Vec3& b1, const Vec3& b2) {
  const Vec3 v = a.cross(n);
  const double c = a.dot(n);
  const Mat3 K = skew(v);
  const Mat3 R = Mat3::Identity() + K + K * K / (1.0 + c);
  Mat32 B;
  B.col(0) = R * b1;
  B.col(1) = R * b2;
  return B;
}

}  // namespace

Mat32 tangent_basis(const Vec3& n) {
  // The minimal rotation from +x to n applied to (y, z) (smooth for n . x > -0.5),
  // else the one from -x applied to (z, y); both give e1 x e2 = n.
  if (n.x() > -0.5) return rotated_pair(Vec3::UnitX(), n, Vec3::UnitY(), Vec3::UnitZ());
  return rotated_pair(-Vec3::UnitX(), n, Vec3::UnitZ(), Vec3::UnitY());
}

Mat3 normal_frame(const Vec3& n) {
  Mat3 Q;
  Q.leftCols<2>() = tangent_basis(n);
  Q.col(2) = n;
  return Q;
}

Mat3 retract_frame(const Mat3& frame, const Eigen::Vector2d& delta) {
  const Vec3 n = frame.col(2);
  const Vec3 v = frame.leftCols<2>() * delta;
  const Mat3 Q = cga::to_eigen(cga::exp_rotor(cga::to_vec3(Vec3(n.cross(v)))).matrix()) * frame;
  // Gram-Schmidt against the rounding drift of repeated corrections.
  Mat3 out;
  out.col(2) = Q.col(2).normalized();
  out.col(0) = (Q.col(0) - Q.col(0).dot(out.col(2)) * out.col(2)).normalized();
  out.col(1) = out.col(2).cross(out.col(0));
  return out;
}

bool is_landmark_frame(const Mat3& frame) {
  return frame.allFinite() && (frame.transpose() * frame - Mat3::Identity()).cwiseAbs().maxCoeff() <= 1e-9 &&
         frame.determinant() > 0;
}

LandmarkLinearisation linearise_landmark(Variant var, const VecX& head_x, const Vec3& centre_world,
                                         const Mat3& frame_world, const LandmarkObservation& z) {
  LandmarkLinearisation L;
  Eigen::Matrix<double, 3, Eigen::Dynamic> Jc, Jn;
  L.centre_head = head_inverse_map(var, head_x, centre_world, 1.0, &Jc);
  L.normal_head = head_inverse_map(var, head_x, frame_world.col(2), 0.0, &Jn);
  Mat3 R;
  Vec3 t;
  head_pose(var, head_x, R, t);
  const Mat32 Bz = tangent_basis(z.normal);
  L.nu.head<3>() = z.centre - L.centre_head;
  L.nu.tail<2>() = -Bz.transpose() * L.normal_head;
  L.H_head.setZero(5, head_dim(var));
  L.H_head.topRows<3>() = Jc;
  L.H_head.bottomRows<2>() = Bz.transpose() * Jn;
  L.H_lmk.topLeftCorner<3, 3>() = R.transpose();
  L.H_lmk.bottomRightCorner<2, 2>() = Bz.transpose() * R.transpose() * frame_world.leftCols<2>();
  Eigen::Matrix<double, 5, 6> T = Eigen::Matrix<double, 5, 6>::Zero();
  T.topLeftCorner<3, 3>().setIdentity();
  T.bottomRightCorner<2, 3>() = Bz.transpose();
  L.R = T * z.covariance * T.transpose();
  L.R = (0.5 * (L.R + L.R.transpose())).eval();
  return L;
}

void landmark_from_observation(Variant var, const VecX& head_x, const LandmarkObservation& z, Vec3& centre_world,
                               Mat3& frame_world, Eigen::Matrix<double, 5, Eigen::Dynamic>* J_y_head,
                               Eigen::Matrix<double, 5, 6>* J_y_z) {
  Mat3 R;
  Vec3 t;
  head_pose(var, head_x, R, t);
  centre_world = R * z.centre + t;
  frame_world = normal_frame((R * z.normal).normalized());
  const Mat32 Bw = frame_world.leftCols<2>();
  if (J_y_head) {
    Eigen::Matrix<double, 3, Eigen::Dynamic> Jrc, Jt, Jrn;
    head_rotate_jacobian(var, head_x, z.centre, Jrc);
    head_translation_jacobian(var, head_x, Jt);
    head_rotate_jacobian(var, head_x, z.normal, Jrn);
    J_y_head->setZero(5, head_dim(var));
    J_y_head->topRows<3>() = Jrc + Jt;
    J_y_head->bottomRows<2>() = Bw.transpose() * Jrn;
  }
  if (J_y_z) {
    J_y_z->setZero();
    J_y_z->topLeftCorner<3, 3>() = R;
    J_y_z->bottomRightCorner<2, 3>() = Bw.transpose() * R;
  }
}

void validate_landmark_observation(const LandmarkObservation& z, const char* function) {
  const std::string f(function);
  if (z.label.empty()) throw InvalidArgument(f + ": the landmark has no label");
  if (!z.centre.allFinite() || !z.normal.allFinite() || !z.covariance.allFinite())
    throw InvalidArgument(f + ": non-finite landmark centre, normal or covariance", {}, z.label);
  if (!(std::abs(z.normal.norm() - 1.0) <= 1e-6))
    throw InvalidArgument(f + ": the landmark normal is not a unit vector", {}, std::to_string(z.normal.norm()));
  if (!(z.centre.z() > 0))
    throw InvalidArgument(f + ": the landmark is behind the head (centre z)", {}, std::to_string(z.centre.z()));
  const double scale = 1.0 + z.covariance.cwiseAbs().maxCoeff();
  if ((z.covariance - z.covariance.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale)
    throw InvalidArgument(f + ": the landmark covariance is not symmetric", {}, z.label);
  Eigen::Matrix<double, 5, 6> T = Eigen::Matrix<double, 5, 6>::Zero();
  T.topLeftCorner<3, 3>().setIdentity();
  T.bottomRightCorner<2, 3>() = tangent_basis(z.normal).transpose();
  const Eigen::Matrix<double, 5, 5> R = T * z.covariance * T.transpose();
  const Eigen::LLT<Eigen::Matrix<double, 5, 5>> llt(0.5 * (R + R.transpose()));
  if (llt.info() != Eigen::Success)
    throw InvalidArgument(f + ": the landmark covariance (centre, normal tangent) is not positive definite", {}, z.label);
}

}  // namespace horopter::slam
