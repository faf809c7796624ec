// The sequence reader (slam/sequence.hpp) on a folder the sim writes: every
// frame, the calibration, the per-frame rig, the ground truth and the joints
// come back as the simulator produced them in memory; malformed folders are
// refused before any processing.
#include "horopter/sim.hpp"
#include "horopter/slam/sequence.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <unistd.h>

#include "error_of.hpp"
#include "sim/sim_test_scene.hpp"
#include "sim_slam.hpp"

namespace fs = std::filesystem;
using namespace horopter::slam;

namespace {

fs::path scratch(const std::string& name) {
  return fs::temp_directory_path() / ("horopter_slam_sequence_" + name + "_" + std::to_string(::getpid()));
}

struct Written {
  fs::path dir;
  std::vector<horopter::sim::Frame> frames;
  horopter::stereo::StereoCalibration calibration;
};

// Renders the small test scene (11 frames, verging eyes) and writes it.
Written write_sequence(const std::string& name) {
  Written w;
  w.dir = scratch(name);
  fs::remove_all(w.dir);
  horopter::sim::Simulator sim(horopter::sim::parse_scene(sim_test::small_scene(), "t", "."));
  {
    horopter::sim::SequenceWriter writer(w.dir.string(), sim.spec(), {horopter::sim::DepthFormat::None});
    for (long i = 0; i < sim.spec().frames; ++i) {
      w.frames.push_back(sim.render(i));
      writer.write(w.frames.back());
    }
    writer.finish();
  }
  w.calibration = horopter::sim::stereo_calibration(sim.spec(), 0, 1);
  return w;
}

void expect_near(const horopter::cga::Motord& a, const horopter::cga::Motord& b, double tol) {
  EXPECT_LT((rotation_of(a) - rotation_of(b)).cwiseAbs().maxCoeff(), tol);
  EXPECT_LT((translation_of(a) - translation_of(b)).cwiseAbs().maxCoeff(), tol);
}

template <class E, class F>
std::string error_of(F&& f) {
  return test_util::error_of<E>(std::forward<F>(f)).what;
}

}  // namespace

TEST(SlamSequence, ReadsBackWhatTheSimWrote) {
  const Written w = write_sequence("good");
  const SequenceFolder seq(w.dir);
  ASSERT_EQ(seq.size(), static_cast<long>(w.frames.size()));
  ASSERT_EQ(seq.size(), 11);
  // The calibration: as in memory (the file keeps every digit).
  const horopter::stereo::StereoCalibration& a = seq.calibration();
  const horopter::stereo::StereoCalibration& b = w.calibration;
  const std::pair<const cv::Mat*, const cv::Mat*> mats[] = {{&a.M1, &b.M1}, {&a.D1, &b.D1}, {&a.M2, &b.M2},
                                                           {&a.D2, &b.D2}, {&a.R, &b.R},   {&a.T, &b.T},
                                                           {&a.E, &b.E},   {&a.F, &b.F}};
  for (const auto& [x, y] : mats) EXPECT_EQ(cv::norm(*x, *y, cv::NORM_INF), 0.0);
  EXPECT_EQ(*seq.calibration().image_size, cv::Size(160, 120));
  ASSERT_TRUE(seq.has_rig());
  ASSERT_EQ(seq.ground_truth().size(), 11u);
  ASSERT_EQ(seq.joints().size(), 11u);
  for (long i = 0; i < seq.size(); ++i) {
    const horopter::sim::Frame& f = w.frames[static_cast<std::size_t>(i)];
    const StereoFrame s = seq.frame(i);
    const StereoFrame m = sim_slam::stereo_frame_of(f, 0, 1);
    EXPECT_EQ(s.index, i);
    EXPECT_NEAR(s.time, f.truth.t, 1e-6);
    EXPECT_NEAR(seq.time(i), f.truth.t, 1e-6);
    // PNG is lossless and the grey conversion is the same: identical images.
    ASSERT_EQ(s.left.type(), CV_8UC1);
    EXPECT_EQ(cv::norm(s.left, m.left, cv::NORM_INF), 0.0) << i;
    EXPECT_EQ(cv::norm(s.right, m.right, cv::NORM_INF), 0.0) << i;
    ASSERT_TRUE(s.head_T_left && s.head_T_right);
    expect_near(*s.head_T_left, *m.head_T_left, 1e-8);  // TUM: 9 decimals
    expect_near(*s.head_T_right, *m.head_T_right, 1e-8);
    expect_near(seq.ground_truth()[static_cast<std::size_t>(i)].world_T_head, sim_slam::pose_of(f.truth.world_T_head), 1e-8);
    const JointSample& j = seq.joints()[static_cast<std::size_t>(i)];
    EXPECT_EQ(j.frame, i);
    EXPECT_NEAR(j.pan, f.truth.joints.pan, 1e-12);
    EXPECT_NEAR(j.tilt, f.truth.joints.tilt, 1e-12);
    EXPECT_NEAR(j.vergence_left, f.truth.joints.vergence_left, 1e-12);
    EXPECT_NEAR(j.vergence_right, f.truth.joints.vergence_right, 1e-12);
  }
  EXPECT_GT(seq.joints().back().vergence_left, 0.01);  // the eyes verge: the per-frame rig matters
  EXPECT_THROW((void)seq.frame(11), horopter::InvalidArgument);
  EXPECT_THROW((void)seq.frame(-1), horopter::InvalidArgument);
  fs::remove_all(w.dir);
}

