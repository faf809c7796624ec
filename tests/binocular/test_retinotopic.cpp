// 2D retinotopic maps (Eqs. 4–7), cortical remap tables, agreement with
// cv::warpPolar on a real image, cyclopean view.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <random>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "horopter/binocular.hpp"

using namespace horopter;
using namespace horopter::binocular;
using C = std::complex<double>;

namespace {

bool ci() {
  const char* v = std::getenv("CI");
  return v != nullptr && std::string(v) == "true";
}

std::string data_file(const std::string& rel) { return std::string(HOROPTER_DATA_CACHE) + "/" + rel; }

/// max over random z of |inverse(forward(z)) − z| / max(1, |z|), and of the
/// reverse composition on the forward images.
template <class Map>
std::pair<double, double> identity_errors(const Map& m, bool right_half_only, unsigned seed) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> u(-400.0, 400.0);
  double e1 = 0, e2 = 0;
  for (int i = 0; i < 20000; ++i) {
    C z(u(g), u(g));
    if (right_half_only) z = C(std::fabs(z.real()), z.imag());
    const C w = m.forward(z);
    if (!std::isfinite(w.real())) continue;
    e1 = std::fmax(e1, std::abs(m.inverse(w) - z) / std::fmax(1.0, std::abs(z)));
    e2 = std::fmax(e2, std::abs(m.forward(m.inverse(w)) - w) / std::fmax(1.0, std::abs(w)));
  }
  return {e1, e2};
}

}  // namespace

// Shown by (5, second part): each 2D map composed with its inverse is the
// identity to 1e-12 on random points.
TEST(Retinotopic, MapsComposeToIdentity) {
  const LogMap<> log_map{15.0, 0.7};
  const SemiLogPolarMap<> semi = SemiLogPolarMap<>::opencv(256, 360, 240.0);
  const DipoleMap<> dipole{15.0, 0.7, 80.0};
  const WedgeMap<> v1{0.3, 0.35, 0.3, 1}, v2{0.3, 0.35, 0.3, 2}, v3{0.3, 0.35, 0.3, 3};
  const WedgeDipoleMap<> wd1{v1, dipole}, wd2{v2, dipole}, wd3{v3, dipole};
  const Hemifields<WedgeDipoleMap<>> full{wd2};
  struct Row {
    const char* name;
    std::pair<double, double> e;
  };
  const Row rows[] = {
      {"log (Eq. 4)", identity_errors(log_map, false, 1)},  {"semi-log polar", identity_errors(semi, false, 2)},
      {"dipole (Eq. 5)", identity_errors(dipole, false, 3)}, {"wedge V1", identity_errors(v1, true, 4)},
      {"wedge V2", identity_errors(v2, true, 5)},           {"wedge V3", identity_errors(v3, true, 6)},
      {"wedge-dipole V1", identity_errors(wd1, true, 7)},   {"wedge-dipole V2", identity_errors(wd2, true, 8)},
      {"wedge-dipole V3", identity_errors(wd3, true, 9)},   {"hemifields wedge-dipole V2", identity_errors(full, false, 10)},
  };
  for (const Row& r : rows) {
    std::cout << "[figures] " << r.name << ": |inv(fwd(z)) - z| " << r.e.first << ", |fwd(inv(w)) - w| " << r.e.second
              << "\n";
    EXPECT_LT(r.e.first, 1e-12) << r.name;
    EXPECT_LT(r.e.second, 1e-12) << r.name;
  }
  // outside the hemifield the wedge map has no image
  EXPECT_TRUE(std::isnan(v1.forward(C(-1.0, 0.2)).real()));
}

