// foveation_loop: the gaze loop of horopter::foveation on the sim's driven
// head, rendered. Each frame: the ColourTracker finds the object in both wide
// views, the wide pair gives its narrow depth Z, Eqs. 7–8 give the wide
// targets, the law (PD or sliding mode) turns pan, tilt and the vergences,
// and the object's window (160 × 120, masked) is warped from the left narrow
// view. Writes, per law, the windows and two CSV files:
//   errors.csv    law,frame,t,narrow_left_px,narrow_right_px,signed_left_u_px,tilt_residual_rad
//                 (the object's true distance from each narrow principal point)
//   commands.csv  law,frame,t,joint,command_rad_s,encoder_rad,true_rad
//   windows/<law>/000000.png
// and prints the settling time, overshoot and RMS per law.
//   foveation_loop --out out/foveation            (examples/foveation/scenes/fixed_scenario.json)
//   python3 examples/foveation/plot_foveation.py out/foveation   (needs matplotlib)
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <opencv2/imgcodecs.hpp>

#include "foveation_loop.hpp"
#include "horopter/detail/atomic_file.hpp"
#include "horopter/detail/frame_count.hpp"
#include "horopter/detail/program_main.hpp"
#include "horopter/foveation/window.hpp"
#include "horopter/sim/simulator.hpp"

namespace {

const char* const kJointNames[] = {"pan", "tilt", "vergence_left", "vergence_right"};

struct LawRun {
  std::string name;
  horopter::foveation::GazeOptions options;
};

std::vector<LawRun> parse_laws(const std::vector<std::string>& names) {
  std::vector<LawRun> out;
  for (const auto& n : names) {
    LawRun r{n, {}};
    if (n == "pd") {
      r.options.law = horopter::foveation::GazeLaw::PD;
    } else if (n == "smc") {
      r.options.law = horopter::foveation::GazeLaw::SlidingMode;
    } else if (n == "pd_noff") {
      r.options.law = horopter::foveation::GazeLaw::PD;
      r.options.feed_forward = horopter::foveation::FeedForward::None;
    } else if (n == "pd_encff") {
      r.options.law = horopter::foveation::GazeLaw::PD;
      r.options.feed_forward = horopter::foveation::FeedForward::Encoders;
    } else {
      throw horopter::InvalidArgument("foveation_loop: unknown law (pd, smc, pd_noff, pd_encff)", {}, n);
    }
    out.push_back(r);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Foveation gaze loop on the sim's driven head (wide-view tracking, Eqs. 7-8, PD / sliding mode)"};
  std::string scene = HOROPTER_FOVEATION_SCENE, out, object = "ball";
  std::vector<std::string> laws{"pd", "smc"};
  int frames = -1, window_every = 1;
  app.add_option("--scene", scene, "scene file: cameras 0, 1 wide, 2, 3 narrow, a moving object, actuators")
      ->check(CLI::ExistingFile);
  app.add_option("--out", out, "output folder (created)")->required();
  app.add_option("--object", object, "name of the object to foveate");
  app.add_option("--laws", laws, "laws to run: pd, smc, pd_noff (PD without feed-forward), pd_encff");
  app.add_option("--frames", frames, "frames to run (-1: the scene's)");
  app.add_option("--window-every", window_every, "write every k-th window (0: none)")->check(CLI::NonNegativeNumber);
  return horopter::detail::guarded_main<CLI::ParseError>("foveation_loop", app, [&]() -> int {
    app.parse(argc, argv);
    horopter::detail::check_frame_count(frames, "foveation_loop: --frames", "the scene's");
    const auto runs = parse_laws(laws);
    const std::filesystem::path dir(out);
    std::filesystem::create_directories(dir);
    std::ostringstream errors, commands;
    errors << "law,frame,t,narrow_left_px,narrow_right_px,signed_left_u_px,tilt_residual_rad\n";
    commands << "law,frame,t,joint,command_rad_s,encoder_rad,true_rad\n";
    for (const auto& run : runs) {
      auto spec = horopter::sim::load_scene_file(scene);
      if (frames > 0) spec.frames = frames;
      const std::filesystem::path wdir = dir / "windows" / run.name;
      if (window_every > 0) std::filesystem::create_directories(wdir);
      horopter::foveation::ObjectWindow window;
      long n = 0, written = 0;
      const auto rec = fov_loop::run_rendered(run.options, spec, object, [&](const fov_loop::RenderedFrame& f) {
        if (window_every > 0 && n % window_every == 0 && f.narrow_left) {
          const cv::Mat& narrow = f.frame->views.at(2).image;
          try {
            horopter::foveation::warp_window(narrow, *f.narrow_left, window);
            char name[32];
            std::snprintf(name, sizeof name, "%06ld.png", n);
            horopter::detail::write_atomically(wdir / name, [&](const std::filesystem::path& tmp) {
              return cv::imwrite(tmp.string(), window.image);
            });
            ++written;
          } catch (const horopter::InvalidArgument&) {
            // the predicted ellipse lies outside the narrow image (before the gaze has settled): no window
          }
        }
        ++n;
      });
      for (std::size_t i = 0; i < rec.size(); ++i) {
        const auto& r = rec[i];
        errors << run.name << ',' << i << ',' << r.t << ',' << r.narrow_left_px << ',' << r.narrow_right_px << ','
               << r.signed_left_u << ',' << r.tilt_residual << '\n';
        for (int k = 0; k < 4; ++k)
          commands << run.name << ',' << i << ',' << r.t << ',' << kJointNames[k] << ',' << r.command[k] << ','
                   << r.encoder[k] << ',' << r.joint[k] << '\n';
      }
      const double end = rec.empty() ? 0 : rec.back().t + 1e-9;
      // judged from 1.5 s (after the acquisition) to 4 s (the scene's acceleration starts), or over
      // the second half of a shorter run
      const double accel = std::min(4.0, end), from = std::min(1.5, 0.5 * accel);
      const auto f = fov_loop::figures(rec, from, accel, 6.4);
      const auto a = fov_loop::figures(rec, accel, end, 6.4);
      std::printf("%-9s settling %.2f s  overshoot %.1f px  RMS %.1f-%.1f s: left %.2f right %.2f px (max %.1f)  ",
                  run.name.c_str(), f.settling, f.overshoot, from, accel, f.rms_left, f.rms_right, f.max_left);
      if (end > accel) std::printf("after %.1f s: RMS %.2f max %.1f px  ", accel, a.rms_left, a.max_left);
      std::printf("windows %ld\n", written);
    }
    horopter::detail::write_stream_atomically(dir / "errors.csv", [&](std::ostream& os) { os << errors.str(); });
    horopter::detail::write_stream_atomically(dir / "commands.csv", [&](std::ostream& os) { os << commands.str(); });
    return 0;
  });
}
