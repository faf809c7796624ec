// Benchmarks of horopter::camera (docs/benchmarks.md, section camera). Every
// benchmark runs over the same 1024 points (or their pixels) of one distorted
// 640x480 camera (fx 500, k1 -0.1, k2 0.02, p1 0.001, p2 -0.0005, k3 0.001):
//   camera/project                 PinholeCamera::project per point
//   camera/project_jacobian        the same with d pixel / d point (2x3)
//   baseline/cv_project_points     cv::projectPoints of the 1024 points (identity pose)
//   camera/undistort_pixel         PinholeCamera::undistort_pixel per pixel (Newton, 1e-13)
//   baseline/cv_undistort_points   cv::undistortPoints of the 1024 pixels (P = K), run to
//                                  the same tolerance (COUNT 50 | EPS 1e-13)
// Time per point (items_processed).
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include <opencv2/calib3d.hpp>

#include "horopter/camera.hpp"

namespace {
using namespace horopter::camera;

constexpr int kPoints = 1024;

const PinholeCamerad& cam() {
  static const PinholeCamerad c(640, 480, {500, 500, 319.5, 239.5}, {-0.1, 0.02, 0.001, -0.0005, 0.001});
  return c;
}

const std::vector<Eigen::Vector3d>& points() {
  static const std::vector<Eigen::Vector3d> p = [] {
    std::mt19937_64 g(1);
    std::uniform_real_distribution<double> u(-0.6, 0.6), z(0.5, 20);
    std::vector<Eigen::Vector3d> v;
    for (int i = 0; i < kPoints; ++i) {
      const double d = z(g);
      v.emplace_back(u(g) * d, 0.75 * u(g) * d, d);
    }
    return v;
  }();
  return p;
}

const std::vector<Eigen::Vector2d>& pixels() {
  static const std::vector<Eigen::Vector2d> p = [] {
    std::vector<Eigen::Vector2d> v;
    for (const auto& X : points()) v.push_back(cam().project(X));
    return v;
  }();
  return p;
}

// One loop for both, with or without the 2x3 Jacobian (a compile-time choice, as at the call sites).
template <bool kJacobian>
void project_points(benchmark::State& state) {
  const PinholeCamerad& c = cam();
  PinholeCamerad::Matrix23 J;
  for (auto _ : state)
    for (const auto& X : points()) {
      benchmark::DoNotOptimize(c.project(X, kJacobian ? &J : nullptr));
      if constexpr (kJacobian) benchmark::DoNotOptimize(J.data());
    }
  state.SetItemsProcessed(state.iterations() * kPoints);
}
void BM_camera_project(benchmark::State& state) { project_points<false>(state); }
BENCHMARK(BM_camera_project)->Name("camera/project");
void BM_camera_project_jacobian(benchmark::State& state) { project_points<true>(state); }
BENCHMARK(BM_camera_project_jacobian)->Name("camera/project_jacobian");

void BM_baseline_cv_project_points(benchmark::State& state) {
  cv::Mat K, D;
  to_opencv(cam(), K, D);
  std::vector<cv::Point3d> obj;
  for (const auto& X : points()) obj.emplace_back(X.x(), X.y(), X.z());
  std::vector<cv::Point2d> out;
  for (auto _ : state) {
    cv::projectPoints(obj, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K, D, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * kPoints);
}
BENCHMARK(BM_baseline_cv_project_points)->Name("baseline/cv_project_points");

void BM_camera_undistort_pixel(benchmark::State& state) {
  const PinholeCamerad& c = cam();
  for (auto _ : state)
    for (const auto& uv : pixels()) benchmark::DoNotOptimize(c.undistort_pixel(uv));
  state.SetItemsProcessed(state.iterations() * kPoints);
}
BENCHMARK(BM_camera_undistort_pixel)->Name("camera/undistort_pixel");

void BM_baseline_cv_undistort_points(benchmark::State& state) {
  cv::Mat K, D;
  to_opencv(cam(), K, D);
  std::vector<cv::Point2d> in, out;
  for (const auto& p : pixels()) in.emplace_back(p.x(), p.y());
  const cv::TermCriteria crit(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 50, 1e-13);
  for (auto _ : state) {
    cv::undistortPoints(in, out, K, D, cv::noArray(), K, crit);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * kPoints);
}
BENCHMARK(BM_baseline_cv_undistort_points)->Name("baseline/cv_undistort_points");

}  // namespace

BENCHMARK_MAIN();
