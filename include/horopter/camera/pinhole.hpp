#pragma once
/// @file
/// PinholeCamera<T>: the one camera model of Horopter. A pinhole with the
/// intrinsics of Ude & Asfour (2008), Eq. 1,
///
///        ⎡ α  γ  x0 ⎤     α = fx, β = fy (focal lengths, pixels), γ = skew,
///    A = ⎢ 0  β  y0 ⎥     (x0, y0) = (cx, cy) the principal point (pixels),
///        ⎣ 0  0  1  ⎦
///
/// and OpenCV's distortion k1 k2 p1 p2 k3 (the 5-coefficient model of
/// cv::projectPoints and cv::stereoCalibrate) applied to normalised
/// coordinates before A:
///
///    x = X/Z, y = Y/Z, r² = x² + y²,
///    x_d = x (1 + k1 r² + k2 r⁴ + k3 r⁶) + 2 p1 x y + p2 (r² + 2x²),
///    y_d = y (1 + k1 r² + k2 r⁴ + k3 r⁶) + p1 (r² + 2y²) + 2 p2 x y,
///    u = fx x_d + γ y_d + cx,   v = fy y_d + cy.
///
/// With γ = 0 this is exactly cv::projectPoints (tested to 1e-9 px); γ enters
/// after the distortion, as in Bouguet's calibration toolbox (OpenCV itself has
/// no skew: a camera with γ ≠ 0 has no OpenCV form, see convert.hpp).
///
/// Conventions (OpenCV's): camera frame x right, y down, z forward along the
/// optical axis; pixel (i, j) — column i, row j — has its centre at image
/// coordinates (u, v) = (i, j), so the image covers [−½, w − ½] × [−½, h − ½].
///
/// Invariants (checked by the constructor, which throws horopter::InvalidArgument):
/// width, height > 0; fx, fy > 0; every number finite.
///
/// Jacobians (J_out_in = ∂out/∂in, row-major meaning, Eigen storage):
/// project() gives J_uv_X (2×3) and J_uv_params (2×10) with the parameter
/// order of parameters(): [fx, fy, cx, cy, γ, k1, k2, p1, p2, k3].

#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>

#include <Eigen/Core>
#include <Eigen/LU>

#include "horopter/error.hpp"

namespace horopter::camera {

/// Intrinsics in pixels (Ude & Asfour's α, β, x0, y0, γ).
template <class T = double>
struct Intrinsics {
  T fx = 0;    ///< α
  T fy = 0;    ///< β
  T cx = 0;    ///< x0
  T cy = 0;    ///< y0
  T skew = 0;  ///< γ: u = fx x_d + γ y_d + cx
  friend bool operator==(const Intrinsics&, const Intrinsics&) = default;
};

/// OpenCV's radial (k1, k2, k3) and tangential (p1, p2) coefficients, in OpenCV's order.
template <class T = double>
struct Distortion {
  T k1 = 0, k2 = 0, p1 = 0, p2 = 0, k3 = 0;
  [[nodiscard]] bool is_zero() const { return k1 == 0 && k2 == 0 && p1 == 0 && p2 == 0 && k3 == 0; }
  [[nodiscard]] std::array<T, 5> array() const { return {k1, k2, p1, p2, k3}; }
  friend bool operator==(const Distortion&, const Distortion&) = default;
};

/// How far undistort() iterates, in normalised coordinates: |distort(x) − x_d|
/// ≤ converged (double 1e-13, about 5e-11 px at f = 500; float 1e-6), or
/// ≤ accepted when rounding stops Newton's method before that (double 1e-10,
/// float 1e-5).
template <class T>
struct UndistortTolerance {
  static constexpr T converged = std::is_same_v<T, float> ? T(1e-6) : T(1e-13);
  static constexpr T accepted = std::is_same_v<T, float> ? T(1e-5) : T(1e-10);
  static constexpr int max_iterations = 50;
  /// Iterates farther from the axis than this (84° off it) count as diverged.
  static constexpr T max_radius = T(10);
};

template <class T = double>
class PinholeCamera {
  static_assert(std::is_floating_point_v<T>, "PinholeCamera<T>: T must be float or double");

 public:
  using Scalar = T;
  using Vector2 = Eigen::Matrix<T, 2, 1>;
  using Vector3 = Eigen::Matrix<T, 3, 1>;
  using Matrix2 = Eigen::Matrix<T, 2, 2>;
  using Matrix3 = Eigen::Matrix<T, 3, 3>;
  using Matrix23 = Eigen::Matrix<T, 2, 3>;
  static constexpr int kParameters = 10;
  using Parameters = Eigen::Matrix<T, kParameters, 1>;
  using ParameterJacobian = Eigen::Matrix<T, 2, kParameters>;

