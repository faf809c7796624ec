// horopter landmarks: Horopter's Viola–Jones cascade trainer (OpenCV 4 ships no
// opencv_createsamples / opencv_traincascade). The cascades it writes are
// OpenCV cascade XML files that cv::CascadeClassifier loads.
//
//   horopter landmarks create-samples --landmark IMG --backgrounds DIR --count N --out DIR
//       [--width 24 --height 24 --seed 1 --max-tilt 20 --max-roll 10 --noise 4 ...]
//       N samples DIR/000000.png ...: the landmark warped, lit and composited over backgrounds
//   horopter landmarks train --positives DIR --backgrounds DIR [--negatives DIR] --out cascade.xml
//       [--feature haar|lbp --mode basic|core|all --width 24 --height 24 --stages 10
//        --min-hit-rate 0.995 --max-false-alarm 0.5 --weight-trim-rate 0.95 --max-weak-count 100
//        --negatives-per-stage 0 --max-features 0 --seed 1 --threads 0 --resize --mirror --quiet]
//       per stage: weak classifiers, positives, negatives, hit rate, false alarms, time
//       (stdout); stages done, rate and ETA on stderr (not with --quiet);
//       the XML is rewritten after every stage (an interrupted run keeps its stages)
//   horopter landmarks evaluate --cascade cascade.xml --positives DIR --negatives DIR [--resize] [--stages N]
//       window-level hit rate and false-alarm rate, by Horopter's evaluator and by
//       cv::CascadeClassifier (detectMultiScale at the window size), and their agreement
//   horopter landmarks detect --cascade cascade.xml --image IMG [--out annotated.png]
//       [--scale-factor 1.1 --min-neighbors 3 --min-size 0]   cv::CascadeClassifier::detectMultiScale
//       [--windows-out DIR]   also every box, resized (bilinear) to the cascade's window, as
//       DIR/<image name>_<k>.png: with --min-neighbors 0 on images without the landmark these are
//       its hard negatives (false alarms) for a further training's --negatives
//   horopter landmarks locate --calib calib.yml --left-dir DL --right-dir DR --out landmarks.csv ...
//       the landmarks in 3D on a folder of stereo pairs (landmarks_locate.cpp)
// Images are read as 8-bit grey (*.png, *.jpg, *.jpeg, *.pgm, *.bmp, sorted by name).
// Errors (missing or malformed files, an empty training set, samples that do
// not have the window's size) print one line "horopter landmarks: error: ..." and exit with 1.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <opencv2/core/ocl.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include "image_files.hpp"
#include "horopter/detail/atomic_file.hpp"
#include "horopter/detail/grey.hpp"
#include "horopter/detail/program_main.hpp"
#include "horopter/error.hpp"
#include "horopter/recognition/cascade_samples.hpp"
#include "horopter/recognition/cascade_trainer.hpp"
#include "horopter/recognition/cascade_xml.hpp"
#include "landmarks_locate.hpp"
#include "programs.hpp"
#include "progress.hpp"

namespace fs = std::filesystem;
using namespace horopter::recognition;

namespace {

std::vector<fs::path> image_files(const fs::path& dir, const std::string& what) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw horopter::IoError("horopter landmarks: the " + what + " folder does not exist", dir.string());
  const std::vector<fs::path> out = horopter::cli::image_files_in(dir, "horopter landmarks");
  if (out.empty()) throw horopter::InvalidArgument("horopter landmarks: the " + what + " folder holds no image", dir.string());
  return out;
}

std::vector<cv::Mat> read_images(const fs::path& dir, const std::string& what) {
  std::vector<cv::Mat> out;
  for (const auto& f : image_files(dir, what)) out.push_back(horopter::detail::read_grey(f, "horopter landmarks"));
  return out;
}

