#pragma once
/// @file
/// Gaze control for a head with pan, one tilt and two vergences (Ude &
/// Asfour 2008, Sec. 2: "turn the eye gaze towards the object and keep the
/// object in the center of narrow-angle cameras based on information from
/// wide-angle views"). The controller drives each eye so that the object's
/// wide-view image sits at the wide target of Eqs. 7–8 (WideNarrowPair::
/// wide_target(Z)), which puts it on the narrow principal point.
///
/// Joints (the order of the sim's driven head): pan, tilt, vergence_left,
/// vergence_right. Eye angles: the left eye's yaw is ψ_L = pan + vergence_left,
/// the right eye's ψ_R = pan − vergence_right (vergence > 0 turns an eye
/// inward, pan > 0 to the right), both eyes' pitch is the tilt (> 0 up).
///
/// Split of the commands: the laws give eye-yaw rates ψ̇_L, ψ̇_R and a pitch
/// rate; pan takes their mean and the vergences their half difference,
///     pan = (ψ̇_L + ψ̇_R)/2,   vergence_left = vergence_right = (ψ̇_L − ψ̇_R)/2,
/// so the head turns toward the object and the eyes verge symmetrically.
/// Shared tilt: there is one tilt for two eyes whose wide targets need not
/// be at the same height (the narrow cameras are mounted separately): the
/// dominant eye (default the left) sets the tilt, and the other eye's pitch
/// error is left over and reported (GazeCommand::tilt_residual).
///
/// Laws (per eye axis, error e in radians = the angle from the target's ray
/// to the object's ray; commands are joint velocities):
///  - PD: u = ω̂ + Kp e + Kd ė. Needs to know of the plant: its loop delay
///    (actuator delay + one frame of measurement) and gain, to choose Kp
///    (Kp τ ≲ 0.5 keeps the delayed integrator well damped) and Kd.
///  - Sliding mode: u = ω̂ + λ e + K sat(e / Φ). Needs a bound on what the
///    feed-forward leaves uncompensated (the target's angular velocity times
///    the gain error, plus its acceleration times the delay): K above that
///    bound makes e = 0 attractive; the boundary layer Φ must exceed the
///    error the delay lets accumulate (≈ K τ) or the switching chatters.
///  ω̂ (optional velocity feed-forward) is the object's angular velocity in
///  command units, smoothed exponentially. Two estimates:
///   - FeedForward::Commanded (default): ė + the command sent `delay_frames`
///     frames ago (the one now acting). At a steady pursuit ė = 0 and ω̂
///     equals the command itself, so the law's feedback term must vanish:
///     no steady error whatever the actuator's gain error (this estimate is
///     an integral action in disguise). Needs the plant's delay for its
///     transient (the steady state holds for any delay_frames).
///   - FeedForward::Encoders: ė + the eye's angular velocity from the
///     encoders. Needs nothing of the plant, but the actuator's gain error
///     (1 + g) then scales ω̂ and leaves a steady error of
///     g ω / ((1 + g) · feedback gain).
///  Without feed-forward the PD law lags a moving object by ω / (Kp (1 + g)).
/// ė is the finite difference of successive errors, smoothed the same way.

#include <array>
#include <deque>
#include <optional>

#include <Eigen/Core>

#include "horopter/camera/pinhole.hpp"

namespace horopter::foveation {

/// Yaw (about the camera's y axis, > 0 when the object is to the right of
/// the target) and pitch (> 0 when it is above) from the target's ray to the
/// object's ray through the wide camera's model (undistorted). Throws
/// InvalidArgument for a pixel without a ray.
struct AngularError {
  double yaw = 0;
  double pitch = 0;
};
[[nodiscard]] AngularError angular_error(const camera::PinholeCamerad& wide, const Eigen::Vector2d& object_px,
                                         const Eigen::Vector2d& target_px);

enum class GazeLaw { PD, SlidingMode };
enum class FeedForward { None, Commanded, Encoders };
enum class DominantEye { Left, Right };

struct GazeOptions {
  GazeLaw law = GazeLaw::PD;
  DominantEye dominant = DominantEye::Left;
  double dt = 0.05;            ///< frame period (s)
  FeedForward feed_forward = FeedForward::Commanded;  ///< velocity feed-forward ω̂
  int delay_frames = 2;        ///< the plant's delay as the controller assumes it (FeedForward::Commanded)
  double smoothing = 0.5;      ///< exponential smoothing weight of the newest sample of ė and ω̂, (0, 1]
  double kp = 4.0;             ///< PD: 1/s
  double kd = 0.05;            ///< PD: s
  double lambda = 3.0;         ///< sliding mode: 1/s
  double k_switch = 0.01;      ///< sliding mode: rad/s
  double boundary = 0.005;     ///< sliding mode: Φ, rad
  double max_rate = 3.0;       ///< rad/s, commands are clamped to ± this
  /// Throws InvalidArgument naming the field.
  void validate() const;
};

/// The errors of one frame. An eye whose object was not seen has no value:
/// its axis gets no feedback (only the feed-forward, which decays).
struct GazeErrors {
  std::optional<AngularError> left, right;
};

/// Joint velocities (rad/s) in the joint order pan, tilt, vergence_left, vergence_right.
struct GazeCommand {
  std::array<double, 4> velocity{};
  double tilt_residual = 0;  ///< the non-dominant eye's pitch error (rad); 0 when unseen
};

class GazeController {
 public:
  explicit GazeController(const GazeOptions& options);
  /// One control step: the frame's errors and the joint velocities measured
  /// by the encoders (rad/s, same order), for the feed-forward.
  GazeCommand step(const GazeErrors& errors, const std::array<double, 4>& measured_velocity);
  void reset();
  [[nodiscard]] const GazeOptions& options() const { return opt_; }

 private:
  struct Axis {
    bool has_prev = false;
    double prev_e = 0, de = 0, omega = 0;
    std::deque<double> sent;  ///< the last delay_frames + 1 commands of this axis, oldest first
    double update(const GazeOptions& o, std::optional<double> e, double measured_rate);
  };
  GazeOptions opt_;
  Axis yaw_l_, yaw_r_, pitch_;
};

}  // namespace horopter::foveation
