// The stereo calibration file: write/read round trips (YAML, XML), the keys a
// caller requires, malformed files, and the conversion to and from a Rig with
// E and F checked by the epipolar constraint on projected points.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "check.hpp"
#include "horopter/camera.hpp"

using namespace horopter;
using namespace horopter::camera;
using namespace horopter::camera::test;
using cga::Motord;
using cga::Vec3d;
namespace fs = std::filesystem;

namespace {

fs::path temp(const std::string& name) { return fs::path(testing::TempDir()) / ("horopter_camera_" + name); }

Rigd verged_rig() {
  const PinholeCamerad l(640, 480, {505, 503, 318.3, 241.6}, {-0.11, 0.03, 0.0008, -0.0005, 0});
  const PinholeCamerad r(800, 600, {612, 610, 399.1, 300.4}, {-0.09, 0.02, 0, 0, 0.001});
  return Rigd::from_poses(l, Motord(cga::rotor(Vec3d{0, 1, 0}, 0.04), Vec3d{-0.06, 0, 0}), r,
                          Motord(cga::rotor(Vec3d{0, 1, 0}, -0.05), Vec3d{0.06, 0.001, 0}));
}

void write_text(const fs::path& p, const std::string& s) { std::ofstream(p) << s; }

}  // namespace

TEST(CameraStereoCalibration, RigRoundTripThroughYamlAndXml) {
  const Rigd rig = verged_rig();
  const StereoCalibration c = stereo_calibration(rig);
  EXPECT_EQ(*c.image_size, cv::Size(640, 480));
  EXPECT_EQ(*c.image_size_2, cv::Size(800, 600));
  for (const char* ext : {".yml", ".xml"}) {
    const fs::path p = temp(std::string("rig") + ext);
    write_stereo_calibration(p, c);
    const StereoCalibration back = read_stereo_calibration(p, {"M1", "D1", "M2", "D2", "R", "T", "E", "F"});
    for (const auto k : kStereoCalibrationKeys) {
      const cv::Mat& a = *c.matrix(k);
      const cv::Mat& b = *back.matrix(k);
      ASSERT_EQ(a.empty(), b.empty()) << k;
      if (!a.empty()) {
        EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0) << k << ext;  // FileStorage keeps 17 digits
      }
    }
    EXPECT_EQ(*back.image_size, cv::Size(640, 480));
    EXPECT_EQ(*back.right_image_size(), cv::Size(800, 600));
    const Rigd r2 = rig_from_calibration(back);
    EXPECT_EQ(r2.left().model, rig.left().model);
    EXPECT_EQ(r2.right().model, rig.right().model);
    EXPECT_LT(pose_diff(r2.right_T_left(), rig.right_T_left()), 1e-15);
    EXPECT_LT(pose_diff(r2.left().head_T_camera, rig.left().head_T_camera), 1e-15);
    fs::remove(p);
  }
}

// E and F against the epipolar constraint of points seen by both cameras (undistorted pixels),
// and the file's conventions: −Rᵀ T is the right centre in the left frame, F(2,2) = 1.
TEST(CameraStereoCalibration, EssentialAndFundamentalSatisfyTheEpipolarConstraint) {
  const Rigd rig = verged_rig();
  const StereoCalibration c = stereo_calibration(rig);
  Eigen::Matrix3d R, E, F;
  Eigen::Vector3d T;
  for (int i = 0; i < 3; ++i) {
    T(i) = c.T.at<double>(i);
    for (int j = 0; j < 3; ++j) {
      R(i, j) = c.R.at<double>(i, j);
      E(i, j) = c.E.at<double>(i, j);
      F(i, j) = c.F.at<double>(i, j);
    }
  }
  EXPECT_EQ(F(2, 2), 1.0);
  const Eigen::Vector3d rc_left = -R.transpose() * T;
  const Vec3d want = rig.left().head_T_camera.inverse().transform(rig.right().head_T_camera.translation());
  EXPECT_TRUE(near(rc_left, cga::to_eigen(want), 1e-15));
  Rng rng(41);
  for (int i = 0; i < 100; ++i) {
    const Vec3d Xh{rng.uniform(-0.5, 0.5), rng.uniform(-0.4, 0.4), rng.uniform(0.5, 5)};
    const Eigen::Vector3d Xl = cga::to_eigen(rig.left().head_T_camera.inverse().transform(Xh));
    const Eigen::Vector3d Xr = cga::to_eigen(rig.right().head_T_camera.inverse().transform(Xh));
    EXPECT_NEAR((Xr / Xr.z()).dot(E * (Xl / Xl.z())), 0, 1e-15);
    const auto ml = rig.left().model.undistort_pixel(rig.left().model.project(Xl));
    const auto mr = rig.right().model.undistort_pixel(rig.right().model.project(Xr));
    ASSERT_TRUE(ml && mr);
    EXPECT_NEAR(mr->homogeneous().dot(F * ml->homogeneous()), 0, 1e-9);
  }
}

