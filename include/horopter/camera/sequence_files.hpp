#pragma once
/// @file
/// The per-frame record files of a sequence folder (docs/sim.md, "Output
/// folder"): objects.csv, lights.csv, commands.csv and events.csv. The sim
/// writes them (sim::SequenceWriter) and both the sim and the slam module's
/// sequence reader (slam::SequenceFolder) read them through the readers here,
/// so the format (the header lines, the field order, the names) is defined
/// once. They live in the camera module because it is the lowest module both
/// sim and slam depend on (slam may not depend on sim), beside the folder's
/// other shared file, the stereo calibration (stereo_calibration.hpp).
///
/// Every reader checks the header line, splits each non-empty line at commas
/// and throws horopter::IoError for a missing file, a wrong header, a line
/// with the wrong number of fields, a value that is not a finite number (or
/// not an integer where one is due) or an unknown name; the message names the
/// reader and the line number of the file (the header is line 1), the file is
/// in the error's file(), the line's text in its value().

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace horopter::camera {

/// A light's kind (sim::Light::Kind is this type).
enum class LightKind { Directional, Point };
/// How a joint command is meant (sim::CommandMode is this type).
enum class CommandMode { Position, Velocity };

/// The joints of a head in the order every file and array uses (the names of
/// commands.csv's joint column and of joints.csv's columns).
inline constexpr std::array<const char*, 4> kSequenceJointNames = {"pan", "tilt", "vergence_left", "vergence_right"};

/// The header lines (first line of each file).
inline constexpr const char* kObjectsCsvHeader =
    "frame,t,camera,object,name,tx,ty,tz,qx,qy,qz,qw,x_min,y_min,x_max,y_max,visible_pixels,silhouette_pixels,"
    "visible_fraction";
inline constexpr const char* kLightsCsvHeader = "frame,t,light,kind,x,y,z,intensity";
inline constexpr const char* kCommandsCsvHeader = "frame,t,joint,mode,command,applied,position,velocity,encoder";
inline constexpr const char* kEventsCsvHeader = "frame,t,black,jump";

/// One row of objects.csv: an object seen by one camera in one frame.
struct ObjectRecord {
  long frame = 0;
  double t = 0;  ///< s
  std::string camera;
  int object = 0;  ///< index of the object in the scene
  std::string name;
  Eigen::Isometry3d world_T_object = Eigen::Isometry3d::Identity();
  double x_min = 0, y_min = 0, x_max = 0, y_max = 0;  ///< the box of its visible pixels (px)
  int visible_pixels = 0, silhouette_pixels = 0;
  double visible_fraction = 0;
};

/// One row of lights.csv: a light in one frame.
struct LightRecord {
  long frame = 0;
  double t = 0;
  int light = 0;
  LightKind kind = LightKind::Directional;
  Eigen::Vector3d vector = Eigen::Vector3d::Zero();  ///< direction towards the light, or its position (world)
  double intensity = 0;
};

/// One row of commands.csv: one joint of a driven frame (joint: index into
/// kSequenceJointNames; radians, rad/s).
struct CommandRecord {
  long frame = 0;
  double t = 0;
  int joint = 0;
  CommandMode mode = CommandMode::Position;
  double command = 0, applied = 0, position = 0, velocity = 0, encoder = 0;
};

/// One row of events.csv (scenes with kidnaps: one row per black or jump frame).
struct EventRecord {
  long frame = 0;
  double t = 0;
  bool black = false;
  bool jump = false;
};

/// @throws horopter::IoError (see the file comment).
[[nodiscard]] std::vector<ObjectRecord> read_objects_csv(const std::filesystem::path& path);
[[nodiscard]] std::vector<LightRecord> read_lights_csv(const std::filesystem::path& path);
[[nodiscard]] std::vector<CommandRecord> read_commands_csv(const std::filesystem::path& path);
[[nodiscard]] std::vector<EventRecord> read_events_csv(const std::filesystem::path& path);

}  // namespace horopter::camera