TEST(Retinotopic, WedgeAreasShareTheirBorders) {
  // Eq. 7: V2 starts where V1 ends (θ = ±π/2 -> Θ1(±π/2)); V3 starts where V2 does (θ = 0±)
  const double a1 = 0.3, a2 = 0.35, a3 = 0.25, h = std::numbers::pi / 2;
  const WedgeMap<> v1{a1, a2, a3, 1}, v2{a1, a2, a3, 2}, v3{a1, a2, a3, 3};
  EXPECT_NEAR(v2.theta_k(h), v1.theta_k(h), 1e-15);
  EXPECT_NEAR(v2.theta_k(-h), v1.theta_k(-h), 1e-15);
  EXPECT_NEAR(v3.theta_k(0.0), v2.theta_k(0.0), 1e-15);
  EXPECT_NEAR(v3.theta_k(-1e-300), v2.theta_k(-1e-300), 1e-15);
  // the pie: V1 |Θ| ≤ a1 π/2, V2 up to (a1 + a2) π/2, V3 up to (a1 + a2 + a3) π/2
  EXPECT_NEAR(v2.theta_k(0.0), (a1 + a2) * h, 1e-15);
  EXPECT_NEAR(v3.theta_k(h), (a1 + a2 + a3) * h, 1e-15);
  // the modulus (eccentricity) is kept: η(r e^{iθ}) = r e^{iΘ(θ)}
  EXPECT_NEAR(std::abs(v2.forward(std::polar(7.0, 0.4))), 7.0, 1e-14);
  // dipole: Eq. 5 reduces to Eq. 4 near the fovea up to the constant −k log b
  const DipoleMap<> d{10.0, 1.0, 1e9};
  const LogMap<> l{10.0, 1.0};
  EXPECT_NEAR(std::abs(d.forward(C(3, 4)) - (l.forward(C(3, 4)) - 10.0 * std::log(1e9))), 0, 1e-7);
}

