// Outputs: map save/load round trip (features + covariance + patches), TUM,
// PLY, CSV log, PNG plot; bad files.
#include "horopter/slam.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <iterator>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <unistd.h>

#include "poses.hpp"
#include "slam_point_sim.hpp"

using namespace horopter::slam;
namespace fs = std::filesystem;

namespace {
fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("horopter_slam_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d / name;
}
StereoEkf small_filter(Variant var) {
  slamtest::SimConfig cfg;
  FilterOptions opt;
  opt.variant = var;
  HeadState h;
  h.world_T_head = slamtest::pose_q(qexp(Vec3(0.1, -0.4, 0.05)), Vec3(0.3, -0.1, 0.5));
  StereoEkf ekf(slamtest::sim_rig(), opt, h, slamtest::sim_initial_cov(cfg));
  for (int i = 0; i < 6; ++i) {
    Patch p;
    p.size = 5;
    for (int k = 0; k < 25; ++k) p.pixels.push_back(static_cast<std::uint8_t>(10 * i + k));
    p.centre = Vec2(2.0 + 0.1 * i, 1.75);
    if (i % 2 == 0) {  // half of them with the camera pose they were cut from
      p.world_T_camera = slamtest::pose(rotation_matrix(qexp(Vec3(0.1 * i, -0.2, 0.3))), Vec3(0.5, -0.25 * i, 1.0));
    }
    (void)ekf.add_feature(Vec3(0.2 * i - 0.5, 0.1, 2.0 + 0.5 * i), Mat3::Identity() * 1e-3, p,
                          i == 5 ? FeatureType::InverseDepth : FeatureType::Xyz);
  }
  ekf.predict(0.05);
  return ekf;
}
}  // namespace

