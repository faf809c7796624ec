// The demo's scene document (demo_scene.json, compiled in): one world
// ("world": textures, objects, lighting, sensor, render, seed) and three
// set-ups on it, each completed to an ordinary scene file (docs/sim.md) and
// read by horopter::sim::parse_scene:
//   "tour"        head, cameras, trajectory: the SLAM sequence;
//   "gaze"        head, cameras (wide + narrow per eye), stereo_pair,
//                 actuators, trajectory, and "target" (the object to centre);
//   "recognition" objects (names of world objects), camera, radius, window
//                 [w, h], train / test {elevation_deg (one or a list),
//                 azimuth_deg[]}: per
//                 object a scene whose one camera circles the object (frame k
//                 at azimuth k, looking at the object's middle).
#include "demo_internal.hpp"
#include "demo_scene_text.hpp"

#include <cmath>
#include <functional>
#include <numbers>

#include "horopter/detail/json.hpp"
#include "horopter/error.hpp"

namespace horopter::demo {

namespace {

using Json = nlohmann::json;

const Json& member(const Json& j, const char* key, const std::string& where) {
  const std::string path = where.empty() ? std::string(key) : where + "." + key;
  if (!j.is_object() || !j.contains(key)) throw InvalidArgument("demo scene: key '" + path + "' missing", {}, path);
  return j.at(key);
}

/// The scene file of one set-up: the world's keys, then the set-up's (less `skip`).
std::string scene_text(const Json& world, const Json& setup, const std::string& description,
                       const std::vector<std::string>& skip = {}) {
  Json s = world;
  for (auto it = setup.begin(); it != setup.end(); ++it)
    if (std::find(skip.begin(), skip.end(), it.key()) == skip.end()) s[it.key()] = it.value();
  s["description"] = description;
  return s.dump();
}

sim::SimulationSpec parse(const std::string& text, const std::string& name) {
  sim::SimulationSpec spec = sim::parse_scene(text, name, ".");
  if (!spec.warnings.empty()) throw InvalidArgument("demo scene: " + spec.warnings.front(), name);
  return spec;
}

/// The middle of world object `name`: its first motion keyframe's position
/// (the named objects of the world are placed by a still "motion"), lifted
/// by half the height for a cylinder (whose origin is its base).
Eigen::Vector3d object_centre(const Json& world, const std::string& name) {
  for (const Json& o : member(world, "objects", "world")) {
    if (!o.contains("name") || o.at("name").get<std::string>() != name) continue;
    const Json& p = o.at("motion").at("keyframes").at(0).at("position");
    Eigen::Vector3d c(p.at(0).get<double>(), p.at(1).get<double>(), p.at(2).get<double>());
    if (o.at("type").get<std::string>() == "cylinder") c.z() += 0.5 * o.at("height").get<double>();
    return c;
  }
  throw InvalidArgument("demo scene: recognition.objects names no world object with a motion", {}, name);
}

/// Camera circling `centre` at `radius`: one keyframe per elevation and
/// azimuth (degrees; azimuth from +x toward +y; elevation one number or a
/// list), the head turned to look at the centre (yaw = azimuth + 180, tilt =
/// -elevation).
Json orbit(const Eigen::Vector3d& centre, double radius, const Json& elevations, const Json& azimuths) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  Json kf = Json::array();
  int k = 0;
  const Json els = elevations.is_array() ? elevations : Json::array({elevations});
  for (const Json& e : els)
  for (const Json& a : azimuths) {
    const double elevation_deg = e.get<double>();
    const double az = a.get<double>() * kDeg, el = elevation_deg * kDeg;
    const Eigen::Vector3d p = centre + radius * Eigen::Vector3d(std::cos(az) * std::cos(el),
                                                                std::sin(az) * std::cos(el), std::sin(el));
    kf.push_back({{"t", k++}, {"position", {p.x(), p.y(), p.z()}}, {"yaw_deg", a.get<double>() + 180.0},
                  {"pan_deg", 0}, {"tilt_deg", -elevation_deg}, {"vergence_deg", 0}});
  }
  return {{"fps", 1}, {"interpolation", "linear"}, {"frames", k}, {"keyframes", kf}};
}

}  // namespace

const char* embedded_scene_text() { return kDemoSceneText; }

DemoScene load_demo_scene(const std::string& text, const std::string& name) {
  const Json doc = detail::parse_json(text, "demo scene", name);
  DemoScene s;
  s.text_hash = std::hash<std::string>{}(text);
  s.description = member(doc, "description", "").get<std::string>();
  const Json& world = member(doc, "world", "");
  s.tour = parse(scene_text(world, member(doc, "tour", ""), "the demo's tour"), name + " (tour)");
  const Json& gaze = member(doc, "gaze", "");
  s.gaze_target = member(gaze, "target", "gaze").get<std::string>();
  s.gaze = parse(scene_text(world, gaze, "the demo's gaze set-up", {"target"}), name + " (gaze)");
  const Json& rec = member(doc, "recognition", "");
  const Json& win = member(rec, "window", "recognition");
  s.window_width = win.at(0).get<int>();
  s.window_height = win.at(1).get<int>();
  const double radius = member(rec, "radius", "recognition").get<double>();
  const Json& camera = member(rec, "camera", "recognition");
  const Json& train = member(rec, "train", "recognition");
  const Json& test = member(rec, "test", "recognition");
  for (const Json& o : member(rec, "objects", "recognition")) {
    TableObject t;
    t.name = o.get<std::string>();
    t.centre = object_centre(world, t.name);
    s.objects.push_back(t);
    for (const bool training : {true, false}) {
      const Json& set = training ? train : test;
      Json setup;
      setup["head"] = {{"baseline", 0.002}};  // the left eye 1 mm off the head's centre, which looks at the object
      Json right = camera;  // the scene's stereo pair; only the left camera is rendered
      right["name"] = camera.at("name").get<std::string>() + "_right";
      right["eye"] = "right";
      setup["cameras"] = Json::array({camera, right});
      setup["trajectory"] = orbit(t.centre, radius, set.at("elevation_deg"), set.at("azimuth_deg"));
      const std::string what = (training ? "training" : "test") + std::string(" views of ") + t.name;
      (training ? s.train_views : s.test_views).push_back(parse(scene_text(world, setup, what), name + " (" + what + ")"));
    }
  }
  if (s.objects.size() < 2) throw InvalidArgument("demo scene: recognition needs at least two objects", name);
  return s;
}

}  // namespace horopter::demo