  /// Throws InvalidArgument (message names the field and value) for a
  /// non-positive size or focal length or a non-finite number.
  PinholeCamera(int width, int height, const Intrinsics<T>& k, const Distortion<T>& d = {})
      : width_(width), height_(height), k_(k), d_(d) {
    validate();
  }
  /// From the parameter vector [fx, fy, cx, cy, γ, k1, k2, p1, p2, k3] (validated).
  static PinholeCamera from_parameters(int width, int height, const Parameters& p) {
    return PinholeCamera(width, height, Intrinsics<T>{p[0], p[1], p[2], p[3], p[4]},
                         Distortion<T>{p[5], p[6], p[7], p[8], p[9]});
  }

  [[nodiscard]] int width() const { return width_; }
  [[nodiscard]] int height() const { return height_; }
  [[nodiscard]] const Intrinsics<T>& intrinsics() const { return k_; }
  [[nodiscard]] const Distortion<T>& distortion() const { return d_; }
  [[nodiscard]] T fx() const { return k_.fx; }
  [[nodiscard]] T fy() const { return k_.fy; }
  [[nodiscard]] T cx() const { return k_.cx; }
  [[nodiscard]] T cy() const { return k_.cy; }
  [[nodiscard]] T skew() const { return k_.skew; }
  [[nodiscard]] bool has_distortion() const { return !d_.is_zero(); }
  /// A = [fx γ cx; 0 fy cy; 0 0 1] (Eq. 1).
  [[nodiscard]] Matrix3 K() const {
    Matrix3 m;
    m << k_.fx, k_.skew, k_.cx, T(0), k_.fy, k_.cy, T(0), T(0), T(1);
    return m;
  }
  [[nodiscard]] Parameters parameters() const {
    Parameters p;
    p << k_.fx, k_.fy, k_.cx, k_.cy, k_.skew, d_.k1, d_.k2, d_.p1, d_.p2, d_.k3;
    return p;
  }
  /// The same camera with another scalar type (validated again: a double
  /// focal length may overflow float).
  template <class U>
  [[nodiscard]] PinholeCamera<U> cast() const {
    return PinholeCamera<U>::from_parameters(width_, height_, parameters().template cast<U>());
  }
  friend bool operator==(const PinholeCamera&, const PinholeCamera&) = default;

  // --- the normalised image plane -----------------------------------------

  /// Distorted normalised coordinates of undistorted ones, and optionally
  /// J_xd_x = ∂(x_d, y_d)/∂(x, y).
  [[nodiscard]] Vector2 distort(const Vector2& xn, Matrix2* J_xd_x = nullptr) const {
    const T x = xn.x(), y = xn.y();
    const T r2 = x * x + y * y;
    const T radial = T(1) + r2 * (d_.k1 + r2 * (d_.k2 + r2 * d_.k3));
    const T xd = x * radial + T(2) * d_.p1 * x * y + d_.p2 * (r2 + T(2) * x * x);
    const T yd = y * radial + d_.p1 * (r2 + T(2) * y * y) + T(2) * d_.p2 * x * y;
    if (J_xd_x != nullptr) {
      const T dradial_dr2 = d_.k1 + r2 * (T(2) * d_.k2 + T(3) * r2 * d_.k3);
      (*J_xd_x)(0, 0) = radial + T(2) * x * x * dradial_dr2 + T(2) * d_.p1 * y + T(6) * d_.p2 * x;
      (*J_xd_x)(0, 1) = T(2) * x * y * dradial_dr2 + T(2) * d_.p1 * x + T(2) * d_.p2 * y;
      (*J_xd_x)(1, 0) = T(2) * x * y * dradial_dr2 + T(2) * d_.p1 * x + T(2) * d_.p2 * y;
      (*J_xd_x)(1, 1) = radial + T(2) * y * y * dradial_dr2 + T(6) * d_.p1 * y + T(2) * d_.p2 * x;
    }
    return {xd, yd};
  }

  /// The inverse of distort(): Newton's method with the analytic Jacobian,
  /// started at x_d, to UndistortTolerance<T>. std::nullopt where the model
  /// has no inverse on its first sheet (Jacobian determinant below 1e-9 at an
  /// iterate; at the solution a radial factor ≤ 0 or det ≤ 0, i.e. beyond the
  /// fold of a strong distortion), or the iteration leaves |x| ≤ 10 or does
  /// not converge: such pixels see no ray of this camera.
  [[nodiscard]] std::optional<Vector2> undistort(const Vector2& xd) const {
    using Tol = UndistortTolerance<T>;
    if (!xd.allFinite()) return std::nullopt;
    if (!has_distortion()) return xd;
    Vector2 x = xd;
    Matrix2 J;
    for (int it = 0; it < Tol::max_iterations; ++it) {
      const Vector2 r = distort(x, &J) - xd;
      if (r.norm() <= Tol::converged) return on_monotone_side(x, J) ? std::optional<Vector2>(x) : std::nullopt;
      const T det = J.determinant();
      if (!(std::abs(det) >= T(1e-9))) return std::nullopt;
      x -= J.inverse() * r;
      if (!x.allFinite() || x.norm() > Tol::max_radius) return std::nullopt;
    }
    if ((distort(x, &J) - xd).norm() <= Tol::accepted && on_monotone_side(x, J)) return x;
    return std::nullopt;
  }

