// Benchmarks of horopter::recognition (docs/benchmarks.md, section recognition).
//   recognition/detect_stereo_band   CascadeDetector::detect_stereo on a 640x480 pair: the
//                                    left image whole, then the right image only in the
//                                    epipolar band of each left face, for sizes within 1.3x
//   baseline/detect_both_full        the baseline: the same cascade on both whole images
//                                    (what pairing without the band would need)
//   recognition/estimate_landmark    the 3D landmark of one face pair (Canny, ZNCC, triangulation,
//                                    sphere, plane, covariances)
//   recognition/poster_pair          the poster cascade (data/cascades/poster_long_tour.xml) by
//                                    detect_stereo on a 640x480 pair of the long tour (frame 1900,
//                                    poster L4 in view; rendered by the sim, undistorted)
//   baseline/face_pair               haarcascade_frontalface_default by detect_stereo on the same
//                                    pair with the same options (scale factor 1.1, minimum size
//                                    32x32, min_neighbors 3, level weights off): the ratio
//                                    poster_pair / face_pair is the poster cascade's cost
// The first two detection runs use haarcascade_frontalface_default with the same options
// (level weights off, so that each image is searched once per call). Data: the
// Solvay 1927 photograph (visp-images-data, scripts/fetch-data.sh) resized to
// 640 wide on a 640x480 canvas, its right view the homography warp of a plane
// 2 m away seen by eyes verged on 1.5 m (as the detector's stereo test).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "horopter/camera/convert.hpp"
#include "horopter/cga/eigen.hpp"
#include "horopter/recognition.hpp"
#ifdef HOROPTER_LONG_TOUR_SCENE
#include "horopter/sim/scene_file.hpp"
#include "horopter/sim/simulator.hpp"
#endif

