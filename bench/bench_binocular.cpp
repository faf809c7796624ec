// Benchmarks of horopter::binocular. Pairs: binocular/<op> against
// baseline/<op> in the same run (docs/benchmarks.md, section binocular).
//   binocular/logpolar_points   (σ, τ, κ) of 1e5 head-frame points
//   baseline/spherical_points   plain spherical coordinates (r, θ = acos(z/r), φ = atan2(y, x)) of the same points
//   binocular/cortical_remap    wedge–dipole remap of a 640×480 image through the prebuilt tables
//   baseline/warp_polar         cv::warpPolar(WARP_POLAR_LOG) of the same image (rebuilds its maps each call)
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "horopter/binocular.hpp"

using namespace horopter::binocular;

namespace {

const std::vector<Vec3d>& points() {
  static const std::vector<Vec3d> pts = [] {
    std::mt19937_64 g(1);
    std::uniform_real_distribution<double> u(-1, 1), z(0.1, 5.0);
    std::vector<Vec3d> v(100000);
    for (auto& p : v) {
      const double zz = z(g);
      p = {1.5 * zz * u(g), zz * u(g), zz};
    }
    return v;
  }();
  return pts;
}

void binocular_logpolar_points(benchmark::State& st) {
  const auto& pts = points();
  std::vector<Binoculard> out(pts.size());
  const double a = 0.06;
  for (auto _ : st) {
    for (std::size_t i = 0; i < pts.size(); ++i) out[i] = binocular_from_head(pts[i], a);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  st.SetItemsProcessed(static_cast<int64_t>(st.iterations() * pts.size()));
}
BENCHMARK(binocular_logpolar_points)->Name("binocular/logpolar_points")->Unit(benchmark::kMicrosecond);

void baseline_spherical_points(benchmark::State& st) {
  const auto& pts = points();
  std::vector<Binoculard> out(pts.size());  // (r, θ, φ) in the same struct layout
  for (auto _ : st) {
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const Vec3d& p = pts[i];
      const double r = std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
      out[i] = {r, std::acos(p.z / r), std::atan2(p.y, p.x)};
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  st.SetItemsProcessed(static_cast<int64_t>(st.iterations() * pts.size()));
}
BENCHMARK(baseline_spherical_points)->Name("baseline/spherical_points")->Unit(benchmark::kMicrosecond);

cv::Mat test_image() {
  cv::Mat img(480, 640, CV_8U);
  cv::randu(img, 0, 255);
  cv::GaussianBlur(img, img, cv::Size(5, 5), 1.5);
  return img;
}

void binocular_cortical_remap(benchmark::State& st) {
  const cv::Mat img = test_image();
  const Hemifields<WedgeDipoleMap<>> map{{{0.3, 0.35, 0.3, 2}, {20.0, 2.0, 400.0}}};
  const cv::Point2d fovea(319.5, 239.5);
  const auto win = RetinotopicRemap::fit_window([map](std::complex<double> z) { return map.forward(z); }, img.size(), fovea);
  const RetinotopicRemap remap = RetinotopicRemap::of(map, img.size(), fovea, cv::Size(640, 480), win);
  for (auto _ : st) {
    cv::Mat c = remap.to_cortical(img);
    benchmark::DoNotOptimize(c.data);
  }
}
BENCHMARK(binocular_cortical_remap)->Name("binocular/cortical_remap")->Unit(benchmark::kMicrosecond);

void baseline_warp_polar(benchmark::State& st) {
  const cv::Mat img = test_image();
  for (auto _ : st) {
    cv::Mat c;
    cv::warpPolar(img, c, cv::Size(640, 480), cv::Point2f(319.5f, 239.5f), 300.0,
                  cv::INTER_LINEAR | cv::WARP_FILL_OUTLIERS | cv::WARP_POLAR_LOG);
    benchmark::DoNotOptimize(c.data);
  }
}
BENCHMARK(baseline_warp_polar)->Name("baseline/warp_polar")->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