// Shown by (5, first part): the log map agrees with cv::warpPolar(WARP_POLAR_LOG)
// on a real image when parameterised as OpenCV 4.6 does.
TEST(Retinotopic, SemiLogPolarMatchesWarpPolarOnRealImage) {
  const std::string path = data_file("binocular/fruits.jpg");
  if (!std::filesystem::exists(path)) {
    if (ci()) FAIL() << "missing " << path << " (run scripts/fetch-data.sh)";
    GTEST_SKIP() << "missing " << path << " (run scripts/fetch-data.sh)";
  }
  const cv::Mat img = cv::imread(path, cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(img.empty());
  // dsize: 256 columns of log radius, 360 rows of angle; centre = image centre; maxRadius = 240
  const cv::Size dsize(256, 360);
  const cv::Point2f centre(img.cols / 2.0f, img.rows / 2.0f);
  const double max_radius = 240.0;
  cv::Mat ref;
  cv::warpPolar(img, ref, dsize, centre, max_radius, cv::INTER_LINEAR | cv::WARP_FILL_OUTLIERS | cv::WARP_POLAR_LOG);
  const long before = RetinotopicRemap::tables_built();
  const RetinotopicRemap remap = RetinotopicRemap::of(SemiLogPolarMap<>::opencv(dsize.width, dsize.height, max_radius),
                                                      img.size(), cv::Point2d(centre.x, centre.y), dsize,
                                                      CorticalWindow{0.0, double(dsize.width), 0.0, double(dsize.height)},
                                                      /*pixel_centres=*/false);
  EXPECT_EQ(RetinotopicRemap::tables_built(), before + 1);
  cv::Mat ours;
  for (int i = 0; i < 3; ++i) ours = remap.to_cortical(img);
  EXPECT_EQ(RetinotopicRemap::tables_built(), before + 1);  // remapping reuses the tables
  const cv::Mat mask = remap.cortical_valid_mask(1.0);
  const int n = cv::countNonZero(mask);
  ASSERT_GT(n, dsize.area() / 2);
  cv::Mat diff;
  cv::absdiff(ours, ref, diff);
  const double mad = cv::mean(diff, mask)[0];
  double maxd = 0;
  cv::minMaxLoc(diff, nullptr, &maxd, nullptr, nullptr, mask);
  std::cout << "[figures] semi-log polar vs cv::warpPolar(WARP_POLAR_LOG) on fruits.jpg " << img.cols << "x" << img.rows
            << ", dsize 256x360 (cols = log radius, rows = angle), maxRadius 240: mean abs diff " << mad
            << " grey levels, max " << maxd << ", over " << n << " valid pixels\n";
  RecordProperty("warp_polar_mad", std::to_string(mad));
  EXPECT_LE(mad, 2.0);
  // and the inverse tables bring the annulus back
  const cv::Mat back = remap.from_cortical(ours);
  cv::Mat ring(img.size(), CV_8U, cv::Scalar(0));
  cv::circle(ring, cv::Point(centre), 200, cv::Scalar(255), cv::FILLED);
  cv::circle(ring, cv::Point(centre), 20, cv::Scalar(0), cv::FILLED);
  cv::Mat d2;
  cv::absdiff(back, img, d2);
  const double mad_back = cv::mean(d2, ring)[0];
  std::cout << "[figures] image -> semi-log polar -> image, annulus 20..200 px: mean abs diff " << mad_back << "\n";
  EXPECT_LT(mad_back, 12.0);
  EXPECT_THROW((void)remap.to_cortical(cv::Mat(10, 10, CV_8U)), InvalidArgument);
}

TEST(Retinotopic, CorticalRemapSamplesTheMap) {
  // a smooth float image f(u, v) = 0.3u + 0.2v + 10: each cortical pixel must hold f at inverse(w)
  const cv::Size isz(160, 120);
  cv::Mat img(isz, CV_32F);
  for (int r = 0; r < isz.height; ++r)
    for (int c = 0; c < isz.width; ++c) img.at<float>(r, c) = static_cast<float>(0.3 * c + 0.2 * r + 10);
  const Hemifields<WedgeDipoleMap<>> map{{{0.3, 0.35, 0.3, 1}, {20.0, 2.0, 200.0}}};
  const cv::Point2d fovea(79.5, 59.5);
  const auto fwd = [map](C z) { return map.forward(z); };
  const CorticalWindow win = RetinotopicRemap::fit_window(fwd, isz, fovea);
  const RetinotopicRemap remap = RetinotopicRemap::of(map, isz, fovea, cv::Size(200, 150), win);
  const cv::Mat cort = remap.to_cortical(img);
  const cv::Mat mask = remap.cortical_valid_mask(1.0);
  int checked = 0;
  for (int r = 0; r < cort.rows; ++r)
    for (int c = 0; c < cort.cols; ++c) {
      if (!mask.at<unsigned char>(r, c)) continue;
      const C z = map.inverse(remap.w_of_pixel(c, r));
      const double expect = 0.3 * (fovea.x + z.real()) + 0.2 * (fovea.y + z.imag()) + 10;
      // cv::remap quantises positions to 1/32 px (INTER_BITS = 5): |∇f| = 0.36 -> ~0.008
      EXPECT_NEAR(cort.at<float>(r, c), expect, 1e-2);
      ++checked;
    }
  EXPECT_GT(checked, 1000);
  // pixel <-> w helpers are inverse to each other
  const cv::Point2d p = remap.pixel_of_w(remap.w_of_pixel(12.0, 34.0));
  EXPECT_NEAR(p.x, 12.0, 1e-9);
  EXPECT_NEAR(p.y, 34.0, 1e-9);
  EXPECT_THROW(RetinotopicRemap::of(map, isz, fovea, cv::Size(0, 10), win), InvalidArgument);
  EXPECT_THROW(RetinotopicRemap::of(map, isz, fovea, cv::Size(10, 10), CorticalWindow{1, 1, 0, 1}), InvalidArgument);
}

TEST(Cyclopean, PointsColouredBySigmaAndViethMuellerCircleDrawn) {
  const StereoRig rig = StereoRig::from_angles(0.2, 2 * std::atan(0.1 / 1.0));  // fixation at 1 m on the median line
  const std::vector<Vec3d> pts{{0.3, 0.0, 1.5}, {-0.4, -0.2, 2.0}, {0.0, 0.0, 0.6}, {0.1, 0.1, -1.0}};
  CyclopeanOptions o;
  o.range = 2.5;
  o.point_radius = 0;
  const CyclopeanView v = render_cyclopean(rig, pts, o);
  EXPECT_EQ(v.drawn, 3u);
  EXPECT_EQ(v.skipped, 1u);  // the point behind the rig
  const double a = rig.half_baseline();
  for (int i = 0; i < 3; ++i) {
    const cv::Point2d px = cyclopean_pixel(pts[i], o, v.pixels_per_metre);
    const cv::Vec3b got = v.image.at<cv::Vec3b>(static_cast<int>(std::lround(px.y)), static_cast<int>(std::lround(px.x)));
    const cv::Vec3b want = sigma_colour(binocular_from_head(pts[i], a).sigma, v.sigma_min, v.sigma_max);
    EXPECT_EQ(got, want) << "point " << i;
  }
  // the Vieth–Müller circle passes through the fixation point (0, 0, 1): that pixel is drawn
  const cv::Point2d f = cyclopean_pixel(Vec3d{0, 0, 1.0}, o, v.pixels_per_metre);
  cv::Vec3b fc(0, 0, 0);
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const cv::Vec3b c = v.image.at<cv::Vec3b>(static_cast<int>(std::lround(f.y)) + dy, static_cast<int>(std::lround(f.x)) + dx);
      if (c[1] > fc[1]) fc = c;
    }
  EXPECT_GT(fc[1], 100);  // yellow (0, 255, 255) antialiased
  EXPECT_GT(fc[2], 100);
  // and a pixel well inside the circle, off every drawn element, is background
  const cv::Point2d in = cyclopean_pixel(Vec3d{0, 0, 0.3}, o, v.pixels_per_metre);
  EXPECT_EQ(v.image.at<cv::Vec3b>(static_cast<int>(in.y), static_cast<int>(in.x)), cv::Vec3b(0, 0, 0));
  // the PNG is written atomically
  const std::string out = (std::filesystem::temp_directory_path() / "horopter_cyclopean_test.png").string();
  write_image_atomic(out, v.image);
  EXPECT_EQ(cv::imread(out).size(), v.image.size());
  std::filesystem::remove(out);
  EXPECT_THROW(write_image_atomic("/nonexistent-dir/x.png", v.image), IoError);
  CyclopeanOptions bad;
  bad.width = 4;
  EXPECT_THROW(render_cyclopean(rig, pts, bad), InvalidArgument);
}