  /// Pixel of distorted normalised coordinates: A (x_d, y_d, 1).
  [[nodiscard]] Vector2 pixel_from_normalised(const Vector2& xd) const {
    return {k_.fx * xd.x() + k_.skew * xd.y() + k_.cx, k_.fy * xd.y() + k_.cy};
  }
  /// Distorted normalised coordinates of a pixel: A⁻¹ (u, v, 1).
  [[nodiscard]] Vector2 normalised_from_pixel(const Vector2& uv) const {
    const T yd = (uv.y() - k_.cy) / k_.fy;
    return {(uv.x() - k_.cx - k_.skew * yd) / k_.fx, yd};
  }

  // --- projection ----------------------------------------------------------

  /// Pixel of the camera-frame point X, with the distortion. Precondition
  /// (not checked: hot path) X.z() > 0; any positive multiple of X gives the
  /// same pixel. Optional Jacobians ∂(u,v)/∂X (2×3) and ∂(u,v)/∂parameters
  /// (2×10, order [fx, fy, cx, cy, γ, k1, k2, p1, p2, k3]).
  [[nodiscard]] Vector2 project(const Vector3& X, Matrix23* J_uv_X = nullptr,
                                ParameterJacobian* J_uv_params = nullptr) const {
    const T iz = T(1) / X.z();
    const Vector2 xn(X.x() * iz, X.y() * iz);
    Matrix2 J_xd_x;
    const Vector2 xd = distort(xn, J_uv_X != nullptr ? &J_xd_x : nullptr);
    if (J_uv_X != nullptr) {
      // M = ∂(u,v)/∂(x,y) = [fx γ; 0 fy] J_xd_x, then J = M ∂(x,y)/∂X with
      // ∂(x,y)/∂X = [1/z 0 −x/z; 0 1/z −y/z], written out (the Eigen product chain took twice as long)
      const T m00 = k_.fx * J_xd_x(0, 0) + k_.skew * J_xd_x(1, 0), m01 = k_.fx * J_xd_x(0, 1) + k_.skew * J_xd_x(1, 1);
      const T m10 = k_.fy * J_xd_x(1, 0), m11 = k_.fy * J_xd_x(1, 1);
      Matrix23& J = *J_uv_X;
      J(0, 0) = m00 * iz;
      J(0, 1) = m01 * iz;
      J(0, 2) = -(m00 * xn.x() + m01 * xn.y()) * iz;
      J(1, 0) = m10 * iz;
      J(1, 1) = m11 * iz;
      J(1, 2) = -(m10 * xn.x() + m11 * xn.y()) * iz;
    }
    if (J_uv_params != nullptr) {
      const T x = xn.x(), y = xn.y(), r2 = x * x + y * y, r4 = r2 * r2, r6 = r4 * r2;
      // ∂(x_d, y_d)/∂(k1, k2, p1, p2, k3)
      Eigen::Matrix<T, 2, 5> D;
      D << x * r2, x * r4, T(2) * x * y, r2 + T(2) * x * x, x * r6,  //
          y * r2, y * r4, r2 + T(2) * y * y, T(2) * x * y, y * r6;
      auto& P = *J_uv_params;
      P.setZero();
      P(0, 0) = xd.x();  // fx
      P(0, 2) = T(1);    // cx
      P(0, 4) = xd.y();  // γ
      P(1, 1) = xd.y();  // fy
      P(1, 3) = T(1);    // cy
      P.template block<1, 5>(0, 5) = k_.fx * D.row(0) + k_.skew * D.row(1);
      P.template block<1, 5>(1, 5) = k_.fy * D.row(1);
    }
    return pixel_from_normalised(xd);
  }

  /// True when the pixel lies in the area spanned by the pixel centres,
  /// shrunk by `border`: border ≤ u ≤ w − 1 − border, likewise v (so a
  /// bilinear sample there stays inside; border = −½ is the whole image).
  [[nodiscard]] bool in_image(const Vector2& uv, T border = T(0)) const {
    return uv.x() >= border && uv.y() >= border && uv.x() <= T(width_ - 1) - border &&
           uv.y() <= T(height_ - 1) - border;
  }
  /// X is in front (z > 0), on the first sheet of the distortion (a point
  /// beyond its fold would be folded back into the image; see undistort()),
  /// and projects in_image(·, border).
  [[nodiscard]] bool visible(const Vector3& X, T border = T(0)) const {
    if (!(X.z() > T(0))) return false;
    const Vector2 xn(X.x() / X.z(), X.y() / X.z());
    if (!on_monotone_side(xn, distortion_jacobian(xn))) return false;
    return in_image(project(X), border);
  }

