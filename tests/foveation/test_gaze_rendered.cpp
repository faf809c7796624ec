// The gaze loop on rendered frames of the sim's driven head: the fixed
// scenario's scene file (ball 1.5 m ahead crossing at 0.3 m/s, delay 2
// frames, gain error 10 %, 20 fps), the ColourTracker on the wide views,
// Z from the wide pair, both laws. Label foveation_long (rendering).
#include <gtest/gtest.h>

#include <cstdio>

#include "foveation_loop.hpp"

namespace {

using horopter::foveation::GazeLaw;

TEST(GazeRendered, BothLawsCentreTheBallInTheNarrowViews) {
  const std::string scene = std::string(HOROPTER_SOURCE_DIR) + "/examples/foveation/scenes/fixed_scenario.json";
  for (const GazeLaw l : {GazeLaw::PD, GazeLaw::SlidingMode}) {
    horopter::foveation::GazeOptions o;
    o.law = l;
    auto spec = horopter::sim::load_scene_file(scene);
    spec.frames = 81;  // 4 s: the constant-velocity part
    const auto rec = fov_loop::run_rendered(o, spec);
    const auto f = fov_loop::figures(rec, 1.5, 4.1, 6.4);
    std::printf("%s (rendered, tracker): settling %.2f s, overshoot %.1f px, RMS after settling left %.2f right %.2f "
                "px (max %.1f)\n",
                l == GazeLaw::PD ? "PD + ff" : "sliding mode + ff", f.settling, f.overshoot, f.rms_left, f.rms_right,
                f.max_left);
    EXPECT_LE(f.rms_left, 6.4);
    EXPECT_LE(f.rms_right, 6.4);
    int unseen = 0;
    for (std::size_t i = 1; i < rec.size(); ++i) unseen += !rec[i].seen;
    EXPECT_EQ(unseen, 0);
  }
}

}  // namespace
