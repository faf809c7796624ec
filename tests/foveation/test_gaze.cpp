// Gaze control on the sim's driven head (DrivenHead: delay, gain error,
// limits, encoder quantisation) in the fixed scenario: an object 1.5 m ahead
// crossing at 0.3 m/s, delay 2 frames, gain error 10 %, 20 fps. The object's
// true distance from the narrow principal points is what is judged.
#include <gtest/gtest.h>

#include <cstdio>

#include "error_of.hpp"
#include "foveation_loop.hpp"
#include "horopter/error.hpp"

namespace {

using horopter::foveation::GazeLaw;
using horopter::foveation::GazeOptions;

constexpr double kBand = 0.01 * 640;  // 1 % of the narrow image width

using horopter::foveation::FeedForward;

GazeOptions law(GazeLaw l, FeedForward ff = FeedForward::Commanded) {
  GazeOptions o;
  o.law = l;
  o.feed_forward = ff;
  return o;
}

void print(const char* name, const fov_loop::Figures& f, const fov_loop::Figures& acc) {
  std::printf("%-22s settling %.2f s, overshoot %.1f px, RMS after settling left %.2f right %.2f px (max %.1f); "
              "accelerating: RMS %.2f px, max %.1f px\n",
              name, f.settling, f.overshoot, f.rms_left, f.rms_right, f.max_left, acc.rms_left, acc.max_left);
}

TEST(Gaze, BothLawsCentreTheObjectInTheFixedScenario) {
  fov_loop::Scenario s;
  s.seconds = 6.0;
  s.accelerate_at = 4.0;  // then 0.3 m/s² for 2 s
  for (const GazeLaw l : {GazeLaw::PD, GazeLaw::SlidingMode}) {
    const auto rec = fov_loop::run(law(l), s);
    const auto f = fov_loop::figures(rec, 1.5, 4.0, kBand);
    const auto acc = fov_loop::figures(rec, 4.0, 6.0, kBand);
    print(l == GazeLaw::PD ? "PD + feed-forward" : "sliding mode + ff", f, acc);
    EXPECT_LE(f.rms_left, kBand);
    EXPECT_LE(f.rms_right, kBand);
    EXPECT_LE(f.settling, 1.5);
    for (const auto& r : rec) ASSERT_TRUE(r.seen) << r.t;
  }
}

TEST(Gaze, BothLawsMeetTheBoundForEverySeed) {
  for (unsigned seed = 2; seed < 12; ++seed)
    for (const GazeLaw l : {GazeLaw::PD, GazeLaw::SlidingMode}) {
      fov_loop::Scenario s;
      s.seed = seed;
      const auto f = fov_loop::figures(fov_loop::run(law(l), s), 1.5, 4.0, kBand);
      EXPECT_LE(f.rms_left, kBand) << seed;
      EXPECT_LE(f.rms_right, kBand) << seed;
    }
}

TEST(Gaze, CommandedFeedForwardAndAWrongPlantModel) {
  // The controller assumes a delay of 2 frames and knows no gain; the plant
  // differs. A gain error of -10..+20 % and a shorter delay keep the bound; a
  // longer delay than assumed (3 frames) mostly does not: the feed-forward then
  // adds the wrong command to the error rate and the loop oscillates (measured:
  // PD 8-103 px, sliding mode 6.1-26 px RMS), unless the controller is told
  // the delay (delay_frames = 3: 2.0-2.5 px).
  for (const int delay : {1, 2, 3})
    for (const double gain_error : {-0.1, 0.1, 0.2})
      for (const GazeLaw l : {GazeLaw::PD, GazeLaw::SlidingMode})
        for (const int assumed : {2, 3}) {
          if (assumed == 3 && delay != 3) continue;
          fov_loop::Scenario s;
          s.delay_frames = delay;
          s.gain_error = gain_error;
          GazeOptions o = law(l);
          o.delay_frames = assumed;
          const auto f = fov_loop::figures(fov_loop::run(o, s), 1.5, 4.0, kBand);
          std::printf("plant delay %d (assumed %d), gain error %+.0f %%, %s: RMS %.2f px, settling %.2f s\n", delay,
                      assumed, 100 * gain_error, l == GazeLaw::PD ? "PD" : "SMC", f.rms_left, f.settling);
          // a delay longer than assumed: reported, not asserted (5 of its 6 runs miss the bound)
          if (delay <= assumed) {
            EXPECT_LE(f.rms_left, kBand) << delay << " " << gain_error;
          }
        }
}

TEST(Gaze, FeedForwardVariants) {
  fov_loop::Scenario s;
  const auto with = fov_loop::figures(fov_loop::run(law(GazeLaw::PD), s), 1.5, 4.0, kBand);
  const auto enc = fov_loop::figures(fov_loop::run(law(GazeLaw::PD, FeedForward::Encoders), s), 1.5, 4.0, kBand);
  print("PD, encoder ff", enc, enc);
  // the gain error scales the encoder-based feed-forward: steady error g ω / ((1 + g) Kp) = 0.02 / 4.4 rad
  EXPECT_NEAR(enc.rms_left, 1600 * std::tan(0.02 / 4.4), 2.0);
  const auto without = fov_loop::figures(fov_loop::run(law(GazeLaw::PD, FeedForward::None), s), 1.5, 4.0, kBand);
  print("PD, no feed-forward", without, without);
  // the ramp lag ω / (Kp (1 + g)) = 0.2 / 4.4 rad = 0.045 rad, 73 px in the narrow view
  EXPECT_GT(without.rms_left, 5 * with.rms_left);
  EXPECT_NEAR(without.rms_left, 1600 * std::tan(0.2 / (4.0 * 1.1)), 20);
}

TEST(Gaze, SharedTiltResidualIsReported) {
  fov_loop::Scenario s;
  const auto rec = fov_loop::run(law(GazeLaw::PD), s);
  double worst = 0;
  for (const auto& r : rec)
    if (r.t >= 1.5) worst = std::max(worst, std::abs(r.tilt_residual));
  std::printf("right eye's pitch residual (left eye dominant) <= %.2e rad = %.2f narrow px\n", worst, 1600 * worst);
  EXPECT_LT(worst, 0.004);  // same mounts on both eyes: small, not zero (the eyes verge)
}

TEST(Gaze, BadOptionsAndInputAreErrors) {
  GazeOptions o;
  o.dt = 0;
  EXPECT_NE(test_util::error_of<horopter::InvalidArgument>([&] { horopter::foveation::GazeController c(o); })
                .what.find("foveation::GazeOptions: dt must be finite and > 0"),
            std::string::npos);
  horopter::foveation::GazeController c{GazeOptions{}};
  horopter::foveation::GazeErrors e;
  e.left = horopter::foveation::AngularError{std::nan(""), 0};
  EXPECT_NE(test_util::error_of<horopter::InvalidArgument>([&] { (void)c.step(e, {0, 0, 0, 0}); })
                .what.find("an angular error is not finite"),
            std::string::npos);
}

}  // namespace