  // --- back-projection -----------------------------------------------------

  /// Pixel of the ideal (undistorted) camera with the same A: A undistort(A⁻¹ uv)
  /// (cv::undistortPoints with P = K).
  [[nodiscard]] std::optional<Vector2> undistort_pixel(const Vector2& uv) const {
    const auto x = undistort(normalised_from_pixel(uv));
    if (!x) return std::nullopt;
    return pixel_from_normalised(*x);
  }
  /// The ray (x, y, 1) through the pixel (its z is 1: a point at camera depth
  /// z is z·ray). std::nullopt where undistort() fails.
  [[nodiscard]] std::optional<Vector3> ray(const Vector2& uv) const {
    const auto x = undistort(normalised_from_pixel(uv));
    if (!x) return std::nullopt;
    return Vector3(x->x(), x->y(), T(1));
  }
  /// The point at camera depth `depth` (z, along the optical axis; not the
  /// range) seen at pixel uv, and optionally J_X_uvd = ∂X/∂(u, v, depth) (3×3).
  /// std::nullopt where undistort() fails. Throws InvalidArgument for a
  /// depth that is not finite and > 0.
  [[nodiscard]] std::optional<Vector3> backproject(const Vector2& uv, T depth, Matrix3* J_X_uvd = nullptr) const {
    if (!(std::isfinite(depth) && depth > T(0)))
      throw InvalidArgument("camera::PinholeCamera::backproject: depth must be finite and > 0", {},
                            std::to_string(depth));
    const auto x = undistort(normalised_from_pixel(uv));
    if (!x) return std::nullopt;
    if (J_X_uvd != nullptr) {
      const Matrix2 J_xd_x = distortion_jacobian(*x);
      Matrix2 Ainv;  // ∂(x_d, y_d)/∂(u, v)
      Ainv << T(1) / k_.fx, -k_.skew / (k_.fx * k_.fy), T(0), T(1) / k_.fy;
      J_X_uvd->setZero();
      J_X_uvd->template block<2, 2>(0, 0) = depth * (J_xd_x.inverse() * Ainv);
      J_X_uvd->template block<2, 1>(0, 2) = *x;
      (*J_X_uvd)(2, 2) = T(1);
    }
    return Vector3(depth * x->x(), depth * x->y(), depth);
  }

 private:
  Matrix2 distortion_jacobian(const Vector2& x) const {
    Matrix2 J;
    (void)distort(x, &J);
    return J;
  }
  /// Locally on the first sheet of the distortion map: the radial factor
  /// 1 + k1 r² + k2 r⁴ + k3 r⁶ is positive (not flipped through the centre)
  /// and det ∂x_d/∂x > 0 (not beyond a fold).
  bool on_monotone_side(const Vector2& x, const Matrix2& J_xd_x) const {
    const T r2 = x.squaredNorm();
    return T(1) + r2 * (d_.k1 + r2 * (d_.k2 + r2 * d_.k3)) > T(0) && J_xd_x.determinant() > T(0);
  }

  void validate() const {
    const auto fail = [](const std::string& what, T value) {
      throw InvalidArgument("camera::PinholeCamera: " + what, {}, std::to_string(value));
    };
    if (width_ <= 0 || height_ <= 0)
      throw InvalidArgument("camera::PinholeCamera: image width and height must be > 0", {},
                            std::to_string(width_) + "x" + std::to_string(height_));
    if (!(std::isfinite(k_.fx) && k_.fx > T(0))) fail("focal length fx must be finite and > 0", k_.fx);
    if (!(std::isfinite(k_.fy) && k_.fy > T(0))) fail("focal length fy must be finite and > 0", k_.fy);
    if (!std::isfinite(k_.cx)) fail("principal point cx is not finite", k_.cx);
    if (!std::isfinite(k_.cy)) fail("principal point cy is not finite", k_.cy);
    if (!std::isfinite(k_.skew)) fail("skew is not finite", k_.skew);
    const std::array<const char*, 5> names{"k1", "k2", "p1", "p2", "k3"};
    const auto d = d_.array();
    for (std::size_t i = 0; i < d.size(); ++i)
      if (!std::isfinite(d[i])) fail(std::string("distortion coefficient ") + names[i] + " is not finite", d[i]);
  }

  int width_;
  int height_;
  Intrinsics<T> k_;
  Distortion<T> d_;
};

using PinholeCamerad = PinholeCamera<double>;
using PinholeCameraf = PinholeCamera<float>;

}  // namespace horopter::camera
