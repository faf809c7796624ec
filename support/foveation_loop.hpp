#pragma once
// The gaze loop of horopter::foveation on the sim's driven head (DrivenHead:
// the actuator model without rendering): an object moving in the base frame,
// its wide-view pixels measured (the true projection plus Gaussian noise,
// standing in for the tracker), Z from the wide pair at the encoder angles,
// the wide targets of Eqs. 7–8, the angular errors, the law, the velocity
// commands. Records the true distance of the object from each narrow
// principal point per frame. run_rendered() is the same loop on rendered
// frames (Simulator::step) with the ColourTracker. Shared by the tests, the
// benchmark and the example; compiled once (foveation_loop.cpp, library
// horopter_support_foveation).
#include <array>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "horopter/camera/rig.hpp"
#include "horopter/foveation/ellipse.hpp"
#include "horopter/foveation/gaze.hpp"
#include "horopter/sim/head.hpp"
#include "horopter/sim/scene_file.hpp"

namespace horopter::sim {
struct Frame;
}

namespace fov_loop {

using horopter::foveation::GazeOptions;

/// The fixed scenario: 1.5 m ahead, crossing at 0.3 m/s, delay 2 frames,
/// gain error 10 %, 20 fps.
struct Scenario {
  double depth = 1.5;           ///< m, base z
  double x0 = -0.25;            ///< m, base x at t = 0 (the object starts 9.5° left)
  double y = -0.08;             ///< m, base y (above the head: the tilt has work)
  double speed = 0.3;           ///< m/s along base x
  double accelerate_at = 1e9;   ///< s: from then on the object accelerates
  double acceleration = 0.3;    ///< m/s²
  double fps = 20;
  int delay_frames = 2;
  double gain_error = 0.1;
  double noise_px = 0.2;        ///< wide-view measurement noise (standard deviation per coordinate)
  double seconds = 4.0;
  unsigned seed = 1;
};

struct Record {
  double t = 0;
  double narrow_left_px = 0, narrow_right_px = 0;   ///< true distance from each narrow principal point
  double signed_left_u = 0;                          ///< signed horizontal offset, left narrow (px)
  double tilt_residual = 0;                          ///< rad
  std::array<double, 4> command{}, encoder{}, joint{};
  bool seen = false;
};

/// The four cameras (wide fx 400 with distortion, narrow fx 1600 3 cm above) and the head (baseline 0.14 m).
[[nodiscard]] std::vector<horopter::sim::EyeCamera> cameras();
[[nodiscard]] horopter::sim::HeadGeometry geometry();
[[nodiscard]] Eigen::Vector3d object_in_base(const Scenario& s, double t);
/// The head point in camera i's frame.
[[nodiscard]] Eigen::Vector3d in_camera(const horopter::camera::Rigd& rig, std::size_t i, const Eigen::Vector3d& head_point);

/// One control step's work (the benchmarked part, tracker excluded): Z from
/// the wide pair (cameras 0, 1), the targets of narrow cameras 2, 3, the errors, the law.
horopter::foveation::GazeCommand control_step(horopter::foveation::GazeController& ctl,
                                              const horopter::camera::Rigd& rig_enc,
                                              const std::optional<Eigen::Vector2d>& uv_l,
                                              const std::optional<Eigen::Vector2d>& uv_r,
                                              const std::array<double, 4>& measured_velocity);

/// The loop on the DrivenHead (no rendering).
[[nodiscard]] std::vector<Record> run(const GazeOptions& options, const Scenario& s);

/// Figures of a run.
struct Figures {
  double rms_left = 0, rms_right = 0;  ///< px, over [from, to)
  double max_left = 0;
  double settling = -1;                ///< s: from then on the left error stays below `band` (-1: never)
  double overshoot = 0;                ///< px: the largest signed offset past zero, opposite to the initial one
};

[[nodiscard]] Figures figures(const std::vector<Record>& r, double from, double to, double band);

/// What one rendered frame of the loop gives the caller (the example writes it).
struct RenderedFrame {
  const horopter::sim::Frame* frame = nullptr;
  std::optional<horopter::foveation::Ellipse> wide_left;     ///< the tracker's ellipse (left wide view)
  std::optional<horopter::foveation::Ellipse> narrow_left;   ///< its prediction in the left narrow view
  Record record;
};

/// The index of scene object `name`; throws when there is none.
[[nodiscard]] int object_index(const horopter::sim::SimulationSpec& spec, const std::string& name);

/// Runs the loop on the scene's frames (cameras 0, 1 wide, 2, 3 narrow, as
/// in examples/foveation/scenes/fixed_scenario.json). The trackers start
/// from the object's true mask in frame 0 (moments of the id image); from
/// then on only the images and the encoders are used.
[[nodiscard]] std::vector<Record> run_rendered(const GazeOptions& options, horopter::sim::SimulationSpec spec,
                                               const std::string& object = "ball",
                                               const std::function<void(const RenderedFrame&)>& on_frame = {});

}  // namespace fov_loop
