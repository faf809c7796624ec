// horopter slam: runs the stereo EKF SLAM front end (horopter::slam::StereoSlam)
// on a stereo sequence folder as written by horopter sim (horopter::slam::
// SequenceFolder: left/, right/, calib.yml, optional head_T_left/right.txt,
// groundtruth.txt, joints.csv).
//
//   horopter slam --sequence DIR --out OUT [--config FILE] [--variant V] [--frames N]
//            [--max-features N] [--sigma-accel A] [--sigma-alpha A]
//            [--landmarks CASCADE] [--landmark-every K] [--quiet]
//   horopter slam --print-config [options]      the options as JSON (for --config)
//
// The options are horopter::slam::SlamOptions: their defaults, then the
// --config file, then the command-line options. Writes OUT/trajectory.tum,
// OUT/frames.csv (pose covariance, ellipsoid axes), OUT/frontend.csv (the
// front end's counts), OUT/timings.csv (stage times: the only output that
// differs between two runs of the same input), OUT/map.ply, OUT/map.bin
// (resumable map), OUT/trajectory.png, and with groundtruth.txt
// OUT/evaluation.json (ATE without / with SE(3) / with Sim(3) alignment, RPE
// at 1 m and 1 s). With groundtruth.txt the filter starts at the first
// ground-truth pose (the sim's world frame; no alignment afterwards).
// --landmarks (front_end.landmarks.cascade: a cascade file or a name such as
// poster_long_tour) adds the Viola-Jones landmark stage
// (recognition::make_stereo_slam): the cascade is loaded before anything
// is read or written (a missing or malformed one is an error, nothing
// written), and OUT/landmarks.csv holds the landmarks mapped (the map file
// holds them too), OUT/landmark_frames.csv what the stage did per frame.
#include "horopter/detail/frame_count.hpp"
#include "horopter/detail/json.hpp"
#include "horopter/detail/program_main.hpp"
#include "horopter/error.hpp"
#ifdef HOROPTER_HAVE_RECOGNITION
#include "horopter/recognition/landmark_sensor.hpp"
#endif
#include "horopter/slam.hpp"
#include "programs.hpp"
#include "progress.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace horopter::slam;

