// Kidnap events (black frames, a jump along the tour) and the recognition
// set (ten objects, each turned by a teacher in front of its own camera).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "horopter/sim.hpp"
#include "error_of.hpp"

using namespace horopter::sim;

namespace {

// A straight walk at 1 m/s (x = t) for 4 s at 10 fps, with `kidnaps` as the
// trajectory's kidnaps entry (JSON) when not empty.
std::string walk_scene(const std::string& kidnaps) {
  return R"({
  "seed": 3,
  "sensor": {"noise_sigma": 2.0},
  "cameras": [
    {"name": "left", "eye": "left", "width": 96, "height": 72, "fx": 80},
    {"name": "right", "eye": "right", "width": 96, "height": 72, "fx": 80}
  ],
  "textures": {"wall": {"type": "noise"}, "poster": {"type": "blocks"}},
  "objects": [
    {"type": "room", "min": [-1, -1.5, 0], "max": [12, 1.5, 2.5], "walls": {"texture": "wall", "tile": 1.0}},
    {"type": "poster", "name": "P", "center": [11.99, 0, 1.5], "facing": [-1, 0, 0], "material": {"texture": "poster"}},
    {"type": "sphere", "name": "ball", "center": [6, 0.7, 1.2], "radius": 0.3, "motion": {"type": "fixed"}}
  ],
  "trajectory": {
    "fps": 10, "interpolation": "linear",
    "keyframes": [{"t": 0, "position": [0, 0, 1.5]}, {"t": 4, "position": [4, 0, 1.5]}])" +
         (kidnaps.empty() ? std::string() : ",\n    \"kidnaps\": " + kidnaps) + "\n  }\n}\n";
}

}  // namespace

// Black frames are black in every view and seen as such in the truth; the
// jump runs the clock (and so the head) skip seconds ahead from its frame on.
TEST(SimKidnap, BlackFramesAndJumpAreInTheTruth) {
  const SimulationSpec spec = parse_scene(
      walk_scene(R"([{"frame": 5, "black_frames": 3}, {"frame": 12, "black_frames": 2, "skip_s": 1.5}])"), "k.json", ".");
  ASSERT_EQ(spec.kidnaps.size(), 2u);
  EXPECT_EQ(spec.frames, 26);  // (4 s - 1.5 s skipped) * 10 fps + 1
  Simulator sim(spec);
  for (long i = 0; i < spec.frames; ++i) {
    const FrameTruth t = sim.truth(i);
    const bool black = (i >= 5 && i < 8) || (i >= 12 && i < 14);
    EXPECT_EQ(t.black, black) << i;
    EXPECT_EQ(t.jumped, i == 12) << i;
    const double expect_t = 0.1 * static_cast<double>(i) + (i >= 12 ? 1.5 : 0.0);
    EXPECT_NEAR(t.t, expect_t, 1e-12) << i;
    EXPECT_NEAR(t.world_T_head.translation().x(), expect_t, 1e-9) << i;  // x = t on this walk
  }
  // The head jumps 1.6 m between frames 11 and 12 (0.1 m per frame elsewhere).
  EXPECT_NEAR(sim.truth(12).world_T_head.translation().x() - sim.truth(11).world_T_head.translation().x(), 1.6, 1e-9);
  for (const long i : {4L, 5L, 7L, 8L, 13L, 14L}) {
    const Frame f = sim.render(i);
    const bool black = f.truth.black;
    for (const View& v : f.views) {
      EXPECT_EQ(cv::countNonZero(v.image.reshape(1)) == 0, black) << i;  // noise on, so a rendered frame is never 0
      EXPECT_EQ(cv::countNonZero(v.depth) == 0, black) << i;
      EXPECT_EQ(cv::countNonZero(v.ids) == 0, black) << i;
    }
    EXPECT_EQ(f.landmarks.empty(), black) << i;
    for (const ObjectView& o : f.object_views) EXPECT_EQ(o.visible_pixels == 0, black) << i;
  }
}