TEST(SlamSequence, MalformedFoldersAreRefusedWithTheReason) {
  const Written w = write_sequence("bad");
  const fs::path d = w.dir;
  auto text_of = [](const fs::path& p) {
    std::ifstream in(p);
    return std::string((std::istreambuf_iterator<char>(in)), {});
  };
  auto write = [](const fs::path& p, const std::string& s) { std::ofstream(p) << s; };
  const std::string gt = text_of(d / "groundtruth.txt"), joints = text_of(d / "joints.csv"),
                    hr = text_of(d / "head_T_right.txt");
  // A ground truth with one row less than the images.
  write(d / "groundtruth.txt", gt.substr(0, gt.rfind('\n', gt.size() - 2) + 1));
  EXPECT_NE(error_of<horopter::InvalidArgument>([&] { SequenceFolder s(d); }).find("groundtruth.txt does not hold one row per image"),
            std::string::npos);
  write(d / "groundtruth.txt", gt);
  // Joints whose time disagrees with the ground truth's.
  std::string j2 = joints;
  j2.replace(j2.find("\n1,0.100000,"), 12, "\n1,0.150000,");
  write(d / "joints.csv", j2);
  EXPECT_NE(error_of<horopter::InvalidArgument>([&] { SequenceFolder s(d); }).find("the times of joints.csv"), std::string::npos);
  write(d / "joints.csv", "frame,t,pan\n");
  EXPECT_NE(error_of<horopter::IoError>([&] { SequenceFolder s(d); }).find("read_joints"), std::string::npos);
  write(d / "joints.csv", joints);
  // One of the two rig files.
  fs::remove(d / "head_T_right.txt");
  EXPECT_NE(error_of<horopter::IoError>([&] { SequenceFolder s(d); }).find("head_T_left.txt and head_T_right.txt"),
            std::string::npos);
  write(d / "head_T_right.txt", hr);
  // A left image without its right one.
  fs::rename(d / "right" / "000003.png", d / "right.png");
  EXPECT_NE(error_of<horopter::IoError>([&] { SequenceFolder s(d); }).find("no right image"), std::string::npos);
  fs::rename(d / "right.png", d / "right" / "000003.png");
  // No calibration.
  fs::rename(d / "calib.yml", d / "calib.bak");
  EXPECT_THROW({ SequenceFolder s(d); }, horopter::IoError);
  fs::rename(d / "calib.bak", d / "calib.yml");
  // An unreadable image shows when the frame is read.
  write(d / "left" / "000005.png", "not a png");
  const SequenceFolder s(d);
  EXPECT_THROW((void)s.frame(5), horopter::IoError);
  EXPECT_NO_THROW((void)s.frame(4));
  EXPECT_THROW({ SequenceFolder x(d / "missing"); }, horopter::IoError);
  fs::remove_all(d);
}
