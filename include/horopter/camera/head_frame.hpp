#pragma once
/// @file
/// HeadFrame<T>: the one construction of the head frame H of a binocular head
/// from the poses of its two primary cameras (docs/camera.md, "Frames").
///
///   - origin: the egocentre, the midpoint of the two optical centres LC, RC;
///   - x: from LC toward RC;
///   - z: the part of z_left + z_right (the optical axes) orthogonal to x, normalised;
///   - y = z × x (down, as in the OpenCV camera frame).
///
/// Poses are named by the frames they map between: a_T_b maps b-coordinates
/// to a-coordinates (x_a = a_T_b x_b). cv::stereoCalibrate's R, T map left- to
/// right-camera coordinates, X_r = R X_l + T, i.e. they are right_T_left, so
/// RC = −Rᵀ T in the left camera frame.
///
/// Errors (horopter::InvalidArgument, messages name the function and value):
/// non-finite poses, poses that are not rigid motions (|M M̃ − 1| above
/// RigidTolerance), coincident centres, optical axes whose sum lies along the
/// baseline, R that is not a rotation.

#include <cmath>
#include <sstream>
#include <string>
#include <type_traits>

#include <Eigen/Core>
#include <Eigen/LU>

#include "horopter/cga/motor.hpp"
#include "horopter/cga/rotor.hpp"
#include "horopter/cga/vec3.hpp"
#include "horopter/error.hpp"

namespace horopter::camera {

/// Tolerances of the checks on poses: |M M̃ − 1| and |R Rᵀ − I| (max
/// coefficient) of a rigid motion / rotation; relative size of a baseline
/// that counts as zero; length of the orthogonal part of the axes' sum that
/// counts as zero.
template <class T>
struct RigidTolerance {
  static constexpr T unit = std::is_same_v<T, float> ? T(1e-4) : T(1e-6);
  static constexpr T baseline = std::is_same_v<T, float> ? T(1e-6) : T(1e-12);
  static constexpr T forward = std::is_same_v<T, float> ? T(1e-4) : T(1e-9);
};

namespace detail {

using cga::detail::vec_text;  // "(x, y, z)" of error messages

/// Throws InvalidArgument("<where>: <what> is not finite / not a rigid motion").
template <class T>
void check_rigid(const cga::Motor<T>& m, const std::string& where, const std::string& what) {
  for (T c : m.coeffs())
    if (!std::isfinite(c)) throw InvalidArgument(where + ": " + what + " is not finite");
  const T e = m.unit_error();
  if (!(e <= RigidTolerance<T>::unit)) {
    std::ostringstream s;
    s << "|M M~ - 1| = " << e;
    throw InvalidArgument(where + ": " + what + " is not a rigid motion (M M~ != 1)", {}, s.str());
  }
}

/// Throws InvalidArgument unless R is finite, R Rᵀ = I (RigidTolerance) and det R > 0.
template <class Derived>
void check_rotation(const Eigen::MatrixBase<Derived>& R, const std::string& where) {
  using T = typename Derived::Scalar;
  if (R.rows() != 3 || R.cols() != 3) throw InvalidArgument(where + ": R must be 3x3");
  if (!R.allFinite()) throw InvalidArgument(where + ": R is not finite");
  const Eigen::Matrix<T, 3, 3> Rm = R;
  const T e = (Rm * Rm.transpose() - Eigen::Matrix<T, 3, 3>::Identity()).cwiseAbs().maxCoeff();
  const T det = Rm.determinant();
  if (!(e <= RigidTolerance<T>::unit && det > T(0))) {
    std::ostringstream s;
    s << "|R R^T - I| = " << e << ", det R = " << det;
    throw InvalidArgument(where + ": R is not a rotation matrix", {}, s.str());
  }
}

/// |RC − LC|; throws InvalidArgument("<where>: coincident ...") when it is
/// ≤ RigidTolerance::baseline · max(1, |LC|, |RC|).
template <class T>
T checked_baseline(const cga::Vec3<T>& lc, const cga::Vec3<T>& rc, const std::string& where) {
  const T b = cga::norm(rc - lc);
  const T scale = std::fmax(T(1), std::fmax(cga::norm(lc), cga::norm(rc)));
  if (!(b > RigidTolerance<T>::baseline * scale))
    throw InvalidArgument(where + ": coincident camera centres (the baseline is zero)", {},
                          vec_text(lc) + " " + vec_text(rc));
  return b;
}

/// x ↦ R x + t as a Motor, after check_rotation(R) and a finiteness check of t.
template <class T>
cga::Motor<T> checked_motor(const Eigen::Matrix<T, 3, 3>& R, const Eigen::Matrix<T, 3, 1>& t, const std::string& where,
                            const char* t_name = "t") {
  check_rotation(R, where);
  if (!t.allFinite()) throw InvalidArgument(where + ": " + t_name + " is not finite");
  cga::Mat3<T> m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = R(i, j);
  return cga::Motor<T>::from_matrix(m, cga::Vec3<T>{t(0), t(1), t(2)});
}

}  // namespace detail

/// The head frame of two camera poses given in a common frame `base`.
/// Made only by the factories below, so every HeadFrame satisfies the checks.
template <class T = double>
class HeadFrame {
 public:
  using Motor = cga::Motor<T>;
  using Vec3 = cga::Vec3<T>;

