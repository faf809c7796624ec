// Determinism (seed), the output files of a sequence, and the calibration
// file read back with cv::FileStorage under the stereo module's names.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>

#include "horopter/camera/stereo_calibration.hpp"
#include "horopter/cga/eigen.hpp"
#include "horopter/sim.hpp"
#include "sim_test_scene.hpp"

using namespace horopter::sim;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("horopter_sim_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  return p;
}

Frame render_frame(std::uint64_t seed, long frame) {
  SceneFileOptions o;
  o.seed = seed;
  Simulator sim(parse_scene(sim_test::small_scene(), "test.json", ".", o));
  return sim.render(frame);
}

bool same(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0;
}

cv::Mat to_cv(const Eigen::MatrixXd& m) {
  cv::Mat o(static_cast<int>(m.rows()), static_cast<int>(m.cols()), CV_64F);
  for (int r = 0; r < o.rows; ++r)
    for (int c = 0; c < o.cols; ++c) o.at<double>(r, c) = m(r, c);
  return o;
}

Eigen::Matrix3d to_eigen3(const cv::Mat& m) {
  Eigen::Matrix3d o;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) o(r, c) = m.at<double>(r, c);
  return o;
}

}  // namespace

TEST(SimDeterminism, SameSeedIdenticalDifferentSeedDiffers) {
  const Frame a = render_frame(11, 4), b = render_frame(11, 4), c = render_frame(12, 4);
  ASSERT_EQ(a.views.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_TRUE(same(a.views[k].image, b.views[k].image)) << "camera " << k;
    EXPECT_TRUE(same(a.views[k].depth, b.views[k].depth)) << "camera " << k;
    cv::Mat diff;
    cv::absdiff(a.views[k].image, c.views[k].image, diff);
    const double share = cv::countNonZero(diff.reshape(1)) / static_cast<double>(diff.total() * 3);
    EXPECT_GT(share, 0.5) << "a different seed changes most pixels (noise, textures)";
  }
  EXPECT_EQ(a.truth.world_T_head.matrix(), b.truth.world_T_head.matrix());
}

TEST(SimDeterminism, NoiseHasTheRequestedSigma) {
  // The same frame with and without noise: the difference has sigma ~ noise_sigma.
  std::string text = sim_test::small_scene();
  const auto k = text.find("\"exposure_amplitude\": 0.05, \"exposure_jitter\": 0.02");
  text.replace(k, std::string("\"exposure_amplitude\": 0.05, \"exposure_jitter\": 0.02").size(), "\"exposure_jitter\": 0");
  Simulator noisy(parse_scene(text, "t", "."));
  std::string clean_text = text;
  clean_text.replace(clean_text.find("\"noise_sigma\": 2.0"), 18, "\"noise_sigma\": 0.0");
  Simulator clean(parse_scene(clean_text, "t", "."));
  const Frame a = noisy.render(3), b = clean.render(3);
  cv::Mat d;
  a.views[0].image.convertTo(d, CV_64F);
  cv::Mat e;
  b.views[0].image.convertTo(e, CV_64F);
  d -= e;
  cv::Scalar mean, sd;
  cv::meanStdDev(d.reshape(1), mean, sd);
  EXPECT_NEAR(sd[0], 2.0, 0.1);
  EXPECT_NEAR(mean[0], 0.0, 0.1);
}

