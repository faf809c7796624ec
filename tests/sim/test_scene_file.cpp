// Scene files: the shipped ones parse; malformed ones give a horopter::Error
// that names the line (JSON syntax) or the key path (content).
#include <filesystem>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "horopter/sim.hpp"
#include "error_of.hpp"
#include "sim_test_scene.hpp"

using namespace horopter::sim;

namespace {

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto k = s.find(from);
  EXPECT_NE(k, std::string::npos) << from;
  if (k != std::string::npos) s.replace(k, from.size(), to);
  return s;
}

// The exception message and value() of a failing parse.
template <class E>
std::pair<std::string, std::string> error_of(const std::string& text) {
  const test_util::Thrown t = test_util::error_of<E>([&] { (void)parse_scene(text, "test.json", "."); });
  return {t.what, t.value};
}

}  // namespace

TEST(SimSceneFile, SmallSceneParses) {
  const SimulationSpec s = parse_scene(sim_test::small_scene(), "test.json", ".");
  EXPECT_EQ(s.seed, 5u);
  EXPECT_EQ(s.cameras.size(), 2u);
  EXPECT_EQ(s.frames, 11);  // 1 s at 10 fps, both ends
  EXPECT_EQ(s.scene.landmarks().size(), 1u);
  EXPECT_EQ(s.cameras[1].camera.cx(), 80.5);
  EXPECT_EQ(s.cameras[0].camera.cx(), 79.5);  // default (w - 1) / 2
  // fixation_distance 3 m -> symmetric vergence atan(B/2 / 3).
  EXPECT_NEAR(s.trajectory.keys()[1].joints.vergence_left, std::atan2(0.06, 3.0), 1e-15);
  EXPECT_NEAR(s.trajectory.keys()[1].joints.pan, 5 * std::numbers::pi / 180, 1e-15);
  // The seed option overrides the file.
  SceneFileOptions o;
  o.seed = 0;
  EXPECT_EQ(parse_scene(sim_test::small_scene(), "test.json", ".", o).seed, 0u);
}

TEST(SimSceneFile, ShippedScenesParse) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(HOROPTER_SIM_SCENES_DIR)) {
    if (e.path().extension() != ".json") continue;
    SceneFileOptions o;
    o.data_cache = "/nonexistent-cache";  // photo textures must fall back to procedural ones
    const SimulationSpec s = load_scene_file(e.path().string(), o);
    EXPECT_GE(s.frames, 100) << e.path();
    EXPECT_GT(s.scene.triangle_count(), 10u) << e.path();
    ++n;
  }
  EXPECT_GE(n, 4);
}

TEST(SimSceneFile, SyntaxErrorNamesTheLine) {
  // Drop the comma after the "seed" line (line 2): the error is on line 3.
  const std::string bad = replace(sim_test::small_scene(), "\"seed\": 5,", "\"seed\": 5");
  const auto [what, value] = error_of<horopter::IoError>(bad);
  EXPECT_NE(what.find("line 3"), std::string::npos) << what;
  EXPECT_NE(what.find("test.json"), std::string::npos) << what;
  EXPECT_EQ(value.rfind("line 3", 0), 0u) << value;
}

TEST(SimSceneFile, ContentErrorsNameTheKey) {
  const std::string s = sim_test::small_scene();
  struct Case {
    std::string from, to, key;
  };
  const Case cases[] = {
      {"\"size\": [0.5, 0.5, 0.6]", "\"sise\": [0.5, 0.5, 0.6]", "objects[2].sise"},
      {"\"size\": [0.5, 0.5, 0.6]", "\"size\": [0.5, 0.5]", "objects[2].size"},
      {"\"size\": [0.5, 0.5, 0.6]", "\"size\": [0.5, -0.5, 0.6]", "objects[2].size"},
      {"\"fx\": 131", "\"fx\": \"big\"", "cameras[1].fx"},
      {"{\"t\": 1,", "{\"t\": 0,", "trajectory.keyframes[1].t"},
      {"\"texture\": \"poster\"", "\"texture\": \"posterr\"", "objects[1].material.texture"},
      {"\"type\": \"box\"", "\"type\": \"boxx\"", "objects[2].type"},
      {"\"eye\": \"right\"", "\"eye\": \"middle\"", "cameras[1].eye"},
      {"\"walls\": {\"texture\": \"wall\", \"tile\": 1.0}", "\"walls\": {\"texture\": \"wall\", \"tile\": -1}",
       "objects[0].walls.tile"},
      {"\"noise_sigma\": 2.0", "\"noise_sigma\": -2.0", "sensor.noise_sigma"},
      {"\"fps\": 10", "\"fps\": 0", "trajectory.fps"},
      {"\"cx\": 80.5", "\"cx\": 80.5, \"skew\": \"x\"", "cameras[1].skew"},
  };
  for (const auto& c : cases) {
    const auto [what, value] = error_of<horopter::InvalidArgument>(replace(s, c.from, c.to));
    EXPECT_EQ(value, c.key) << what;
    EXPECT_NE(what.find("'" + c.key + "'"), std::string::npos) << what;
  }
  // Missing required key.
  const auto [what, value] = error_of<horopter::InvalidArgument>(replace(s, "\"name\": \"P\", ", ""));
  EXPECT_EQ(value, "objects[1].name") << what;
  EXPECT_NE(what.find("missing"), std::string::npos) << what;
}

