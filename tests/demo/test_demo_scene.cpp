// The demo's scene document (apps/demo/demo_scene.cpp): the embedded scene's
// set-ups as the simulator reads them, the recognition cameras aimed at their
// objects (checked by projecting each object's centre with the simulator's
// own truth), and bad documents refused with the key named.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "demo_internal.hpp"
#include "horopter/error.hpp"

namespace {

using horopter::demo::DemoScene;
using horopter::demo::load_demo_scene;

const DemoScene& embedded() {
  static const DemoScene s = load_demo_scene(horopter::demo::embedded_scene_text(), "embedded");
  return s;
}

TEST(DemoScene, EmbeddedSetUpsAreTheDocumented) {
  const DemoScene& s = embedded();
  EXPECT_EQ(s.tour.frames, 561);  // 30 s less the kidnap's 2 s jump, at 20 fps
  EXPECT_DOUBLE_EQ(s.tour.fps, 20);
  // the kidnap on the last leg (out, back, out again): 6 black frames from frame 520 (t 26 s), the head carried
  // 2 s on along its path (to x 5.0 m, the body turned 12 deg)
  ASSERT_EQ(s.tour.kidnaps.size(), 1u);
  EXPECT_EQ(s.tour.kidnaps[0].frame, 520);
  EXPECT_EQ(s.tour.kidnaps[0].black_frames, 6);
  EXPECT_DOUBLE_EQ(s.tour.kidnaps[0].skip, 2.0);
  // four posters: L1, L3 on the side walls, L5 and T1 side by side on the end wall (x 10.59, facing -x)
  const auto& posters = s.tour.scene.landmarks();
  ASSERT_EQ(posters.size(), 4u);
  for (const auto& p : posters) {
    const Eigen::Vector3d c = 0.25 * (p.corners[0] + p.corners[1] + p.corners[2] + p.corners[3]);
    if (p.name == "L5" || p.name == "T1") {
      EXPECT_NEAR(c.x(), 10.59, 1e-9) << p.name;
    }
    if (p.name == "L5") {
      EXPECT_NEAR((c - Eigen::Vector3d(10.59, 0.45, 1.45)).norm(), 0, 1e-9);
    }
    if (p.name == "L1" || p.name == "L3") {
      EXPECT_NEAR(std::abs(c.y()), 1.09, 1e-9) << p.name;
    }
  }
  ASSERT_EQ(s.tour.cameras.size(), 2u);
  EXPECT_EQ(s.tour.cameras[0].camera.width(), 640);
  EXPECT_EQ(s.gaze.frames, 51);  // 2.5 s at 20 fps
  ASSERT_EQ(s.gaze.cameras.size(), 4u);  // wide and narrow per eye
  EXPECT_EQ(s.gaze_target, "ball");
  ASSERT_EQ(s.objects.size(), 4u);
  EXPECT_EQ(s.objects[0].name, "ball");
  // the ball's centre as placed in the scene file; the cup's is its base + half its 0.1 m height
  EXPECT_NEAR((s.objects[0].centre - Eigen::Vector3d(9.45, -0.05, 0.76)).norm(), 0, 1e-12);
  EXPECT_NEAR((s.objects[1].centre - Eigen::Vector3d(9.55, 0.35, 0.75)).norm(), 0, 1e-12);
  ASSERT_EQ(s.train_views.size(), 4u);
  ASSERT_EQ(s.test_views.size(), 4u);
  EXPECT_EQ(s.train_views[0].frames, 14);  // 2 elevations x 7 azimuths
  EXPECT_EQ(s.test_views[0].frames, 12);
  EXPECT_EQ(s.window_width, 80);
  EXPECT_EQ(s.window_height, 60);
  // the same text, the same hash (the cache key); another text, another one
  EXPECT_EQ(load_demo_scene(horopter::demo::embedded_scene_text(), "again").text_hash, s.text_hash);
}

// Each recognition view looks at its object: the object's centre projects
// within 3 px of the principal point (the left eye is 1 mm off the head's
// centre: 0.8 px at 0.5 m), at 0.5 m from the camera.
TEST(DemoScene, RecognitionCamerasLookAtTheirObjects) {
  const DemoScene& s = embedded();
  for (const bool training : {true, false}) {
    const auto& specs = training ? s.train_views : s.test_views;
    for (std::size_t k = 0; k < specs.size(); ++k) {
      horopter::sim::Simulator sim(specs[k]);
      const auto& cam = specs[k].cameras[0].camera;
      for (long f = 0; f < specs[k].frames; ++f) {
        const horopter::sim::FrameTruth t = sim.truth(f);
        const Eigen::Isometry3d world_T_cam = t.world_T_head * t.head_T_cam[0];
        const Eigen::Vector3d X = world_T_cam.inverse() * s.objects[k].centre;
        ASSERT_GT(X.z(), 0) << k << ' ' << f;
        EXPECT_NEAR(X.norm(), 0.5, 0.002) << k << ' ' << f;
        const Eigen::Vector2d uv = cam.project(X);
        EXPECT_NEAR(uv.x(), cam.cx(), 3.0) << s.objects[k].name << " frame " << f << (training ? " train" : " test");
        EXPECT_NEAR(uv.y(), cam.cy(), 3.0) << s.objects[k].name << " frame " << f << (training ? " train" : " test");
      }
    }
  }
}

TEST(DemoScene, BadDocumentsNameTheProblem) {
  EXPECT_THROW((void)load_demo_scene("{\"world\": [}", "bad"), horopter::IoError);
  try {
    (void)load_demo_scene("{\"description\": \"x\", \"world\": {}}", "bad");
    FAIL() << "a document without set-ups was accepted";
  } catch (const horopter::InvalidArgument& e) {
    EXPECT_EQ(e.value(), "tour");
  }
  // a recognition object that is not in the world
  std::string text = horopter::demo::embedded_scene_text();
  const auto at = text.find("\"objects\": [\n   \"ball\"");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, std::string("\"objects\": [\n   \"ball\"").size(), "\"objects\": [\n   \"lamp\"");
  try {
    (void)load_demo_scene(text, "bad");
    FAIL() << "an unknown recognition object was accepted";
  } catch (const horopter::InvalidArgument& e) {
    EXPECT_EQ(e.value(), "lamp");
  }
}

}  // namespace
