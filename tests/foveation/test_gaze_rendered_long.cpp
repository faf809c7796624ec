// The full fixed scenario on rendered frames (6 s: 4 s at 0.3 m/s, then
// 2 s accelerating at 0.3 m/s²), both laws and PD without feed-forward.
// Label foveation_long (about half a minute of rendering).
#include <gtest/gtest.h>

#include <cstdio>

#include "foveation_loop.hpp"

namespace {

using horopter::foveation::FeedForward;
using horopter::foveation::GazeLaw;

TEST(GazeRenderedLong, FullScenarioWithAcceleration) {
  const std::string scene = std::string(HOROPTER_SOURCE_DIR) + "/examples/foveation/scenes/fixed_scenario.json";
  struct Case {
    const char* name;
    GazeLaw law;
    FeedForward ff;
  };
  for (const Case c : {Case{"PD + ff", GazeLaw::PD, FeedForward::Commanded},
                       Case{"sliding mode + ff", GazeLaw::SlidingMode, FeedForward::Commanded},
                       Case{"PD, no ff", GazeLaw::PD, FeedForward::None}}) {
    horopter::foveation::GazeOptions o;
    o.law = c.law;
    o.feed_forward = c.ff;
    const auto rec = fov_loop::run_rendered(o, horopter::sim::load_scene_file(scene));
    const auto f = fov_loop::figures(rec, 1.5, 4.0, 6.4);
    const auto acc = fov_loop::figures(rec, 4.0, 6.05, 6.4);
    std::printf("%s (rendered): settling %.2f s, overshoot %.1f px, RMS 1.5-4 s left %.2f right %.2f px (max %.1f); "
                "accelerating 4-6 s: RMS %.2f px, max %.1f px\n",
                c.name, f.settling, f.overshoot, f.rms_left, f.rms_right, f.max_left, acc.rms_left, acc.max_left);
    if (c.ff != FeedForward::None) {
      EXPECT_LE(f.rms_left, 6.4);
      EXPECT_LE(f.rms_right, 6.4);
      EXPECT_LE(acc.rms_left, 3 * 6.4);  // the acceleration is not fed forward: a lag, bounded
    } else {
      EXPECT_GT(f.rms_left, 30.0);  // the ramp lag ω / (Kp (1 + g))
    }
  }
}

}  // namespace
