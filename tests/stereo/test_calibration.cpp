// Calibration on the real OpenCV chessboard pairs, FileStorage round trip and
// bad inputs.
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>

#include <unistd.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "horopter/detail/grey.hpp"
#include "horopter/error.hpp"
#include "stereo_data.hpp"

using namespace horopter::stereo;
using namespace stereo_test;

namespace {

fs::path scratch(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("horopter_stereo_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d / name;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

bool same(const cv::Mat& a, const cv::Mat& b) {
  if (a.empty() || b.empty()) return a.empty() && b.empty();
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0.0;
}

void expect_identical(const StereoCalibration& a, const StereoCalibration& b) {
  EXPECT_TRUE(same(a.M1, b.M1));
  EXPECT_TRUE(same(a.D1, b.D1));
  EXPECT_TRUE(same(a.M2, b.M2));
  EXPECT_TRUE(same(a.D2, b.D2));
  EXPECT_TRUE(same(a.R, b.R));
  EXPECT_TRUE(same(a.T, b.T));
  EXPECT_TRUE(same(a.E, b.E));
  EXPECT_TRUE(same(a.F, b.F));
  EXPECT_TRUE(same(a.R1, b.R1));
  EXPECT_TRUE(same(a.R2, b.R2));
  EXPECT_TRUE(same(a.P1, b.P1));
  EXPECT_TRUE(same(a.P2, b.P2));
  EXPECT_TRUE(same(a.Q, b.Q));
  EXPECT_EQ(a.image_size, b.image_size);
}

std::size_t files_in(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

}  // namespace

TEST(StereoCalibration, TenChessboardPairsConvergeBelowOnePixel) {
  STEREO_REQUIRE(cache(pair_name("left", 1)));
  const auto& c = training_calibration();
  EXPECT_EQ(c.used.size(), 10u);
  EXPECT_TRUE(c.failures.empty());
  std::printf("[stereo] calibration on 10 pairs: stereo RMS %.4f px (mono L %.4f, R %.4f), |T| = %.5f m\n",
              c.rms, c.rms_left, c.rms_right, cv::norm(c.calib.T));
  EXPECT_GT(c.rms, 0.0);
  EXPECT_LT(c.rms, 1.0);
  ASSERT_TRUE(c.calib.image_size.has_value());
  EXPECT_EQ(*c.calib.image_size, cv::Size(640, 480));
  // Epipolar constraint of the calibration on the held-out raw corners: the
  // F of the training pairs must also explain the pairs it never saw.
  for (int i : held_out_ids()) {
    const cv::Mat l = read_grey(cache(pair_name("left", i))), r = read_grey(cache(pair_name("right", i)));
    auto cl = find_chessboard(l, {9, 6}), cr = find_chessboard(r, {9, 6});
    ASSERT_TRUE(cl && cr) << "pair " << i;
    std::vector<cv::Point2f> ul, ur;
    cv::undistortPoints(*cl, ul, c.calib.M1, c.calib.D1, cv::noArray(), c.calib.M1);
    cv::undistortPoints(*cr, ur, c.calib.M2, c.calib.D2, cv::noArray(), c.calib.M2);
    const cv::Matx33d F(c.calib.F);
    double worst = 0;
    for (std::size_t k = 0; k < ul.size(); ++k) {
      const cv::Vec3d line = F * cv::Vec3d(ul[k].x, ul[k].y, 1);
      worst = std::max(worst, std::abs(line.dot(cv::Vec3d(ur[k].x, ur[k].y, 1))) / std::hypot(line[0], line[1]));
    }
    EXPECT_LT(worst, 2.0) << "held-out pair " << i << ": max distance to the epipolar line (px)";
  }
}

TEST(StereoCalibration, YamlAndXmlRoundTripIdentical) {
  STEREO_REQUIRE(cache(pair_name("left", 1)));
  const StereoCalibration& c = training_calibration().calib;
  for (const char* ext : {".yml", ".xml"}) {
    const fs::path a = scratch(std::string("calib_a") + ext), b = scratch(std::string("calib_b") + ext);
    write_calibration(a, c);
    std::vector<std::string> notes;
    const StereoCalibration back = read_calibration(a, &notes);
    EXPECT_TRUE(notes.empty());
    expect_identical(c, back);
    write_calibration(b, back);
    EXPECT_EQ(slurp(a), slurp(b)) << ext;
    cv::FileStorage fsr(a.string(), cv::FileStorage::READ);
    EXPECT_EQ(static_cast<int>(fsr["image_width"]), 640);
    EXPECT_EQ(static_cast<int>(fsr["image_height"]), 480);
  }
}

TEST(StereoCalibration, MissingSizeIsTakenFromTheFirstImage) {
  STEREO_REQUIRE(cache(pair_name("left", 1)));
  StereoCalibration c = training_calibration().calib;
  const fs::path f = scratch("nosize.yml");
  {
    cv::FileStorage out(f.string(), cv::FileStorage::WRITE);
    out << "M1" << c.M1 << "D1" << c.D1 << "M2" << c.M2 << "D2" << c.D2 << "R" << c.R << "T" << c.T
        << "E" << c.E << "F" << c.F;
  }
  std::vector<std::string> notes;
  StereoCalibration r = read_calibration(f, &notes);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("image_width"), std::string::npos);
  EXPECT_FALSE(r.image_size.has_value());
  EXPECT_FALSE(r.has_rectification());
  const cv::Mat l = read_grey(cache(pair_name("left", 12)));
  EXPECT_EQ(resolve_image_size(r, l.size()), cv::Size(640, 480));
  EXPECT_EQ(*r.image_size, cv::Size(640, 480));
  // A calibration that does not fit: the 640x480 camera against a 200x150 image.
  StereoCalibration r2 = read_calibration(f);
  EXPECT_THROW((void)resolve_image_size(r2, cv::Size(200, 150)), horopter::InvalidArgument);
  EXPECT_FALSE(r2.image_size.has_value());
  // With a stated size, another image size is refused.
  EXPECT_THROW((void)resolve_image_size(c, cv::Size(320, 240)), horopter::InvalidArgument);
}

TEST(StereoCalibration, ReportsWhichPairsFailedAndWhy) {
  STEREO_REQUIRE(cache(pair_name("left", 1)));
  STEREO_REQUIRE(cache("aloe/aloeL.jpg"));
  std::vector<std::pair<fs::path, fs::path>> pairs;
  for (int i : {1, 2, 3}) pairs.emplace_back(cache(pair_name("left", i)), cache(pair_name("right", i)));
  pairs.emplace_back(cache("chessboard/left10.jpg"), cache("chessboard/right10.jpg"));  // does not exist
  pairs.emplace_back(cache("aloe/aloeL.jpg"), cache("aloe/aloeR.jpg"));                 // other size
  pairs.emplace_back(cache(pair_name("left", 4)), cache("aloe/aloeR.jpg"));            // L/R sizes differ
  // A 640x480 image without a board: the left chessboard image flipped to a flat grey.
  const fs::path flat = scratch("flat.png");
  cv::imwrite(flat.string(), cv::Mat(480, 640, CV_8U, cv::Scalar(128)));
  pairs.emplace_back(flat, cache(pair_name("right", 5)));
  const auto c = calibrate_chessboard(pairs, {{9, 6}, 0.025, 0.0});
  EXPECT_EQ(c.used, (std::vector<std::size_t>{0, 1, 2}));
  ASSERT_EQ(c.failures.size(), 4u);
  EXPECT_EQ(c.failures[0].index, 3u);
  EXPECT_NE(std::string(c.failures[0].reason).find("does not exist"), std::string::npos);
  EXPECT_EQ(c.failures[1].index, 4u);
  EXPECT_NE(c.failures[1].reason.find("another size than the first"), std::string::npos);
  EXPECT_EQ(c.failures[2].index, 5u);
  EXPECT_NE(c.failures[2].reason.find("right image has another size"), std::string::npos);
  EXPECT_EQ(c.failures[3].index, 6u);
  EXPECT_EQ(c.failures[3].file, flat);
  EXPECT_NE(c.failures[3].reason.find("not found in the left"), std::string::npos);
  for (const auto& f : c.failures) std::printf("[stereo] pair %zu left out: %s\n", f.index, f.reason.c_str());
  // Too few usable pairs.
  std::vector<std::pair<fs::path, fs::path>> two(pairs.begin(), pairs.begin() + 2);
  EXPECT_THROW((void)calibrate_chessboard(two), horopter::InvalidArgument);
}

TEST(StereoCalibration, BadInputsThrowAndWriteNothing) {
  STEREO_REQUIRE(cache(pair_name("left", 1)));
  const StereoCalibration& good = training_calibration().calib;
  EXPECT_THROW((void)read_calibration(scratch("does_not_exist.yml")), horopter::IoError);
  EXPECT_THROW((void)read_grey(scratch("does_not_exist.png")), horopter::IoError);
  // A calibration file with a missing matrix.
  const fs::path f = scratch("no_m2.yml");
  {
    cv::FileStorage out(f.string(), cv::FileStorage::WRITE);
    out << "image_width" << 640 << "image_height" << 480 << "M1" << good.M1 << "D1" << good.D1
        << "D2" << good.D2 << "R" << good.R << "T" << good.T << "E" << good.E << "F" << good.F;
  }
  try {
    (void)read_calibration(f);
    ADD_FAILURE() << "no exception";
  } catch (const horopter::IoError& e) {
    EXPECT_EQ(e.value(), "M2");
    EXPECT_EQ(e.file(), f.string());
  }
  // Not a FileStorage file.
  const fs::path junk = scratch("junk.yml");
  { std::ofstream(junk) << "this is : : not [ yaml"; }
  EXPECT_THROW((void)read_calibration(junk), horopter::IoError);
  // Writing an invalid calibration writes nothing (no target, no temp file).
  const fs::path dir = scratch("w").parent_path() / "write_test";
  fs::create_directories(dir);
  const std::size_t before = files_in(dir);
  StereoCalibration bad = good;
  bad.M2 = cv::Mat();
  EXPECT_THROW(write_calibration(dir / "bad.yml", bad), horopter::InvalidArgument);
  bad = good;
  bad.T = cv::Mat::zeros(4, 1, CV_64F);
  EXPECT_THROW(write_calibration(dir / "bad.yml", bad), horopter::InvalidArgument);
  bad = good;
  bad.image_size.reset();
  EXPECT_THROW(write_calibration(dir / "bad.yml", bad), horopter::InvalidArgument);
  bad = good;
  bad.Q = cv::Mat();  // rectification must be all or none
  EXPECT_THROW(write_calibration(dir / "bad.yml", bad), horopter::InvalidArgument);
  EXPECT_THROW(write_calibration(dir / "bad.txt", good), horopter::InvalidArgument);
  EXPECT_THROW(write_calibration(dir / "no_such_dir" / "c.yml", good), horopter::IoError);
  EXPECT_EQ(files_in(dir), before);
  // An existing file is not damaged by a failed write.
  write_calibration(dir / "keep.yml", good);
  const std::string kept = slurp(dir / "keep.yml");
  bad = good;
  bad.F = cv::Mat::eye(2, 2, CV_64F);
  EXPECT_THROW(write_calibration(dir / "keep.yml", bad), horopter::InvalidArgument);
  EXPECT_EQ(slurp(dir / "keep.yml"), kept);
  EXPECT_EQ(files_in(dir), before + 1);
  // Images of different sizes.
  const cv::Mat l = read_grey(cache(pair_name("left", 12)));
  cv::Mat small;
  cv::resize(l, small, cv::Size(320, 240));
  EXPECT_THROW(check_pair(good, l, small), horopter::InvalidArgument);
  EXPECT_THROW(check_pair(good, small, small), horopter::InvalidArgument);
  EXPECT_NO_THROW(check_pair(good, l, l));
  EXPECT_THROW(ZnccMatcher(l, small), horopter::InvalidArgument);
  const Rectification rect = make_rectification(good);
  EXPECT_THROW((void)rectify_pair(rect, l, small), horopter::InvalidArgument);
  // Empty / outside region of interest.
  EXPECT_THROW((void)canny_points(l, cv::Rect(10, 10, 0, 5)), horopter::InvalidArgument);
  EXPECT_THROW((void)shi_tomasi_corners(l, cv::Rect(), {}), horopter::InvalidArgument);
  EXPECT_THROW((void)canny_points(l, cv::Rect(600, 400, 100, 100)), horopter::InvalidArgument);
}

// Distortion that is not a lens over the image (a k1 of 1e6, or one that
// folds the image over) is refused by validate and by read_calibration; the
// real calibration's distortion (factor within a few per cent of 1) passes.
TEST(StereoCalibration, DistortionThatIsNotALensIsRefused) {
  STEREO_REQUIRE(cache(pair_name("left", 1)));
  const StereoCalibration& good = training_calibration().calib;
  EXPECT_NO_THROW(horopter::stereo::validate(good));
  const auto with_d1 = [&](std::initializer_list<double> d) {
    StereoCalibration c = good;
    c.D1 = cv::Mat(std::vector<double>(d), true).reshape(1, 1);
    return c;
  };
  // k1 = 1e6: the radial factor at the image corner is about 1e6 * r^2.
  try {
    horopter::stereo::validate(with_d1({1e6, 0, 0, 0, 0}));
    ADD_FAILURE() << "no exception";
  } catch (const horopter::InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("the distortion D1 is not a lens over the image"), std::string::npos) << e.what();
  }
  // k1 = -2 folds the image over before its corner (r_d = r - 2 r^3 peaks at r = 0.41;
  // the corner of this 640x480 camera with f about 530 px is at r of about 0.75).
  EXPECT_THROW(horopter::stereo::validate(with_d1({-2, 0, 0, 0, 0})), horopter::InvalidArgument);
  // A strong but real barrel distortion passes: k1 = -0.3, k2 = 0.1.
  EXPECT_NO_THROW(horopter::stereo::validate(with_d1({-0.3, 0.1, 0, 0, 0})));
  // The rational model's denominator counts: k4 = 1e3 shrinks the corner 400-fold.
  EXPECT_THROW(horopter::stereo::validate(with_d1({0, 0, 0, 0, 0, 1e3, 0, 0})), horopter::InvalidArgument);
  // Through the reader, as an IoError naming the file.
  const fs::path f = scratch("d1_huge.yml");
  horopter::camera::write_stereo_calibration(f, with_d1({1e6, 0, 0, 0, 0}));  // shapes only
  try {
    (void)read_calibration(f);
    ADD_FAILURE() << "no exception";
  } catch (const horopter::IoError& e) {
    EXPECT_NE(std::string(e.what()).find("is not a lens"), std::string::npos) << e.what();
    EXPECT_EQ(e.file(), f.string());
  }
}

// A square that is not finite or absurdly large (inf, 1e300 overflow the
// object points inside cv::calibrateCamera) is refused before any image is read.
TEST(StereoCalibration, ChessboardOptionsOutOfRangeAreRefusedFirst) {
  const std::vector<std::pair<fs::path, fs::path>> none_read{{"/nonexistent/l.png", "/nonexistent/r.png"}};
  for (const double s : {std::numeric_limits<double>::infinity(), 1e300, std::nan(""), 0.0, -0.025, 1.000001e6}) {
    ChessboardOptions o;
    o.square_size = s;
    EXPECT_THROW(validate(o), horopter::InvalidArgument) << s;
    EXPECT_THROW((void)calibrate_chessboard(none_read, o), horopter::InvalidArgument) << s;
  }
  ChessboardOptions o;
  o.square_size = 1e6;
  EXPECT_NO_THROW(validate(o));
  o.board = {2000, 6};
  EXPECT_THROW(validate(o), horopter::InvalidArgument);
  o.board = {9, 6};
  o.rectify_alpha = 2;
  EXPECT_THROW(validate(o), horopter::InvalidArgument);
}

// The image-size budget reads the size from the header (PNG, JPEG, PNM)
// without decoding: the sizes of files OpenCV wrote, and a refused header.
TEST(StereoCalibration, ImageHeaderSizeAndBudget) {
  const cv::Mat img(23, 37, CV_8UC3, cv::Scalar(10, 200, 90)), grey(23, 37, CV_8UC1, cv::Scalar(77));
  for (const std::string ext : {".png", ".jpg", ".pgm", ".ppm"}) {
    const fs::path p = scratch("header" + ext);
    ASSERT_TRUE(cv::imwrite(p.string(), ext == ".pgm" ? grey : img)) << ext;
    const auto size = horopter::detail::image_header_size(p);
    ASSERT_TRUE(size.has_value()) << ext;
    const cv::Mat back = cv::imread(p.string(), cv::IMREAD_UNCHANGED);
    EXPECT_EQ((*size)[0], static_cast<std::uint64_t>(back.cols)) << ext;
    EXPECT_EQ((*size)[1], static_cast<std::uint64_t>(back.rows)) << ext;
    EXPECT_NO_THROW((void)read_grey(p)) << ext;
  }
  const fs::path big = scratch("big.pgm");
  { std::ofstream(big, std::ios::binary) << "P5\n# comment\n8193 8192\n255\n"; }
  try {
    (void)read_grey(big);
    ADD_FAILURE() << "a 8193 x 8192 image was read";
  } catch (const horopter::IoError& e) {
    EXPECT_EQ(e.value(), "8193x8192");
    EXPECT_EQ(e.file(), big.string());
  }
  const fs::path text = scratch("not_an_image.png");
  { std::ofstream(text) << "hello"; }
  EXPECT_FALSE(horopter::detail::image_header_size(text).has_value());
  EXPECT_THROW((void)read_grey(text), horopter::IoError);
}
