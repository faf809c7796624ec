// horopter visual-space: a rectified stereo pair (or a disparity map) and its
// calibration in; the cyclopean view and the 3D log-polar voxel grid summary
// out (the 2D cortical image of an image is `horopter retina`)
// (docs/binocular.md, "Example program"). Every output is written to a
// temporary file and renamed. --print-config prints the options as JSON (for
// --config FILE): their defaults, then the file, then the command line.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <string>
#include <type_traits>
#include <utility>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "horopter/binocular.hpp"
#include "horopter/camera/stereo_calibration.hpp"
#include "horopter/detail/atomic_file.hpp"
#include "horopter/detail/grey.hpp"
#include "horopter/detail/json.hpp"
#include "horopter/detail/program_main.hpp"
#include "programs.hpp"

using namespace horopter;
using namespace horopter::binocular;

namespace {

void write_text_atomic(const std::filesystem::path& path, const std::string& text) {
  horopter::detail::write_stream_atomically(path, [&](std::ostream& f) { f << text; }, true);
}

/// The largest grid_bins: kMaxGridBins^3 = LogPolarGrid::kMaxCells.
constexpr int kMaxGridBins = 512;
static_assert(std::size_t{kMaxGridBins} * kMaxGridBins * kMaxGridBins == LogPolarGrid::kMaxCells);

/// The options (not the files): what --config reads and --print-config writes.

struct ViewConfig {
  double disparity_scale = 1.0;  ///< stored value per pixel of disparity (16 for SGBM PNGs)
  double focal = 0;              ///< px (without a calibration file)
  double cx = -1, cy = -1;       ///< px; -1: the image centre
  double baseline = 0;           ///< m (without a calibration file)
  double doffs = 0;              ///< disparity offset cx' - cx (px)
  double fixation_depth = 0;     ///< draw the Vieth-Mueller circle of a fixation at this depth (m; 0: none)
  int num_disparities = 128;     ///< cv::StereoSGBM numDisparities (multiple of 16)
  int sgbm_block = 5;            ///< cv::StereoSGBM block size
  int grid_bins = 32;            ///< cells per axis of the (sigma, tau, kappa) grid, in [1, kMaxGridBins]
};

template <class P, class V>
  requires std::is_same_v<std::remove_const_t<P>, ViewConfig>
void visit_fields(P& p, V&& v) {
  v("disparity_scale", p.disparity_scale);
  v("focal", p.focal);
  v("cx", p.cx);
  v("cy", p.cy);
  v("baseline", p.baseline);
  v("doffs", p.doffs);
  v("fixation_depth", p.fixation_depth);
  v("num_disparities", p.num_disparities);
  v("sgbm_block", p.sgbm_block);
  v("grid_bins", p.grid_bins);
}

}  // namespace