namespace {

struct Command {
  SlamOptions options;
  std::string sequence, out;
  long max_frames = -1;
  bool print_config = false, quiet = false;
};

/// Defaults, then the --config file, then the command line.
Command parse_command_line(int argc, char** argv, CLI::App& app) {
  Command c;
  if (const std::string f = horopter::detail::config_argument(argc, argv); !f.empty()) c.options = read_slam_options(f);
  std::string variant = to_string(c.options.filter.variant), config;
  app.add_option("--sequence", c.sequence, "sequence folder (left/, right/, calib.yml, ...)");
  app.add_option("--out", c.out, "output folder");
  app.add_option("--config", config, "options file (JSON, as --print-config writes it)");
  app.add_flag("--print-config", c.print_config, "print the options as JSON and exit");
  app.add_option("--variant", variant, "error_state | quaternion | motor")
      ->check(CLI::IsMember({"error_state", "quaternion", "motor"}));
  app.add_option("--frames", c.max_frames, "process at most N frames (-1: all)");
  app.add_option("--max-features", c.options.filter.max_features, "bounded map size");
  app.add_option("--sigma-accel", c.options.filter.sigma_accel, "linear acceleration noise (m/s^2)");
  app.add_option("--sigma-alpha", c.options.filter.sigma_alpha, "angular acceleration noise (rad/s^2)");
  app.add_option("--landmarks", c.options.front_end.landmarks.cascade,
                 "landmark cascade (file, or a name such as poster_long_tour): the Viola-Jones landmark stage");
  app.add_option("--landmark-every", c.options.front_end.landmarks.every, "detect landmarks on every k-th frame");
  app.add_flag("--quiet", c.quiet, "no progress output (frames done, rate, ETA on stderr)");
  app.parse(argc, argv);
  horopter::detail::check_frame_count(c.max_frames, "horopter slam: --frames");
  c.options.filter.variant = variant_from_string(variant);
  validate(c.options);
  return c;
}

/// The filter starts at the first true pose when there is one (the world is
/// then the truth's: the sim's is z-up), else at the identity (the world is
/// the first head frame: y points down).
struct Start {
  HeadState head;
  Vec3 world_up = -Vec3::UnitY();
};
Start start_of(const SequenceFolder& seq) {
  Start s;
  if (!seq.ground_truth().empty()) {
    s.head = head_state_at(seq.ground_truth().front().world_T_head);
    s.world_up = Vec3::UnitZ();
  }
  return s;
}

/// The landmark stage's sensor (null when no cascade is given): loaded
/// first, so that a missing or malformed cascade stops the program before
/// the sequence is read or anything is written.
std::shared_ptr<LandmarkSensor> landmark_sensor(const SlamOptions& options) {
  if (options.front_end.landmarks.cascade.empty()) return nullptr;
#ifdef HOROPTER_HAVE_RECOGNITION
  return std::make_shared<horopter::recognition::CascadeLandmarkSensor>(options.front_end.landmarks);
#else
  throw horopter::InvalidArgument("horopter slam: built without the recognition module: no landmark stage",
                                  {}, options.front_end.landmarks.cascade);
#endif
}

/// Per frame, what the landmark stage did.
struct LandmarkLog {
  struct Row {
    long frame = 0;
    LandmarkStageReport report;
  };
  std::vector<Row> rows;
  int relocalisations = 0;
};

RunLog run(const SequenceFolder& seq, const SlamOptions& options, const std::shared_ptr<LandmarkSensor>& sensor,
           const Start& start, long frames, std::unique_ptr<StereoSlam>& slam, LandmarkLog& landmarks,
           horopter::cli::Progress& progress) {
  RunLog log;
  if (sensor)
    slam = std::make_unique<StereoSlam>(seq.calibration(), options, start.head, options.initial.covariance(), sensor);
  else
    slam = std::make_unique<StereoSlam>(seq.calibration(), options, start.head);
  double prev_t = 0;
  for (long i = 0; i < frames; ++i) {
    const StereoFrame f = seq.frame(i);
    const double dt = i == 0 ? 0.0 : f.time - prev_t;
    prev_t = f.time;
    FrontEndReport rep = slam->process(f.left, f.right, dt, f.head_T_left, f.head_T_right);
    if (sensor) {
      landmarks.relocalisations += rep.landmarks.relocalised ? 1 : 0;
      landmarks.rows.push_back({i, rep.landmarks});
    }
    log.add(*slam, f.time, rep);
    progress.step();
  }
  progress.finish();
  return log;
}

/// OUT/landmarks.csv: the map's landmarks (world centre, normal, the
/// centre's standard deviations, sightings); OUT/landmark_frames.csv: the
/// stage per frame.
void write_landmarks(const fs::path& out, const StereoEkf& ekf, const LandmarkLog& log) {
  write_landmarks_csv((out / "landmarks.csv").string(), ekf);
  std::ofstream f(out / "landmark_frames.csv");
  f << "frame,ran,detections,pairs,failed,observations,invalid,accepted,added,rejected,lost,relocalised,fix_landmarks\n";
  for (const LandmarkLog::Row& r : log.rows) {
    const LandmarkStageReport& s = r.report;
    f << r.frame << ',' << int(s.ran) << ',' << s.detections << ',' << s.pairs << ',' << s.failed << ','
      << s.observations.size() << ',' << s.invalid << ',' << s.update.accepted << ',' << s.update.added << ','
      << s.update.rejected << ',' << int(s.lost) << ',' << int(s.relocalised) << ','
      << (s.relocalised && s.fix ? s.fix->matched : 0) << '\n';
  }
  if (!f) throw horopter::IoError("horopter slam: cannot write landmark_frames.csv", (out / "landmark_frames.csv").string());
}

void write_outputs(const fs::path& out, const RunLog& log, const StereoEkf& ekf, const SequenceFolder& seq,
                   const Start& start) {
  fs::create_directories(out);
  write_tum((out / "trajectory.tum").string(), log.trajectory);
  write_frame_log((out / "frames.csv").string(), log.frames);
  write_front_end_log((out / "frontend.csv").string(), log.front_end);
  write_timings((out / "timings.csv").string(), log.frames, log.front_end);
  write_map_ply((out / "map.ply").string(), ekf);
  save_map((out / "map.bin").string(), ekf);
  std::vector<Vec3> truth, map_points;
  for (std::size_t i = 0; i < seq.ground_truth().size() && i < log.trajectory.size(); ++i)
    truth.push_back(translation_of(seq.ground_truth()[i].world_T_head));
  for (const Feature& f : ekf.features()) map_points.push_back(ekf.feature_position(f.id));
  plot_trajectory_png((out / "trajectory.png").string(), log.frames, truth, map_points, start.world_up);
}

void print_summary(const RunLog& log, const StereoEkf& ekf) {
  double sum = 0, max = 0;
  for (const FrontEndRecord& r : log.front_end) {
    sum += r.total_us;
    max = std::max(max, r.total_us);
  }
  const std::size_t n = log.frames.size();
  std::printf("frames %zu, features in map %d, mean frame %.2f ms (max %.2f ms)\n", n, ekf.feature_count(),
              sum / 1000.0 / static_cast<double>(n), max / 1000.0);
  auto trace = [&](std::size_t i) { return log.frames[i].pose_covariance.bottomRightCorner<3, 3>().trace(); };
  std::size_t imax = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (trace(i) > trace(imax)) imax = i;
  std::printf("position covariance trace: max %.6g m^2 at frame %zu, final %.6g m^2\n", trace(imax), imax, trace(n - 1));
  if (ekf.variant() == Variant::Motor) {
    double me = 0;
    for (const FrameRecord& r : log.frames) me = std::max(me, r.motor_error);
    std::printf("max |M M~ - 1| over the run %.3g\n", me);
  }
}

/// Against the ground truth (when the folder has it): ATE, RPE, and the head
/// angles against the encoders for a head on a fixed base.
void evaluate(const fs::path& out, const RunLog& log, const SequenceFolder& seq) {
  if (seq.ground_truth().empty()) return;
  const std::vector<TimedPose> truth(seq.ground_truth().begin(),
                                     seq.ground_truth().begin() + static_cast<std::ptrdiff_t>(log.trajectory.size()));
  const TrajectoryErrors e = evaluate_trajectory(log.trajectory, truth);
  write_evaluation(out / "evaluation.json", e);
  std::printf("ATE RMSE %.4f m (no alignment), path length %.3f m, ATE/path %.3f %%, rotation RMSE %.3f deg, "
              "final position error %.4f m\n",
              e.ate_rmse, e.path_length, e.path_length > 0 ? 100 * e.ate_rmse / e.path_length : 0.0, e.rotation_rmse_deg,
              e.final_position_error);
  if (std::isnan(e.ate_sim3_rmse))
    std::printf("ATE RMSE after SE(3) alignment %.4f m, after Sim(3) alignment: none (the true positions stay at one point)\n",
                e.ate_se3_rmse);
  else
    std::printf("ATE RMSE after SE(3) alignment %.4f m, after Sim(3) alignment %.4f m (scale %.5f)\n", e.ate_se3_rmse,
                e.ate_sim3_rmse, e.sim3_scale);
  std::printf("RPE over 1 m: %zu pairs, translation RMSE %.4f m, rotation RMSE %.3f deg; over 1 s: %zu pairs, "
              "translation RMSE %.4f m, rotation RMSE %.3f deg\n",
              e.rpe_1m.pairs, e.rpe_1m.translation_rmse, e.rpe_1m.rotation_rmse_deg, e.rpe_1s.pairs,
              e.rpe_1s.translation_rmse, e.rpe_1s.rotation_rmse_deg);
  if (seq.joints().empty()) return;
  const std::vector<JointSample> joints(seq.joints().begin(),
                                        seq.joints().begin() + static_cast<std::ptrdiff_t>(log.trajectory.size()));
  double turn = 0;
  if (const auto a = compare_with_encoders(log.trajectory, truth, joints, &turn))
    std::printf("camera angles vs encoders (base fixed): pan RMS %.3f deg, tilt RMS %.3f deg\n", a->pan_rms_deg,
                a->tilt_rms_deg);
  else  // e.g. the corridor walk: the body turns, the comparison is meaningless
    std::printf("camera angles vs encoders: not reported, the head's base turns (by up to %.1f deg)\n", turn);
}

}  // namespace

