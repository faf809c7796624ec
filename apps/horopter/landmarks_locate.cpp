// horopter landmarks locate: Viola–Jones landmarks in 3D (paper Secs. 4.2–4.3) on a
// folder of stereo pairs.
//
//   horopter landmarks locate --calib calib.yml --left-dir DL --right-dir DR --out landmarks.csv
//       [--cascade haarcascade_frontalface_default] [--label face]
//       [--head-left head_T_left.txt --head-right head_T_right.txt]
//       [--min-depth 0.3] [--max-depth 20] [--min-size 0] [--max-size inf] [--sigma 0.5] [--share 0.9] [--plane-threshold 0.05]
//
// The pairs are the images of DL and DR in name order (.png, .jpg). With the
// per-frame camera poses of a verging head (TUM files, one row per pair, as
// the sim writes them), each pair uses its own rig; without them the
// calibration's. One CSV row per landmark (head frame H, metres):
//   frame,left_image,label,lx,ly,lw,lh,rx,ry,rw,rh,disparity,points,
//   cx,cy,cz,radius,nx,ny,nz,d,px,py,pz,
//   c_xx,c_xy,c_xz,c_yy,c_yz,c_zz,n_xx,n_xy,n_xz,n_yy,n_yz,n_zz
// (c = centre of gravity, p = plane centroid, n = normal; the covariances'
// upper triangles). A pair whose landmark cannot be built (too few points, a
// degenerate plane) is reported on stderr and left out. The CSV is written
// to a temporary name and renamed.
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "image_files.hpp"
#include "landmarks_locate.hpp"
#include "horopter/camera/convert.hpp"
#include "horopter/camera/stereo_calibration.hpp"
#include "horopter/detail/atomic_file.hpp"
#include "horopter/detail/grey.hpp"
#include "horopter/detail/tum.hpp"
#include "horopter/error.hpp"
#include "horopter/recognition.hpp"
#include "horopter/stereo/calibration.hpp"

namespace fs = std::filesystem;
using namespace horopter;

namespace {

std::vector<fs::path> images_in(const fs::path& dir) {
  return horopter::cli::image_files_in(dir, "horopter landmarks locate");
}

cga::Motord pose_of(const detail::TumRow& r) { return camera::motor_from_rotation(r.q.toRotationMatrix(), r.t); }

void upper(std::ostream& o, const Eigen::Matrix3d& C) {
  o << ',' << C(0, 0) << ',' << C(0, 1) << ',' << C(0, 2) << ',' << C(1, 1) << ',' << C(1, 2) << ',' << C(2, 2);
}

}  // namespace

