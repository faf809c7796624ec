// slam_run: runs the stereo EKF SLAM front end (horopter::slam::StereoSlam)
// on a stereo image folder as written by sim_render:
//   DIR/left/NNNNNN.png, DIR/right/NNNNNN.png, DIR/calib.yml,
//   optional DIR/head_T_left.txt + DIR/head_T_right.txt (per-frame rig, TUM),
//   optional DIR/joints.csv (frame,t,pan,tilt,vergence_left,vergence_right),
//   optional DIR/groundtruth.txt (world_T_head, TUM).
// Writes OUT/trajectory.tum, OUT/frames.csv (pose covariance, ellipsoid axes,
// filter stage timings), OUT/frontend.csv (front-end stage timings and
// counts), OUT/map.ply, OUT/map.bin (resumable map), OUT/trajectory.png.
// With groundtruth.txt the filter starts at the first ground-truth pose (the
// sim's world frame; no alignment afterwards) and the ATE RMSE is printed.
#include <horopter/detail/atomic_file.hpp>
#include <horopter/error.hpp>
#include <horopter/slam.hpp>
#include <horopter/stereo/calibration.hpp>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace horopter::slam;

namespace {

struct TumRow {
  double t;
  Pose pose;
};

std::vector<TumRow> read_tum(const fs::path& p) {
  std::ifstream in(p);
  if (!in) throw horopter::IoError("cannot read", p.string());
  std::vector<TumRow> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    double t, x, y, z, qx, qy, qz, qw;
    if (!(ss >> t >> x >> y >> z >> qx >> qy >> qz >> qw)) throw horopter::IoError("malformed TUM line", p.string(), line);
    TumRow r;
    r.t = t;
    r.pose.R = Eigen::Quaterniond(qw, qx, qy, qz).normalized().toRotationMatrix();
    r.pose.t = Vec3(x, y, z);
    rows.push_back(r);
  }
  return rows;
}

struct Joint {
  double t, pan, tilt, vl, vr;
};

std::vector<Joint> read_joints(const fs::path& p) {
  std::ifstream in(p);
  if (!in) throw horopter::IoError("cannot read", p.string());
  std::vector<Joint> rows;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    for (char& c : line)
      if (c == ',') c = ' ';
    std::istringstream ss(line);
    double f;
    Joint j;
    if (!(ss >> f >> j.t >> j.pan >> j.tilt >> j.vl >> j.vr)) throw horopter::IoError("malformed joints line", p.string(), line);
    rows.push_back(j);
  }
  return rows;
}