// sigma_colour is OpenCV's JET map of the normalised sigma (0 = lo = blue,
// 1 = hi = red), rounded to one of its 256 entries, clamped outside [lo, hi]:
// checked against cv::applyColorMap on each grey level, far outside the range
// and with an empty range (the middle colour).
TEST(Cyclopean, SigmaColourIsTheJetColourMap) {
  const double lo = 0.02, hi = 0.3;
  for (int i = 0; i < 256; ++i) {
    cv::Mat g(1, 1, CV_8U, cv::Scalar(i)), c;
    cv::applyColorMap(g, c, cv::COLORMAP_JET);
    const double sigma = lo + (hi - lo) * i / 255.0;
    EXPECT_EQ(sigma_colour(sigma, lo, hi), c.at<cv::Vec3b>(0, 0)) << i;
  }
  EXPECT_EQ(sigma_colour(-5.0, lo, hi), sigma_colour(lo, lo, hi));
  EXPECT_EQ(sigma_colour(5.0, lo, hi), sigma_colour(hi, lo, hi));
  EXPECT_EQ(sigma_colour(0.1, 0.1, 0.1), sigma_colour(0.5, 0.0, 1.0));
  const cv::Vec3b far = sigma_colour(lo, lo, hi), near = sigma_colour(hi, lo, hi);  // BGR
  EXPECT_GT(far[0], far[2]);    // blue: far (small vergence)
  EXPECT_GT(near[2], near[0]);  // red: near
}