namespace horopter::cli {

CLI::App* add_locate_subcommand(CLI::App& parent, LocateCommand& c) {
  CLI::App* app = parent.add_subcommand(
      "locate", "Viola-Jones landmarks in 3D on a folder of stereo pairs (CSV of landmarks in the head frame)");
  app->add_option("--calib", c.calib_file, "stereo calibration (OpenCV YAML: M1 D1 M2 D2 R T)")->required();
  app->add_option("--left-dir", c.left_dir, "left images")->required();
  app->add_option("--right-dir", c.right_dir, "right images")->required();
  app->add_option("--out", c.out, "CSV of the landmarks")->required();
  app->add_option("--cascade", c.cascade, "cascade file or stock name (/usr/share/opencv4/{haar,lbp}cascades)")
      ->capture_default_str();
  app->add_option("--label", c.label, "label of the landmarks")->capture_default_str();
  app->add_option("--head-left", c.head_left, "per-pair head_T_left poses (TUM), with --head-right");
  app->add_option("--head-right", c.head_right, "per-pair head_T_right poses (TUM)");
  app->add_option("--min-depth", c.dopt.min_depth, "nearest landmark (m)");
  app->add_option("--max-depth", c.dopt.max_depth, "farthest landmark (m)");
  app->add_option("--min-size", c.dopt.min_object_size, "smallest physical size of the landmark class (m)");
  app->add_option("--max-size", c.dopt.max_object_size, "largest physical size of the landmark class (m)");
  app->add_option("--sigma", c.lopt.sigma_px, "pixel noise of the triangulation covariance");
  app->add_option("--share", c.lopt.share, "share of the points inside the covering sphere");
  app->add_option("--plane-threshold", c.lopt.plane_threshold, "RANSAC plane inlier distance (m)");
  return app;
}

int run_locate(const LocateCommand& c) {
    const auto& [calib_file, left_dir, right_dir, out, head_left, head_right, cascade, label, dopt, lopt] = c;
    const stereo::StereoCalibration calib = stereo::read_calibration(calib_file);
    camera::Rigd rig = camera::rig_from_calibration(calib);
    const auto L = images_in(left_dir), R = images_in(right_dir);
    if (L.empty() || L.size() != R.size())
      throw InvalidArgument("horopter landmarks locate: the left and right folders must hold the same, non-zero number of images", {},
                            std::to_string(L.size()) + " vs " + std::to_string(R.size()));
    if (head_left.empty() != head_right.empty())
      throw InvalidArgument("horopter landmarks locate: give both --head-left and --head-right or neither");
    std::vector<detail::TumRow> pl, pr;
    if (!head_left.empty()) {
      pl = detail::read_tum(head_left, "horopter landmarks locate");
      pr = detail::read_tum(head_right, "horopter landmarks locate");
      if (pl.size() != L.size() || pr.size() != L.size())
        throw InvalidArgument("horopter landmarks locate: the pose files need one row per pair", {},
                              std::to_string(pl.size()) + ", " + std::to_string(pr.size()) + " for " + std::to_string(L.size()));
    }
    recognition::validate(lopt);
    recognition::CascadeDetector det(cascade, dopt);
    recognition::LandmarkEstimate probe;  // checks the label before any work
    probe.radius = 1.0;
    (void)recognition::make_landmark(label, probe);

    std::ostringstream csv;
    csv << "frame,left_image,label,lx,ly,lw,lh,rx,ry,rw,rh,disparity,points,cx,cy,cz,radius,nx,ny,nz,d,px,py,pz,"
           "c_xx,c_xy,c_xz,c_yy,c_yz,c_zz,n_xx,n_xy,n_xz,n_yy,n_yz,n_zz\n";
    csv.precision(9);
    std::size_t total = 0;
    for (std::size_t k = 0; k < L.size(); ++k) {
      if (!pl.empty()) {
        std::vector<cga::Motord> poses{pose_of(pl[k]), pose_of(pr[k])};
        rig.set_head_T_cameras(poses);
      }
      const cv::Mat left = detail::read_grey(L[k], "horopter landmarks locate"), right = detail::read_grey(R[k], "horopter landmarks locate");
      cv::Mat ul, ur;
      recognition::undistort_pair(left, right, rig, ul, ur);
      const auto found = det.detect_stereo(ul, ur, rig);
      std::size_t made = 0;
      for (const auto& p : found.pairs) {
        try {
          const auto e = recognition::estimate_landmark(ul, ur, rig, p, lopt);
          const auto lm = recognition::make_landmark(label, e);
          const Eigen::Vector3d c = lm.centre(), n = lm.normal();
          csv << k << ',' << L[k].filename().string() << ',' << label << ',' << p.left.box.x << ',' << p.left.box.y << ','
              << p.left.box.width << ',' << p.left.box.height << ',' << p.right.box.x << ',' << p.right.box.y << ','
              << p.right.box.width << ',' << p.right.box.height << ',' << p.disparity << ',' << lm.points << ',' << c.x()
              << ',' << c.y() << ',' << c.z() << ',' << lm.radius() << ',' << n.x() << ',' << n.y() << ',' << n.z() << ','
              << lm.distance() << ',' << lm.plane_centroid.x() << ',' << lm.plane_centroid.y() << ','
              << lm.plane_centroid.z();
          upper(csv, e.centre_cov);
          upper(csv, e.normal_cov());
          csv << '\n';
          ++made;
        } catch (const InvalidArgument& ex) {
          std::cerr << L[k].filename().string() << ": pair of left box (" << p.left.box.x << "," << p.left.box.y << " "
                    << p.left.box.width << "x" << p.left.box.height << ") left out: " << ex.what() << "\n";
        }
      }
      std::cout << L[k].filename().string() << ": " << found.left.size() << " left detections, " << found.pairs.size()
                << " stereo pairs, " << made << " landmarks\n";
      total += made;
    }
    detail::write_stream_atomically(out, [&](std::ostream& o) { o << csv.str(); });
    std::cout << "wrote " << total << " landmarks to " << out.string() << "\n";
    return 0;
}

}  // namespace horopter::cli