TEST(SlamIo, MapSaveLoadRoundTripResumesTheSameFilter) {
  for (Variant var : {Variant::Quaternion, Variant::ErrorState, Variant::Motor}) {
    StereoEkf ekf = small_filter(var);
    const std::string path = scratch("map.bin").string();
    save_map(path, ekf);
    const FilterSnapshot s = load_map(path);
    StereoEkf resumed(ekf.rig(), ekf.options(), s);
    EXPECT_EQ(resumed.variant(), var);
    EXPECT_EQ(resumed.feature_count(), ekf.feature_count());
    EXPECT_EQ((resumed.covariance() - ekf.covariance()).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ((resumed.head_parameters() - ekf.head_parameters()).cwiseAbs().maxCoeff(), 0.0);
    for (int i = 0; i < ekf.feature_count(); ++i) {
      EXPECT_EQ(resumed.features()[i].patch.pixels, ekf.features()[i].patch.pixels);
      EXPECT_EQ(resumed.features()[i].patch.centre, ekf.features()[i].patch.centre);
      ASSERT_EQ(resumed.features()[i].patch.world_T_camera.has_value(), i % 2 == 0);
      if (i % 2 == 0) {
        const horopter::cga::Motord& a = *resumed.features()[i].patch.world_T_camera;
        const horopter::cga::Motord& b = *ekf.features()[i].patch.world_T_camera;
        for (int k = 0; k < 8; ++k) EXPECT_EQ(a[k], b[k]);  // the motor's coefficients, bit for bit
      }
      EXPECT_EQ(resumed.features()[i].type, ekf.features()[i].type);
      EXPECT_EQ((resumed.features()[i].y - ekf.features()[i].y).norm(), 0.0);
    }
    // both continue identically
    ekf.predict(0.03);
    resumed.predict(0.03);
    EXPECT_EQ((resumed.covariance() - ekf.covariance()).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ(resumed.add_feature(Vec3(0, 0, 3), Mat3::Identity() * 1e-3), ekf.add_feature(Vec3(0, 0, 3), Mat3::Identity() * 1e-3));
  }
}

TEST(SlamIo, BadMapFilesAreRejected) {
  EXPECT_THROW(load_map(scratch("missing.bin").string()), horopter::IoError);
  const std::string p = scratch("garbage.bin").string();
  { std::ofstream(p) << "not a map"; }
  EXPECT_THROW(load_map(p), horopter::IoError);
  StereoEkf ekf = small_filter(Variant::Motor);
  const std::string q = scratch("trunc.bin").string();
  save_map(q, ekf);
  fs::resize_file(q, fs::file_size(q) - 100);
  EXPECT_THROW(load_map(q), horopter::IoError);
  // a failed write leaves no file behind
  EXPECT_THROW(save_map((scratch("no_such_dir") / "x" / "map.bin").string(), ekf), horopter::IoError);
  EXPECT_FALSE(fs::exists(scratch("no_such_dir") / "x" / "map.bin"));
}

TEST(SlamIo, TumPlyCsvAndPng) {
  slamtest::SimConfig cfg;
  cfg.frames = 90;
  // run a filter and record
  std::vector<FrameRecord> recs;
  std::vector<TimedPose> tum;
  StereoEkf ekf = small_filter(Variant::ErrorState);
  for (int k = 0; k < 30; ++k) {
    ekf.predict(1.0 / 30);
    const UpdateReport rep = ekf.update({});
    recs.push_back(make_record(ekf, k / 30.0, rep));
    tum.push_back({k / 30.0, ekf.world_T_head()});
  }
  const std::string t = scratch("traj.txt").string();
  write_tum(t, tum);
  std::ifstream is(t);
  std::string line;
  std::getline(is, line);
  EXPECT_EQ(line[0], '#');
  std::getline(is, line);
  std::istringstream ls(line);
  double v[8];
  for (double& x : v) ls >> x;
  EXPECT_NEAR(v[0], 0.0, 1e-12);
  EXPECT_NEAR(v[1], translation_of(tum[0].world_T_head).x(), 1e-8);
  const Eigen::Quaterniond q0(rotation_of(tum[0].world_T_head));
  EXPECT_NEAR(std::abs(v[4] * q0.x() + v[5] * q0.y() + v[6] * q0.z() + v[7] * q0.w()), 1.0, 1e-8);
  const std::string ply = scratch("map.ply").string();
  write_map_ply(ply, ekf);
  std::ifstream ps(ply);
  std::string all((std::istreambuf_iterator<char>(ps)), {});
  // 30 frames without matches: features in view failed max_failures times and were deleted
  EXPECT_LT(ekf.feature_count(), 6);
  EXPECT_NE(all.find("element vertex " + std::to_string(ekf.feature_count()) + "\n"), std::string::npos);
  int vertices = 0;
  std::istringstream pl(all.substr(all.find("end_header\n") + 11));
  while (std::getline(pl, line)) ++vertices;
  EXPECT_EQ(vertices, ekf.feature_count());
  const std::string csv = scratch("frames.csv").string();
  write_frame_log(csv, recs);
  std::ifstream cs(csv);
  int lines = 0;
  while (std::getline(cs, line)) ++lines;
  EXPECT_EQ(lines, 31);
  // ellipsoid axes: the covariance is recovered from them
  const Mat3 P = recs.back().pose_covariance.bottomRightCorner<3, 3>();
  const Mat3 A = ellipsoid_axes(P);
  EXPECT_LT((A * A.transpose() - P).cwiseAbs().maxCoeff(), 1e-12 * (1 + P.cwiseAbs().maxCoeff()));
  // without measurements the covariance trace grows every frame
  for (std::size_t k = 1; k < recs.size(); ++k)
    EXPECT_GT(recs[k].pose_covariance.trace(), recs[k - 1].pose_covariance.trace());
  const std::string png = scratch("traj.png").string();
  plot_trajectory_png(png, recs, {}, {}, Vec3::UnitZ(), 5, 400);
  const cv::Mat img = cv::imread(png);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, 400);
}

TEST(SlamIo, TumReadBackAndFrontEndLogs) {
  std::vector<TimedPose> poses;
  for (int k = 0; k < 5; ++k) {
    // crosses the quaternion hemisphere
    poses.push_back({0.05 * k, slamtest::pose(rotation_matrix(qexp(Vec3(0.1 * k, -0.3, 0.2 * k))), Vec3(0.5 * k, -1.25, 3.0 + k))});
  }
  const std::string t = scratch("readback.tum").string();
  write_tum(t, poses);
  const std::vector<TimedPose> back = read_tum(t);
  ASSERT_EQ(back.size(), poses.size());
  for (std::size_t k = 0; k < poses.size(); ++k) {
    EXPECT_NEAR(back[k].time, poses[k].time, 1e-6);
    EXPECT_LT((translation_of(back[k].world_T_head) - translation_of(poses[k].world_T_head)).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT((rotation_of(back[k].world_T_head) - rotation_of(poses[k].world_T_head)).cwiseAbs().maxCoeff(), 1e-8);
  }
  // Malformed files name the line.
  const std::string bad = scratch("bad.tum").string();
  std::ofstream(bad) << "# comment\n0 1 2 3 0 0 0 1\n0.05 1 2 3 0 0 1\n";
  try {
    (void)read_tum(bad);
    ADD_FAILURE() << "no exception";
  } catch (const horopter::IoError& e) {
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
  }
  std::ofstream(bad) << "0 1 2 3 0 0 0 2\n";  // not a unit quaternion
  EXPECT_THROW((void)read_tum(bad), horopter::IoError);
  EXPECT_THROW((void)read_tum(scratch("missing.tum")), horopter::IoError);
  // Front-end counts and timings: one line per frame, the times only in timings.csv.
  std::vector<FrameRecord> frames(3);
  std::vector<FrontEndRecord> fe(3);
  for (int k = 0; k < 3; ++k) {
    frames[static_cast<std::size_t>(k)].frame = k;
    fe[static_cast<std::size_t>(k)].frame = k;
    fe[static_cast<std::size_t>(k)].found = 10 + k;
    fe[static_cast<std::size_t>(k)].total_us = 1000.5 + k;
  }
  const std::string fcsv = scratch("frontend.csv").string(), tcsv = scratch("timings.csv").string();
  write_front_end_log(fcsv, fe);
  write_timings(tcsv, frames, fe);
  std::ifstream fs(fcsv), ts(tcsv);
  std::string header, row;
  std::getline(fs, header);
  EXPECT_EQ(header.find("_us"), std::string::npos) << header;
  std::getline(fs, row);
  EXPECT_EQ(row, "0,0,0,0,10,0,0,0,0,0,0,0");
  std::getline(ts, header);
  std::getline(ts, row);
  EXPECT_NE(row.find("1000.5"), std::string::npos) << row;
  frames.pop_back();
  EXPECT_THROW(write_timings(tcsv, frames, fe), horopter::InvalidArgument);
}

TEST(SlamIo, TrajectoryPlotUsesTheGroundPlaneOfItsWorld) {
  // A walk of 10 m along +y in a z-up world (the sim's): in the top view it
  // runs up the image and spans at least half its height (the former plot
  // drew world x-z and made it a point).
  std::vector<FrameRecord> recs(101);
  for (int k = 0; k <= 100; ++k) {
    FrameRecord& r = recs[static_cast<std::size_t>(k)];
    r.frame = k;
    r.world_T_head = slamtest::pose(Mat3::Identity(), Vec3(2.0, 0.1 * k, 1.5));
    r.pose_covariance = Eigen::Matrix<double, 6, 6>::Identity() * 1e-6;
  }
  const int size = 500;
  // Rows and columns of the pixels of the trajectory's colour (BGR 200, 60, 20; anti-aliased).
  auto extent = [&](const Vec3& up, int& rows, int& cols, int& top_row_of_last) {
    const std::string png = scratch("ground.png").string();
    plot_trajectory_png(png, recs, {}, {}, up, 1000, size);
    const cv::Mat img = cv::imread(png);
    int r0 = size, r1 = -1, c0 = size, c1 = -1;
    for (int y = 0; y < img.rows; ++y)
      for (int x = 0; x < img.cols; ++x)
        if (cv::norm(cv::Vec3d(img.at<cv::Vec3b>(y, x)) - cv::Vec3d(200, 60, 20)) < 40) {
          r0 = std::min(r0, y);
          r1 = std::max(r1, y);
          c0 = std::min(c0, x);
          c1 = std::max(c1, x);
        }
    rows = r1 - r0;
    cols = c1 - c0;
    top_row_of_last = r0;
  };
  int rows = 0, cols = 0, top = 0;
  extent(Vec3::UnitZ(), rows, cols, top);
  std::printf("[slam] plot of a 10 m walk along +y, z up: %d rows x %d columns of %d px\n", rows, cols, size);
  EXPECT_GE(rows, size / 2);  // the drawing spans (size - 40) / 1.1 = 418 px
  EXPECT_LE(cols, 6);         // a vertical line (2 px wide, anti-aliased)
  // A world whose up is -y (the first head frame: y down) sees the same walk
  // along its vertical axis: no extent on the ground plane.
  extent(-Vec3::UnitY(), rows, cols, top);
  EXPECT_LE(rows, 6);
  EXPECT_LE(cols, 6);
  EXPECT_THROW(plot_trajectory_png(scratch("x.png").string(), recs, {}, {}, Vec3::Zero()), horopter::InvalidArgument);
}

// The covariance size field must be what the state implies (head + features):
// 100000 used to end in std::bad_alloc (80 GB), a 5 x 5 matrix next to the
// features loaded as a valid map.
TEST(SlamIo, CovarianceSizeMustMatchTheState) {
  StereoEkf ekf = small_filter(Variant::Quaternion);
  const std::string good = scratch("cov_good.bin").string();
  save_map(good, ekf);
  const auto n = static_cast<std::int32_t>(ekf.covariance().rows());
  std::string bytes;
  {
    std::ifstream in(good, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const std::size_t field = bytes.size() - sizeof(double) * static_cast<std::size_t>(n) * n - sizeof(std::int32_t);
  std::int32_t stored = 0;
  std::memcpy(&stored, bytes.data() + field, sizeof stored);
  ASSERT_EQ(stored, n);
  auto expect_rejected = [&](std::int32_t size, std::size_t doubles, const std::string& text) {
    std::string b = bytes.substr(0, field);
    b.append(reinterpret_cast<const char*>(&size), sizeof size);
    b.append(bytes, field + sizeof size, std::min(doubles * sizeof(double), bytes.size() - field - sizeof size));
    b.append(std::string(doubles * sizeof(double) - std::min(doubles * sizeof(double), bytes.size() - field - sizeof size), '\0'));
    const std::string p = scratch("cov_bad.bin").string();
    { std::ofstream(p, std::ios::binary) << b; }
    try {
      (void)load_map(p);
      ADD_FAILURE() << "size " << size << " loaded";
    } catch (const horopter::IoError& e) {
      EXPECT_NE(std::string(e.what()).find("the covariance size differs from the state's"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
  };
  expect_rejected(100000, 0, "100000 vs " + std::to_string(n) + " for 6 features");
  expect_rejected(5, 25, "5 vs " + std::to_string(n) + " for 6 features");
  expect_rejected(n - 1, static_cast<std::size_t>(n - 1) * (n - 1), std::to_string(n - 1) + " vs ");
  EXPECT_NO_THROW((void)load_map(good));
}

// Found by reading the loader while fuzzing it (fuzz/slam_map.cpp): the
// covariance size was checked against the state but not against the file,
// so 160 KB of small version-1 features implied a 12012 x 12012 covariance
// (1.1 GB) that was allocated before the file was found short. Now an
// IoError before the allocation.
TEST(SlamIo, CovarianceLongerThanTheFileIsRefusedBeforeAllocating) {
  const std::string p = scratch("long_cov.bin").string();
  constexpr int kFeatures = 2000;
  {
    std::ofstream o(p, std::ios::binary);
    auto put = [&](auto v) { o.write(reinterpret_cast<const char*>(&v), sizeof v); };
    o.write("HOROPTER-SLAM-MAP", 18);  // with its NUL
    put(std::uint32_t{1});             // version 1: no patch centre or pose
    put(std::int32_t{1});              // Variant::ErrorState: 13 parameters, 12 covariance coordinates
    put(std::int64_t{0});
    put(std::int32_t{0});
    put(std::int32_t{13});
    for (int i = 0; i < 13; ++i) put(i == 3 ? 1.0 : 0.0);
    put(std::int32_t{kFeatures});
    for (int k = 0; k < kFeatures; ++k) {
      put(std::int32_t{k});
      put(std::int32_t{1});  // inverse depth: 6 coordinates
      put(std::int32_t{12 + 6 * k});
      for (int i = 0; i < 6; ++i) put(0.0);
      put(std::int32_t{0});
      put(std::int32_t{0});
      put(std::int64_t{0});
      put(std::int32_t{0});  // an empty patch
    }
    put(std::int32_t{12 + 6 * kFeatures});
    for (int i = 0; i < 100; ++i) put(0.0);
  }
  try {
    (void)load_map(p);
    ADD_FAILURE() << "the map loaded";
  } catch (const horopter::IoError& e) {
    EXPECT_EQ(std::string(e.what()),
              "load_map: the map file is truncated (shorter than its covariance) (12012x12012) [file: " + p + "]");
  }
  fs::remove(p);
}
