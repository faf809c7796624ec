#pragma once
/// @file
/// Rig<T>: the cameras of a binocular head, any number per eye (e.g. a wide
/// and a narrow camera per eye, as in Ude & Asfour 2008), each with its
/// PinholeCamera model and its pose head_T_camera in the head frame H.
///
/// The primary pair is one camera of each eye (by default the first camera
/// of each eye in index order): the pair whose optical centres and axes
/// define H (head_frame.hpp) and whose right_T_left is the stereo
/// calibration. The factories from a calibration or from poses put the rig in
/// the canonical H of its primary pair; when the eyes verge, the caller sets
/// every head_T_camera per frame from the joint angles (set_head_T_cameras),
/// in the head frame of the kinematics (which, for vergence about each eye's
/// own vertical axis, is that same canonical H).
///
/// Errors: horopter::InvalidArgument for an empty or repeated name, an eye
/// without a camera, a primary camera on the wrong eye, a pose that is not
/// finite or not a rigid motion, a zero baseline, an index or name that does
/// not exist. A rig is never left half-changed by a throwing call.

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "horopter/camera/head_frame.hpp"
#include "horopter/camera/pinhole.hpp"
#include "horopter/cga/motor.hpp"
#include "horopter/error.hpp"

namespace horopter::camera {

enum class Eye { Left, Right };

[[nodiscard]] inline const char* to_string(Eye e) { return e == Eye::Left ? "left" : "right"; }

/// One camera of a rig.
template <class T = double>
struct RigCamera {
  std::string name;             ///< unique in the rig ("left", "right", "left_narrow", ...)
  Eye eye = Eye::Left;          ///< the eye it is mounted on (it moves with that eye)
  PinholeCamera<T> model;       ///< intrinsics and distortion
  cga::Motor<T> head_T_camera;  ///< camera coordinates → head coordinates
};

template <class T = double>
class Rig {
 public:
  using Motor = cga::Motor<T>;
  using Camera = RigCamera<T>;

  /// Cameras in index order; the primary pair is cameras `left` and `right`
  /// (default: the first camera of each eye). Throws InvalidArgument unless
  /// the names are non-empty and different, each eye has a camera, the
  /// primary cameras are on their eyes, the poses are rigid and the primary
  /// centres apart.
  explicit Rig(std::vector<Camera> cameras, std::optional<std::size_t> left = std::nullopt,
               std::optional<std::size_t> right = std::nullopt) {
    const std::string where = "camera::Rig";
    for (std::size_t i = 0; i < cameras.size(); ++i) {
      check_camera(cameras[i], where);
      for (std::size_t j = 0; j < i; ++j)
        if (cameras[j].name == cameras[i].name)
          throw InvalidArgument(where + ": two cameras with the same name", {}, cameras[i].name);
    }
    const auto first_of = [&](Eye e) -> std::size_t {
      for (std::size_t i = 0; i < cameras.size(); ++i)
        if (cameras[i].eye == e) return i;
      throw InvalidArgument(where + ": no camera on the " + to_string(e) + " eye");
    };
    const std::size_t l = left ? *left : first_of(Eye::Left), r = right ? *right : first_of(Eye::Right);
    for (const std::size_t i : {l, r})
      if (i >= cameras.size())
        throw InvalidArgument(where + ": primary camera index out of range", {},
                              std::to_string(i) + " of " + std::to_string(cameras.size()));
    if (cameras[l].eye != Eye::Left)
      throw InvalidArgument(where + ": the primary left camera must be on the left eye", {}, cameras[l].name);
    if (cameras[r].eye != Eye::Right)
      throw InvalidArgument(where + ": the primary right camera must be on the right eye", {}, cameras[r].name);
    check_baseline(cameras[l].head_T_camera, cameras[r].head_T_camera, where);
    cameras_ = std::move(cameras);
    left_ = l;
    right_ = r;
  }
  /// The primary pair alone (indices 0 and 1), poses given in H.
  Rig(Camera left, Camera right) : Rig(std::vector<Camera>{std::move(left), std::move(right)}, 0, 1) {}

  /// Primary pair from a head frame (the canonical H of the pair).
  static Rig from_head_frame(const HeadFrame<T>& h, PinholeCamera<T> left, PinholeCamera<T> right,
                             std::string left_name = "left", std::string right_name = "right") {
    return Rig(Camera{std::move(left_name), Eye::Left, std::move(left), h.head_T_left()},
               Camera{std::move(right_name), Eye::Right, std::move(right), h.head_T_right()});
  }
  /// From cv::stereoCalibrate's R, T (X_r = R X_l + T): HeadFrame::from_stereo_calibration.
  static Rig from_stereo_calibration(PinholeCamera<T> left, PinholeCamera<T> right, const Eigen::Matrix<T, 3, 3>& R,
                                     const Eigen::Matrix<T, 3, 1>& t) {
    return from_head_frame(HeadFrame<T>::from_stereo_calibration(R, t), std::move(left), std::move(right));
  }
  /// From the right camera's pose in the left camera's frame inverted: right_T_left.
  static Rig from_right_T_left(PinholeCamera<T> left, PinholeCamera<T> right, const Motor& right_T_left) {
    return from_head_frame(HeadFrame<T>::from_right_T_left(right_T_left), std::move(left), std::move(right));
  }
  /// From the two camera poses in any common frame: HeadFrame::from_poses.
  static Rig from_poses(PinholeCamera<T> left, const Motor& base_T_left, PinholeCamera<T> right,
                        const Motor& base_T_right) {
    return from_head_frame(HeadFrame<T>::from_poses(base_T_left, base_T_right), std::move(left), std::move(right));
  }

