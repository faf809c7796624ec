#pragma once
/// @file
/// The scene file: one JSON document with the scene, the head, the cameras,
/// the trajectory, the sensor model and a seed (format in docs/sim.md).
/// Everything that varies randomly (procedural textures, shaking, exposure
/// jitter, sensor noise) derives from the seed, so a scene file plus a seed
/// determines every output byte.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "horopter/sim/actuator.hpp"
#include "horopter/sim/head.hpp"
#include "horopter/sim/renderer.hpp"
#include "horopter/sim/scene.hpp"
#include "horopter/sim/sensor.hpp"
#include "horopter/sim/trajectory.hpp"

namespace horopter::sim {

/// A kidnap event of a tour (scene key trajectory.kidnaps; docs/sim.md,
/// "Kidnap events"): the `black_frames` frames from `frame` on are black
/// (lens covered: every image, depth and id pixel 0, no landmark or object
/// seen), and from `frame` on the tour's clock runs `skip` seconds ahead:
/// the head (and every moving object and light) jumps to where the
/// trajectory is `skip` seconds later. FrameTruth::black / jumped tell.
struct Kidnap {
  long frame = 0;
  long black_frames = 0;
  double skip = 0;  ///< seconds
};

struct SimulationSpec {
  std::string source;  ///< file (or name) the spec was read from
  std::uint64_t seed = 0;
  Scene scene;
  RenderOptions render;
  SensorModel sensor;
  HeadGeometry head;
  std::vector<EyeCamera> cameras;
  std::array<int, 2> stereo_pair{0, 1};  ///< indices into cameras: the pair written as calib.yml
  Trajectory trajectory;
  ActuatorModel actuators;  ///< the driven head's joints (Simulator::step), scene key "actuators"
  double fps = 20;
  int frames = 1;
  /// Sorted by frame, not overlapping; frame t = first keyframe t + frame / fps
  /// + the skips of every kidnap at or before the frame.
  std::vector<Kidnap> kidnaps;
  std::vector<std::string> warnings;  ///< e.g. a photo texture that was missing and replaced by its fallback
};

/// The pixel budget of a scene file: each camera renders
/// width x height x supersampling^2 samples, at most 2^26 (8192 x 8192 at
/// supersampling 1, 2048 x 2048 at 4); a larger camera is an InvalidArgument
/// naming cameras[i].width, before anything is allocated.
inline constexpr std::size_t kMaxRenderedPixels = std::size_t{1} << 26;

struct SceneFileOptions {
  /// Replaces ${HOROPTER_DATA_CACHE} in paths; empty = the environment
  /// variable HOROPTER_DATA_CACHE, else ".cache/data".
  std::string data_cache;
  std::optional<std::uint64_t> seed;  ///< overrides the file's "seed"
};

/// Reads a scene file. Throws horopter::IoError for an unreadable file or
/// malformed JSON (the message names line and column) and
/// horopter::InvalidArgument for a missing, unknown or ill-typed key (the
/// message and value() name the key path, e.g. objects[3].size).
[[nodiscard]] SimulationSpec load_scene_file(const std::string& path, const SceneFileOptions& options = {});

/// The same from text; relative paths are resolved against base_dir.
[[nodiscard]] SimulationSpec parse_scene(const std::string& text, const std::string& name,
                                         const std::string& base_dir, const SceneFileOptions& options = {});

}  // namespace horopter::sim