namespace {

namespace fs = std::filesystem;
using namespace horopter;

fs::path photo_path() {
  fs::path root = std::getenv("HOROPTER_DATA_CACHE") ? fs::path(std::getenv("HOROPTER_DATA_CACHE"))
                                                      : fs::path(__FILE__).parent_path().parent_path() / ".cache" / "data";
  return root / "recognition" / "solvay" / "1280px-Solvay_conference_1927.png";
}

Eigen::Matrix3d rot_y(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix(); }

struct Fixture {
  camera::Rigd rig;
  cv::Mat left, right;
  Fixture() : rig(make_rig()) {
    const cv::Mat photo = cv::imread(photo_path().string(), cv::IMREAD_GRAYSCALE);
    if (photo.empty()) throw std::runtime_error("bench_recognition: run scripts/fetch-data.sh (" + photo_path().string() + ")");
    cv::Mat small;
    cv::resize(photo, small, cv::Size(640, 463), 0, 0, cv::INTER_AREA);
    left = cv::Mat(480, 640, CV_8UC1, cv::Scalar(110));
    small.copyTo(left(cv::Rect(0, 8, 640, 463)));
    const cga::Motord right_T_left = rig.right_T_left();
    const Eigen::Matrix3d R = camera::rotation_matrix(right_T_left);
    const Eigen::Vector3d t = cga::to_eigen(right_T_left.translation());
    const Eigen::Vector3d n = rot_y(20.0 * 3.14159265358979 / 180) * Eigen::Vector3d::UnitZ();
    const Eigen::Matrix3d H = rig.right().model.K() * (R + t * n.transpose() / 2.0) * rig.left().model.K().inverse();
    cv::Matx33d Hcv;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) Hcv(i, j) = H(i, j);
    cv::warpPerspective(left, right, Hcv, left.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(110));
  }
  static camera::Rigd make_rig() {
    const double v = std::atan(0.06 / 1.5);
    const camera::PinholeCamerad cam(640, 480, camera::Intrinsics<double>{800, 800, 319.5, 239.5, 0.0});
    return camera::Rigd(camera::RigCamera<double>{"left", camera::Eye::Left, cam, camera::motor_from_rotation(rot_y(v), Eigen::Vector3d(-0.06, 0, 0))},
                        camera::RigCamera<double>{"right", camera::Eye::Right, cam,
                                                  camera::motor_from_rotation(rot_y(-v), Eigen::Vector3d(0.06, 0, 0))});
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

recognition::DetectorOptions options() {
  recognition::DetectorOptions o;
  o.level_weights = false;
  return o;
}

/// Times detect_stereo on one pair (left image whole, right image along the
/// epipolar bands) and reports the left detections and the pairs.
void time_detect_stereo(benchmark::State& state, recognition::CascadeDetector& det, const cv::Mat& left_image,
                        const cv::Mat& right_image, const camera::Rigd& rig) {
  std::size_t pairs = 0, left = 0;
  for (auto _ : state) {
    const auto r = det.detect_stereo(left_image, right_image, rig);
    pairs = r.pairs.size();
    left = r.left.size();
    benchmark::DoNotOptimize(pairs);
  }
  state.counters["left"] = double(left);
  state.counters["pairs"] = double(pairs);
}

void BM_DetectStereoBand(benchmark::State& state) {
  const Fixture& f = fixture();
  recognition::CascadeDetector det("haarcascade_frontalface_default", options());
  time_detect_stereo(state, det, f.left, f.right, f.rig);
}
BENCHMARK(BM_DetectStereoBand)->Name("recognition/detect_stereo_band")->Unit(benchmark::kMillisecond);

void BM_DetectBothFull(benchmark::State& state) {
  const Fixture& f = fixture();
  recognition::CascadeDetector det("haarcascade_frontalface_default", options());
  std::size_t n = 0;
  for (auto _ : state) {
    const auto l = det.detect(f.left);
    const auto r = det.detect(f.right);
    n = l.size() + r.size();
    benchmark::DoNotOptimize(n);
  }
  state.counters["boxes"] = double(n);
}
BENCHMARK(BM_DetectBothFull)->Name("baseline/detect_both_full")->Unit(benchmark::kMillisecond);

void BM_EstimateLandmark(benchmark::State& state) {
  const Fixture& f = fixture();
  recognition::CascadeDetector det("haarcascade_frontalface_default", options());
  const auto r = det.detect_stereo(f.left, f.right, f.rig);
  const recognition::StereoDetection* pair = nullptr;  // the first pair that makes a landmark
  for (const auto& p : r.pairs) {
    try {
      (void)recognition::estimate_landmark(f.left, f.right, f.rig, p);
      pair = &p;
      break;
    } catch (const horopter::InvalidArgument&) {
    }
  }
  if (!pair) {
    state.SkipWithError("no pair makes a landmark");
    return;
  }
  std::size_t points = 0;
  for (auto _ : state) {
    const auto e = recognition::estimate_landmark(f.left, f.right, f.rig, *pair);
    points = e.points.size();
    benchmark::DoNotOptimize(points);
  }
  state.counters["points"] = double(points);
}
BENCHMARK(BM_EstimateLandmark)->Name("recognition/estimate_landmark")->Unit(benchmark::kMicrosecond);

#ifdef HOROPTER_LONG_TOUR_SCENE
// A pair of the long tour (the sim renders it once), undistorted with the rig's own camera matrices.
struct TourPair {
  camera::Rigd rig;
  cv::Mat left, right;
  static TourPair make() {
    sim::SceneFileOptions so;
    so.data_cache = std::getenv("HOROPTER_DATA_CACHE") ? std::getenv("HOROPTER_DATA_CACHE")
                                                        : (fs::path(__FILE__).parent_path().parent_path() / ".cache" / "data").string();
    sim::Simulator simulator(sim::load_scene_file(HOROPTER_LONG_TOUR_SCENE, so));
    const sim::Frame f = simulator.render(1900);
    TourPair p{sim::rig(simulator.spec(), f.truth.joints), {}, {}};
    recognition::undistort_pair(f.views[0].image, f.views[1].image, p.rig, p.left, p.right);
    return p;
  }
};

const TourPair& tour_pair() {
  static const TourPair p = TourPair::make();
  return p;
}

recognition::DetectorOptions pair_options() {
  recognition::DetectorOptions o;
  o.scale_factor = 1.1;
  o.min_neighbors = 3;
  o.min_size = {32, 32};
  o.level_weights = false;
  return o;
}

void detect_pair(benchmark::State& state, const std::string& cascade) {
  const TourPair& p = tour_pair();
  recognition::CascadeDetector det(cascade, pair_options());
  time_detect_stereo(state, det, p.left, p.right, p.rig);
}

void BM_PosterPair(benchmark::State& state) { detect_pair(state, HOROPTER_POSTER_CASCADE); }
BENCHMARK(BM_PosterPair)->Name("recognition/poster_pair")->Unit(benchmark::kMillisecond);

void BM_FacePair(benchmark::State& state) { detect_pair(state, "haarcascade_frontalface_default"); }
BENCHMARK(BM_FacePair)->Name("baseline/face_pair")->Unit(benchmark::kMillisecond);
#endif  // HOROPTER_LONG_TOUR_SCENE

}  // namespace

BENCHMARK_MAIN();