int horopter::programs::visual_space(int argc, char** argv) {
  CLI::App app{"Horopter visual space: cyclopean view and 3D log-polar voxel grid of a stereo pair or disparity map"};
  return horopter::detail::guarded_main<CLI::ParseError>(argv[0], app, [&]() -> int {
    // Defaults, then the --config file, then the command line.
    ViewConfig c;
    if (const std::string f = horopter::detail::config_argument(argc, argv); !f.empty())
      c = horopter::detail::options_from_text<ViewConfig>(horopter::detail::read_text_file(f, "horopter visual-space config"),
                                                          "horopter visual-space config", f);
    std::string left, right, disparity_path, calib, out, config;
    bool print_config = false;
    app.add_option("--config", config, "options file (JSON, as --print-config writes it)");
    app.add_flag("--print-config", print_config, "print the options as JSON and exit");
    app.add_option("--left", left, "rectified left image")->check(CLI::ExistingFile);
    app.add_option("--right", right, "rectified right image (disparity by cv::StereoSGBM when --disparity is absent)")
        ->check(CLI::ExistingFile);
    app.add_option("--disparity", disparity_path, "disparity map (pixels x --disparity-scale; 0 = unknown)")
        ->check(CLI::ExistingFile);
    app.add_option("--disparity-scale", c.disparity_scale, "stored value per pixel of disparity (16 for SGBM PNGs)")
        ->check(CLI::PositiveNumber);
    app.add_option("--calib", calib, "OpenCV YAML/XML with the 4x4 reprojection matrix Q of cv::stereoRectify")
        ->check(CLI::ExistingFile);
    app.add_option("--focal", c.focal, "focal length [px] (without --calib)");
    app.add_option("--cx", c.cx, "principal point x [px] (default: image centre)");
    app.add_option("--cy", c.cy, "principal point y [px] (default: image centre)");
    app.add_option("--baseline", c.baseline, "baseline [m] (without --calib)");
    app.add_option("--doffs", c.doffs, "disparity offset cx' - cx [px]: Z = f B / (d + doffs)");
    app.add_option("--fixation-depth", c.fixation_depth, "draw the Vieth-Mueller circle of a fixation at this depth [m]");
    app.add_option("--num-disparities", c.num_disparities, "StereoSGBM numDisparities (multiple of 16)");
    app.add_option("--grid-bins", c.grid_bins, "cells per axis of the (sigma, tau, kappa) grid, fitted to the data")
        ->check(CLI::PositiveNumber);
    app.add_option("--out", out, "output folder (created)");
    app.parse(argc, argv);
    for (const auto& [name, v] : {std::pair<const char*, double>{"focal", c.focal}, {"cx", c.cx}, {"cy", c.cy},
                                  {"baseline", c.baseline}, {"doffs", c.doffs}, {"disparity_scale", c.disparity_scale},
                                  {"fixation_depth", c.fixation_depth}})
      if (!std::isfinite(v))
        throw InvalidArgument(std::string("horopter visual-space: ") + name + " must be finite", {}, std::to_string(v));
    if (!(c.disparity_scale > 0)) throw InvalidArgument("horopter visual-space: disparity_scale must be > 0", {}, std::to_string(c.disparity_scale));
    // Every option's range before any file is read or written (docs/inputs.md).
    if (c.grid_bins < 1 || c.grid_bins > kMaxGridBins)
      throw InvalidArgument("horopter visual-space: grid_bins must be in [1, 512] (512^3 cells is LogPolarGrid's budget)", {},
                            std::to_string(c.grid_bins));
    if (c.num_disparities < 16 || c.num_disparities > 4096 || c.num_disparities % 16 != 0)
      throw InvalidArgument("horopter visual-space: num_disparities must be a positive multiple of 16, at most 4096", {},
                            std::to_string(c.num_disparities));
    if (c.sgbm_block < 1 || c.sgbm_block % 2 == 0)
      throw InvalidArgument("horopter visual-space: sgbm_block must be odd and >= 1", {}, std::to_string(c.sgbm_block));
    if (print_config) {
      std::cout << horopter::detail::options_to_text(c);
      return 0;
    }
    if (left.empty() || out.empty()) throw InvalidArgument("horopter visual-space: give --left and --out");
    RectifiedCamera cam{c.focal, c.cx, c.cy, c.baseline, c.doffs};
    const double disparity_scale = c.disparity_scale, fixation_depth = c.fixation_depth;
    const int num_disp = c.num_disparities, block = c.sgbm_block, grid_bins = c.grid_bins;
    LogPolarGridSpec spec;
    spec.sigma = {0.0, 0.3, 60};
    spec.tau = {-1.0, 1.0, 40};
    spec.kappa = {-1.0, 1.0, 40};
    const cv::Mat img = horopter::detail::read_grey(left, "horopter visual-space");
    if (!calib.empty()) {
      const horopter::camera::StereoCalibration calibration = horopter::camera::read_stereo_calibration(calib, {"Q"});
      cv::Matx44d Q;
      calibration.Q.copyTo(cv::Mat(4, 4, CV_64F, Q.val));
      cam = RectifiedCamera::from_Q(Q);
    } else {
      if (!(cam.focal > 0 && cam.baseline > 0)) throw InvalidArgument("horopter visual-space: give --calib, or --focal and --baseline (> 0)");
      if (cam.cx < 0) cam.cx = (img.cols - 1) / 2.0;
      if (cam.cy < 0) cam.cy = (img.rows - 1) / 2.0;
    }
    cv::Mat disp;
    if (!disparity_path.empty()) {
      cv::Mat raw = horopter::detail::read_image_file(disparity_path, cv::IMREAD_UNCHANGED, "horopter visual-space");
      if (raw.channels() != 1) throw InvalidArgument("horopter visual-space: the disparity map must have one channel", disparity_path);
      raw.convertTo(disp, CV_32F, 1.0 / disparity_scale);
    } else if (!right.empty()) {
      const cv::Mat r = horopter::detail::read_grey(right, "horopter visual-space");
      if (r.size() != img.size()) throw InvalidArgument("horopter visual-space: the left and right images differ in size", right);
      auto sgbm = cv::StereoSGBM::create(0, num_disp, block, 8 * block * block, 32 * block * block, 1, 63, 10, 100, 2,
                                         cv::StereoSGBM::MODE_SGBM);
      cv::Mat d16;
      sgbm->compute(img, r, d16);
      d16.convertTo(disp, CV_32F, 1.0 / 16.0);
    } else {
      throw InvalidArgument("horopter visual-space: give --disparity or --right");
    }
    if (disp.size() != img.size()) throw InvalidArgument("horopter visual-space: the disparity map and the image differ in size");
    std::filesystem::create_directories(out);
    const std::filesystem::path dir(out);

    // 1. points, binocular coordinates, voxel grid
    const DisparityPoints pts = points_from_disparity(disp, cam.Q());
    const StereoRig rig = cam.rig();
    const BinocularFrame frame(rig);
    std::vector<Binoculard> b(pts.points.size());
    std::vector<PointStatus> st(pts.points.size());
    const std::size_t ok = pts.points.empty() ? 0 : frame.to_binocular(pts.points, b, st);
    {
      // fit the grid to the data: [min, max] of σ, τ, κ over the converted points
      double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
      for (std::size_t i = 0; i < b.size(); ++i)
        if (st[i] == PointStatus::ok)
          for (int k = 0; k < 3; ++k) {
            lo[k] = std::min(lo[k], b[i][k]);
            hi[k] = std::max(hi[k], b[i][k]);
          }
      if (ok > 0) {
        GridAxis* ax[3] = {&spec.sigma, &spec.tau, &spec.kappa};
        for (int k = 0; k < 3; ++k) {
          const double pad = 1e-9 + 1e-6 * (hi[k] - lo[k]);
          *ax[k] = {lo[k] - pad, hi[k] + pad, grid_bins};
        }
        spec.sigma.min = std::max(0.0, spec.sigma.min);
        spec.sigma.max = std::min(std::numbers::pi, spec.sigma.max);
      }
    }
    LogPolarGrid grid(spec);
    grid.add(b, st);

    // 2. cyclopean view (rectified rig: parallel axes, so the fixation circle is optional)
    CyclopeanOptions o;
    o.width = 900;
    o.height = 700;
    o.point_radius = 1;
    if (fixation_depth > 0) o.circle_sigmas.push_back(sigma_on_median_line(fixation_depth, frame.half_baseline()));
    std::vector<Vec3d> sub;
    const std::size_t stride = std::max<std::size_t>(1, pts.points.size() / 50000);
    for (std::size_t i = 0; i < pts.points.size(); i += stride) sub.push_back(pts.points[i]);
    const CyclopeanView view = render_cyclopean(rig, sub, o);
    write_image_atomic((dir / "cyclopean.png").string(), view.image);

    // 3. summary
    nlohmann::json j;
    j["image"] = {{"width", img.cols}, {"height", img.rows}};
    j["camera"] = {{"focal", cam.focal}, {"cx", cam.cx}, {"cy", cam.cy}, {"baseline", cam.baseline}, {"doffs", cam.doffs}};
    j["pixels"] = {{"valid_disparity", pts.points.size()}, {"invalid_disparity", pts.invalid}, {"binocular_ok", ok}};
    j["grid"] = {{"sigma", {spec.sigma.min, spec.sigma.max, spec.sigma.n}},
                 {"tau", {spec.tau.min, spec.tau.max, spec.tau.n}},
                 {"kappa", {spec.kappa.min, spec.kappa.max, spec.kappa.n}},
                 {"cells", grid.cells()},
                 {"occupied", grid.occupied()},
                 {"inside", grid.inside()},
                 {"outside", grid.outside()},
                 {"rejected", grid.rejected()}};
    auto vox = grid.occupied_voxels();
    std::sort(vox.begin(), vox.end(), [](const Voxel& x, const Voxel& y) { return x.count > y.count; });
    nlohmann::json top = nlohmann::json::array();
    for (std::size_t i = 0; i < std::min<std::size_t>(10, vox.size()); ++i) {
      const Vec3d c = frame.from_binocular(vox[i].centre);
      top.push_back({{"cell", {vox[i].i_sigma, vox[i].i_tau, vox[i].i_kappa}},
                     {"count", vox[i].count},
                     {"sigma_tau_kappa", {vox[i].centre.sigma, vox[i].centre.tau, vox[i].centre.kappa}},
                     {"centre_left_camera_m", {c.x, c.y, c.z}}});
    }
    j["grid"]["top_cells"] = top;
    j["cyclopean"] = {{"drawn", view.drawn}, {"skipped", view.skipped}, {"sigma_range", {view.sigma_min, view.sigma_max}}};
    write_text_atomic(dir / "voxels.json", j.dump(2) + "\n");
    std::cout << "horopter visual-space: " << pts.points.size() << " points, " << grid.occupied() << " occupied voxels of "
              << grid.cells() << "; wrote " << (dir / "cyclopean.png").string() << ", voxels.json\n";
    return 0;
  });
}