Mat3 Rx(double a) { return Eigen::AngleAxisd(a, Vec3::UnitX()).toRotationMatrix(); }
Mat3 Ry(double a) { return Eigen::AngleAxisd(a, Vec3::UnitY()).toRotationMatrix(); }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"stereo EKF SLAM (horopter::slam) on a stereo image sequence folder"};
  std::string seq, out, variant = "error_state";
  long max_frames = -1;
  double sigma_accel = 2.0, sigma_alpha = 2.0;
  int max_features = 400;
  app.add_option("--sequence", seq, "sequence folder (left/, right/, calib.yml, ...)")->required();
  app.add_option("--out", out, "output folder")->required();
  app.add_option("--variant", variant, "error_state | quaternion | motor")
      ->check(CLI::IsMember({"error_state", "quaternion", "motor"}));
  app.add_option("--frames", max_frames, "process at most N frames");
  app.add_option("--max-features", max_features, "bounded map size");
  app.add_option("--sigma-accel", sigma_accel, "linear acceleration noise (m/s^2)");
  app.add_option("--sigma-alpha", sigma_alpha, "angular acceleration noise (rad/s^2)");
  CLI11_PARSE(app, argc, argv);

  try {
    const fs::path dir(seq);
    std::vector<std::string> notes;
    horopter::stereo::StereoCalibration cal = horopter::stereo::read_calibration(dir / "calib.yml", &notes);
    std::vector<fs::path> lefts;
    for (const auto& e : fs::directory_iterator(dir / "left"))
      if (e.path().extension() == ".png") lefts.push_back(e.path());
    std::sort(lefts.begin(), lefts.end());
    if (lefts.empty()) throw horopter::IoError("no PNG images in", (dir / "left").string());
    if (max_frames > 0 && static_cast<long>(lefts.size()) > max_frames) lefts.resize(static_cast<std::size_t>(max_frames));

    std::vector<TumRow> gt, hl, hr;
    std::vector<Joint> joints;
    if (fs::exists(dir / "groundtruth.txt")) gt = read_tum(dir / "groundtruth.txt");
    const bool per_frame_rig = fs::exists(dir / "head_T_left.txt") && fs::exists(dir / "head_T_right.txt");
    if (per_frame_rig) {
      hl = read_tum(dir / "head_T_left.txt");
      hr = read_tum(dir / "head_T_right.txt");
    }
    if (fs::exists(dir / "joints.csv")) joints = read_joints(dir / "joints.csv");

    FilterOptions fo;
    fo.variant = variant == "quaternion" ? Variant::Quaternion : variant == "motor" ? Variant::Motor : Variant::ErrorState;
    fo.sigma_accel = sigma_accel;
    fo.sigma_alpha = sigma_alpha;
    fo.sigma_pixel = 1.0;
    fo.max_features = max_features;
    fo.max_failures = 1000000;  // the front end's policy decides (FrontEndOptions)
    fo.image_border = 6;
    FrontEndOptions feo;
    HeadState h0;
    if (!gt.empty()) {
      h0.t = gt[0].pose.t;
      h0.q = to_wxyz(Eigen::Quaterniond(gt[0].pose.R));
    }
    Eigen::Matrix<double, 12, 12> P0 = Eigen::Matrix<double, 12, 12>::Zero();
    P0.diagonal() << Vec3::Constant(1e-8), Vec3::Constant(1e-8), Vec3::Constant(0.05 * 0.05), Vec3::Constant(0.05 * 0.05);

    std::optional<StereoSlam> slam;
    std::vector<FrameRecord> records;
    std::vector<TimedPose> traj;
    fs::create_directories(out);
    const fs::path o(out);
    std::ostringstream fe;  // frontend.csv, written at the end (complete or absent)
    fe << "frame,time,searched,not_searched,found,deferred,accepted,rejected,initialised,features,predict_us,search_us,"
          "update_us,init_us,total_us\n";
    double prev_t = 0;
    double sum_total = 0, max_total = 0;
    for (std::size_t i = 0; i < lefts.size(); ++i) {
      const fs::path rp = dir / "right" / lefts[i].filename();
      const cv::Mat L = horopter::stereo::read_grey(lefts[i]);
      const cv::Mat R = horopter::stereo::read_grey(rp);
      if (!slam) {
        horopter::stereo::resolve_image_size(cal, L.size());  // calibration must fit the images
        slam.emplace(cal, fo, feo, h0, P0);
      }
      double t = i < joints.size() ? joints[i].t : i < gt.size() ? gt[i].t : 0.05 * static_cast<double>(i);
      const double dt = i == 0 ? 0.0 : t - prev_t;
      prev_t = t;
      std::optional<Pose> pl, pr;
      if (per_frame_rig && i < hl.size() && i < hr.size()) {
        pl = hl[i].pose;
        pr = hr[i].pose;
      }
      const FrontEndReport rep = slam->process(L, R, dt, pl, pr);
      records.push_back(make_record(slam->filter(), t, rep.update));
      traj.push_back({t, slam->filter().world_T_head()});
      sum_total += rep.total_us;
      max_total = std::max(max_total, rep.total_us);
      fe << i << ',' << t << ',' << rep.searched << ',' << rep.not_searched << ',' << rep.found << ',' << rep.deferred
         << ',' << rep.update.accepted << ','
         << rep.update.rejected << ',' << rep.initialised << ',' << slam->filter().feature_count() << ','
         << rep.predict_us << ',' << rep.search_us << ',' << rep.update_us << ',' << rep.init_us << ','
         << rep.total_us << '\n';
    }
    horopter::detail::write_stream_atomically(o / "frontend.csv", [&](std::ostream& os) { os << fe.str(); });
    const StereoEkf& ekf = slam->filter();
    write_tum((o / "trajectory.tum").string(), traj);
    write_frame_log((o / "frames.csv").string(), records);
    write_map_ply((o / "map.ply").string(), ekf);
    save_map((o / "map.bin").string(), ekf);
    std::vector<Vec3> truth, mp;
    for (std::size_t i = 0; i < gt.size() && i < traj.size(); ++i) truth.push_back(gt[i].pose.t);
    for (const Feature& f : ekf.features()) mp.push_back(ekf.feature_position(f.id));
    plot_trajectory_png((o / "trajectory.png").string(), records, truth, mp);

    const std::size_t n = records.size();
    std::printf("frames %zu, features in map %d, mean frame %.2f ms (max %.2f ms)\n", n, ekf.feature_count(),
                sum_total / 1000.0 / static_cast<double>(n), max_total / 1000.0);
    // Position covariance trace: maximum over the run and at the end.
    std::size_t imax = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (records[i].pose_covariance.bottomRightCorner<3, 3>().trace() >
          records[imax].pose_covariance.bottomRightCorner<3, 3>().trace())
        imax = i;
    std::printf("position covariance trace: max %.6g m^2 at frame %zu, final %.6g m^2\n",
                records[imax].pose_covariance.bottomRightCorner<3, 3>().trace(), imax,
                records.back().pose_covariance.bottomRightCorner<3, 3>().trace());
    if (!gt.empty()) {
      double se = 0, len = 0, rot = 0;
      std::size_t m = std::min(n, gt.size());
      for (std::size_t i = 0; i < m; ++i) {
        se += (traj[i].world_T_head.t - gt[i].pose.t).squaredNorm();
        const Eigen::AngleAxisd d(gt[i].pose.R.transpose() * traj[i].world_T_head.R);
        rot += d.angle() * d.angle();
        if (i > 0) len += (gt[i].pose.t - gt[i - 1].pose.t).norm();
      }
      const double ate = std::sqrt(se / static_cast<double>(m));
      std::printf("ATE RMSE %.4f m (no alignment), path length %.3f m, ATE/path %.3f %%, rotation RMSE %.3f deg, "
                  "final position error %.4f m\n",
                  ate, len, len > 0 ? 100 * ate / len : 0.0, std::sqrt(rot / static_cast<double>(m)) * 180 / M_PI,
                  (traj[m - 1].world_T_head.t - gt[m - 1].pose.t).norm());
    }
    if (!joints.empty() && !gt.empty()) {
      // Camera (head) angles: base_R_head = Ry(pan) Rx(tilt) (docs/sim.md); the
      // base is taken as fixed at its first-frame pose (the Fig. 9 sequence).
      const Mat3 world_R_base = gt[0].pose.R * (Ry(joints[0].pan) * Rx(joints[0].tilt)).transpose();
      double sp = 0, st = 0, base_turn = 0;
      std::size_t m = std::min({n, joints.size(), gt.size()});
      for (std::size_t i = 0; i < m; ++i) {
        const Mat3 wRb = gt[i].pose.R * (Ry(joints[i].pan) * Rx(joints[i].tilt)).transpose();
        base_turn = std::max(base_turn, Eigen::AngleAxisd(world_R_base.transpose() * wRb).angle());
        const Mat3 B = world_R_base.transpose() * traj[i].world_T_head.R;
        const double tilt = std::atan2(-B(1, 2), B(1, 1));
        const double pan = std::atan2(-B(2, 0), B(0, 0));
        sp += std::pow(pan - joints[i].pan, 2);
        st += std::pow(tilt - joints[i].tilt, 2);
      }
      if (base_turn > 1e-6)  // e.g. the corridor walk: the body turns, the comparison is meaningless
        std::printf("camera angles vs encoders: not reported, the head's base turns (by up to %.1f deg)\n",
                    base_turn * 180 / M_PI);
      else
        std::printf("camera angles vs encoders (base fixed): pan RMS %.3f deg, tilt RMS %.3f deg\n",
                    std::sqrt(sp / static_cast<double>(m)) * 180 / M_PI, std::sqrt(st / static_cast<double>(m)) * 180 / M_PI);
    }
    if (ekf.variant() == Variant::Motor) {
      double me = 0;
      for (const auto& r : records) me = std::max(me, r.motor_error);
      std::printf("max |M M~ - 1| over the run %.3g\n", me);
    }
    for (const auto& s : notes) std::printf("note: %s\n", s.c_str());
  } catch (const std::exception& e) {
    std::cerr << "slam_run: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
