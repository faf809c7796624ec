// horopter stereo: the stereo pipeline of Sec. 4.3 on real image pairs.
//
//   horopter stereo calibrate --pairs DIR [--board 9x6] [--square 0.025]
//       [--left-names 'left*'] [--right-names 'right*'] [--max-rms 5] --out calib.yml
//       chessboard calibration from DIR/left*.{jpg,png} + DIR/right*.{jpg,png}
//       (MRPT-style names: --left-names '*_left' --right-names '*_right');
//       paired by sorted name; an RMS above 2 px is a warning, above --max-rms
//       an error (nothing written: mis-paired images give tens of pixels)
//   horopter stereo match --calib calib.yml (--left L --right R | --left-dir DL --right-dir DR)
//       [--roi x,y,w,h] [--points canny|corners] [--preset paper|middlebury] [--dmin 0 --dmax 63]
//       [--window 11] [--sigma 0.5] [--share 0.9] --out DIR
//       per pair: <stem>_matches.csv, <stem>_cloud.ply (per-point covariance trace),
//       <stem>_disparity.png; the landmark's centre of gravity, covering sphere and
//       plane on stdout. Every file is written to a temporary name and renamed.
//   horopter stereo --print-config [subcommand options]   the options as JSON (for --config FILE)
// The options: their defaults, then the --config file, then the command line
// (--preset replaces the whole matcher, the matcher flags then change it).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include <CLI/CLI.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "image_files.hpp"
#include "horopter/detail/atomic_file.hpp"
#include "horopter/detail/json.hpp"
#include "horopter/detail/program_main.hpp"
#include "horopter/error.hpp"
#include "horopter/stereo.hpp"
#include "programs.hpp"

namespace fs = std::filesystem;
using namespace horopter::stereo;