TEST(SimKidnap, EventsFileListsBlackAndJumpFrames) {
  const SimulationSpec spec =
      parse_scene(walk_scene(R"([{"frame": 2, "black_frames": 2}, {"frame": 6, "skip_s": 1}])"), "k.json", ".");
  const auto dir = std::filesystem::temp_directory_path() / "horopter_sim_events";
  std::filesystem::remove_all(dir);
  {
    Simulator sim(spec);
    SequenceWriter w(dir.string(), spec, {DepthFormat::None});
    for (long i = 0; i < 8; ++i) w.write(sim.render(i));
    w.finish();
  }
  const auto ev = read_events_csv((dir / "events.csv").string());
  ASSERT_EQ(ev.size(), 3u);
  EXPECT_EQ(ev[0].frame, 2);
  EXPECT_TRUE(ev[0].black && !ev[0].jump);
  EXPECT_EQ(ev[1].frame, 3);
  EXPECT_TRUE(ev[1].black && !ev[1].jump);
  EXPECT_EQ(ev[2].frame, 6);
  EXPECT_TRUE(!ev[2].black && ev[2].jump);
  EXPECT_NEAR(ev[2].t, 1.6, 1e-6);
  std::filesystem::remove_all(dir);
  // No kidnaps, no events.csv.
  {
    const SimulationSpec plain = parse_scene(walk_scene(""), "k.json", ".");
    Simulator sim(plain);
    SequenceWriter w(dir.string(), plain, {DepthFormat::None});
    w.write(sim.render(0));
    w.finish();
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "events.csv"));
  std::filesystem::remove_all(dir);
  const auto bad = dir.string() + "_bad.csv";
  {
    std::FILE* f = std::fopen(bad.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs("frame,t,black,jump\n3,0.3,2,0\n", f);
    std::fclose(f);
  }
  const test_util::Thrown t = test_util::error_of<horopter::IoError>([&] { (void)read_events_csv(bad); });
  EXPECT_NE(t.what.find("line 2"), std::string::npos) << t.what;
  std::filesystem::remove(bad);
}

TEST(SimKidnap, MalformedKidnapEntriesNameTheKey) {
  struct Case {
    std::string kidnaps, key;
  };
  const Case cases[] = {
      {R"({"frame": 2})", "trajectory.kidnaps"},
      {R"([{"black_frames": 2}])", "trajectory.kidnaps[0].frame"},
      {R"([{"frame": -1, "black_frames": 2}])", "trajectory.kidnaps[0].frame"},
      {R"([{"frame": 2.5, "black_frames": 2}])", "trajectory.kidnaps[0].frame"},
      {R"([{"frame": 2, "black_frames": -2}])", "trajectory.kidnaps[0].black_frames"},
      {R"([{"frame": 2, "skip_s": -1}])", "trajectory.kidnaps[0].skip_s"},
      {R"([{"frame": 2}])", "trajectory.kidnaps[0]"},
      {R"([{"frame": 0, "skip_s": 1}])", "trajectory.kidnaps[0].frame"},
      {R"([{"frame": 2, "black_frames": 1, "teleport": 1}])", "trajectory.kidnaps[0].teleport"},
      {R"([{"frame": 5, "black_frames": 3}, {"frame": 7, "black_frames": 1}])", "trajectory.kidnaps[1].frame"},
      {R"([{"frame": 500, "black_frames": 3}])", "trajectory.kidnaps[0].frame"},
      {R"([{"frame": 2, "skip_s": 10}])", "trajectory.kidnaps"},
  };
  for (const auto& c : cases) {
    const test_util::Thrown t =
        test_util::error_of<horopter::InvalidArgument>([&] { (void)parse_scene(walk_scene(c.kidnaps), "k.json", "."); });
    EXPECT_EQ(t.value, c.key) << c.kidnaps << ": " << t.what;
    EXPECT_NE(t.what.find("'" + c.key + "'"), std::string::npos) << t.what;
  }
}

