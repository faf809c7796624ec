#pragma once
/// @file
/// StereoRig: the two camera centres LC, RC and the head frame H of a
/// binocular head (paper Sec. 3.2, Fig. 3), with the binocular quantities
/// built on them: egocentre, optical axes, vergence, version, fixation point.
/// The head frame is the camera module's one construction
/// (camera::HeadFrame; docs/frames.md, "The head frame H").
///
/// Frames (poses are named by the frames they map between, `a_T_b` maps
/// b-coordinates to a-coordinates):
/// - `base`: the frame the rig was given in. from_calibration(): the left
///   camera frame of cv::stereoCalibrate; from_angles(): the neck frame before
///   the tilt (x along the baseline, y down, z forward); from_poses(): the
///   frame of the two poses; from_rig(): the rig's head frame.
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
/// the baseline, poses that are not rigid motions, R that is not a rotation
/// and non-finite input throw horopter::InvalidArgument.

#include <cmath>
#include <numbers>
#include <optional>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "horopter/camera/convert.hpp"
#include "horopter/camera/head_frame.hpp"
#include "horopter/camera/rig.hpp"
#include "horopter/cga/eigen.hpp"
#include "horopter/cga/motor.hpp"
#include "horopter/cga/rotor.hpp"
#include "horopter/cga/vec3.hpp"
#include "horopter/error.hpp"

namespace horopter::binocular {

using cga::Vec3d;
using Motord = cga::Motor<double>;

namespace detail {
/// Rotation about the head's y axis (down) by ψ: turns z toward +x.
inline cga::Rotor<double> yaw(double psi) { return cga::rotor(Vec3d{0, 1, 0}, psi); }
/// Rotation about x by θ: turns z toward −y (up, in the y-down convention).
inline cga::Rotor<double> pitch(double theta) { return cga::rotor(Vec3d{1, 0, 0}, theta); }
}  // namespace detail

/// A binocular head: two pinhole camera frames and the head frame built from them.
class StereoRig {
 public:
  /// The general constructor: the two camera poses in a common `base` frame
  /// (camera::HeadFrame::from_poses). Throws InvalidArgument for non-finite
  /// or non-rigid poses, coincident centres or optical axes whose sum has no
  /// part orthogonal to the baseline.
  static StereoRig from_poses(const Motord& base_T_left, const Motord& base_T_right) {
    return StereoRig(camera::HeadFramed::from_poses(base_T_left, base_T_right), base_T_left, base_T_right);
  }

  /// The primary pair of a camera rig; base = the rig's head frame.
  static StereoRig from_rig(const camera::Rigd& rig) {
    return from_poses(rig.left().head_T_camera, rig.right().head_T_camera);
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
  /// frame, so RC = −Rᵀ T there (R must be a rotation to 1e-6:
  /// camera::motor_from_rotation).
  static StereoRig from_calibration(const Eigen::Matrix3d& R, const Eigen::Vector3d& T) {
    const Motord right_T_left = camera::motor_from_rotation<double>(R, T);
    return StereoRig(camera::HeadFramed::from_right_T_left(right_T_left), Motord(), right_T_left.inverse());
  }

  // --- frames ---------------------------------------------------------------
  [[nodiscard]] const Motord& base_T_head() const { return frame_.base_T_head(); }
  [[nodiscard]] Motord head_T_base() const { return frame_.base_T_head().inverse(); }
  [[nodiscard]] const Motord& head_T_left() const { return frame_.head_T_left(); }
  [[nodiscard]] const Motord& head_T_right() const { return frame_.head_T_right(); }
  /// The head frame (camera::HeadFrame) the rig was built on.
  [[nodiscard]] const camera::HeadFramed& head_frame() const { return frame_; }
  [[nodiscard]] const Motord& base_T_left() const { return base_T_left_; }
  [[nodiscard]] const Motord& base_T_right() const { return base_T_right_; }
  /// Eigen forms of the same poses.
  [[nodiscard]] Eigen::Isometry3d base_T_head_iso() const { return cga::to_isometry(base_T_head()); }
  [[nodiscard]] Eigen::Isometry3d head_T_left_iso() const { return cga::to_isometry(head_T_left()); }
  [[nodiscard]] Eigen::Isometry3d head_T_right_iso() const { return cga::to_isometry(head_T_right()); }

  /// A point given in base coordinates, in head coordinates, and back.
  [[nodiscard]] Vec3d head_from_base(const Vec3d& p_base) const {
    // inverse rigid motion: Rᵀ (p − t)
    return base_T_head().rotor().inverse().rotate(p_base - base_T_head().translation());
  }
  [[nodiscard]] Vec3d base_from_head(const Vec3d& p_head) const { return base_T_head().transform(p_head); }

  // --- geometry (base frame) -------------------------------------------------
  [[nodiscard]] Vec3d left_centre() const { return base_T_left_.translation(); }
  [[nodiscard]] Vec3d right_centre() const { return base_T_right_.translation(); }
  /// The egocentre: midpoint of LC and RC (origin of H).
  [[nodiscard]] Vec3d egocentre() const { return base_T_head().translation(); }
  [[nodiscard]] double baseline() const { return frame_.baseline(); }
  /// ρ0 = B/2, the radius of the unit horopter sphere s0.
  [[nodiscard]] double half_baseline() const { return 0.5 * frame_.baseline(); }
  /// Head axes in base coordinates.
  [[nodiscard]] Vec3d head_x() const { return base_T_head().rotor().rotate(Vec3d{1, 0, 0}); }
  [[nodiscard]] Vec3d head_y() const { return base_T_head().rotor().rotate(Vec3d{0, 1, 0}); }
  [[nodiscard]] Vec3d forward() const { return base_T_head().rotor().rotate(Vec3d{0, 0, 1}); }
  /// Optical axes (unit) in base coordinates.
  [[nodiscard]] Vec3d left_axis() const { return base_T_left_.rotor().rotate(Vec3d{0, 0, 1}); }
  [[nodiscard]] Vec3d right_axis() const { return base_T_right_.rotor().rotate(Vec3d{0, 0, 1}); }

  /// Azimuths ψ of the optical axes in the head frame (see the file comment).
  [[nodiscard]] double left_azimuth() const { return azimuth(head_T_left()); }
  [[nodiscard]] double right_azimuth() const { return azimuth(head_T_right()); }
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
  StereoRig(const camera::HeadFramed& frame, const Motord& base_T_left, const Motord& base_T_right)
      : frame_(frame), base_T_left_(base_T_left), base_T_right_(base_T_right) {}
  camera::HeadFramed frame_;
  Motord base_T_left_, base_T_right_;  ///< as given (not recomposed from frame_)
};

}  // namespace horopter::binocular