// The extrinsics file of OpenCV's stereo_calib sample holds R T R1 R2 P1 P2 Q only.
TEST(CameraStereoCalibration, ReadsWhatTheCallerRequires) {
  const fs::path p = temp("extrinsics.yml");
  StereoCalibration c = stereo_calibration(verged_rig());
  StereoCalibration ex;
  ex.R = c.R;
  ex.T = c.T;
  ex.R1 = ex.R2 = cv::Mat::eye(3, 3, CV_64F);
  ex.P1 = ex.P2 = cv::Mat::zeros(3, 4, CV_64F);
  ex.Q = cv::Mat::eye(4, 4, CV_64F);
  write_stereo_calibration(p, ex);
  std::vector<std::string> notes;
  const StereoCalibration back = read_stereo_calibration(p, {"R", "T"}, &notes);
  EXPECT_TRUE(back.M1.empty());
  EXPECT_TRUE(back.has_rectification());
  EXPECT_FALSE(back.image_size.has_value());
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("lacks image_width/image_height"), std::string::npos);
  EXPECT_EQ(message_of<IoError>([&] { (void)read_stereo_calibration(p, {"R", "T", "M1"}); }),
            "camera::read_stereo_calibration: a required entry is missing (M1) [file: " + p.string() + "]");
  EXPECT_EQ(message_of<IoError>([&] { (void)read_stereo_calibration(p, {"image_size"}); }),
            "camera::read_stereo_calibration: a required entry is missing (image_size) [file: " + p.string() + "]");
  EXPECT_THROW((void)rig_from_calibration(back), InvalidArgument);
  EXPECT_THROW((void)read_stereo_calibration(p, {"nonsense"}), InvalidArgument);
  fs::remove(p);
}

