// The sequence reader (slam/sequence.hpp) on a folder the sim writes: every
// frame, the calibration, the per-frame rig, the ground truth and the joints
// come back as the simulator produced them in memory; malformed folders are
// refused before any processing.
#include "horopter/cga/eigen.hpp"
#include "horopter/sim.hpp"
#include "horopter/slam/sequence.hpp"

#include <gtest/gtest.h>

#include <algorithm>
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

namespace {

// The small scene with a moving object (the teacher's crate), a directional
// and a keyframed point light, a driven pan with delay and encoder noise, a
// black frame (2) and a 0.2 s jump (frame 4); frames made by Simulator::step.
struct WrittenRecords {
  fs::path dir;
  std::vector<horopter::sim::Frame> frames;
};

WrittenRecords write_record_sequence(const std::string& name) {
  std::string text = sim_test::crate_lights_actuators_scene();
  const std::string fps = R"("fps": 10,)";
  text.replace(text.find(fps), fps.size(),
               R"("fps": 10, "kidnaps": [{"frame": 2, "black_frames": 1}, {"frame": 4, "skip_s": 0.2}],)");
  horopter::sim::Simulator sim(horopter::sim::parse_scene(text, "t", "."));
  WrittenRecords w;
  w.dir = scratch(name);
  fs::remove_all(w.dir);
  {
    horopter::sim::SequenceWriter writer(w.dir.string(), sim.spec(), {horopter::sim::DepthFormat::None});
    for (int n = 0; n < 6; ++n) {
      w.frames.push_back(sim.step(horopter::sim::JointCommand::position({0.05 * n, 0, 0.02, 0.02})));
      writer.write(w.frames.back());
    }
    writer.finish();
  }
  return w;
}

}  // namespace

