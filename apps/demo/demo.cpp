// horopter demo [--out DIR] [--overwrite] [--cache DIR] [--quiet]
//   [--landmark-every K] [--scene FILE]
// The end-to-end perception demo (docs/demo.md): the embedded scene (a
// corridor with landmark posters and a table with objects) rendered in
// memory; stereo EKF SLAM (motor variant) with and without the Viola-Jones
// landmark stage; the gaze loop that centres the table's ball in the narrow
// views; the cyclopean view with the horopter; jet recognition of the table's
// objects, trained in the run. Writes the report folder DIR (refused when it
// is not empty, unless --overwrite). Exit status 0 when every figure of
// summary.json is inside its bound, 3 when one is not (named on stderr), 1
// for bad input or a failure.
#include "demo.hpp"
#include "demo_internal.hpp"

#include <CLI/CLI.hpp>

#include <iostream>

#include "horopter/detail/json.hpp"
#include "horopter/detail/program_main.hpp"
#include "horopter/error.hpp"
#include "horopter/recognition/landmark_sensor.hpp"

namespace horopter::programs {

namespace {

namespace fs = std::filesystem;

struct Command {
  std::string out, cache, scene;
  bool overwrite = false, quiet = false;
  int landmark_every = 4;
};

/// The output folder: absent, or empty, or (with --overwrite) anything; a
/// file that is not a folder is refused.
void check_output(const Command& c) {
  if (c.out.empty()) throw InvalidArgument("demo: give --out DIR (the report folder)");
  const fs::path out(c.out);
  if (fs::exists(out)) {
    if (!fs::is_directory(out)) throw IoError("demo: --out is not a folder", c.out);
    if (!c.overwrite && !fs::is_empty(out))
      throw IoError("demo: the output folder is not empty (give --overwrite to write into it)", c.out);
  }
}

}  // namespace

int demo(int argc, char** argv) {
  const std::string program = argc > 0 && argv[0] ? argv[0] : "horopter demo";
  CLI::App app{"The perception system end to end on the embedded scene: stereo EKF SLAM with Viola-Jones landmarks, "
               "gaze control, the cyclopean view with the horopter, jet recognition; one report folder"};
  app.name(program);
  Command c;
  app.add_option("--out", c.out, "report folder (created; refused when not empty unless --overwrite)");
  app.add_flag("--overwrite", c.overwrite, "write into a non-empty --out (the demo's files are replaced)");
  app.add_option("--cache", c.cache, "folder for the rendered tour frames (reused when they are there)");
  app.add_option("--scene", c.scene, "a demo scene document instead of the embedded one (as apps/demo/demo_scene.json)");
  app.add_option("--landmark-every", c.landmark_every, "run the landmark detector on every k-th frame")
      ->check(CLI::Range(1, 1000));
  app.add_flag("--quiet", c.quiet, "no progress lines on stderr");
  return detail::guarded_main<CLI::ParseError>(program.c_str(), app, [&]() -> int {
    app.parse(argc, argv);
    const demo::Stopwatch wall;
    const demo::Progress progress{program, c.quiet};
    // Every input first: the folder, the scene, the cascade, the 3D view's scripts.
    check_output(c);
    const std::string text =
        c.scene.empty() ? std::string(demo::embedded_scene_text()) : detail::read_text_file(c.scene, "demo scene");
    const demo::DemoScene scene = demo::load_demo_scene(text, c.scene.empty() ? "embedded demo scene" : c.scene);
    slam::SlamOptions points;
    points.filter.variant = slam::Variant::Motor;
    slam::SlamOptions landmarks = points;
    landmarks.front_end.landmarks.cascade = "poster_long_tour";
    landmarks.front_end.landmarks.every = c.landmark_every;
    // Stricter first sightings than the defaults (3, 15 deg): with them two cascade false positives by the table
    // (the floor-wall corner, the table top) were confirmed on the tour; the posters are seen 10-49 times
    // with steady normals (docs/demo.md).
    landmarks.front_end.landmarks.confirm_sightings = 4;
    landmarks.front_end.landmarks.confirm_angle_deg = 8;
    // The fix's upright prior (off by default): two posters on the end wall
    // fit both assignments, the second upside down.
    landmarks.front_end.landmarks.relocalise_max_tilt_deg = 30;
    slam::validate(landmarks);
    const auto sensor = std::make_shared<recognition::CascadeLandmarkSensor>(landmarks.front_end.landmarks);
    const demo::ThreeJs three = demo::find_three_js();
    progress("cascade " + recognition::resolve_cascade("poster_long_tour").string() + ", 3D view from " +
             three.three.parent_path().string());
    fs::path cache;
    if (!c.cache.empty()) {
      char key[32];
      std::snprintf(key, sizeof key, "tour-%016zx", scene.text_hash);
      cache = fs::path(c.cache) / key;
    }

    demo::Stopwatch sw;
    const demo::TourResult tour = demo::run_tour(scene, points, landmarks, sensor, cache, progress);
    const double tour_s = sw.ms() / 1000;
    sw = {};
    const demo::GazeResult gaze = demo::run_gaze(scene, progress);
    const double gaze_s = sw.ms() / 1000;
    sw = {};
    const demo::RecognitionResult rec = demo::run_recognition(scene, progress);
    const double rec_s = sw.ms() / 1000;

    demo::Report rep;
    rep.scene = &scene;
    rep.tour = &tour;
    rep.gaze = &gaze;
    rep.recognition = &rec;
    rep.figures = demo::figures_of(tour, gaze, rec);
    double render = 0, s0 = 0, s1 = 0, lmk = 0;
    long ran = 0;
    for (const auto& f : tour.frames) {
      render += f.render_ms;
      s0 += f.slam_ms[0];
      s1 += f.slam_ms[1];
      if (f.landmarks.ran) {
        lmk += f.landmark_ms;
        ++ran;
      }
    }
    const double n = std::max<double>(1, static_cast<double>(tour.frames.size()));
    rep.timings_ms = {{"tour render (second thread) or cache read, per frame", render / n},
                      {"EKF without landmarks, per frame", s0 / n},
                      {"EKF with landmarks, per frame", s1 / n},
                      {"landmark stage, per frame it ran", ran > 0 ? lmk / static_cast<double>(ran) : 0.0},
                      {"gaze loop (render 4 views + track + control), per frame", gaze.frame_ms},
                      {"cyclopean view", gaze.cyclopean_ms},
                      {"recognition render, per view", rec.render_ms},
                      {"recognition jets, per window", rec.features_ms},
                      {"recognition SVM, per window", rec.predict_ms},
                      {"recognition training (whole)", rec.train_ms},
                      {"tour stage, whole", tour_s * 1000},
                      {"gaze stage, whole", gaze_s * 1000},
                      {"recognition stage, whole", rec_s * 1000}};
    rep.wall_s = wall.ms() / 1000;
    rep.figures.push_back({"wall_time_s", "s", "the demo's wall time before the report is written", rep.wall_s, 120,
                           true});
    fs::create_directories(c.out);
    demo::write_report(c.out, rep, three, progress);
    int bad = 0;
    for (const auto& f : rep.figures)
      if (!f.ok()) {
        std::cerr << program << ": figure " << f.name << " = " << f.value << ' ' << f.unit << " is outside its bound ("
                  << (f.upper ? "<= " : ">= ") << f.bound << ")\n";
        ++bad;
      }
    progress("done in " + std::to_string(static_cast<int>(wall.ms() / 1000)) + " s: " + c.out + "/index.html" +
             (bad ? ", " + std::to_string(bad) + " figures outside their bounds" : ", every figure inside its bound"));
    return bad ? 3 : 0;
  });
}

}  // namespace horopter::programs