TEST(CameraStereoCalibration, BadFilesAndCalibrationsThrow) {
  const fs::path missing = temp("does_not_exist.yml");
  EXPECT_EQ(message_of<IoError>([&] { (void)read_stereo_calibration(missing); }),
            "camera::read_stereo_calibration: the calibration file does not exist [file: " + missing.string() + "]");
  const fs::path p = temp("bad.yml");
  write_text(p, "%YAML:1.0\n---\nR: [1, 2\n");
  EXPECT_NE(message_of<IoError>([&] { (void)read_stereo_calibration(p); }).find("cannot be parsed"), std::string::npos);
  write_text(p, "%YAML:1.0\n---\nR: 3\n");
  EXPECT_EQ(message_of<IoError>([&] { (void)read_stereo_calibration(p); }),
            "camera::read_stereo_calibration: the entry is not a one-channel matrix (R) [file: " + p.string() + "]");
  write_text(p, "%YAML:1.0\n---\nimage_width: 640\n");
  EXPECT_NE(message_of<IoError>([&] { (void)read_stereo_calibration(p); }).find("only one of image_width/image_height"),
            std::string::npos);
  // a 3-coefficient distortion vector, a 2x2 R, a partial rectification: malformed
  StereoCalibration c = stereo_calibration(verged_rig());
  c.D1 = cv::Mat::zeros(1, 3, CV_64F);
  EXPECT_THROW(write_stereo_calibration(p, c), InvalidArgument);
  {
    cv::FileStorage fs(p.string(), cv::FileStorage::WRITE);
    fs << "D1" << c.D1 << "R" << cv::Mat::eye(2, 2, CV_64F);
  }
  EXPECT_NE(message_of<IoError>([&] { (void)read_stereo_calibration(p); }).find("the calibration file is malformed"),
            std::string::npos);
  c = stereo_calibration(verged_rig());
  c.Q = cv::Mat::eye(3, 4, CV_64F);
  EXPECT_THROW(validate(c), InvalidArgument);
  c.Q = cv::Mat();
  c.M1.at<double>(0, 0) = std::nan("");
  EXPECT_THROW(validate(c), InvalidArgument);
  EXPECT_THROW(write_stereo_calibration(temp("calib.txt"), stereo_calibration(verged_rig())), InvalidArgument);
  // a failed write leaves an existing file as it was
  const StereoCalibration good = stereo_calibration(verged_rig());
  write_stereo_calibration(p, good);
  const auto before = fs::file_size(p);
  EXPECT_THROW(write_stereo_calibration(p, c), InvalidArgument);
  EXPECT_EQ(fs::file_size(p), before);
  fs::remove(p);
  // a rig with skew has no OpenCV calibration
  const PinholeCamerad skewed(640, 480, {500, 500, 319.5, 239.5, 0.5});
  const Rigd rig = Rigd::from_right_T_left(skewed, skewed, Motord(cga::Rotor<double>(), Vec3d{-0.1, 0, 0}));
  EXPECT_THROW((void)stereo_calibration(rig), InvalidArgument);
  EXPECT_THROW((void)stereo_calibration(verged_rig(), 0, 5), InvalidArgument);
  EXPECT_EQ(message_of([&] { (void)stereo_calibration(verged_rig(), 1, 1); }),
            "camera::stereo_calibration: the two cameras must differ (1)");
}

// Found by fuzzing (fuzz/corpus/stereo_calibration/): rows: 100000, cols:
// 100000 made OpenCV allocate 80 GB before it found one value; a NUL byte in
// a YAML sequence made cv::FileStorage::open throw std::length_error, which
// no catch of cv::Exception caught, and NUL bytes in an XML file crashed it.
// All are IoErrors now.
TEST(CameraStereoCalibration, FuzzFindingsAreIoErrors) {
  const fs::path p = temp("fuzz.yml");
  write_text(p, "%YAML:1.0\n---\nM1: !!opencv-matrix\n   rows: 100000\n   cols: 100000\n   dt: d\n   data: [ 1.0 ]\n");
  EXPECT_EQ(message_of<IoError>([&] { (void)read_stereo_calibration(p); }),
            "camera::read_stereo_calibration: the entry is not a matrix of 1 to 16 rows and columns (M1 100000x100000) [file: " +
                p.string() + "]");
  // NUL bytes, on which OpenCV 4.6's parsers throw std::length_error or crash
  // (SIGSEGV), are refused before OpenCV sees the file.
  const fs::path corpus = fs::path(HOROPTER_TEST_DATA_DIR) / "../../fuzz/corpus/stereo_calibration";
  for (const auto& [name, offset] : {std::pair{"finding_length_error_in_open.yml", 702}, {"finding_opencv_segv_nul_bytes.xml", 14}}) {
    const fs::path f = corpus / name;
    ASSERT_TRUE(fs::exists(f)) << f;
    EXPECT_EQ(message_of<IoError>([&] { (void)read_stereo_calibration(f); }),
              "camera::read_stereo_calibration: the file is not text (a NUL byte at offset " + std::to_string(offset) +
                  ") [file: " + f.string() + "]");
  }
}