// objects.csv, lights.csv, commands.csv, events.csv and the id images of a
// sim folder come back through SequenceFolder as the simulator made them.
TEST(SlamSequence, ReadsTheSimsRecordFiles) {
  const WrittenRecords w = write_record_sequence("records");
  const SequenceFolder seq(w.dir);
  ASSERT_EQ(seq.size(), 6);
  // objects.csv: one row per frame and camera (the crate), in frame order.
  ASSERT_EQ(seq.objects().size(), 6u * 2u);
  for (std::size_t k = 0; k < seq.objects().size(); ++k) {
    const horopter::camera::ObjectRecord& o = seq.objects()[k];
    ASSERT_EQ(o.frame, static_cast<long>(k / 2));
    const horopter::sim::Frame& f = w.frames[k / 2];
    EXPECT_EQ(o.camera, k % 2 == 0 ? "left" : "right");
    EXPECT_EQ(o.name, "crate");
    EXPECT_EQ(o.object, f.object_views[k % 2].object);
    EXPECT_NEAR(o.t, f.truth.t, 1e-6);
    const Eigen::Isometry3d T = horopter::cga::to_isometry(f.objects[0].world_T_object);
    EXPECT_LT((o.world_T_object.translation() - T.translation()).cwiseAbs().maxCoeff(), 1e-9);  // 9 decimals
    EXPECT_LT((o.world_T_object.linear() - T.linear()).cwiseAbs().maxCoeff(), 1e-11);           // 12 decimals
    const horopter::sim::ObjectView& v = f.object_views[k % 2];
    EXPECT_EQ(o.visible_pixels, v.visible_pixels);
    EXPECT_EQ(o.silhouette_pixels, v.silhouette_pixels);
    EXPECT_EQ(o.x_min, v.x_min);
    EXPECT_EQ(o.y_max, v.y_max);
    EXPECT_NEAR(o.visible_fraction, v.visible_fraction, 1e-6);
    EXPECT_EQ(o.visible_pixels == 0, f.truth.black) << o.frame;  // frame 2 is black
  }
  // The crate moves between frames.
  EXPECT_GT((seq.objects()[10].world_T_object.translation() - seq.objects()[0].world_T_object.translation()).norm(), 1e-3);
  // lights.csv: two lights per frame; the point light is at x = 2 + 2 t.
  ASSERT_EQ(seq.lights().size(), 6u * 2u);
  for (std::size_t k = 0; k < seq.lights().size(); ++k) {
    const horopter::camera::LightRecord& l = seq.lights()[k];
    EXPECT_EQ(l.frame, static_cast<long>(k / 2));
    EXPECT_EQ(l.light, static_cast<int>(k % 2));
    EXPECT_EQ(l.kind, k % 2 == 0 ? horopter::sim::Light::Kind::Directional : horopter::sim::Light::Kind::Point);
    const horopter::sim::LightState& s = w.frames[k / 2].lights[k % 2];
    EXPECT_LT((l.vector - s.vector).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_NEAR(l.intensity, s.intensity, 1e-9);
  }
  const double t5 = w.frames[5].truth.t;
  EXPECT_NEAR(t5, 0.7, 1e-12);  // frame 5 after the 0.2 s jump
  EXPECT_NEAR(seq.lights()[11].vector.x(), 2 + 2 * t5, 1e-9);
  // commands.csv: four joints per driven frame, in the order pan, tilt, vergence_left, vergence_right.
  ASSERT_EQ(seq.commands().size(), 6u * 4u);
  for (std::size_t k = 0; k < seq.commands().size(); ++k) {
    const horopter::camera::CommandRecord& c = seq.commands()[k];
    const horopter::sim::Frame& f = w.frames[k / 4];
    const std::size_t j = k % 4;
    EXPECT_EQ(c.frame, static_cast<long>(k / 4));
    EXPECT_EQ(c.joint, static_cast<int>(j));
    EXPECT_EQ(c.mode, horopter::sim::CommandMode::Position);
    EXPECT_NEAR(c.command, f.drive->command.value[j], 1e-12);
    EXPECT_NEAR(c.applied, f.drive->applied.value[j], 1e-12);
    EXPECT_NEAR(c.position, horopter::sim::joint_array(f.drive->joints)[j], 1e-12);
    EXPECT_NEAR(c.velocity, horopter::sim::joint_array(f.drive->velocity)[j], 1e-12);
    EXPECT_NEAR(c.encoder, horopter::sim::joint_array(f.drive->encoders)[j], 1e-12);
  }
  EXPECT_NEAR(seq.commands()[4 * 3].command, 0.15, 1e-12);  // pan command of frame 3
  EXPECT_EQ(seq.commands()[4 * 1].applied, 0.0);            // one frame of delay: frame 1 applies frame 0's 0
  // joints.csv holds the encoders of the driven head.
  for (long i = 0; i < 6; ++i)
    EXPECT_NEAR(seq.joints()[static_cast<std::size_t>(i)].pan, seq.commands()[static_cast<std::size_t>(4 * i)].encoder, 1e-12);
  // events.csv: the black frame 2 and the jump at frame 4 (t = 0.4 + 0.2 s).
  ASSERT_EQ(seq.events().size(), 2u);
  EXPECT_EQ(seq.events()[0].frame, 2);
  EXPECT_TRUE(seq.events()[0].black && !seq.events()[0].jump);
  EXPECT_EQ(seq.events()[1].frame, 4);
  EXPECT_TRUE(!seq.events()[1].black && seq.events()[1].jump);
  EXPECT_NEAR(seq.events()[1].t, 0.6, 1e-6);
  EXPECT_NEAR(seq.time(4), 0.6, 1e-6);
  // The id images: the views' masks, lossless.
  ASSERT_TRUE(seq.has_ids());
  for (long i = 0; i < seq.size(); ++i) {
    const StereoFrame s = seq.frame(i);
    ASSERT_EQ(s.left_ids.type(), CV_8UC1);
    EXPECT_EQ(cv::norm(s.left_ids, w.frames[static_cast<std::size_t>(i)].views[0].ids, cv::NORM_INF), 0.0) << i;
    EXPECT_EQ(cv::norm(s.right_ids, w.frames[static_cast<std::size_t>(i)].views[1].ids, cv::NORM_INF), 0.0) << i;
  }
  EXPECT_GT(cv::countNonZero(seq.frame(0).left_ids), 20);
  fs::remove_all(w.dir);
}

// A folder without the record files: empty records, no id images.
TEST(SlamSequence, RecordFilesAreOptional) {
  const WrittenRecords w = write_record_sequence("norecords");
  for (const char* f : {"objects.csv", "lights.csv", "commands.csv", "events.csv", "ids_left", "ids_right"})
    ASSERT_GT(fs::remove_all(w.dir / f), 0u) << f;  // the sim wrote each of them
  const SequenceFolder seq(w.dir);
  EXPECT_EQ(seq.size(), 6);
  EXPECT_TRUE(seq.objects().empty());
  EXPECT_TRUE(seq.lights().empty());
  EXPECT_TRUE(seq.commands().empty());
  EXPECT_TRUE(seq.events().empty());
  EXPECT_FALSE(seq.has_ids());
  EXPECT_TRUE(seq.frame(0).left_ids.empty() && seq.frame(0).right_ids.empty());
  fs::remove_all(w.dir);
}

// A truncated last line of each record file is an IoError naming the
// reader, the line and the file; a row of a frame the folder lacks, or at
// another time, and one id folder without the other are refused too.
TEST(SlamSequence, MalformedRecordFilesNameTheFileAndLine) {
  const WrittenRecords w = write_record_sequence("badrecords");
  const fs::path d = w.dir;
  auto text_of = [](const fs::path& p) {
    std::ifstream in(p);
    return std::string((std::istreambuf_iterator<char>(in)), {});
  };
  auto write = [](const fs::path& p, const std::string& s) { std::ofstream(p) << s; };
  const std::pair<const char*, const char*> files[] = {{"objects.csv", "read_objects_csv"},
                                                        {"lights.csv", "read_lights_csv"},
                                                        {"commands.csv", "read_commands_csv"},
                                                        {"events.csv", "read_events_csv"}};
  for (const auto& [file, reader] : files) {
    const std::string good = text_of(d / file);
    // Cut the last line in half (a file written by a crashed program).
    const std::size_t start = good.rfind('\n', good.size() - 2) + 1;
    const long lines = static_cast<long>(std::count(good.begin(), good.end(), '\n'));
    const std::string last = good.substr(start, good.size() - 1 - start);
    write(d / file, good.substr(0, start) + last.substr(0, last.size() / 2) + "\n");
    const std::string what = error_of<horopter::IoError>([&] { SequenceFolder s(d); });
    EXPECT_NE(what.find(std::string(reader) + ": line " + std::to_string(lines) + ":"), std::string::npos) << what;
    EXPECT_NE(what.find((d / file).string()), std::string::npos) << what;
    // A non-number in the first row.
    const std::size_t second = good.find('\n') + 1;
    write(d / file, good.substr(0, second) + "x" + good.substr(second + 1));
    const std::string what2 = error_of<horopter::IoError>([&] { SequenceFolder s(d); });
    EXPECT_NE(what2.find(std::string(reader) + ": line 2: 'x"), std::string::npos) << what2;
    // A row of frame 9 (the folder has 6).
    write(d / file, good.substr(0, second) + "9" + good.substr(second + 1));
    EXPECT_NE(error_of<horopter::InvalidArgument>([&] { SequenceFolder s(d); })
                  .find(std::string(file) + " row 1 names a frame the folder does not have"),
              std::string::npos);
    write(d / file, good);
  }
  // A header that is not the file's.
  const std::string lights = text_of(d / "lights.csv");
  write(d / "lights.csv", "frame,t,light\n");
  EXPECT_NE(error_of<horopter::IoError>([&] { SequenceFolder s(d); }).find("read_lights_csv: the first line is not the header"),
            std::string::npos);
  // An unknown kind, on line 3.
  std::string l2 = lights;
  l2.replace(l2.find(",point,"), 7, ",spot,");
  write(d / "lights.csv", l2);
  EXPECT_NE(error_of<horopter::IoError>([&] { SequenceFolder s(d); }).find("read_lights_csv: line 3: kind 'spot'"),
            std::string::npos);
  // A row whose time is not its frame's.
  std::string l3 = lights;
  l3.replace(l3.find("\n1,0.100000,"), 12, "\n1,0.150000,");
  write(d / "lights.csv", l3);
  EXPECT_NE(error_of<horopter::InvalidArgument>([&] { SequenceFolder s(d); }).find("the time of lights.csv row 3"),
            std::string::npos);
  write(d / "lights.csv", lights);
  // The line number counts blank lines (the file's line, not the row's index).
  const std::string events = text_of(d / "events.csv");
  write(d / "events.csv", "frame,t,black,jump\n\n2,0.200000,2,0\n");
  EXPECT_NE(error_of<horopter::IoError>([&] { SequenceFolder s(d); }).find("read_events_csv: line 3: '2' is not 0 or 1"),
            std::string::npos);
  write(d / "events.csv", events);
  // One id folder without the other.
  fs::rename(d / "ids_right", d / "ids_r");
  EXPECT_NE(error_of<horopter::IoError>([&] { SequenceFolder s(d); }).find("ids_left/ and ids_right/"), std::string::npos);
  fs::rename(d / "ids_r", d / "ids_right");
  EXPECT_NO_THROW({ SequenceFolder s(d); });
  fs::remove_all(d);
}
