// The long tour (examples/sim/scenes/long_tour.json) rendered in memory:
// posters seen on the way out and on the way back, the two that share a
// texture look alike, the kidnap events are in the frame truth.
// Integration label. To stay cheap the tour is rendered at 320 x 240 (the
// scene's 640 x 480 cameras with A scaled by 1/2, same distortion), only the
// left camera and every 4th frame, plus the frames around the kidnap events; the poster
// appearance check re-renders 7 frames at the scene's full resolution.
#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "horopter/sim.hpp"

using namespace horopter::sim;

namespace {

SimulationSpec tour() {
  SceneFileOptions opt;
  opt.data_cache = HOROPTER_DATA_CACHE;
  return load_scene_file(std::string(HOROPTER_SIM_SCENES_DIR) + "/long_tour.json", opt);
}

// The poster's texture seen in a view, warped to 48 x 48 grey (the
// homography of its projected corners; the distortion is left in).
cv::Mat poster_patch(const SimulationSpec& spec, const FrameTruth& t, const View& v, const Landmark& l, int camera) {
  const PinholeCamera& cam = spec.cameras[static_cast<std::size_t>(camera)].camera;
  const Eigen::Isometry3d cam_T_world =
      (t.world_T_head * t.head_T_cam[static_cast<std::size_t>(camera)]).inverse(Eigen::Isometry);
  std::vector<cv::Point2f> img, ref{{0, 0}, {47, 0}, {47, 47}, {0, 47}};
  for (const auto& c : l.corners) {
    const Eigen::Vector2d p = cam.project(cam_T_world * c);
    img.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()));
  }
  cv::Mat grey, out;
  cv::cvtColor(v.image, grey, cv::COLOR_BGR2GRAY);
  cv::warpPerspective(grey, out, cv::getPerspectiveTransform(img, ref), cv::Size(48, 48));
  out.convertTo(out, CV_32F);
  return out;
}

double zncc(const cv::Mat& a, const cv::Mat& b) {
  cv::Scalar ma, sa, mb, sb;
  cv::meanStdDev(a, ma, sa);
  cv::meanStdDev(b, mb, sb);
  const double num = cv::mean((a - ma[0]).mul(b - mb[0]))[0];
  return num / (sa[0] * sb[0]);  // NaN for a flat patch: fails every comparison below
}

}  // namespace

TEST(SimTour, PostersOnBothPassesAndKidnapsInTheTruth) {
  const SimulationSpec full = tour();
  EXPECT_TRUE(full.warnings.empty()) << full.warnings.front();
  ASSERT_GE(full.frames, 2500);
  ASSERT_EQ(full.kidnaps.size(), 2u);
  SimulationSpec spec = full;
  for (auto& c : spec.cameras) {
    const PinholeCamera& a = c.camera;
    auto p = a.parameters();  // fx fy cx cy γ k1 k2 p1 p2 k3
    p[0] /= 2;
    p[1] /= 2;
    p[2] = (p[2] + 0.5) / 2 - 0.5;
    p[3] = (p[3] + 0.5) / 2 - 0.5;
    p[4] /= 2;
    c.camera = PinholeCamera::from_parameters(a.width() / 2, a.height() / 2, p);
  }
  Simulator sim(spec);
  // Out: up to the turn at the end of corridor B (t < 76 s); back: after it (t > 84 s).
  std::map<std::string, int> out, back;
  std::map<std::string, std::pair<double, long>> best;  // largest box of each seen poster (left camera)
  std::map<std::string, double> maxfrac;
  std::vector<long> frames;
  for (long i = 0; i < spec.frames; i += 4) frames.push_back(i);
  for (const Kidnap& k : spec.kidnaps)
    for (long i = k.frame - 2; i < k.frame + k.black_frames + 2; ++i) frames.push_back(i);
  std::sort(frames.begin(), frames.end());
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  long rendered = 0;
  for (const long i : frames) {
    Frame f;  // the left camera only
    f.truth = sim.truth(i);
    f.views.push_back(sim.render_camera(f.truth, 0));
    f.landmarks = sim.landmark_boxes(f.truth, f.views);
    ++rendered;
    const bool black = (i >= 1560 && i < 1580) || (i >= 2340 && i < 2355);
    ASSERT_EQ(f.truth.black, black) << i;
    ASSERT_EQ(f.truth.jumped, i == 2340) << i;
    if (black) {
      EXPECT_EQ(cv::countNonZero(f.views[0].image.reshape(1)), 0) << i;
      EXPECT_TRUE(f.landmarks.empty()) << i;
    }
    for (const LandmarkBox& b : f.landmarks) {
      if (b.camera == 0) maxfrac[b.name] = std::max(maxfrac[b.name], b.visible_fraction);
      // Seen: at least half of its 12 x 12 grid in the image and confirmed
      // unoccluded by the depth, and a box of at least ~9 x 9 pixels.
      if (b.camera != 0 || b.visible_fraction < 0.5) continue;
      const double area = (b.x_max - b.x_min) * (b.y_max - b.y_min);
      if (area < 80) continue;
      (f.truth.t < 76 ? out : back)[b.name]++;
      if (f.truth.t > 84 || f.truth.t < 76)
        if (area > best[b.name].first) best[b.name] = {area, i};
    }
  }
  std::printf("rendered %ld of %d frames at 320x240\n", rendered, spec.frames);
  for (const auto& l : full.scene.landmarks())
    std::printf("  %s: out %d, back %d frames (of the rendered), max fraction %.3f\n", l.name.c_str(), out[l.name],
                back[l.name], maxfrac[l.name]);
  // Side-wall posters and the hall's far wall: on both passes; the end wall of corridor B: on the way out.
  for (const char* n : {"L1", "L2", "L3", "L4", "T1", "T2"}) {
    EXPECT_GE(out[n], 3) << n;
    EXPECT_GE(back[n], 3) << n;
  }
  EXPECT_GE(out["L5"], 3);
  // The jump: the clock runs 4 s ahead at frame 2340 (in the hall on the way
  // back), the head is carried metres along its path, against centimetres per frame before.
  const double step_before = (sim.truth(2339).world_T_head.translation() - sim.truth(2338).world_T_head.translation()).norm();
  const double jump = (sim.truth(2340).world_T_head.translation() - sim.truth(2339).world_T_head.translation()).norm();
  EXPECT_NEAR(sim.truth(2340).t - sim.truth(2339).t, 4.05, 1e-9);
  EXPECT_LT(step_before, 0.05);
  EXPECT_GT(jump, 1.0);
  std::printf("step before the jump %.3f m, jump %.3f m\n", step_before, jump);

  // Appearance at full resolution: T1 and T2 (one texture) alike, the other posters unlike them and each other.
  Simulator big(full);
  std::map<std::string, cv::Mat> patch;
  for (const auto& l : full.scene.landmarks()) {
    ASSERT_TRUE(best.count(l.name)) << l.name;
    const FrameTruth t = big.truth(best[l.name].second);
    patch[l.name] = poster_patch(full, t, big.render_camera(t, 0), l, 0);
  }
  const double twins = zncc(patch["T1"], patch["T2"]);
  std::printf("ZNCC T1-T2 %.3f\n", twins);
  EXPECT_GT(twins, 0.7);
  for (const auto& [a, pa] : patch)
    for (const auto& [b, pb] : patch) {
      if (a >= b || (a == "T1" && b == "T2")) continue;
      const double z = zncc(pa, pb);
      std::printf("ZNCC %s-%s %.3f\n", a.c_str(), b.c_str(), z);
      EXPECT_LT(z, 0.5) << a << " vs " << b;
    }
}