// The recognition set: ten objects in two sequences (training 208 views at
// 4 frames/s, test 487 at 10 frames/s); camera k sees object k and no other.
// Renders 3 frames of each sequence (11 cameras of 320 x 240 each).
TEST(SimRecognition, EveryObjectIsSeenAloneByItsCamera) {
  const std::string cache = HOROPTER_DATA_CACHE;
  if (!std::filesystem::exists(cache + "/sim/meshes/cow.off"))
    GTEST_SKIP() << "the CGAL meshes are missing: run scripts/fetch-data.sh";
  SceneFileOptions opt;
  opt.data_cache = cache;
  struct Seq {
    const char* file;
    int frames;
    double fps;
  };
  std::vector<std::vector<cv::Mat>> mid_pose(2);
  for (const Seq& q : {Seq{"recognition_train.json", 208, 4}, Seq{"recognition_test.json", 487, 10}}) {
    SCOPED_TRACE(q.file);
    const SimulationSpec spec = load_scene_file(std::string(HOROPTER_SIM_SCENES_DIR) + "/" + q.file, opt);
    EXPECT_TRUE(spec.warnings.empty()) << spec.warnings.front();
    ASSERT_EQ(spec.scene.objects().size(), 10u);
    EXPECT_EQ(spec.frames, q.frames);
    EXPECT_EQ(spec.fps, q.fps);
    Simulator sim(spec);
    const int n_obj = 10;
    for (const long i : {0L, static_cast<long>(q.frames / 2), static_cast<long>(q.frames - 1)}) {
      const Frame f = sim.render(i);
      // camera of object k: the camera named as the object (camera 1 is object 0's right-eye view)
      for (int k = 0; k < n_obj; ++k) {
        const std::string& name = spec.scene.objects()[static_cast<std::size_t>(k)].name;
        int cam = -1;
        for (int c = 0; c < static_cast<int>(spec.cameras.size()); ++c)
          if (spec.cameras[static_cast<std::size_t>(c)].name == name) cam = c;
        ASSERT_GE(cam, 0) << name;
        const View& v = f.views[static_cast<std::size_t>(cam)];
        const ObjectView& ov = f.object_views[static_cast<std::size_t>(cam * n_obj + k)];
        ASSERT_EQ(ov.object, k);
        // its own object: many pixels, whole (teacher in the view: nothing occludes or truncates it)
        EXPECT_GT(ov.visible_pixels, 1500) << name << " frame " << i;
        EXPECT_NEAR(ov.visible_fraction, 1.0, 1e-9) << name << " frame " << i;
        EXPECT_GT(ov.x_min, 0) << name;
        EXPECT_LT(ov.x_max, v.image.cols - 1) << name;
        EXPECT_GT(ov.y_min, 0) << name;
        EXPECT_LT(ov.y_max, v.image.rows - 1) << name;
        // no other object in its camera: the mask is the object's alone
        std::set<int> ids;
        for (int y = 0; y < v.ids.rows; ++y)
          for (int x = 0; x < v.ids.cols; ++x) ids.insert(v.ids.at<unsigned char>(y, x));
        EXPECT_EQ(ids, (std::set<int>{kBackgroundId, object_id(k)})) << name;
        if (i == q.frames / 2) mid_pose[q.fps == 4 ? 0 : 1].push_back(object_mask(v, k));
      }
    }
  }
  // The three same-shape pairs differ in texture: the mean colour inside the
  // masks differs; training and test differ in their walks: different masks
  // in the middle of the sequences.
  const Seq train{"recognition_train.json", 208, 4};
  const SimulationSpec spec = load_scene_file(std::string(HOROPTER_SIM_SCENES_DIR) + "/" + train.file, opt);
  Simulator sim(spec);
  const Frame f = sim.render(0);
  auto mean_in_mask = [&](int k) {
    const std::string& name = spec.scene.objects()[static_cast<std::size_t>(k)].name;
    for (int c = 0; c < static_cast<int>(spec.cameras.size()); ++c)
      if (spec.cameras[static_cast<std::size_t>(c)].name == name)
        return cv::mean(f.views[static_cast<std::size_t>(c)].image, object_mask(f.views[static_cast<std::size_t>(c)], k));
    return cv::Scalar();
  };
  for (const auto& [a, b] : {std::pair{4, 5}, std::pair{6, 7}, std::pair{8, 9}}) {
    const cv::Scalar ma = mean_in_mask(a), mb = mean_in_mask(b);
    const double d = std::abs(ma[0] - mb[0]) + std::abs(ma[1] - mb[1]) + std::abs(ma[2] - mb[2]);
    EXPECT_GT(d, 20) << spec.scene.objects()[static_cast<std::size_t>(a)].name << " vs "
                     << spec.scene.objects()[static_cast<std::size_t>(b)].name;
  }
  ASSERT_EQ(mid_pose[0].size(), 10u);
  ASSERT_EQ(mid_pose[1].size(), 10u);
  for (std::size_t k = 0; k < 10; ++k) {
    const double inter = cv::countNonZero(mid_pose[0][k] & mid_pose[1][k]);
    const double uni = cv::countNonZero(mid_pose[0][k] | mid_pose[1][k]);
    std::printf("object %zu: mask IoU training/test (middle frames) %.3f\n", k, inter / uni);
    EXPECT_LT(inter / uni, 0.9) << "object " << k << ": training and test views alike";
  }
}