TEST(SimWriter, CalibrationReadsBackWithOpenCvNames) {
  const SimulationSpec spec = parse_scene(sim_test::small_scene(), "t", ".");
  const fs::path dir = scratch("calib");
  fs::create_directories(dir);
  const horopter::camera::StereoCalibration c = stereo_calibration(spec, 0, 1);
  write_stereo_calibration((dir / "calib.yml").string(), c);
  cv::FileStorage fsr((dir / "calib.yml").string(), cv::FileStorage::READ);
  ASSERT_TRUE(fsr.isOpened());
  cv::Mat M1, D1, M2, D2, R, T, E, F;
  int w = 0, h = 0;
  fsr["M1"] >> M1;
  fsr["D1"] >> D1;
  fsr["M2"] >> M2;
  fsr["D2"] >> D2;
  fsr["R"] >> R;
  fsr["T"] >> T;
  fsr["E"] >> E;
  fsr["F"] >> F;
  fsr["image_width"] >> w;
  fsr["image_height"] >> h;
  EXPECT_EQ(w, 160);
  EXPECT_EQ(h, 120);
  ASSERT_EQ(M1.size(), cv::Size(3, 3));
  ASSERT_EQ(D1.total(), 5u);
  EXPECT_EQ(cv::norm(M1, to_cv(spec.cameras[0].camera.K()), cv::NORM_INF), 0);
  EXPECT_EQ(cv::norm(M2, to_cv(spec.cameras[1].camera.K()), cv::NORM_INF), 0);
  EXPECT_DOUBLE_EQ(D1.at<double>(0), -0.05);
  EXPECT_DOUBLE_EQ(D1.at<double>(1), 0.01);
  EXPECT_EQ(cv::norm(D2), 0);
  // Zero joint angles: parallel eyes, right centre at (+B, 0, 0) in the left frame: -R^T T.
  ASSERT_EQ(T.total(), 3u);
  const cv::Mat rc = -R.t() * T.reshape(1, 3);
  EXPECT_NEAR(rc.at<double>(0), 0.12, 1e-12);
  EXPECT_NEAR(rc.at<double>(1), 0, 1e-12);
  EXPECT_NEAR(cv::norm(R, cv::Mat::eye(3, 3, CV_64F), cv::NORM_INF), 0, 1e-12);
  // X_r = R X_l + T on a world point seen by both cameras, and x_r^T F x_l = 0 (pixels, undistorted).
  const Eigen::Vector3d Xl(0.3, -0.2, 2.5);
  cv::Mat xl = (cv::Mat_<double>(3, 1) << Xl.x(), Xl.y(), Xl.z());
  const cv::Mat Xr = R * xl + T.reshape(1, 3);
  const cv::Mat ul = M1 * xl / Xl.z(), ur = M2 * Xr / Xr.at<double>(2);
  EXPECT_NEAR(cv::Mat(ur.t() * F * ul).at<double>(0), 0, 1e-9);
  EXPECT_NEAR(cv::norm(E - [&] {
                cv::Mat tx = (cv::Mat_<double>(3, 3) << 0, -T.at<double>(2), T.at<double>(1), T.at<double>(2), 0,
                              -T.at<double>(0), -T.at<double>(1), T.at<double>(0), 0);
                return cv::Mat(tx * R);
              }()),
              0, 1e-12);
  // With vergence the eyes turn inward: left_R_right = Ry(-(v_l + v_r)) (the right
  // axis turns toward the left eye), so R = right_R_left is Ry(+(v_l + v_r)).
  JointAngles q;
  q.vergence_left = 0.05;
  q.vergence_right = 0.03;
  const horopter::camera::StereoCalibration cv_ = stereo_calibration(spec, 0, 1, q);
  const Eigen::Matrix3d Rv = to_eigen3(cv_.R);
  const Eigen::Vector3d Tv(cv_.T.at<double>(0), cv_.T.at<double>(1), cv_.T.at<double>(2));
  EXPECT_NEAR(Eigen::AngleAxisd(Rv).angle(), 0.08, 1e-12);
  EXPECT_NEAR(Eigen::AngleAxisd(Rv).axis().y(), 1, 1e-12);
  // The axes cross at the fixation point; a point 100 m out on the left axis
  // lies beyond it, hence to the right (x > 0) of the right camera's axis.
  const Eigen::Vector3d far_r = Rv * Eigen::Vector3d(0, 0, 100) + Tv;
  EXPECT_GT(far_r.x(), 0);
  fs::remove_all(dir);
}

// Every entry of a written sequence folder is one SequenceWriter::entries()
// names (what `horopter sim --overwrite` removes), info.json last.
namespace {
void expect_entries_named(const fs::path& dir, const std::vector<std::string>& cameras) {
  const std::vector<std::string> named = SequenceWriter::entries(cameras);
  ASSERT_FALSE(named.empty());
  EXPECT_EQ(named.back(), "info.json");
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    ++n;
    EXPECT_NE(std::find(named.begin(), named.end(), e.path().filename().string()), named.end())
        << e.path().filename() << " is written but not named by SequenceWriter::entries";
  }
  EXPECT_GT(n, 5);
}
}  // namespace

