// g++ 12 reports a false -Wmaybe-uninitialized inside its own AVX-512
// intrinsics when Eigen's packet code is inlined with -march=native (GCC bug
// 105593); silenced for this file only.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include "horopter/stereo/triangulation.hpp"

#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "horopter/error.hpp"

namespace horopter::stereo {

std::optional<TriangulatedPoint> triangulate_dlt(const Eigen::Matrix<double, 3, 4>& P1,
                                                 const Eigen::Matrix<double, 3, 4>& P2,
                                                 const Eigen::Vector2d& x1,
                                                 const Eigen::Vector2d& x2, double sigma_px,
                                                 Eigen::Matrix<double, 3, 4>* J_X_x) {
  if (!(sigma_px >= 0) || !P1.allFinite() || !P2.allFinite() || !x1.allFinite() || !x2.allFinite())
    throw InvalidArgument("triangulate_dlt: non-finite input or negative sigma.");
  Eigen::Matrix4d A;
  A.row(0) = x1.x() * P1.row(2) - P1.row(0);
  A.row(1) = x1.y() * P1.row(2) - P1.row(1);
  A.row(2) = x2.x() * P2.row(2) - P2.row(0);
  A.row(3) = x2.y() * P2.row(2) - P2.row(1);
  const Eigen::Matrix<double, 4, 3> A3 = A.leftCols<3>();
  const Eigen::Vector4d a = A.col(3);
  const Eigen::Matrix3d M = A3.transpose() * A3;
  Eigen::FullPivLU<Eigen::Matrix3d> lu(M);
  if (lu.rank() < 3 || std::abs(lu.determinant()) < 1e-12 * std::pow(M.norm(), 3)) return std::nullopt;
  const Eigen::Matrix3d Minv = lu.inverse();
  TriangulatedPoint tp;
  tp.X = -Minv * (A3.transpose() * a);
  const Eigen::Vector4d Xh(tp.X.x(), tp.X.y(), tp.X.z(), 1.0);
  const Eigen::Vector4d r = A * Xh;  // residual of the normal equations' system
  // Differentiating A3^T (A3 X + a) = 0 w.r.t. pixel coordinate i (which only
  // changes row i of A by p_3 of its camera): dX = -M^-1 (p3_xyz r_i + A3_i^T (p3 . Xh)).
  Eigen::Matrix<double, 3, 4> J;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Matrix<double, 1, 4> p3 = i < 2 ? P1.row(2) : P2.row(2);
    const double w = p3.dot(Xh);
    J.col(i) = -Minv * (p3.leftCols<3>().transpose() * r(i) + A3.row(i).transpose() * w);
  }
  tp.cov = sigma_px * sigma_px * J * J.transpose();
  if (J_X_x) *J_X_x = J;
  return tp;
}

std::optional<TriangulatedPoint> triangulate_disparity(const Eigen::Matrix4d& Q, double x_left,
                                                       double y_left, double disparity,
                                                       double sigma_px, Eigen::Matrix3d* J_X_x) {
  if (!(sigma_px >= 0) || !Q.allFinite() || !std::isfinite(x_left) || !std::isfinite(y_left) ||
      !std::isfinite(disparity))
    throw InvalidArgument("triangulate_disparity: non-finite input or negative sigma.");
  const Eigen::Vector4d hcoord = Q * Eigen::Vector4d(x_left, y_left, disparity, 1.0);
  const double W = hcoord(3);
  if (!(std::abs(W) > 1e-12 * hcoord.head<3>().norm()) || W == 0.0) return std::nullopt;
  TriangulatedPoint tp;
  tp.X = hcoord.head<3>() / W;
  // dX/dh = [I/W, -X/W]; dh/d(x, y, d) = Q columns 0..2; d(x, y, d)/d(xl, yl, xr) = [1 0 0; 0 1 0; 1 0 -1].
  Eigen::Matrix<double, 3, 4> dX_dh;
  dX_dh.leftCols<3>() = Eigen::Matrix3d::Identity() / W;
  dX_dh.col(3) = -tp.X / W;
  Eigen::Matrix3d dxyd_dpix;
  dxyd_dpix << 1, 0, 0, 0, 1, 0, 1, 0, -1;
  const Eigen::Matrix3d J = dX_dh * Q.leftCols<3>() * dxyd_dpix;
  tp.cov = sigma_px * sigma_px * J * J.transpose();
  if (J_X_x) *J_X_x = J;
  return tp;
}

}  // namespace horopter::stereo