// The silhouette shortcut (skip the alone pass of an object that nothing
// occludes) gives the same counts as drawing every object alone, in the
// shipped scenes with moving objects (distortion, several objects on a
// table, a teacher-turned toy) and with 2x2 supersampling.
TEST(SimObjects, SilhouetteShortcutMatchesTheAlonePass) {
  SceneFileOptions opt;
  opt.data_cache = HOROPTER_DATA_CACHE;
  for (const char* file : {"table_cup.json", "foveation_moving_object.json"})
    for (const int ss : {1, 2}) {
      SCOPED_TRACE(std::string(file) + " supersampling " + std::to_string(ss));
      SimulationSpec a = load_scene_file(std::string(HOROPTER_SIM_SCENES_DIR) + "/" + file, opt);
      a.render.supersampling = ss;
      SimulationSpec b = a;
      b.render.silhouette_shortcut = false;
      Simulator fast(a), slow(b);
      int compared = 0, occluded = 0;
      for (long i = 0; i < a.frames; i += a.frames / 5) {
        const FrameTruth t = fast.truth(i);
        for (int c = 0; c < 2; ++c) {
          const View va = fast.render_camera(t, c), vb = slow.render_camera(t, c);
          ASSERT_EQ(va.silhouette_pixels.size(), vb.silhouette_pixels.size());
          for (std::size_t k = 0; k < va.silhouette_pixels.size(); ++k) {
            EXPECT_EQ(va.silhouette_pixels[k], vb.silhouette_pixels[k]) << "frame " << i << " camera " << c << " object " << k;
            ++compared;
            const int visible = cv::countNonZero(object_mask(vb, static_cast<int>(k)));
            occluded += visible < vb.silhouette_pixels[k] ? 1 : 0;
          }
        }
      }
      EXPECT_GT(compared, 10);
      std::printf("%s ss %d: %d silhouettes compared, %d of them occluded\n", file, ss, compared, occluded);
    }
}

// A mesh with "fit": its bounding box centred on the object's frame, the
// largest side scaled to `fit` metres; with "scale" as well it is an error.
TEST(SimSceneFile, MeshFitCentresAndScales) {
  const auto off = std::filesystem::temp_directory_path() / "horopter_fit.off";
  {
    std::FILE* f = std::fopen(off.string().c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs("OFF\n4 4 0\n10 20 30\n14 20 30\n10 22 30\n10 20 31\n3 0 1 2\n3 0 1 3\n3 0 2 3\n3 1 2 3\n", f);
    std::fclose(f);
  }
  auto scene = [&](const std::string& keys) {
    return R"({"cameras": [{"name": "l", "eye": "left"}, {"name": "r", "eye": "right"}],
      "objects": [{"type": "mesh", "name": "m", "path": ")" + off.string() + R"(", )" + keys +
           R"(, "motion": {"type": "fixed"}}],
      "trajectory": {"keyframes": [{"t": 0}]}})";
  };
  const SimulationSpec s = parse_scene(scene(R"("fit": 0.5)"), "f.json", ".");
  ASSERT_EQ(s.scene.objects().size(), 1u);
  const Eigen::AlignedBox3d& b = s.scene.objects()[0].bounds;
  EXPECT_NEAR(b.min().x(), -0.25, 1e-6);  // x side 4 -> 0.5
  EXPECT_NEAR(b.max().x(), 0.25, 1e-6);
  EXPECT_NEAR(b.min().y(), -0.125, 1e-6);  // y side 2 -> 0.25
  EXPECT_NEAR(b.max().y(), 0.125, 1e-6);
  EXPECT_NEAR(b.min().z(), -0.0625, 1e-6);  // z side 1 -> 0.125
  EXPECT_NEAR(b.max().z(), 0.0625, 1e-6);
  for (const auto& [keys, key] : {std::pair{std::string(R"("fit": 0.5, "scale": 2)"), std::string("objects[0].fit")},
                                  std::pair{std::string(R"("fit": 0)"), std::string("objects[0].fit")}}) {
    const test_util::Thrown t =
        test_util::error_of<horopter::InvalidArgument>([&] { (void)parse_scene(scene(keys), "f.json", "."); });
    EXPECT_EQ(t.value, key) << t.what;
  }
  std::filesystem::remove(off);
}
