#pragma once
/// @file
/// StereoRig: the two camera centres LC, RC and the head frame H of a
/// binocular head (paper Sec. 3.2, Fig. 3; docs/frames.md, "The head frame H").
///
/// Frames (poses are named by the frames they map between, `a_T_b` maps
/// b-coordinates to a-coordinates):
/// - `base`: the frame the rig was given in. from_calibration(): the left
///   camera frame of cv::stereoCalibrate; from_angles(): the neck frame before
///   the tilt (x along the baseline, y down, z forward); from_poses(): the
///   frame of the two poses.
/// - `head` (H): origin at the egocentre (midpoint of LC and RC), x from LC
///   toward RC, z = the part of (z_left + z_right) orthogonal to x,
///   normalised, y = z × x (down): the OpenCV camera convention.
/// - `left`, `right`: the camera frames (z = optical axis, OpenCV convention).
///
/// Angles (head frame): an eye's azimuth ψ = atan2(a.x, a.z) of its optical
/// axis a (positive = turned toward +x, i.e. to the right); vergence =
/// ψ_left − ψ_right (positive when the eyes converge), version =
/// ½(ψ_left + ψ_right). For from_angles() the optical axes meet and the
/// vergence angle LC–F–RC at the fixation point F equals `vergence`.
///
/// Errors: coincident camera centres, optical axes whose sum is parallel to
/// the baseline, and non-finite input throw horopter::InvalidArgument.

#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "horopter/cga/eigen.hpp"
#include "horopter/cga/motor.hpp"
#include "horopter/cga/rotor.hpp"
#include "horopter/cga/vec3.hpp"
#include "horopter/error.hpp"

namespace horopter::binocular {

using cga::Vec3d;
using Motord = cga::Motor<double>;

namespace detail {
inline std::string vec_text(const Vec3d& v) {
  std::ostringstream s;
  s.precision(17);
  s << "(" << v.x << ", " << v.y << ", " << v.z << ")";
  return s.str();
}
inline bool finite_motor(const Motord& m) {
  for (double c : m.coeffs())
    if (!std::isfinite(c)) return false;
  return true;
}
/// Rotation about the head's y axis (down) by ψ: turns z toward +x.
inline cga::Rotor<double> yaw(double psi) { return cga::rotor(Vec3d{0, 1, 0}, psi); }
/// Rotation about x by θ: turns z toward −y (up, in the y-down convention).
inline cga::Rotor<double> pitch(double theta) { return cga::rotor(Vec3d{1, 0, 0}, theta); }
}  // namespace detail

/// A binocular head: two pinhole camera frames and the head frame built from them.
class StereoRig {
 public:
  /// The general constructor: the two camera poses in a common `base` frame.
  /// Throws InvalidArgument for non-finite poses, coincident centres
  /// (|RC − LC| ≤ 1e-12 · max(1, |LC|, |RC|)) or optical axes whose sum has no
  /// part orthogonal to the baseline.
  static StereoRig from_poses(const Motord& base_T_left, const Motord& base_T_right) {
    if (!detail::finite_motor(base_T_left) || !detail::finite_motor(base_T_right))
      throw InvalidArgument("StereoRig: camera pose is not finite");
    StereoRig r;
    r.base_T_left_ = base_T_left;
    r.base_T_right_ = base_T_right;
    const Vec3d lc = base_T_left.translation(), rc = base_T_right.translation();
    const double b = cga::norm(rc - lc);
    const double scale = std::fmax(1.0, std::fmax(cga::norm(lc), cga::norm(rc)));
    if (!(b > 1e-12 * scale))
      throw InvalidArgument("StereoRig: coincident camera centres (baseline is zero)", {},
                            detail::vec_text(lc) + " " + detail::vec_text(rc));
    const Vec3d x = (rc - lc) / b;
    const Vec3d zl = base_T_left.rotor().rotate(Vec3d{0, 0, 1});
    const Vec3d zr = base_T_right.rotor().rotate(Vec3d{0, 0, 1});
    const Vec3d s = zl + zr;
    const Vec3d zs = s - x * cga::dot(s, x);
    const double nz = cga::norm(zs);
    if (!(nz > 1e-9))
      throw InvalidArgument("StereoRig: optical axes give no forward direction (their sum is along the baseline)");
    const Vec3d z = zs / nz;
    const Vec3d y = cga::cross(z, x);
    cga::Mat3<double> m;
    for (int i = 0; i < 3; ++i) {
      m(i, 0) = x[i];
      m(i, 1) = y[i];
      m(i, 2) = z[i];
    }
    r.baseline_ = b;
    r.base_T_head_ = Motord::from_matrix(m, (lc + rc) * 0.5);
    r.head_T_left_ = r.base_T_head_.inverse() * base_T_left;
    r.head_T_right_ = r.base_T_head_.inverse() * base_T_right;
    return r;
  }