  /// Adds a camera (e.g. the narrow camera of an eye) and returns its index.
  std::size_t add_camera(Camera c) {
    const std::string where = "camera::Rig::add_camera";
    check_camera(c, where);
    if (find(c.name)) throw InvalidArgument(where + ": two cameras with the same name", {}, c.name);
    cameras_.push_back(std::move(c));
    return cameras_.size() - 1;
  }

  [[nodiscard]] std::size_t size() const { return cameras_.size(); }
  [[nodiscard]] const std::vector<Camera>& cameras() const { return cameras_; }
  [[nodiscard]] const Camera& camera(std::size_t i) const { return cameras_.at(checked(i, "camera::Rig::camera")); }
  [[nodiscard]] const Camera& camera(std::string_view name) const { return cameras_[index(name)]; }
  /// Index of the camera called `name`, if any.
  [[nodiscard]] std::optional<std::size_t> find(std::string_view name) const {
    for (std::size_t i = 0; i < cameras_.size(); ++i)
      if (cameras_[i].name == name) return i;
    return std::nullopt;
  }
  /// Index of the camera called `name`; throws InvalidArgument when there is none.
  [[nodiscard]] std::size_t index(std::string_view name) const {
    if (const auto i = find(name)) return *i;
    throw InvalidArgument("camera::Rig::index: no camera of that name", {}, std::string(name));
  }
  /// The primary cameras and their indices.
  [[nodiscard]] const Camera& left() const { return cameras_[left_]; }
  [[nodiscard]] const Camera& right() const { return cameras_[right_]; }
  [[nodiscard]] std::size_t left_index() const { return left_; }
  [[nodiscard]] std::size_t right_index() const { return right_; }
  /// Indices of the cameras on one eye, in the order they were added (the primary first).
  [[nodiscard]] std::vector<std::size_t> cameras_of(Eye e) const {
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < cameras_.size(); ++i)
      if (cameras_[i].eye == e) out.push_back(i);
    return out;
  }

  /// i_T_j: coordinates of camera j → coordinates of camera i.
  [[nodiscard]] Motor camera_T_camera(std::size_t i, std::size_t j) const {
    return camera(i).head_T_camera.inverse() * camera(j).head_T_camera;
  }
  /// right_T_left of the primary pair: cv::stereoCalibrate's R, T (X_r = R X_l + T).
  [[nodiscard]] Motor right_T_left() const { return camera_T_camera(right_, left_); }
  /// |RC − LC| of the primary pair.
  [[nodiscard]] T baseline() const {
    return cga::norm(right().head_T_camera.translation() - left().head_T_camera.translation());
  }
  /// The canonical head frame of the current primary poses, in the rig's H
  /// (base = H): its base_T_head is the identity when H is canonical.
  [[nodiscard]] HeadFrame<T> head_frame() const {
    return HeadFrame<T>::from_poses(left().head_T_camera, right().head_T_camera);
  }

  /// Per-frame update of one camera's pose (verging eyes). Validated; the rig
  /// is unchanged when it throws.
  void set_head_T_camera(std::size_t i, const Motor& head_T_camera) {
    const std::string where = "camera::Rig::set_head_T_camera";
    checked(i, where);
    detail::check_rigid(head_T_camera, where, "head_T_camera of '" + cameras_[i].name + "'");
    check_baseline(i == left_ ? head_T_camera : left().head_T_camera,
                   i == right_ ? head_T_camera : right().head_T_camera, where);
    cameras_[i].head_T_camera = head_T_camera;
  }
  /// Per-frame update of every pose at once (one per camera, in index order).
  /// All are checked before any is set.
  void set_head_T_cameras(std::span<const Motor> head_T_cameras) {
    const std::string where = "camera::Rig::set_head_T_cameras";
    if (head_T_cameras.size() != cameras_.size())
      throw InvalidArgument(where + ": need one pose per camera", {},
                            std::to_string(head_T_cameras.size()) + " for " + std::to_string(cameras_.size()));
    for (std::size_t i = 0; i < cameras_.size(); ++i)
      detail::check_rigid(head_T_cameras[i], where, "head_T_camera of '" + cameras_[i].name + "'");
    check_baseline(head_T_cameras[left_], head_T_cameras[right_], where);
    for (std::size_t i = 0; i < cameras_.size(); ++i) cameras_[i].head_T_camera = head_T_cameras[i];
  }

 private:
  std::size_t checked(std::size_t i, const std::string& where) const {
    if (i >= cameras_.size())
      throw InvalidArgument(where + ": camera index out of range", {},
                            std::to_string(i) + " of " + std::to_string(cameras_.size()));
    return i;
  }
  static void check_camera(const Camera& c, const std::string& where) {
    if (c.name.empty()) throw InvalidArgument(where + ": a camera needs a name");
    detail::check_rigid(c.head_T_camera, where, "head_T_camera of '" + c.name + "'");
  }
  static void check_baseline(const Motor& head_T_left, const Motor& head_T_right, const std::string& where) {
    detail::checked_baseline(head_T_left.translation(), head_T_right.translation(), where);
  }

  std::vector<Camera> cameras_;
  std::size_t left_ = 0, right_ = 1;
};

using Rigd = Rig<double>;
using Rigf = Rig<float>;

}  // namespace horopter::camera