// A camera's skew (Ude & Asfour's γ) is read; a skewed stereo pair renders but has no
// OpenCV calibration (the sequence writer's calib.yml refuses it with the camera module's message).
TEST(SimSceneFile, CameraSkew) {
  const std::string s = replace(sim_test::small_scene(), "\"cx\": 80.5", "\"cx\": 80.5, \"skew\": 1.5");
  const SimulationSpec spec = parse_scene(s, "test.json", ".");
  EXPECT_EQ(spec.cameras[1].camera.skew(), 1.5);
  EXPECT_EQ(spec.cameras[0].camera.skew(), 0.0);
  try {
    (void)stereo_calibration(spec, 0, 1);
    ADD_FAILURE() << "no exception";
  } catch (const horopter::InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("a camera with skew has no OpenCV form"), std::string::npos) << e.what();
  }
}

TEST(SimSceneFile, MissingImageWithoutFallbackIsAnError) {
  const std::string s = replace(sim_test::small_scene(), "\"wall\": {\"type\": \"noise\"}",
                                "\"wall\": {\"type\": \"image\", \"path\": \"no/such/file.png\"}");
  const auto [what, value] = error_of<horopter::InvalidArgument>(s);
  EXPECT_EQ(value, "textures.wall.path") << what;
  const std::string f = replace(sim_test::small_scene(), "\"wall\": {\"type\": \"noise\"}",
                                "\"wall\": {\"type\": \"image\", \"path\": \"no/such/file.png\", \"fallback\": {\"type\": \"noise\"}}");
  const SimulationSpec spec = parse_scene(f, "test.json", ".");
  ASSERT_EQ(spec.warnings.size(), 1u);
  EXPECT_NE(spec.warnings[0].find("fallback"), std::string::npos);
}

TEST(SimSceneFile, MissingFileIsIoError) {
  EXPECT_THROW((void)load_scene_file("/nonexistent/scene.json"), horopter::IoError);
}

// The pixel budget: width x height x supersampling^2 <= 2^26 a camera. A
// 16384 x 16384 camera at supersampling 4 used to pass and die allocating.
TEST(SimSceneFile, PixelBudgetNamesTheCameraKey) {
  const std::string big = replace(replace(sim_test::small_scene(), "\"width\": 160, \"height\": 120, \"fx\": 131",
                                          "\"width\": 16384, \"height\": 16384, \"fx\": 131"),
                                  "\"supersampling\": 1", "\"supersampling\": 4");
  const auto [what, value] = error_of<horopter::InvalidArgument>(big);
  EXPECT_EQ(value, "cameras[1].width") << what;
  EXPECT_NE(what.find("4294967296"), std::string::npos) << what;
  EXPECT_NE(what.find("budget of 2^26"), std::string::npos) << what;
  // 8192 x 8192 at supersampling 1 is the budget exactly, 2048 x 2048 at 4 too.
  EXPECT_NO_THROW((void)parse_scene(replace(sim_test::small_scene(), "\"width\": 160, \"height\": 120, \"fx\": 131",
                                            "\"width\": 8192, \"height\": 8192, \"fx\": 131"),
                                    "test.json", "."));
  EXPECT_NO_THROW((void)parse_scene(replace(replace(sim_test::small_scene(), "\"width\": 160, \"height\": 120, \"fx\": 131",
                                                    "\"width\": 2048, \"height\": 2048, \"fx\": 131"),
                                            "\"supersampling\": 1", "\"supersampling\": 4"),
                                    "test.json", "."));
}

// Found by fuzzing (fuzz/corpus/scene_json/bad_fps_1e12.json): fps 1e12 or a
// keyframe at t = 1e300 made duration x fps overflow the int frame count
// (undefined behaviour; 0 frames in practice). Now an error naming the key.
TEST(SimSceneFile, FrameCountBeyondTheLimitIsAnError) {
  const auto [what, value] =
      error_of<horopter::InvalidArgument>(replace(sim_test::small_scene(), "\"fps\": 10", "\"fps\": 1e12"));
  EXPECT_EQ(value, "trajectory") << what;
  EXPECT_NE(what.find("lasts more than 10000000 frames at its fps"), std::string::npos) << what;
  const auto far = error_of<horopter::InvalidArgument>(
      replace(sim_test::small_scene(), "{\"t\": 1, \"position\": [1, 0, 1.5]", "{\"t\": 1e300, \"position\": [1, 0, 1.5]"));
  EXPECT_EQ(far.second, "trajectory") << far.first;
  // With "frames" given the long default does not matter.
  EXPECT_EQ(parse_scene(replace(sim_test::small_scene(), "\"fps\": 10", "\"fps\": 1e12, \"frames\": 3"), "test.json", ".").frames,
            3);
}

// Found by fuzzing (fuzz/corpus/options_json/finding_number_overflow.json):
// a number beyond double is nlohmann's out_of_range, not a parse_error, and
// left every JSON reader (scene, options, --config) as an uncaught exception.
TEST(SimSceneFile, NumberBeyondDoubleIsAnIoError) {
  const auto [what, value] = error_of<horopter::IoError>(replace(sim_test::small_scene(), "\"fps\": 10", "\"fps\": 1e400"));
  EXPECT_NE(what.find(": malformed JSON: [json.exception.out_of_range.406] number overflow parsing '1e400'"), std::string::npos)
      << what;
}