  /// From baseline B > 0 and eye angles (radians): in the head frame LC =
  /// (−B/2, 0, 0), RC = (B/2, 0, 0), the left eye turned by ψ_l = version +
  /// vergence/2 and the right by ψ_r = version − vergence/2 about the head's y
  /// axis; the head is tilted by `tilt` about the baseline (positive = up), so
  /// base_T_head is that rotation. |ψ| < π/2 required.
  static StereoRig from_angles(double baseline, double vergence, double version = 0.0, double tilt = 0.0) {
    if (!(std::isfinite(baseline) && std::isfinite(vergence) && std::isfinite(version) && std::isfinite(tilt)))
      throw InvalidArgument("StereoRig::from_angles: non-finite argument");
    if (!(baseline > 0)) throw InvalidArgument("StereoRig::from_angles: baseline must be > 0", {}, std::to_string(baseline));
    const double pl = version + 0.5 * vergence, pr = version - 0.5 * vergence;
    if (!(std::fabs(pl) < 0.5 * std::numbers::pi && std::fabs(pr) < 0.5 * std::numbers::pi))
      throw InvalidArgument("StereoRig::from_angles: eye azimuths must lie in (-pi/2, pi/2)");
    const Motord base_T_head(detail::pitch(tilt));
    const Motord head_T_left(detail::yaw(pl), Vec3d{-0.5 * baseline, 0, 0});
    const Motord head_T_right(detail::yaw(pr), Vec3d{0.5 * baseline, 0, 0});
    return from_poses(base_T_head * head_T_left, base_T_head * head_T_right);
  }