namespace {

/// Shell-style match of a whole name: '*' any run of characters, '?' one.
bool glob_match(const std::string& pattern, const std::string& name) {
  std::size_t p = 0, n = 0, star = std::string::npos, mark = 0;
  while (n < name.size()) {
    if (p < pattern.size() && (pattern[p] == '?' || pattern[p] == name[n])) {
      ++p;
      ++n;
    } else if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      mark = n;
    } else if (star != std::string::npos) {
      p = star + 1;
      n = ++mark;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

/// The images of `dir` (image_files.hpp) whose name without the
/// extension matches `stem_pattern` ("" or "*": every image), sorted by name.
std::vector<fs::path> images_matching(const fs::path& dir, const std::string& stem_pattern) {
  std::vector<fs::path> out;
  for (const fs::path& p : horopter::cli::image_files_in(dir, "horopter stereo"))
    if (stem_pattern.empty() || glob_match(stem_pattern, p.stem().string())) out.push_back(p);
  return out;
}

void write_atomic(const fs::path& file, const std::string& text) {
  horopter::detail::write_stream_atomically(file, [&](std::ostream& o) { o << text; }, true);
}

void write_png_atomic(const fs::path& file, const cv::Mat& img) {
  std::vector<uchar> buf;
  if (!cv::imencode(".png", img, buf)) throw horopter::IoError("horopter stereo: cannot encode the image", file.string());
  horopter::detail::write_stream_atomically(
      file, [&](std::ostream& o) { o.write(reinterpret_cast<const char*>(buf.data()), static_cast<std::streamsize>(buf.size())); },
      true);
}

cv::Rect parse_roi(const std::string& s, cv::Size size) {
  if (s.empty()) return {0, 0, size.width, size.height};
  int x, y, w, h;
  char c1, c2, c3;
  std::istringstream in(s);
  if (!(in >> x >> c1 >> y >> c2 >> w >> c3 >> h) || c1 != ',' || c2 != ',' || c3 != ',')
    throw horopter::InvalidArgument("horopter stereo: --roi must be x,y,w,h", {}, s);
  return {x, y, w, h};
}

/// The options of both subcommands (not the files): what --config reads and --print-config writes.
struct CalibrateOptions {
  std::string board = "9x6";  ///< inner corners WxH
  double square = 0.025;      ///< square size (unit of T)
  std::string left_names = "left*";    ///< left images: pattern of the name without extension
  std::string right_names = "right*";  ///< right images
  double max_rms = 5.0;  ///< px: a stereo RMS above it is an error (above 2 px: a warning)
};
struct MatchOptions {
  std::string roi;            ///< x,y,w,h in the rectified left image ("": the whole image)
  std::string points = "canny";  ///< canny or corners
  int max_corners = 2000;
  double sigma = 0.5, share = 0.9, plane_threshold = 0.005;
  ZnccParams matcher = ZnccParams::paper();
};
struct Options {
  CalibrateOptions calibrate;
  MatchOptions match;
};

template <class P, class V>
  requires std::is_same_v<std::remove_const_t<P>, CalibrateOptions>
void visit_fields(P& p, V&& v) {
  v("board", p.board);
  v("square", p.square);
  v("left_names", p.left_names);
  v("right_names", p.right_names);
  v("max_rms", p.max_rms);
}
template <class P, class V>
  requires std::is_same_v<std::remove_const_t<P>, MatchOptions>
void visit_fields(P& p, V&& v) {
  v("roi", p.roi);
  v("points", p.points);
  v("max_corners", p.max_corners);
  v("sigma", p.sigma);
  v("share", p.share);
  v("plane_threshold", p.plane_threshold);
  v("matcher", p.matcher);
}
template <class P, class V>
  requires std::is_same_v<std::remove_const_t<P>, Options>
void visit_fields(P& p, V&& v) {
  v("calibrate", p.calibrate);
  v("match", p.match);
}

int run_calibrate(const fs::path& dir, const CalibrateOptions& o, const fs::path& out) {
  int bw = 0, bh = 0;
  if (std::sscanf(o.board.c_str(), "%dx%d", &bw, &bh) != 2)
    throw horopter::InvalidArgument("horopter stereo: --board must be WxH", {}, o.board);
  const ChessboardOptions co{{bw, bh}, o.square, 0.0};
  validate(co);  // before any folder is listed or image read
  if (!(o.max_rms > 0) || !std::isfinite(o.max_rms))
    throw horopter::InvalidArgument("horopter stereo: max_rms must be finite and > 0", {}, std::to_string(o.max_rms));
  if (o.left_names == o.right_names)
    throw horopter::InvalidArgument("horopter stereo: left_names and right_names must differ", {}, o.left_names);
  const auto L = images_matching(dir, o.left_names), R = images_matching(dir, o.right_names);
  if (L.size() != R.size() || L.empty())
    throw horopter::InvalidArgument("horopter stereo: the folder must hold as many left as right images (names '" + o.left_names +
                                        "' and '" + o.right_names + "', without the extension)",
                                    dir.string(), std::to_string(L.size()) + " left, " + std::to_string(R.size()) + " right");
  std::vector<std::pair<fs::path, fs::path>> pairs;
  for (std::size_t i = 0; i < L.size(); ++i) {
    for (const auto& r : R)
      if (r == L[i]) throw horopter::InvalidArgument("horopter stereo: an image matches both name patterns", r.string());
    pairs.emplace_back(L[i], R[i]);
  }
  const auto c = calibrate_chessboard(pairs, co);
  for (const auto& f : c.failures) std::cout << "left out: " << f.file.string() << ": " << f.reason << "\n";
  std::cout << "calibrated from " << c.used.size() << " pairs: RMS " << c.rms << " px (left alone " << c.rms_left
            << ", right alone " << c.rms_right << "); baseline " << cv::norm(c.calib.T) << "\n";
  // A stereo RMS far above each camera's own is what mis-paired images give
  // (each camera calibrates well, the pairs disagree on R, T).
  if (!(c.rms <= o.max_rms)) {
    std::ostringstream m;
    m << "horopter stereo: the stereo RMS reprojection error is above max_rms " << o.max_rms << " px (left alone "
      << c.rms_left << " px, right alone " << c.rms_right
      << " px); are the left and right images paired by name? Nothing written";
    throw horopter::InvalidArgument(m.str(), dir.string(), std::to_string(c.rms));
  }
  if (c.rms > 2.0)
    std::cerr << "horopter stereo: warning: the stereo RMS reprojection error is " << c.rms
              << " px (above 2 px): check the board size, the pairing and the images\n";
  write_calibration(out, c.calib);
  std::cout << "wrote " << out.string() << "\n";
  return 0;
}

struct MatchFiles {
  fs::path calib, left, right, left_dir, right_dir, out;
};

int run_match(const MatchFiles& io, const MatchOptions& o) {
  std::vector<std::string> notes;
  StereoCalibration calib = read_calibration(io.calib, &notes);
  for (const auto& n : notes) std::cout << "note: " << n << "\n";
  std::vector<std::pair<fs::path, fs::path>> pairs;
  if (!io.left.empty() || !io.right.empty()) {
    if (io.left.empty() || io.right.empty()) throw horopter::InvalidArgument("horopter stereo: give both --left and --right");
    pairs.emplace_back(io.left, io.right);
  } else {
    const auto L = images_matching(io.left_dir, ""), R = images_matching(io.right_dir, "");
    if (L.size() != R.size() || L.empty())
      throw horopter::InvalidArgument("horopter stereo: --left-dir and --right-dir must hold the same number of images");
    for (std::size_t i = 0; i < L.size(); ++i) pairs.emplace_back(L[i], R[i]);
  }
  if (o.points != "canny" && o.points != "corners")
    throw horopter::InvalidArgument("horopter stereo: points must be canny or corners", {}, o.points);
  validate(o.matcher);  // a bad matcher stops before anything is read or written
  // The landmark options too: they are used after the first pair's files are written.
  if (!(o.share > 0 && o.share <= 1))
    throw horopter::InvalidArgument("horopter stereo: share must be in (0, 1]", {}, std::to_string(o.share));
  if (!(o.plane_threshold > 0) || !std::isfinite(o.plane_threshold))
    throw horopter::InvalidArgument("horopter stereo: plane_threshold must be finite and > 0", {},
                                    std::to_string(o.plane_threshold));
  if (!(o.sigma >= 0) || !std::isfinite(o.sigma))
    throw horopter::InvalidArgument("horopter stereo: sigma must be finite and >= 0", {}, std::to_string(o.sigma));
  if (o.max_corners < 1)
    throw horopter::InvalidArgument("horopter stereo: max_corners must be >= 1", {}, std::to_string(o.max_corners));
  if (!fs::is_directory(io.out)) throw horopter::IoError("horopter stereo: the output folder does not exist", io.out.string());
  // Read every image first: a bad input stops before anything is written.
  std::vector<std::pair<cv::Mat, cv::Mat>> images;
  for (const auto& [l, r] : pairs) images.emplace_back(read_grey(l), read_grey(r));
  resolve_image_size(calib, images.front().first.size());
  for (const auto& [l, r] : images) check_pair(calib, l, r);
  const Rectification rect = make_rectification(calib);
  Eigen::Matrix4d Q;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) Q(i, j) = rect.Q.at<double>(i, j);
  // A disparity beyond the image width cannot match: clamp d_max to width - 1.
  ZnccParams zp = o.matcher;
  if (zp.d_max > calib.image_size->width - 1) {
    std::cout << "note: dmax " << zp.d_max << " is beyond the image width; using " << calib.image_size->width - 1 << "\n";
    zp.d_max = calib.image_size->width - 1;
    if (zp.d_min > zp.d_max)
      throw horopter::InvalidArgument("horopter stereo: dmin is beyond the image width", {}, std::to_string(zp.d_min));
  }
  const cv::Rect roi = parse_roi(o.roi, *calib.image_size);
  if (roi.width <= 0 || roi.height <= 0 || (roi & cv::Rect(cv::Point(), *calib.image_size)) != roi)
    throw horopter::InvalidArgument("horopter stereo: --roi is empty or not inside the image", {}, o.roi);
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const auto [l, r] = rectify_pair(rect, images[k].first, images[k].second);
    const auto pts = o.points == "corners" ? shi_tomasi_corners(l, roi, {o.max_corners, 0.01, 5.0, 3}) : canny_points(l, roi);
    MatchStats st;
    const auto matches = ZnccMatcher(l, r, zp).match_rectified(pts, &st);
    std::ostringstream csv, ply;
    csv << "index,x_left,y_left,x_right,y_right,disparity,score,X,Y,Z,cov_trace\n";
    std::vector<Eigen::Vector3d> cloud;
    std::vector<double> traces;
    for (const auto& m : matches) {
      const auto t = triangulate_disparity(Q, m.left.x, m.left.y, m.disparity, o.sigma);
      if (!t) continue;
      cloud.push_back(t->X);
      traces.push_back(t->cov.trace());
      csv << m.index << ',' << m.left.x << ',' << m.left.y << ',' << m.right.x << ',' << m.right.y << ',' << m.disparity << ','
          << m.score << ',' << t->X.x() << ',' << t->X.y() << ',' << t->X.z() << ',' << t->cov.trace() << '\n';
    }
    ply << "ply\nformat ascii 1.0\ncomment horopter horopter stereo: rectified left camera frame, units of T\n"
        << "element vertex " << cloud.size() << "\nproperty float x\nproperty float y\nproperty float z\n"
        << "property float cov_trace\nend_header\n";
    for (std::size_t i = 0; i < cloud.size(); ++i)
      ply << cloud[i].x() << ' ' << cloud[i].y() << ' ' << cloud[i].z() << ' ' << traces[i] << '\n';
    // Disparity visualisation: matched points coloured by disparity over the rectified left image.
    cv::Mat vis;
    cv::cvtColor(l, vis, cv::COLOR_GRAY2BGR);
    cv::Mat lut(1, 256, CV_8UC1);
    for (int i = 0; i < 256; ++i) lut.at<uchar>(i) = static_cast<uchar>(i);
    cv::Mat colours;
    cv::applyColorMap(lut, colours, cv::COLORMAP_JET);
    for (const auto& m : matches) {
      const double a = (m.disparity - zp.d_min) / std::max(1, zp.d_max - zp.d_min);
      const auto c = colours.at<cv::Vec3b>(0, std::clamp(static_cast<int>(a * 255), 0, 255));
      cv::circle(vis, m.left, 1, cv::Scalar(c[0], c[1], c[2]), cv::FILLED);
    }
    cv::rectangle(vis, roi, cv::Scalar(255, 255, 255));
    const std::string stem = pairs[k].first.stem().string();
    write_atomic(io.out / (stem + "_matches.csv"), csv.str());
    write_atomic(io.out / (stem + "_cloud.ply"), ply.str());
    write_png_atomic(io.out / (stem + "_disparity.png"), vis);
    std::cout << stem << ": " << pts.size() << " points, " << matches.size() << " matched (border " << st.border
              << ", no texture " << st.no_texture << ", low score " << st.low_score << ", at bound " << st.at_bound
              << ", not unique " << st.not_unique << ", left-right " << st.lr_failed << ")\n";
    // A range that misses the true disparities leaves most points unmatched
    // and piles the best scores at its bounds: say so (the output stays).
    const std::size_t tried = pts.size() - st.border - st.no_texture;
    if (tried >= 50 && (st.at_bound * 5 >= tried || matches.size() * 10 < tried))
      std::cerr << "horopter stereo: warning: " << stem << ": " << st.at_bound << " of " << tried
                << " textured points had their best score at a bound of the disparity range [" << zp.d_min << ", "
                << zp.d_max << "] and " << matches.size() << " matched: the true disparities may lie outside it (--dmin, --dmax)\n";
    if (cloud.size() >= 3) {
      const auto g = landmark_geometry(cloud, o.share, o.plane_threshold);
      std::cout << "  centre of gravity " << g.centre_of_gravity.transpose() << "; covering sphere radius "
                << g.sphere.radius << " (" << g.sphere.inside << " of " << cloud.size() << " points)\n";
      if (g.plane)
        std::cout << "  plane normal " << g.plane->normal.transpose() << ", d " << g.plane->d << ", "
                  << g.plane->inliers.size() << " inliers, RMS " << g.plane->rms << "\n";
    }
  }
  return 0;
}

}  // namespace

