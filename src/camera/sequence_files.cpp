#include "horopter/camera/sequence_files.hpp"

#include "horopter/error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

namespace horopter::camera {

namespace fs = std::filesystem;

namespace {

// One non-empty line of a record file, split at commas; its accessors throw
// IoError naming the reader, the line number and the file.
struct Row {
  const char* function;
  const fs::path* path;
  long line = 0;
  std::string text;
  std::vector<std::string> fields;

  [[noreturn]] void fail(const std::string& what) const {
    throw IoError(std::string(function) + ": line " + std::to_string(line) + ": " + what, path->string(), text);
  }
  [[nodiscard]] const std::string& str(std::size_t k) const { return fields[k]; }
  [[nodiscard]] double number(std::size_t k) const {
    const std::string& s = fields[k];
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v)) fail("'" + s + "' is not a finite number");
    return v;
  }
  [[nodiscard]] long integer(std::size_t k) const {
    const double v = number(k);
    if (v != std::floor(v) || std::abs(v) > 1e15) fail("'" + fields[k] + "' is not an integer");
    return static_cast<long>(v);
  }
  /// An integer an int holds (object and light numbers, pixel counts).
  [[nodiscard]] int int32(std::size_t k) const {
    const long v = integer(k);
    if (v < std::numeric_limits<int>::lowest() || v > std::numeric_limits<int>::max())
      fail("'" + fields[k] + "' is out of the range of int");
    return static_cast<int>(v);
  }
  [[nodiscard]] bool flag(std::size_t k) const {
    if (fields[k] != "0" && fields[k] != "1") fail("'" + fields[k] + "' is not 0 or 1");
    return fields[k] == "1";
  }
};

// The one CSV row parser of the record files: the header line must be
// `header`; every non-empty line must have as many fields as the header and
// becomes one record through `parse(row)`.
template <class Record, class Parse>
std::vector<Record> read_rows(const fs::path& path, const char* function, const std::string& header, Parse parse) {
  std::ifstream in(path);
  if (!in) throw IoError(std::string(function) + ": cannot open the file", path.string());
  std::string line;
  if (!std::getline(in, line) || line != header)
    throw IoError(std::string(function) + ": the first line is not the header '" + header + "'", path.string(), line);
  const std::size_t n = static_cast<std::size_t>(std::count(header.begin(), header.end(), ',')) + 1;
  std::vector<Record> out;
  Row row{function, &path, 1, {}, {}};
  while (std::getline(in, line)) {
    ++row.line;
    if (line.empty()) continue;
    row.text = line;
    row.fields.clear();
    std::stringstream ss(line);
    std::string x;
    while (std::getline(ss, x, ',')) row.fields.push_back(x);
    if (line.back() == ',') row.fields.emplace_back();  // getline drops a trailing empty field
    if (row.fields.size() != n)
      row.fail(std::to_string(row.fields.size()) + " fields, not " + std::to_string(n) + " (a truncated line?)");
    out.push_back(parse(row));
  }
  return out;
}

}  // namespace

std::vector<ObjectRecord> read_objects_csv(const fs::path& path) {
  return read_rows<ObjectRecord>(path, "read_objects_csv", kObjectsCsvHeader, [](const Row& f) {
    ObjectRecord r;
    r.frame = f.integer(0);
    r.t = f.number(1);
    r.camera = f.str(2);
    r.object = f.int32(3);
    r.name = f.str(4);
    const Eigen::Quaterniond q(f.number(11), f.number(8), f.number(9), f.number(10));
    if (!(std::abs(q.norm() - 1) < 1e-6)) f.fail("the quaternion is not a unit quaternion");
    r.world_T_object.linear() = q.normalized().toRotationMatrix();
    r.world_T_object.translation() = Eigen::Vector3d(f.number(5), f.number(6), f.number(7));
    r.x_min = f.number(12);
    r.y_min = f.number(13);
    r.x_max = f.number(14);
    r.y_max = f.number(15);
    r.visible_pixels = f.int32(16);
    r.silhouette_pixels = f.int32(17);
    r.visible_fraction = f.number(18);
    return r;
  });
}

std::vector<LightRecord> read_lights_csv(const fs::path& path) {
  return read_rows<LightRecord>(path, "read_lights_csv", kLightsCsvHeader, [](const Row& f) {
    LightRecord r;
    r.frame = f.integer(0);
    r.t = f.number(1);
    r.light = f.int32(2);
    if (f.str(3) == "point") r.kind = LightKind::Point;
    else if (f.str(3) != "directional") f.fail("kind '" + f.str(3) + "' is not directional or point");
    r.vector = Eigen::Vector3d(f.number(4), f.number(5), f.number(6));
    r.intensity = f.number(7);
    return r;
  });
}

std::vector<CommandRecord> read_commands_csv(const fs::path& path) {
  return read_rows<CommandRecord>(path, "read_commands_csv", kCommandsCsvHeader, [](const Row& f) {
    CommandRecord r;
    r.frame = f.integer(0);
    r.t = f.number(1);
    r.joint = -1;
    for (std::size_t j = 0; j < kSequenceJointNames.size(); ++j)
      if (f.str(2) == kSequenceJointNames[j]) r.joint = static_cast<int>(j);
    if (r.joint < 0) f.fail("unknown joint '" + f.str(2) + "'");
    if (f.str(3) == "velocity") r.mode = CommandMode::Velocity;
    else if (f.str(3) != "position") f.fail("mode '" + f.str(3) + "' is not position or velocity");
    r.command = f.number(4);
    r.applied = f.number(5);
    r.position = f.number(6);
    r.velocity = f.number(7);
    r.encoder = f.number(8);
    return r;
  });
}

std::vector<EventRecord> read_events_csv(const fs::path& path) {
  return read_rows<EventRecord>(path, "read_events_csv", kEventsCsvHeader, [](const Row& f) {
    EventRecord r;
    r.frame = f.integer(0);
    r.t = f.number(1);
    r.black = f.flag(2);
    r.jump = f.flag(3);
    return r;
  });
}

}  // namespace horopter::camera
