// Benchmarks of horopter::foveation (docs/benchmarks.md, section foveation).
//   foveation/control_step     one control step per stereo frame: the ColourTracker in both
//                              wide views (640 x 480 BGR, rendered by the sim from
//                              examples/foveation/scenes/fixed_scenario.json), Z from the
//                              wide pair (undistortion + triangulation), the wide targets
//                              (Eqs. 7-8 + distortion, overlap check), the angular errors
//                              and the PD law; frames 0 and 1 alternate
//   foveation/window_warp      warp_window: the 640 x 480 narrow image to the 160 x 120
//                              masked window (one cv::warpAffine + the mask), buffers reused
//   baseline/cv_remap_640x480  one cv::remap of a 640 x 480 BGR image (bilinear, the
//                              CV_16SC2 fixed-point maps of cv::initUndistortRectifyMap,
//                              OpenCV's fastest map form) in the same run
#include <benchmark/benchmark.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "foveation_loop.hpp"
#include "horopter/foveation.hpp"
#include "horopter/sim/simulator.hpp"

namespace {

struct Frames {
  std::vector<horopter::sim::Frame> frames;
  horopter::camera::Rigd rig;
  int object = 0;
};

const Frames& frames() {
  static const Frames f = [] {
    auto spec = horopter::sim::load_scene_file(HOROPTER_FOVEATION_SCENE);
    const int object = fov_loop::object_index(spec, "ball");
    horopter::sim::Simulator sim(spec);
    std::vector<horopter::sim::Frame> v;
    // frames 20 and 21 of the open-loop head: the ball is well inside both wide views
    v.push_back(sim.render(20));
    v.push_back(sim.render(21));
    auto rig = horopter::sim::rig(sim.spec(), v.front().truth.joints);
    return Frames{std::move(v), std::move(rig), object};
  }();
  return f;
}

void BM_ControlStep(benchmark::State& state) {
  const auto& f = frames();
  std::optional<horopter::foveation::ColourTracker> tr[2];
  for (int i = 0; i < 2; ++i) {
    const auto& view = f.frames[0].views[static_cast<std::size_t>(i)];
    tr[i].emplace(view.image,
                  horopter::foveation::Ellipse::from_moments(cv::moments(horopter::sim::object_mask(view, f.object), true)));
  }
  horopter::foveation::GazeController ctl{horopter::foveation::GazeOptions{}};
  long n = 0;
  for (auto _ : state) {
    const auto& fr = f.frames[static_cast<std::size_t>(++n % 2)];
    const auto l = tr[0]->track(fr.views[0].image), r = tr[1]->track(fr.views[1].image);
    const auto c = fov_loop::control_step(ctl, f.rig, l.found ? std::optional(l.ellipse.centre) : std::nullopt,
                                          r.found ? std::optional(r.ellipse.centre) : std::nullopt, {0, 0, 0, 0});
    if (!l.found || !r.found) state.SkipWithError("lost the ball");
    benchmark::DoNotOptimize(c);
  }
}
BENCHMARK(BM_ControlStep)->Name("foveation/control_step")->Unit(benchmark::kMicrosecond);

void BM_WindowWarp(benchmark::State& state) {
  const auto& view = frames().frames[0].views.at(2);  // left narrow
  const horopter::foveation::Ellipse e{{330.2, 228.7}, 150, 110, 0.3};
  horopter::foveation::ObjectWindow w;
  for (auto _ : state) {
    horopter::foveation::warp_window(view.image, e, w);
    benchmark::DoNotOptimize(w.image.data);
  }
}
BENCHMARK(BM_WindowWarp)->Name("foveation/window_warp")->Unit(benchmark::kMicrosecond);

void BM_Remap(benchmark::State& state) {
  const auto& view = frames().frames[0].views.at(0);
  const cv::Matx33d K(400, 0, 319.5, 0, 400, 239.5, 0, 0, 1);
  cv::Mat m1, m2, out;
  cv::initUndistortRectifyMap(K, cv::Vec<double, 5>(-0.1, 0.02, 0, 0, 0), cv::noArray(), K, view.image.size(), CV_16SC2,
                              m1, m2);
  for (auto _ : state) {
    cv::remap(view.image, out, m1, m2, cv::INTER_LINEAR);
    benchmark::DoNotOptimize(out.data);
  }
}
BENCHMARK(BM_Remap)->Name("baseline/cv_remap_640x480")->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