  /// The construction (see the file comment). Throws InvalidArgument for
  /// non-finite or non-rigid poses, coincident centres (|RC − LC| ≤
  /// RigidTolerance::baseline · max(1, |LC|, |RC|)) or optical axes whose sum
  /// has no part orthogonal to the baseline.
  static HeadFrame from_poses(const Motor& base_T_left, const Motor& base_T_right) {
    const std::string where = "camera::HeadFrame::from_poses";
    detail::check_rigid(base_T_left, where, "base_T_left");
    detail::check_rigid(base_T_right, where, "base_T_right");
    const Vec3 lc = base_T_left.translation(), rc = base_T_right.translation();
    const T b = detail::checked_baseline(lc, rc, where);
    const Vec3 x = (rc - lc) / b;
    const Vec3 s = base_T_left.rotor().rotate(Vec3{0, 0, 1}) + base_T_right.rotor().rotate(Vec3{0, 0, 1});
    const Vec3 zs = s - x * cga::dot(s, x);
    const T nz = cga::norm(zs);
    if (!(nz > RigidTolerance<T>::forward))
      throw InvalidArgument(where + ": the optical axes give no forward direction (their sum lies along the baseline)",
                            {}, detail::vec_text(s));
    const Vec3 z = zs / nz;
    const Vec3 y = cga::cross(z, x);
    cga::Mat3<T> m;
    for (int i = 0; i < 3; ++i) {
      m(i, 0) = x[i];
      m(i, 1) = y[i];
      m(i, 2) = z[i];
    }
    HeadFrame h;
    h.baseline_ = b;
    h.base_T_head_ = Motor::from_matrix(m, (lc + rc) * T(0.5));
    const Motor head_T_base = h.base_T_head_.inverse();
    h.head_T_left_ = head_T_base * base_T_left;
    h.head_T_right_ = head_T_base * base_T_right;
    return h;
  }

  /// From the right camera's pose relative to the left one (right_T_left,
  /// i.e. cv::stereoCalibrate's X_r = R X_l + T); base = the left camera frame.
  static HeadFrame from_right_T_left(const Motor& right_T_left) {
    detail::check_rigid(right_T_left, "camera::HeadFrame::from_right_T_left", "right_T_left");
    return from_poses(Motor(), right_T_left.inverse());
  }

  /// From cv::stereoCalibrate's R, T (X_r = R X_l + T); base = the left camera
  /// frame, so RC = −Rᵀ T there. Throws InvalidArgument when R is not a
  /// rotation (|R Rᵀ − I| > RigidTolerance::unit or det R ≤ 0) or T is not finite.
  static HeadFrame from_stereo_calibration(const Eigen::Matrix<T, 3, 3>& R, const Eigen::Matrix<T, 3, 1>& t) {
    return from_right_T_left(detail::checked_motor(R, t, "camera::HeadFrame::from_stereo_calibration", "T"));
  }

  /// The head frame H in the base frame.
  [[nodiscard]] const Motor& base_T_head() const { return base_T_head_; }
  /// The left camera in H: its centre is (−B/2, 0, 0).
  [[nodiscard]] const Motor& head_T_left() const { return head_T_left_; }
  /// The right camera in H: its centre is (+B/2, 0, 0).
  [[nodiscard]] const Motor& head_T_right() const { return head_T_right_; }
  /// B = |RC − LC| > 0.
  [[nodiscard]] T baseline() const { return baseline_; }
  /// The camera poses in the base frame, recomposed (base_T_head · head_T_camera).
  [[nodiscard]] Motor base_T_left() const { return base_T_head_ * head_T_left_; }
  [[nodiscard]] Motor base_T_right() const { return base_T_head_ * head_T_right_; }

 private:
  HeadFrame() = default;
  Motor base_T_head_, head_T_left_, head_T_right_;
  T baseline_ = 0;
};

using HeadFramed = HeadFrame<double>;
using HeadFramef = HeadFrame<float>;

}  // namespace horopter::camera