// Windows of exactly `window` pixels (resized with area averaging when `resize`).
std::vector<cv::Mat> read_windows(const fs::path& dir, const std::string& what, cv::Size window, bool resize) {
  std::vector<cv::Mat> out;
  for (const auto& f : image_files(dir, what)) {
    cv::Mat g = horopter::detail::read_grey(f, "horopter landmarks");
    if (g.size() != window) {
      if (!resize)
        throw horopter::InvalidArgument("horopter landmarks: a " + what + " sample does not have the window size " +
                                            std::to_string(window.width) + "x" + std::to_string(window.height) +
                                            " (use --resize, or --width/--height)",
                                        f.string(), std::to_string(g.cols) + "x" + std::to_string(g.rows));
      cv::Mat r;
      cv::resize(g, r, window, 0, 0, g.cols > window.width ? cv::INTER_AREA : cv::INTER_LINEAR);
      g = r;
    }
    out.push_back(g);
  }
  return out;
}

void write_png(const fs::path& file, const cv::Mat& img) {
  std::vector<uchar> buf;
  if (!cv::imencode(".png", img, buf)) throw horopter::IoError("horopter landmarks: cannot encode the image", file.string());
  horopter::detail::write_stream_atomically(
      file, [&](std::ostream& o) { o.write(reinterpret_cast<const char*>(buf.data()), static_cast<std::streamsize>(buf.size())); },
      true);
}

void require_dir(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw horopter::IoError("horopter landmarks: the output folder does not exist", dir.string());
}

cv::CascadeClassifier load_opencv(const fs::path& file) {
  (void)read_cascade_xml(file);  // clear errors for missing or malformed files
  cv::CascadeClassifier cc;
  if (!cc.load(file.string())) throw horopter::IoError("horopter landmarks: cv::CascadeClassifier cannot load the cascade", file.string());
  return cc;
}

bool opencv_accepts(cv::CascadeClassifier& cc, const cv::Mat& w) {
  std::vector<cv::Rect> found;
  cc.detectMultiScale(w, found, 1.1, 0, 0, w.size(), w.size());
  return !found.empty();
}

}  // namespace