  /// From cv::stereoCalibrate's R, T (X_r = R X_l + T); base = left camera
  /// frame, so RC = −Rᵀ T there. R must be a rotation (checked to 1e-6).
  static StereoRig from_calibration(const Eigen::Matrix3d& R, const Eigen::Vector3d& T) {
    if (!R.allFinite() || !T.allFinite()) throw InvalidArgument("StereoRig::from_calibration: R or T is not finite");
    if (!((R * R.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-6 && R.determinant() > 0))
      throw InvalidArgument("StereoRig::from_calibration: R is not a rotation matrix");
    const Eigen::Matrix3d Rt = R.transpose();
    const Eigen::Vector3d rc = -Rt * T;
    const Motord left;  // identity
    const Motord right = cga::motor(Eigen::Quaterniond(Rt), rc);
    return from_poses(left, right);
  }

  // --- frames ---------------------------------------------------------------
  [[nodiscard]] const Motord& base_T_head() const { return base_T_head_; }
  [[nodiscard]] Motord head_T_base() const { return base_T_head_.inverse(); }
  [[nodiscard]] const Motord& head_T_left() const { return head_T_left_; }
  [[nodiscard]] const Motord& head_T_right() const { return head_T_right_; }
  [[nodiscard]] const Motord& base_T_left() const { return base_T_left_; }
  [[nodiscard]] const Motord& base_T_right() const { return base_T_right_; }
  /// Eigen forms of the same poses.
  [[nodiscard]] Eigen::Isometry3d base_T_head_iso() const { return cga::to_isometry(base_T_head_); }
  [[nodiscard]] Eigen::Isometry3d head_T_left_iso() const { return cga::to_isometry(head_T_left_); }
  [[nodiscard]] Eigen::Isometry3d head_T_right_iso() const { return cga::to_isometry(head_T_right_); }

  /// A point given in base coordinates, in head coordinates, and back.
  [[nodiscard]] Vec3d head_from_base(const Vec3d& p_base) const {
    // inverse rigid motion: Rᵀ (p − t)
    return base_T_head_.rotor().inverse().rotate(p_base - base_T_head_.translation());
  }
  [[nodiscard]] Vec3d base_from_head(const Vec3d& p_head) const { return base_T_head_.transform(p_head); }

  // --- geometry (base frame) -------------------------------------------------
  [[nodiscard]] Vec3d left_centre() const { return base_T_left_.translation(); }
  [[nodiscard]] Vec3d right_centre() const { return base_T_right_.translation(); }
  /// The egocentre: midpoint of LC and RC (origin of H).
  [[nodiscard]] Vec3d egocentre() const { return base_T_head_.translation(); }
  [[nodiscard]] double baseline() const { return baseline_; }
  /// ρ0 = B/2, the radius of the unit horopter sphere s0.
  [[nodiscard]] double half_baseline() const { return 0.5 * baseline_; }
  /// Head axes in base coordinates.
  [[nodiscard]] Vec3d head_x() const { return base_T_head_.rotor().rotate(Vec3d{1, 0, 0}); }
  [[nodiscard]] Vec3d head_y() const { return base_T_head_.rotor().rotate(Vec3d{0, 1, 0}); }
  [[nodiscard]] Vec3d forward() const { return base_T_head_.rotor().rotate(Vec3d{0, 0, 1}); }
  /// Optical axes (unit) in base coordinates.
  [[nodiscard]] Vec3d left_axis() const { return base_T_left_.rotor().rotate(Vec3d{0, 0, 1}); }
  [[nodiscard]] Vec3d right_axis() const { return base_T_right_.rotor().rotate(Vec3d{0, 0, 1}); }

  /// Azimuths ψ of the optical axes in the head frame (see the file comment).
  [[nodiscard]] double left_azimuth() const { return azimuth(head_T_left_); }
  [[nodiscard]] double right_azimuth() const { return azimuth(head_T_right_); }
  [[nodiscard]] double vergence() const { return left_azimuth() - right_azimuth(); }
  [[nodiscard]] double version() const { return 0.5 * (left_azimuth() + right_azimuth()); }

  /// The fixation point (base frame): midpoint of the shortest segment
  /// between the two optical axes. std::nullopt when the axes are parallel
  /// (to 1e-12) or the closest points lie behind a camera.
  [[nodiscard]] std::optional<Vec3d> fixation_point() const {
    const Vec3d p = left_centre(), q = right_centre(), u = left_axis(), v = right_axis();
    const Vec3d w = p - q;
    const double b = cga::dot(u, v), d = cga::dot(u, w), e = cga::dot(v, w);
    const double den = 1.0 - b * b;
    if (!(den > 1e-12)) return std::nullopt;
    const double s = (b * e - d) / den, t = (e - b * d) / den;
    if (!(s > 0 && t > 0)) return std::nullopt;
    return (p + u * s + q + v * t) * 0.5;
  }

 private:
  static double azimuth(const Motord& head_T_eye) {
    const Vec3d a = head_T_eye.rotor().rotate(Vec3d{0, 0, 1});
    return std::atan2(a.x, a.z);
  }
  StereoRig() = default;
  double baseline_ = 0;
  Motord base_T_head_, head_T_left_, head_T_right_, base_T_left_, base_T_right_;
};

}  // namespace horopter::binocular
