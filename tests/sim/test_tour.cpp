// The long tour (examples/sim/scenes/long_tour.json) rendered in memory:
// posters seen on the way out and on the way back, the two that share a
// texture look alike, the kidnap events are in the frame truth.
// Integration label. To stay cheap the tour is rendered at 160 x 120 (the
// scene's 640 x 480 cameras with A scaled by 1/4, same distortion) and only
// every 5th frame, plus the frames around the kidnap events; the poster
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
    p[0] /= 4;
    p[1] /= 4;
    p[2] = (p[2] + 0.5) / 4 - 0.5;
    p[3] = (p[3] + 0.5) / 4 - 0.5;
    p[4] /= 4;
    c.camera = PinholeCamera::from_parameters(a.width() / 4, a.height() / 4, p);
  }
  Simulator sim(spec);
  // Out: up to the turn at the end of corridor B (t < 76 s); back: after it (t > 84 s).
  std::map<std::string, int> out, back;
  std::map<std::string, std::pair<double, long>> best;  // largest fully visible box of each poster (left camera)
  std::vector<long> frames;
  for (long i = 0; i < spec.frames; i += 5) frames.push_back(i);
  for (const Kidnap& k : spec.kidnaps)
    for (long i = k.frame - 2; i < k.frame + k.black_frames + 2; ++i) frames.push_back(i);
  std::sort(frames.begin(), frames.end());
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  long rendered = 0;
  for (const long i : frames) {
    const Frame f = sim.render(i);
    ++rendered;
    const bool black = (i >= 1560 && i < 1580) || (i >= 2700 && i < 2715);
    ASSERT_EQ(f.truth.black, black) << i;
    ASSERT_EQ(f.truth.jumped, i == 2700) << i;
    if (black) {
      EXPECT_EQ(cv::countNonZero(f.views[0].image.reshape(1)), 0) << i;
      EXPECT_TRUE(f.landmarks.empty()) << i;
    }
    for (const LandmarkBox& b : f.landmarks) {
      if (b.camera != 0 || b.visible_fraction < 0.99) continue;
      const double area = (b.x_max - b.x_min) * (b.y_max - b.y_min);
      if (area < 40) continue;  // at least ~6 x 6 pixels at 160 x 120
      (f.truth.t < 76 ? out : back)[b.name]++;
      if (f.truth.t > 84 || f.truth.t < 76)
        if (area > best[b.name].first) best[b.name] = {area, i};
    }
  }
  std::printf("rendered %ld of %d frames at 160x120\n", rendered, spec.frames);
  for (const auto& l : full.scene.landmarks())
    std::printf("  %s: out %d, back %d frames (of the rendered)\n", l.name.c_str(), out[l.name], back[l.name]);
  // Side-wall posters and the hall's far wall: on both passes; the end wall of corridor B: on the way out.
  for (const char* n : {"L1", "L2", "L3", "L4", "T1", "T2"}) {
    EXPECT_GE(out[n], 3) << n;
    EXPECT_GE(back[n], 3) << n;
  }
  EXPECT_GE(out["L5"], 3);
  // The jump: the clock runs 6 s ahead at frame 2700, the head is carried
  // about 3.6 m along corridor A (0.6 m/s), against 3 cm per frame before.
  const double step_before = (sim.truth(2699).world_T_head.translation() - sim.truth(2698).world_T_head.translation()).norm();
  const double jump = (sim.truth(2700).world_T_head.translation() - sim.truth(2699).world_T_head.translation()).norm();
  EXPECT_NEAR(sim.truth(2700).t - sim.truth(2699).t, 6.05, 1e-9);
  EXPECT_LT(step_before, 0.05);
  EXPECT_GT(jump, 3.0);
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