int horopter::programs::slam(int argc, char** argv) {
  CLI::App app{"stereo EKF SLAM (horopter::slam) on a stereo image sequence folder"};
  return horopter::detail::guarded_main<CLI::ParseError>(argv[0], app, [&]() -> int {
    const Command c = parse_command_line(argc, argv, app);
    if (c.print_config) {
      std::cout << to_json(c.options);
      return 0;
    }
    if (c.sequence.empty() || c.out.empty()) throw horopter::InvalidArgument("horopter slam: give --sequence and --out");
    const std::shared_ptr<LandmarkSensor> sensor = landmark_sensor(c.options);
    const SequenceFolder seq(c.sequence);
    const long frames = c.max_frames > 0 ? std::min(c.max_frames, seq.size()) : seq.size();
    const Start start = start_of(seq);
    std::unique_ptr<StereoSlam> slam;
    LandmarkLog landmarks;
    horopter::cli::Progress progress(argv[0], frames, "frames", c.quiet, std::cerr);
    const RunLog log = run(seq, c.options, sensor, start, frames, slam, landmarks, progress);
    write_outputs(c.out, log, slam->filter(), seq, start);
    if (sensor) {
      write_landmarks(c.out, slam->filter(), landmarks);
      std::printf("landmarks in map %d, relocalisations %d\n", slam->filter().landmark_count(), landmarks.relocalisations);
    }
    print_summary(log, slam->filter());
    evaluate(c.out, log, seq);
    for (const std::string& s : seq.notes()) std::printf("note: %s\n", s.c_str());
    return 0;
  });
}