int horopter::programs::stereo(int argc, char** argv) {
  CLI::App app{"Horopter stereo: calibration, ZNCC matching, triangulation and landmark geometry (Sec. 4.3)"};
  return horopter::detail::guarded_main<CLI::ParseError>(argv[0], app, [&]() -> int {
    // Defaults, then the --config file, then the command line.
    Options opt;
    if (const std::string f = horopter::detail::config_argument(argc, argv); !f.empty())
      opt = horopter::detail::options_from_text<Options>(horopter::detail::read_text_file(f, "horopter stereo config"),
                                                         "horopter stereo config", f);
    std::string config, preset;
    bool print_config = false;
    app.add_option("--config", config, "options file (JSON, as --print-config writes it)");
    app.add_flag("--print-config", print_config, "print the options as JSON and exit");
    app.require_subcommand(0, 1);
    fs::path pairs_dir, calib_out;
    auto* cal = app.add_subcommand("calibrate", "Stereo calibration from chessboard pairs (left*/right* images)");
    cal->fallthrough();  // --config / --print-config after the subcommand too
    cal->add_option("--pairs", pairs_dir, "Folder with left*.jpg|png and right*.jpg|png");
    cal->add_option("--board", opt.calibrate.board, "Inner corners WxH")->capture_default_str();
    cal->add_option("--square", opt.calibrate.square, "Square size (unit of T)")->capture_default_str();
    cal->add_option("--left-names", opt.calibrate.left_names, "Left images: name without extension, * and ? wildcards")
        ->capture_default_str();
    cal->add_option("--right-names", opt.calibrate.right_names, "Right images: name without extension")->capture_default_str();
    cal->add_option("--max-rms", opt.calibrate.max_rms, "Largest stereo RMS reprojection error accepted (px)")
        ->capture_default_str();
    cal->add_option("--out", calib_out, "Calibration file to write (.yml or .xml)");
    MatchFiles io;
    MatchOptions& o = opt.match;
    int window = 0, subpixel_window = -1, dmin = 0, dmax = 0;
    bool slanted = false, symmetric = false;
    double robust = 0;
    auto* mat = app.add_subcommand("match", "Match, triangulate and describe a landmark region");
    mat->fallthrough();
    mat->add_option("--calib", io.calib, "Stereo calibration (OpenCV YAML/XML)");
    auto* l = mat->add_option("--left", io.left, "Left image");
    mat->add_option("--right", io.right, "Right image");
    auto* ld = mat->add_option("--left-dir", io.left_dir, "Folder of left images (paired by sorted name)");
    mat->add_option("--right-dir", io.right_dir, "Folder of right images");
    l->excludes(ld);
    mat->add_option("--roi", o.roi, "Region of interest x,y,w,h in the rectified left image");
    mat->add_option("--points", o.points, "canny or corners")->check(CLI::IsMember({"canny", "corners"}))->capture_default_str();
    mat->add_option("--preset", preset, "Matcher preset (replaces the matcher): paper, epipolar, middlebury")
        ->check(CLI::IsMember({"paper", "epipolar", "middlebury"}));
    auto* o_dmin = mat->add_option("--dmin", dmin, "Smallest disparity (px)");
    auto* o_dmax = mat->add_option("--dmax", dmax, "Largest disparity (px)");
    auto* o_window = mat->add_option("--window", window, "ZNCC window size (odd)");
    auto* o_sub = mat->add_option("--subpixel-window", subpixel_window, "Window of the sub-pixel step (odd; 0 = --window)");
    auto* o_slanted = mat->add_flag("--slanted", slanted, "Sub-pixel step on a slanted window (d + a u + b v)");
    auto* o_symmetric = mat->add_flag("--symmetric", symmetric, "Average the forward and backward sub-pixel estimates");
    auto* o_robust = mat->add_option("--robust", robust, "Cauchy constant of the robust sub-pixel step (0 = off, 2.385 usual)");
    mat->add_option("--sigma", o.sigma, "Pixel noise std for the covariance (px)")->capture_default_str();
    mat->add_option("--share", o.share, "Share of points inside the covering sphere")->capture_default_str();
    mat->add_option("--plane-threshold", o.plane_threshold, "Plane inlier distance (unit of T)")->capture_default_str();
    mat->add_option("--out", io.out, "Output folder (must exist)");
    app.parse(argc, argv);
    // The matcher: --preset replaces it, then the flags given change it.
    ZnccParams& zp = o.matcher;
    if (!preset.empty()) zp = ZnccParams::preset(preset);
    if (*o_window) {
      if (window < 3 || window % 2 == 0) throw horopter::InvalidArgument("horopter stereo: --window must be odd and >= 3", {}, std::to_string(window));
      zp.half_window = window / 2;
    }
    if (*o_sub) {
      if (subpixel_window != 0 && (subpixel_window < 3 || subpixel_window % 2 == 0))
        throw horopter::InvalidArgument("horopter stereo: --subpixel-window must be 0 or odd and >= 3", {},
                                        std::to_string(subpixel_window));
      zp.subpixel_half_window = subpixel_window / 2;
    }
    if (*o_dmin) zp.d_min = dmin;
    if (*o_dmax) zp.d_max = dmax;
    if (*o_slanted) zp.slanted_subpixel = slanted;
    if (*o_symmetric) zp.symmetric_subpixel = symmetric;
    if (*o_robust) zp.robust_subpixel = robust;
    validate(zp);
    if (print_config) {
      std::cout << horopter::detail::options_to_text(opt);
      return 0;
    }
    if (*cal) {
      if (pairs_dir.empty() || calib_out.empty()) throw horopter::InvalidArgument("horopter stereo: calibrate needs --pairs and --out");
      return run_calibrate(pairs_dir, opt.calibrate, calib_out);
    }
    if (*mat) {
      if (io.calib.empty() || io.out.empty()) throw horopter::InvalidArgument("horopter stereo: match needs --calib and --out");
      return run_match(io, o);
    }
    throw horopter::InvalidArgument("horopter stereo: give a subcommand (calibrate or match) or --print-config");
  });
}