TEST(SimWriter, SequenceFilesAndFormats) {
  SceneFileOptions o;
  Simulator sim(parse_scene(sim_test::small_scene(), "t", ".", o));
  const fs::path dir = scratch("seq");
  {
    SequenceWriter w(dir.string(), sim.spec(), {DepthFormat::Png16});
    for (long i = 0; i < 3; ++i) w.write(sim.render(i));
    w.finish();
  }
  for (const char* f : {"calib.yml", "groundtruth.txt", "joints.csv", "landmarks.csv", "head_T_left.txt",
                        "head_T_right.txt", "info.json", "left/000000.png", "right/000002.png",
                        "depth_left/000001.png"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << "left-over temporary " << e.path();
  expect_entries_named(dir, {"left", "right"});
  // TUM lines: t tx ty tz qx qy qz qw = world_T_head.
  std::ifstream gt(dir / "groundtruth.txt");
  std::string line;
  std::getline(gt, line);
  EXPECT_EQ(line[0], '#');
  Eigen::Quaterniond prev = Eigen::Quaterniond::Identity();
  for (long i = 0; i < 3; ++i) {
    ASSERT_TRUE(std::getline(gt, line));
    std::istringstream ls(line);
    double t, x, y, z, qx, qy, qz, qw;
    ls >> t >> x >> y >> z >> qx >> qy >> qz >> qw;
    const FrameTruth tr = sim.truth(i);
    EXPECT_NEAR(t, tr.t, 1e-6);
    EXPECT_NEAR(x, tr.world_T_head.translation().x(), 1e-9);
    const Eigen::Quaterniond q(qw, qx, qy, qz);
    EXPECT_NEAR(q.angularDistance(Eigen::Quaterniond(tr.world_T_head.linear())), 0, 1e-8);
    EXPECT_GE(q.coeffs().dot(prev.coeffs()), 0) << "quaternion sign kept continuous";
    prev = q;
  }
  // 16-bit depth in millimetres equals the float depth rounded.
  const cv::Mat mm = cv::imread((dir / "depth_left/000001.png").string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(mm.type(), CV_16U);
  const Frame f1 = sim.render(1);
  const float z = f1.views[0].depth.at<float>(60, 80);
  ASSERT_GT(z, 0);
  EXPECT_EQ(mm.at<std::uint16_t>(60, 80), static_cast<std::uint16_t>(std::lround(z * 1000.0)));
  // Landmark P (on the end wall, straight ahead) is visible in both cameras.
  std::ifstream lm(dir / "landmarks.csv");
  std::string all((std::istreambuf_iterator<char>(lm)), std::istreambuf_iterator<char>());
  EXPECT_NE(all.find("0,0.000000,left,P,"), std::string::npos) << all;
  EXPECT_NE(all.find("0,0.000000,right,P,"), std::string::npos) << all;
  // The PNG images are the rendered ones.
  const cv::Mat img = cv::imread((dir / "left/000001.png").string(), cv::IMREAD_COLOR);
  EXPECT_EQ(cv::norm(img, f1.views[0].image, cv::NORM_INF), 0);
  fs::remove_all(dir);
}

TEST(SimWriter, PfmRoundTrip) {
  const fs::path dir = scratch("pfm");
  fs::create_directories(dir);
  cv::Mat m(7, 5, CV_32F);
  for (int y = 0; y < 7; ++y)
    for (int x = 0; x < 5; ++x) m.at<float>(y, x) = 0.25f * static_cast<float>(y * 5 + x) + 0.125f;
  write_pfm((dir / "d.pfm").string(), m);
  const cv::Mat r = read_pfm((dir / "d.pfm").string());
  EXPECT_EQ(cv::norm(m, r, cv::NORM_INF), 0);
  EXPECT_THROW((void)read_pfm((dir / "none.pfm").string()), horopter::IoError);
  // Found by fuzzing (fuzz/corpus/pfm/bad_huge.pfm): a header of 2e9 x 2e9
  // was allocated (16 EB) before the data was read. Now the image budget and
  // the file's length are checked first.
  auto what_of = [&](const std::string& text) {
    { std::ofstream(dir / "bad.pfm", std::ios::binary) << text; }
    try {
      (void)read_pfm((dir / "bad.pfm").string());
    } catch (const horopter::IoError& e) {
      return std::string(e.what());
    }
    return std::string("no IoError");
  };
  EXPECT_EQ(what_of("Pf\n2000000000 2000000000\n-1.0\n12345678"),
            "read_pfm: the image is larger than the budget of 2^26 pixels (8192 x 8192) (2000000000x2000000000) [file: " +
                (dir / "bad.pfm").string() + "]");
  EXPECT_EQ(what_of("Pf\n8192 8192\n-1.0\n12345678"),
            "read_pfm: the file is truncated (8192x8192) [file: " + (dir / "bad.pfm").string() + "]");
  fs::remove_all(dir);
}

TEST(SimWriter, LandmarkBoxMatchesProjectedCorners) {
  Simulator sim(parse_scene(sim_test::small_scene(), "t", "."));
  const Frame f = sim.render(0);
  const auto& l = sim.spec().scene.landmarks().at(0);
  for (const auto& b : f.landmarks) {
    const PinholeCamera& cam = sim.spec().cameras[static_cast<std::size_t>(b.camera)].camera;
    const Eigen::Isometry3d cam_T_world =
        (f.truth.world_T_head * f.truth.head_T_cam[static_cast<std::size_t>(b.camera)]).inverse();
    double x0 = 1e9, x1 = -1e9;
    for (const auto& c : l.corners) {
      const Eigen::Vector2d p = cam.project(cam_T_world * c);
      x0 = std::min(x0, p.x());
      x1 = std::max(x1, p.x());
    }
    // A flat quad: the box of the border is within a pixel of the corners' box (distortion bends edges slightly).
    EXPECT_NEAR(b.x_min, x0, 1.0);
    EXPECT_NEAR(b.x_max, x1, 1.0);
    EXPECT_GT(b.visible_fraction, 0.99);
  }
  EXPECT_EQ(f.landmarks.size(), 2u);
}

TEST(SimWriter, SameSceneAndSeedWriteIdenticalFiles) {
  auto write = [](const fs::path& dir) {
    Simulator sim(parse_scene(sim_test::small_scene(), "t", "."));
    SequenceWriter w(dir.string(), sim.spec(), {DepthFormat::Pfm});
    for (long i = 0; i < 2; ++i) w.write(sim.render(i));
    w.finish();
  };
  const fs::path a = scratch("det_a"), b = scratch("det_b");
  write(a);
  write(b);
  auto bytes = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(a)) {
    if (!e.is_regular_file()) continue;
    const fs::path rel = fs::relative(e.path(), a);
    ASSERT_TRUE(fs::exists(b / rel)) << rel;
    EXPECT_EQ(bytes(e.path()), bytes(b / rel)) << rel;
    ++files;
  }
  EXPECT_EQ(files, 2 * 2 * 2 + 8);  // 2 cameras x (image + depth) x 2 frames + calib, 2 TUM extrinsics, gt, joints, landmarks, lights, info
  fs::remove_all(a);
  fs::remove_all(b);
}

// The extra files of a scene with a moving object, two lights and a driven
// head, read back with the library's readers: one objects.csv row per frame,
// camera and object with the pose, box and fraction of the frame; lights.csv;
// commands.csv with the encoders that joints.csv also holds; the id images.
// A camera with skew is written with OpenCV's K (no skew) plus M1_skew/M2_skew,
// and F from the true A (x_r^T F x_l = 0 for the rendered pixels).
TEST(SimWriter, ObjectsLightsCommandsAndSkewKey) {
  std::string text = sim_test::crate_lights_actuators_scene();
  text.replace(text.find("\"cx\": 80.5"), 10, "\"cx\": 80.5, \"skew\": 1.25");
  // The small scene's left camera has distortion; F is checked on undistorted points.
  SimulationSpec spec = parse_scene(text, "test.json", ".");
  Simulator sim(std::move(spec));
  const fs::path dir = scratch("objects");
  std::vector<Frame> frames;
  {
    SequenceWriter w(dir.string(), sim.spec());
    for (int n = 0; n < 4; ++n) {
      frames.push_back(sim.step(JointCommand::position({0.05 * n, 0, 0.02, 0.02})));
      w.write(frames.back());
    }
    w.finish();
  }
  expect_entries_named(dir, {"left", "right"});
  const auto objects = read_objects_csv((dir / "objects.csv").string());
  ASSERT_EQ(objects.size(), 4u * 2u);
  for (const auto& o : objects) {
    const Frame& f = frames[static_cast<std::size_t>(o.frame)];
    const int c = o.camera == "left" ? 0 : 1;
    const ObjectView& v = f.object_views[static_cast<std::size_t>(c)];
    EXPECT_EQ(o.name, "crate");
    const Eigen::Isometry3d T = horopter::cga::to_isometry(f.objects[0].world_T_object);
    EXPECT_LT((o.world_T_object.translation() - T.translation()).norm(), 1e-8);
    EXPECT_LT((o.world_T_object.linear() - T.linear()).norm(), 1e-10);
    EXPECT_EQ(o.visible_pixels, v.visible_pixels);
    EXPECT_EQ(o.silhouette_pixels, v.silhouette_pixels);
    EXPECT_GT(o.visible_pixels, 20);
    EXPECT_NEAR(o.visible_fraction, v.visible_fraction, 1e-6);
    EXPECT_EQ(o.x_min, v.x_min);
    // The id image on disk is the view's.
    const cv::Mat ids = cv::imread((dir / ("ids_" + o.camera) / "000002.png").string(), cv::IMREAD_UNCHANGED);
    ASSERT_EQ(ids.type(), CV_8U);
    EXPECT_EQ(cv::norm(ids, frames[2].views[static_cast<std::size_t>(c)].ids, cv::NORM_INF), 0);
  }
  const auto lights = read_lights_csv((dir / "lights.csv").string());
  ASSERT_EQ(lights.size(), 8u);
  EXPECT_EQ(lights[3].kind, Light::Kind::Point);
  EXPECT_NEAR(lights[3].vector.x(), 2.2, 1e-9);  // frame 1 = t 0.1 s: 2 + 2 * 0.1
  EXPECT_NEAR(lights[3].intensity, 0.2, 1e-9);
  const auto cmds = read_commands_csv((dir / "commands.csv").string());
  ASSERT_EQ(cmds.size(), 16u);
  std::ifstream joints(dir / "joints.csv");
  std::string line;
  std::getline(joints, line);
  for (int n = 0; n < 4; ++n) {
    const CommandRecord& pan = cmds[static_cast<std::size_t>(4 * n)];
    EXPECT_EQ(pan.joint, 0);
    EXPECT_NEAR(pan.command, 0.05 * n, 1e-12);
    EXPECT_NEAR(pan.position, frames[static_cast<std::size_t>(n)].truth.joints.pan, 1e-12);
    EXPECT_NEAR(pan.encoder, frames[static_cast<std::size_t>(n)].drive->encoders.pan, 1e-12);
    std::getline(joints, line);
    EXPECT_NEAR(std::stod(line.substr(line.find(',', line.find(',') + 1) + 1)), pan.encoder, 1e-12) << line;
  }
  // calib.yml: OpenCV's names, K without skew, the skew beside it.
  cv::FileStorage fsr((dir / "calib.yml").string(), cv::FileStorage::READ);
  ASSERT_TRUE(fsr.isOpened());
  cv::Mat M1, M2, F;
  fsr["M1"] >> M1;
  fsr["M2"] >> M2;
  fsr["F"] >> F;
  EXPECT_EQ(M2.at<double>(0, 1), 0.0);
  EXPECT_EQ(static_cast<double>(fsr["M2_skew"]), 1.25);
  EXPECT_EQ(static_cast<double>(fsr["M1_skew"]), 0.0);
  const auto& cams = sim.spec().cameras;
  for (const Eigen::Vector3d& X : {Eigen::Vector3d(0.3, -0.2, 3.0), Eigen::Vector3d(-0.5, 0.4, 5.0)}) {
    // Undistorted pixels of the true cameras at zero joint angles (left at the origin, right at +B).
    const Eigen::Vector3d xl = cams[0].camera.K() * X, xr = cams[1].camera.K() * (X - Eigen::Vector3d(0.12, 0, 0));
    cv::Mat a = (cv::Mat_<double>(3, 1) << xl.x() / xl.z(), xl.y() / xl.z(), 1);
    cv::Mat b = (cv::Mat_<double>(3, 1) << xr.x() / xr.z(), xr.y() / xr.z(), 1);
    EXPECT_NEAR(cv::Mat(b.t() * F * a).at<double>(0, 0), 0.0, 1e-9);
  }
  EXPECT_NO_THROW((void)horopter::camera::read_stereo_calibration((dir / "calib.yml").string()));
  fs::remove_all(dir);
}

// Found while fuzzing the record readers (fuzz/corpus/sequence_files/
// bad_lights_int_overflow.csv): a light or object number beyond int was
// narrowed silently (99999999999 became 1215752191). Now an IoError naming
// the line.
TEST(SimWriter, RecordIntegersBeyondIntAreErrors) {
  const fs::path dir = scratch("records_int");
  fs::create_directories(dir);
  const fs::path p = dir / "lights.csv";
  { std::ofstream(p) << "frame,t,light,kind,x,y,z,intensity\n0,0,99999999999,point,1,2,3,0.25\n"; }
  try {
    (void)horopter::camera::read_lights_csv(p);
    ADD_FAILURE() << "the file was read";
  } catch (const horopter::IoError& e) {
    EXPECT_EQ(std::string(e.what()), "read_lights_csv: line 2: '99999999999' is out of the range of int (0,0,99999999999,point,1,2,3,0.25) [file: " +
                                         p.string() + "]");
  }
  { std::ofstream(p) << "frame,t,light,kind,x,y,z,intensity\n0,0,2147483647,point,1,2,3,0.25\n"; }
  EXPECT_EQ(horopter::camera::read_lights_csv(p).at(0).light, 2147483647);
  fs::remove_all(dir);
}
