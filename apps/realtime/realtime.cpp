// horopter realtime [--out DIR] [--overwrite] [--frames N] [--discovery-every K]
//   [--recognition-every R] [--gaze-every G] [--serial] [--no-predicted]
//   [--opencv-threads T] [--scene FILE] [--quiet]
// The whole perception system per frame over a sequence rendered into
// memory first (pipeline.hpp): stereo + EKF every frame, the landmark
// cascade's full pass every k-th frame and the predicted regions between,
// gaze every g-th frame, recognition every r-th; prints the per-stage table
// (ms per frame, frames/s) and writes DIR/realtime.json and DIR/frames.csv
// (per frame and stage). Exit status 0, 1 for bad input or a failure.
#include "realtime.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>

#include <nlohmann/json.hpp>
#include <opencv2/core/utility.hpp>

#include "horopter/detail/atomic_file.hpp"
#include "horopter/detail/json.hpp"
#include "horopter/detail/program_main.hpp"
#include "horopter/error.hpp"
#include "horopter/recognition/landmark_sensor.hpp"
#include "pipeline.hpp"

namespace horopter::programs {

namespace {

namespace fs = std::filesystem;

struct Command {
  std::string out, scene;
  bool overwrite = false, quiet = false, serial = false, no_predicted = false;
  long frames = 0;
  realtime::Options o;
};

void check_output(const Command& c) {
  if (c.out.empty()) return;
  const fs::path out(c.out);
  if (fs::exists(out)) {
    if (!fs::is_directory(out)) throw IoError("realtime: --out is not a folder", c.out);
    if (!c.overwrite && !fs::is_empty(out))
      throw IoError("realtime: the output folder is not empty (give --overwrite to write into it)", c.out);
  }
}

struct Row {
  const char* name;
  double realtime::FrameTimes::*stage;
  const char* rate;
};

}  // namespace

int realtime(int argc, char** argv) {
  const std::string program = argc > 0 && argv[0] ? argv[0] : "horopter realtime";
  CLI::App app{"The whole perception system per frame over a sequence rendered into memory first: stereo + EKF every "
               "frame, Viola-Jones landmarks (full pass every k-th frame, predicted regions between), gaze, "
               "recognition at a stated rate; per-stage timings and frames/s"};
  app.name(program);
  Command c;
  app.add_option("--out", c.out, "folder for realtime.json and frames.csv (refused when not empty unless --overwrite)");
  app.add_flag("--overwrite", c.overwrite, "write into a non-empty --out");
  app.add_option("--frames", c.frames, "tour frames (0: all 631 of the extended tour)")->check(CLI::Range(0L, 631L));
  app.add_option("--discovery-every", c.o.discovery_every, "k: the cascade's full pass on every k-th frame")
      ->check(CLI::Range(1, 1000));
  app.add_option("--recognition-every", c.o.recognition_every, "r: jets + SVM on every r-th frame")
      ->check(CLI::Range(1, 1000));
  app.add_option("--gaze-every", c.o.gaze_every, "g: tracking + gaze command on every g-th frame")
      ->check(CLI::Range(1, 1000));
  app.add_option("--opencv-threads", c.o.opencv_threads, "cv::setNumThreads for the timed loop (0: OpenCV serial)")
      ->check(CLI::Range(0, 64));
  app.add_flag("--serial", c.serial, "one thread: no landmark sensing or gaze beside the point front end");
  app.add_flag("--no-predicted", c.no_predicted, "no landmark search between the full passes");
  app.add_option("--scene", c.scene, "demo scene file (default: the embedded scene)");
  app.add_flag("--quiet", c.quiet, "no progress lines on stderr");
  return detail::guarded_main<CLI::ParseError>(program.c_str(), app, [&]() -> int {
    app.parse(argc, argv);
    c.o.concurrent = !c.serial;
    c.o.predicted = !c.no_predicted;
    const demo::Progress progress{program, c.quiet};
    // Every input first: the folder, the scene, the options, the cascade.
    check_output(c);
    const std::string text =
        c.scene.empty() ? std::string(demo::embedded_scene_text()) : detail::read_text_file(c.scene, "demo scene");
    const std::string name = c.scene.empty() ? "embedded demo scene" : c.scene;
    const demo::DemoScene scene = demo::load_demo_scene(text, name);
    const sim::SimulationSpec tour = realtime::extended_tour(text, name, 31.5);
    const slam::SlamOptions so = realtime::slam_options(c.o);
    auto sensor = std::make_shared<recognition::CascadeLandmarkSensor>(so.front_end.landmarks);

    progress("rendering the sequence into memory (not timed)");
    const realtime::Sequence seq = realtime::render_sequence(tour, scene, c.frames, progress);
    progress("training the recognizer on the scene's training views (not timed)");
    const realtime::Recognition rec = realtime::train_recognition(scene);
    char line[512];
    std::snprintf(line, sizeof line, "%zu stereo frames %dx%d in memory (%.0f MB, rendered in %.1f s), %zu gaze frames; "
                  "recognizer: %d windows, %.1f s", seq.frames.size(), seq.frames.front().left.cols,
                  seq.frames.front().left.rows, static_cast<double>(seq.bytes()) / 1e6, seq.render_s, seq.gaze.size(),
                  rec.train_windows, rec.train_s);
    progress(line);
    progress("timed loop: " + std::string(c.o.concurrent ? "two threads" : "one thread") + ", OpenCV threads " +
             std::to_string(c.o.opencv_threads));
    const realtime::Result r = realtime::run_pipeline(seq, rec, scene, c.o, sensor);

    using FT = realtime::FrameTimes;
    // "every frame", "every 2nd frame", "every 10th frame"
    const auto every = [](int n) {
      if (n == 1) return std::string("every frame");
      const int t = n % 100, u = n % 10;
      const char* suffix = (t >= 11 && t <= 13) ? "th" : u == 1 ? "st" : u == 2 ? "nd" : u == 3 ? "rd" : "th";
      return "every " + std::to_string(n) + suffix + " frame";
    };
    const std::string landmark_rate = c.o.predicted ? "full pass " + every(c.o.discovery_every) + ", predicted regions between"
                                                    : "full pass " + every(c.o.discovery_every);
    const std::string rec_rate = every(c.o.recognition_every);
    const std::string gaze_rate = every(c.o.gaze_every);
    const Row rows[] = {
        {"stereo (new features)", &FT::stereo, "when the map needs features"},
        {"EKF (predict, search, update)", &FT::ekf, "every frame"},
        {"landmarks (sensor + update)", &FT::landmarks, landmark_rate.c_str()},
        {"  of which cascade", &FT::detect, ""},
        {"  of which 3D landmarks", &FT::landmark_3d, ""},
        {"  waited for (concurrent)", &FT::landmark_wait, ""},
        {"gaze (track, command, window)", &FT::gaze, gaze_rate.c_str()},
        {"recognition (jets + SVM)", &FT::recognition, rec_rate.c_str()},
        {"slam process (stereo+EKF+landmarks)", &FT::slam, "every frame"},
        {"frame (wall clock)", &FT::frame, "every frame"},
    };
    std::printf("%-38s %12s %14s  %s\n", "stage", "ms/frame", "ms when run", "rate");
    nlohmann::json stages = nlohmann::json::object();
    for (const Row& row : rows) {
      std::printf("%-38s %12.2f %14.2f  %s\n", row.name, r.mean(row.stage), r.mean_when_run(row.stage), row.rate);
      stages[row.name] = {{"ms_per_frame", r.mean(row.stage)}, {"ms_when_run", r.mean_when_run(row.stage)}, {"rate", row.rate}};
    }
    long full = 0, regions = 0;
    for (const auto& f : r.frames) {
      full += f.full ? 1 : 0;
      regions += f.regions ? 1 : 0;
    }
    std::printf("%zu frames in %.2f s: %.1f frames/s (%s); landmark full passes %ld, predicted-region passes %ld; "
                "landmarks in the map %d, landmark updates %ld; ATE %.3f m; recognised %d windows, %d as the %s\n",
                r.frames.size(), r.wall_s, r.fps(), r.fps() >= 20 ? ">= 20: met" : "< 20: not met", full, regions,
                r.landmarks_in_map, r.landmark_updates, r.errors.ate_rmse, r.recognised, r.correct, r.target.c_str());
    if (!c.out.empty()) {
      const fs::path out(c.out);
      fs::create_directories(out);
      nlohmann::json j;
      j["frames"] = r.frames.size();
      j["width"] = seq.frames.front().left.cols;
      j["height"] = seq.frames.front().left.rows;
      j["wall_s"] = r.wall_s;
      j["fps"] = r.fps();
      j["target_fps"] = 20;
      j["discovery_every"] = c.o.discovery_every;
      j["predicted_regions"] = c.o.predicted;
      j["recognition_every"] = c.o.recognition_every;
      j["gaze_every"] = c.o.gaze_every;
      j["concurrent"] = c.o.concurrent;
      j["opencv_threads"] = c.o.opencv_threads;
      j["full_passes"] = full;
      j["region_passes"] = regions;
      j["landmarks_in_map"] = r.landmarks_in_map;
      j["landmark_updates"] = r.landmark_updates;
      j["ate_rmse_m"] = r.errors.ate_rmse;
      j["recognised_windows"] = r.recognised;
      j["recognised_as_target"] = r.correct;
      j["gaze_target"] = r.target;
      j["stages"] = stages;
      detail::write_stream_atomically(out / "realtime.json", [&](std::ostream& os) { os << j.dump(2) << '\n'; });
      detail::write_stream_atomically(out / "frames.csv", [&](std::ostream& os) {
        os << "frame,frame_ms,slam_ms,ekf_ms,stereo_ms,landmarks_ms,detect_ms,landmark_3d_ms,landmark_wait_ms,gaze_ms,"
              "recognition_ms,full_pass,region_pass,recognised\n";
        for (std::size_t i = 0; i < r.frames.size(); ++i) {
          const auto& f = r.frames[i];
          os << i << ',' << f.frame << ',' << f.slam << ',' << f.ekf << ',' << f.stereo << ',' << f.landmarks << ','
             << f.detect << ',' << f.landmark_3d << ',' << f.landmark_wait << ',' << f.gaze << ',' << f.recognition
             << ',' << int(f.full) << ',' << int(f.regions) << ',' << int(f.recognised) << '\n';
        }
      });
      progress("wrote " + (out / "realtime.json").string() + " and frames.csv");
    }
    return 0;
  });
}

}  // namespace horopter::programs