int horopter::programs::landmarks(int argc, char** argv) {
  CLI::App app{"Viola-Jones landmarks: cascade samples, training (OpenCV cascade XML), evaluation, detection, 3D landmarks"};
  app.require_subcommand(1, 1);
  return horopter::detail::guarded_main<CLI::ParseError>(argv[0], app, [&]() -> int {
    // create-samples
    auto* cs = app.add_subcommand("create-samples", "Positive samples from one landmark image over background images");
    fs::path landmark, backgrounds, samples_out;
    std::size_t count = 0;
    SampleSynthesisOptions so;
    cs->add_option("--landmark", landmark, "Image of the landmark")->required();
    cs->add_option("--backgrounds", backgrounds, "Folder of background images")->required();
    cs->add_option("--count", count, "Number of samples")->required()->check(CLI::PositiveNumber);
    cs->add_option("--out", samples_out, "Output folder (must exist)")->required();
    cs->add_option("--width", so.window.width, "Sample width")->capture_default_str();
    cs->add_option("--height", so.window.height, "Sample height")->capture_default_str();
    cs->add_option("--fill", so.fill, "Landmark size as a share of the window")->capture_default_str();
    cs->add_option("--max-tilt", so.max_tilt_deg, "Out-of-plane rotation limit (degrees)")->capture_default_str();
    cs->add_option("--max-roll", so.max_roll_deg, "In-plane rotation limit (degrees)")->capture_default_str();
    cs->add_option("--scale-jitter", so.scale_jitter, "Relative scale jitter")->capture_default_str();
    cs->add_option("--max-shift", so.max_shift, "Centre shift limit (share of the window)")->capture_default_str();
    cs->add_option("--gain-min", so.gain_min, "Smallest grey-level gain")->capture_default_str();
    cs->add_option("--gain-max", so.gain_max, "Largest grey-level gain")->capture_default_str();
    cs->add_option("--max-offset", so.max_offset, "Grey-level offset limit")->capture_default_str();
    cs->add_option("--noise", so.noise_sigma, "Gaussian noise std (grey levels)")->capture_default_str();
    cs->add_option("--seed", so.seed, "Random seed")->capture_default_str();

    // train
    auto* tr = app.add_subcommand("train", "Train a cascade and write it as OpenCV cascade XML");
    fs::path positives, train_bg, ready_negs, cascade_out;
    std::string feature = "haar", mode = "basic";
    int threads = 0;
    bool resize = false, mirror = false;
    CascadeTrainingOptions to;
    tr->add_option("--positives", positives, "Folder of positive windows")->required();
    tr->add_option("--backgrounds", train_bg, "Folder of background images (negatives are bootstrapped from them)");
    tr->add_option("--negatives", ready_negs, "Folder of ready-made negative windows (tried before the backgrounds)");
    tr->add_option("--out", cascade_out, "Cascade XML to write")->required();
    tr->add_option("--feature", feature, "haar or lbp")->check(CLI::IsMember({"haar", "lbp"}))->capture_default_str();
    tr->add_option("--mode", mode, "Haar set: basic, core or all (all: with 45-degree features)")
        ->check(CLI::IsMember({"basic", "core", "all"}))->capture_default_str();
    tr->add_option("--width", to.window.width, "Window width")->capture_default_str();
    tr->add_option("--height", to.window.height, "Window height")->capture_default_str();
    tr->add_option("--stages", to.stages, "Number of stages")->capture_default_str();
    tr->add_option("--min-hit-rate", to.params.min_hit_rate, "Per-stage minimum hit rate")->capture_default_str();
    tr->add_option("--max-false-alarm", to.params.max_false_alarm, "Per-stage maximum false-alarm rate")->capture_default_str();
    tr->add_option("--weight-trim-rate", to.params.weight_trim_rate, "Weight trimming")->capture_default_str();
    tr->add_option("--max-weak-count", to.params.max_weak_count, "Most stumps per stage")->capture_default_str();
    tr->add_option("--negatives-per-stage", to.negatives_per_stage, "Negatives per stage (0: twice the positives)")->capture_default_str();
    tr->add_option("--max-features", to.max_features, "Random feature subset per stage (0: all)")->capture_default_str();
    tr->add_option("--seed", to.seed, "Random seed")->capture_default_str();
    tr->add_option("--threads", threads, "Threads (0: all cores)")->capture_default_str();
    tr->add_flag("--resize", resize, "Resize samples that do not have the window size");
    tr->add_flag("--mirror", mirror, "Also train on the positives mirrored left-right");
    bool quiet = false;
    tr->add_flag("--quiet", quiet, "No progress output (stages done, rate, ETA on stderr)");

    // evaluate
    auto* ev = app.add_subcommand("evaluate", "Window-level hit rate and false alarms of a cascade");
    fs::path cascade_in, eval_pos, eval_neg;
    bool eval_resize = false;
    int eval_stages = 0;
    ev->add_option("--cascade", cascade_in, "Cascade XML")->required();
    ev->add_option("--stages", eval_stages, "Use only the first N stages (0: all)")->capture_default_str();
    ev->add_option("--positives", eval_pos, "Folder of positive windows")->required();
    ev->add_option("--negatives", eval_neg, "Folder of negative windows")->required();
    ev->add_flag("--resize", eval_resize, "Resize windows to the cascade's window size");

    // detect
    auto* de = app.add_subcommand("detect", "cv::CascadeClassifier::detectMultiScale on an image");
    fs::path det_cascade, det_image, det_out, det_windows;
    double scale_factor = 1.1;
    int min_neighbors = 3, min_size = 0;
    de->add_option("--cascade", det_cascade, "Cascade XML")->required();
    de->add_option("--image", det_image, "Image")->required();
    de->add_option("--out", det_out, "Annotated image to write (PNG)");
    de->add_option("--windows-out", det_windows, "Folder (must exist) for every box resized to the cascade's window");
    de->add_option("--scale-factor", scale_factor, "Scale step (> 1)")->capture_default_str();
    de->add_option("--min-neighbors", min_neighbors, "Grouping threshold")->capture_default_str();
    de->add_option("--min-size", min_size, "Smallest object width (px)")->capture_default_str();

    // locate: 3D landmarks of a folder of stereo pairs (landmarks_locate.cpp)
    horopter::cli::LocateCommand locate;
    auto* lo = horopter::cli::add_locate_subcommand(app, locate);

    app.parse(argc, argv);
    cv::ocl::setUseOpenCL(false);

    if (*lo) return horopter::cli::run_locate(locate);
    if (*cs) {
      require_dir(samples_out);
      const cv::Mat lm = horopter::detail::read_grey(landmark, "horopter landmarks");
      const auto samples = synthesize_positives(lm, read_images(backgrounds, "backgrounds"), count, so);
      for (std::size_t i = 0; i < samples.size(); ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "%06zu.png", i);
        write_png(samples_out / name, samples[i]);
      }
      std::cout << "wrote " << samples.size() << " samples of " << so.window.width << "x" << so.window.height << " to "
                << samples_out.string() << "\n";
      return 0;
    }
    if (*tr) {
      if (threads < 0) throw horopter::InvalidArgument("horopter landmarks: --threads must be >= 0", {}, std::to_string(threads));
      if (threads > 0) cv::setNumThreads(threads);
      if (train_bg.empty() && ready_negs.empty())
        throw horopter::InvalidArgument("horopter landmarks: train needs --backgrounds and/or --negatives");
      to.type = feature == "lbp" ? CascadeFeatureType::Lbp : CascadeFeatureType::Haar;
      to.haar_mode = mode == "all" ? HaarMode::All : mode == "core" ? HaarMode::Core : HaarMode::Basic;
      if (to.window.width < 3 || to.window.height < 3)
        throw horopter::InvalidArgument("horopter landmarks: the window must be at least 3x3", {},
                                        std::to_string(to.window.width) + "x" + std::to_string(to.window.height));
      auto pos = read_windows(positives, "positives", to.window, resize);
      if (mirror) {
        const std::size_t n = pos.size();
        for (std::size_t i = 0; i < n; ++i) {
          cv::Mat f;
          cv::flip(pos[i], f, 1);
          pos.push_back(f);
        }
      }
      std::vector<cv::Mat> bgs, ready;
      if (!train_bg.empty()) bgs = read_images(train_bg, "backgrounds");
      if (!ready_negs.empty()) ready = read_windows(ready_negs, "negatives", to.window, resize);
      NegativeSource negs(bgs, ready, to.seed);
      std::cout << "training a " << (to.type == CascadeFeatureType::Haar ? "HAAR " + mode : std::string("LBP")) << " cascade of "
                << to.stages << " stages, window " << to.window.width << "x" << to.window.height << ", " << pos.size()
                << " positives, " << cv::getNumThreads() << " threads\n";
      std::cout << "stage  weak  positives  negatives  hit_rate  false_alarm  cum_hit_rate  neg_acceptance  features  seconds\n";
      // Progress on stderr: the ETA takes the stages so far as the measure
      // (later stages take longer: their negatives are harder to find).
      horopter::cli::Progress progress{std::string(argv[0]) + " train", to.stages, "stages", quiet, std::cerr};
      to.on_stage = [&cascade_out, &progress](const StageReport& r, const CascadeModel& so_far) {
        std::printf("%5d  %4d  %9zu  %9zu  %8.4f  %11.4f  %12.4f  %14.3g  %8zu  %7.2f\n", r.stage, r.weak_count, r.positives,
                    r.negatives, r.hit_rate, r.false_alarm, r.cumulative_hit_rate, r.negative_acceptance, r.features, r.seconds);
        std::fflush(stdout);
        write_cascade_xml(so_far, cascade_out);  // the stages so far, complete or not at all
        progress.step();
      };
      const auto t0 = std::chrono::steady_clock::now();
      const auto res = train_cascade(pos, negs, to);
      const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      progress.finish();
      if (res.positives_gated > 0)
        std::cout << "note: " << res.positives_gated << " positives are flat (std <= 10): OpenCV's Haar evaluator rejects them\n";
      if (!res.stopped_early.empty()) std::cout << "stopped after " << res.stages.size() << " stages: " << res.stopped_early << "\n";
      write_cascade_xml(res.model, cascade_out);
      std::printf("wrote %s: %zu stages, %zu features, %.1f s\n", cascade_out.string().c_str(), res.model.stages.size(),
                  res.model.feature_count(), secs);
      return 0;
    }
    if (*ev) {
      CascadeModel m = read_cascade_xml(cascade_in);
      if (eval_stages < 0 || eval_stages > static_cast<int>(m.stages.size()))
        throw horopter::InvalidArgument("horopter landmarks: --stages must be in [0, " + std::to_string(m.stages.size()) + "]", {},
                                        std::to_string(eval_stages));
      fs::path cascade_file = cascade_in;
      fs::path tmp;
      if (eval_stages > 0 && eval_stages < static_cast<int>(m.stages.size())) {
        // OpenCV reads the first N stages from a file of its own
        m.stages.resize(static_cast<std::size_t>(eval_stages));
        tmp = fs::temp_directory_path() / ("horopter_landmarks_" + std::to_string(::getpid()) + ".xml");
        write_cascade_xml(m, tmp);
        cascade_file = tmp;
      }
      cv::CascadeClassifier cc = load_opencv(cascade_file);
      if (!tmp.empty()) fs::remove(tmp);
      std::printf("%zu stages\n", m.stages.size());
      CascadeEvaluator ours(m);
      const int all = static_cast<int>(m.stages.size());
      std::size_t agree = 0, total = 0;
      for (int cls = 0; cls < 2; ++cls) {
        const auto ws = read_windows(cls == 0 ? eval_pos : eval_neg, cls == 0 ? "positives" : "negatives", m.window, eval_resize);
        std::size_t a_ours = 0, a_cv = 0;
        for (const auto& w : ws) {
          const bool o = ours.run_window(w) == all, c = opencv_accepts(cc, w);
          a_ours += o ? 1 : 0;
          a_cv += c ? 1 : 0;
          agree += o == c ? 1 : 0;
          ++total;
        }
        std::printf("%s: %zu windows, accepted %zu (%.4f) by Horopter's evaluator, %zu (%.4f) by cv::CascadeClassifier\n",
                    cls == 0 ? "positives (hit rate)" : "negatives (false-alarm rate)", ws.size(), a_ours,
                    static_cast<double>(a_ours) / ws.size(), a_cv, static_cast<double>(a_cv) / ws.size());
      }
      std::printf("agreement: %zu / %zu windows\n", agree, total);
      return 0;
    }
    if (*de) {
      if (!(scale_factor > 1.0)) throw horopter::InvalidArgument("horopter landmarks: --scale-factor must be > 1", {}, std::to_string(scale_factor));
      if (!det_windows.empty()) require_dir(det_windows);
      cv::CascadeClassifier cc = load_opencv(det_cascade);
      const cv::Mat img = horopter::detail::read_grey(det_image, "horopter landmarks");
      std::vector<cv::Rect> found;
      cc.detectMultiScale(img, found, scale_factor, min_neighbors, 0, cv::Size(min_size, min_size));
      std::cout << found.size() << " detections\n";
      for (const auto& r : found) std::cout << r.x << " " << r.y << " " << r.width << " " << r.height << "\n";
      if (!det_out.empty()) {
        cv::Mat vis;
        cv::cvtColor(img, vis, cv::COLOR_GRAY2BGR);
        for (const auto& r : found) cv::rectangle(vis, r, cv::Scalar(0, 255, 0), 2);
        write_png(det_out, vis);
      }
      if (!det_windows.empty()) {
        const cv::Size window = read_cascade_xml(det_cascade).window;
        for (std::size_t k = 0; k < found.size(); ++k) {
          cv::Mat w;
          cv::resize(img(found[k] & cv::Rect(0, 0, img.cols, img.rows)), w, window, 0, 0, cv::INTER_LINEAR);
          write_png(det_windows / (det_image.stem().string() + "_" + std::to_string(k) + ".png"), w);
        }
      }
      return 0;
    }
    return 1;
  });
}
