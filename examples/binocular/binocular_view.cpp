// binocular_view: a rectified stereo pair (or a disparity map) and its
// calibration in; the cortical image (wedge–dipole model, both hemifields),
// the cyclopean view and the 3D log-polar voxel grid summary out
// (docs/binocular.md, "Example program"). Every output is written to a
// temporary file and renamed.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "horopter/binocular.hpp"
#include "horopter/camera/stereo_calibration.hpp"
#include "horopter/detail/atomic_file.hpp"

using namespace horopter;
using namespace horopter::binocular;

namespace {

void write_text_atomic(const std::filesystem::path& path, const std::string& text) {
  horopter::detail::write_stream_atomically(path, [&](std::ostream& f) { f << text; }, true);
}

cv::Mat read_image(const std::string& path, int flags) {
  cv::Mat m = cv::imread(path, flags);
  if (m.empty()) throw IoError("cannot read the image", path);
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Horopter binocular view: cortical image, cyclopean view, log-polar voxel grid"};
  std::string left, right, disparity_path, calib, out;
  double disparity_scale = 1.0;
  RectifiedCamera cam{0, -1, -1, 0, 0};
  double fixation_depth = 0;
  int num_disp = 128, block = 5;
  LogPolarGridSpec spec;
  spec.sigma = {0.0, 0.3, 60};
  spec.tau = {-1.0, 1.0, 40};
  spec.kappa = {-1.0, 1.0, 40};
  app.add_option("--left", left, "rectified left image")->required()->check(CLI::ExistingFile);
  app.add_option("--right", right, "rectified right image (disparity by cv::StereoSGBM when --disparity is absent)")
      ->check(CLI::ExistingFile);
  app.add_option("--disparity", disparity_path, "disparity map (pixels x --disparity-scale; 0 = unknown)")
      ->check(CLI::ExistingFile);
  app.add_option("--disparity-scale", disparity_scale, "stored value per pixel of disparity (16 for SGBM PNGs)")
      ->check(CLI::PositiveNumber);
  app.add_option("--calib", calib, "OpenCV YAML/XML with the 4x4 reprojection matrix Q of cv::stereoRectify")
      ->check(CLI::ExistingFile);
  app.add_option("--focal", cam.focal, "focal length [px] (without --calib)");
  app.add_option("--cx", cam.cx, "principal point x [px] (default: image centre)");
  app.add_option("--cy", cam.cy, "principal point y [px] (default: image centre)");
  app.add_option("--baseline", cam.baseline, "baseline [m] (without --calib)");
  app.add_option("--doffs", cam.doffs, "disparity offset cx' - cx [px]: Z = f B / (d + doffs)");
  app.add_option("--fixation-depth", fixation_depth, "draw the Vieth-Mueller circle of a fixation at this depth [m]");
  app.add_option("--num-disparities", num_disp, "StereoSGBM numDisparities (multiple of 16)");
  int grid_bins = 32;
  app.add_option("--grid-bins", grid_bins, "cells per axis of the (sigma, tau, kappa) grid, fitted to the data")
      ->check(CLI::PositiveNumber);
  app.add_option("--out", out, "output folder (created)")->required();
  CLI11_PARSE(app, argc, argv);
  try {
    const cv::Mat img = read_image(left, cv::IMREAD_GRAYSCALE);
    if (!calib.empty()) {
      const horopter::camera::StereoCalibration c = horopter::camera::read_stereo_calibration(calib, {"Q"});
      cv::Matx44d Q;
      c.Q.copyTo(cv::Mat(4, 4, CV_64F, Q.val));
      cam = RectifiedCamera::from_Q(Q);
    } else {
      if (!(cam.focal > 0 && cam.baseline > 0)) throw InvalidArgument("give --calib, or --focal and --baseline (> 0)");
      if (cam.cx < 0) cam.cx = (img.cols - 1) / 2.0;
      if (cam.cy < 0) cam.cy = (img.rows - 1) / 2.0;
    }
    cv::Mat disp;
    if (!disparity_path.empty()) {
      cv::Mat raw = read_image(disparity_path, cv::IMREAD_UNCHANGED);
      if (raw.channels() != 1) throw InvalidArgument("the disparity map must have one channel", disparity_path);
      raw.convertTo(disp, CV_32F, 1.0 / disparity_scale);
    } else if (!right.empty()) {
      const cv::Mat r = read_image(right, cv::IMREAD_GRAYSCALE);
      if (r.size() != img.size()) throw InvalidArgument("left and right images differ in size", right);
      auto sgbm = cv::StereoSGBM::create(0, num_disp, block, 8 * block * block, 32 * block * block, 1, 63, 10, 100, 2,
                                         cv::StereoSGBM::MODE_SGBM);
      cv::Mat d16;
      sgbm->compute(img, r, d16);
      d16.convertTo(disp, CV_32F, 1.0 / 16.0);
    } else {
      throw InvalidArgument("give --disparity or --right");
    }
    if (disp.size() != img.size()) throw InvalidArgument("the disparity map and the image differ in size");
    std::filesystem::create_directories(out);
    const std::filesystem::path dir(out);

    // 1. cortical image: wedge–dipole model (V1), both hemifields side by side
    const Hemifields<WedgeDipoleMap<>> map{{{0.3, 0.35, 0.3, 1}, {40.0, 2.0, 0.6 * std::max(img.cols, img.rows)}}};
    const cv::Point2d fovea((img.cols - 1) / 2.0, (img.rows - 1) / 2.0);
    const auto win =
        RetinotopicRemap::fit_window([map](std::complex<double> z) { return map.forward(z); }, img.size(), fovea);
    // the window is much wider than tall (V1 compresses the angle): shown stretched vertically
    const int cw = 640, chh = 320;
    const RetinotopicRemap remap = RetinotopicRemap::of(map, img.size(), fovea, cv::Size(cw, chh), win);
    write_image_atomic((dir / "cortical.png").string(), remap.to_cortical(img));

    // 2. points, binocular coordinates, voxel grid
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

    // 3. cyclopean view (rectified rig: parallel axes, so the fixation circle is optional)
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

    // 4. summary
    nlohmann::json j;
    j["image"] = {{"width", img.cols}, {"height", img.rows}};
    j["camera"] = {{"focal", cam.focal}, {"cx", cam.cx}, {"cy", cam.cy}, {"baseline", cam.baseline}, {"doffs", cam.doffs}};
    j["pixels"] = {{"valid_disparity", pts.points.size()}, {"invalid_disparity", pts.invalid}, {"binocular_ok", ok}};
    j["cortical"] = {{"width", cw}, {"height", chh}, {"window", {win.u_min, win.u_max, win.v_min, win.v_max}}};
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
    std::cout << "binocular_view: " << pts.points.size() << " points, " << grid.occupied() << " occupied voxels of "
              << grid.cells() << "; wrote " << (dir / "cortical.png").string() << ", cyclopean.png, voxels.json\n";
  } catch (const Error& e) {
    std::cerr << "binocular_view: " << e.what() << "\n";
    return 1;
  } catch (const cv::Exception& e) {
    std::cerr << "binocular_view: OpenCV: " << e.what() << "\n";
    return 1;
  } catch (const std::filesystem::filesystem_error& e) {
    std::cerr << "binocular_view: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
