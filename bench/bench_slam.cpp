// Benchmarks of the slam module.
//   slam/frame/<N>           one predict + update of StereoEkf (quaternion
//                            variant) with N map features, 20 of them measured
//                            in both cameras (80 rows): block-wise P H^T,
//                            Cholesky of S, one symmetric rank-80 update.
//   slam/frame_error_state/<N>  the same for the invariant error_state variant
//                            (its prediction adds a rank-6 update of the feature block).
//   baseline/dense_frame/<N> the baseline (a dense EKF frame): the same block-wise
//                            prediction, then a dense m x n H, PHt = P H^T as
//                            one dense product, S = H PHt + R, K = PHt S^-1 by
//                            a Cholesky solve, P <- P - (K S) K^T as full
//                            (non-symmetric) matrix products.
//   slam/zncc_windows        the active search's scoring: stereo's
//                            zncc_unit_template at the 441 integer windows of
//                            a 12 px circle (11x11 patch, 8-bit image);
//   baseline/own_zncc_windows   the same with the active search's own loop
//                            from before it called stereo's (a copy).
//   slam/active_search       one active_search of that patch (S = 16 I, 3 sigma,
//                            uniqueness margin 0.05, parabola refinement).
//   slam/landmark_frame/<N>  one predict + update_landmarks of the error_state
//                            filter with N map features and 4 landmarks, all 4
//                            seen (20 rows: association, gate, the same joint
//                            update); compare with slam/frame_error_state/<N>
//                            (20 point features, 80 rows) in the same run.
// Run: ./build-slam/bench/bench_slam --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include "horopter/slam.hpp"
#include "horopter/slam/active_search.hpp"
#include "horopter/stereo/zncc_score.hpp"

#include <benchmark/benchmark.h>

#include <Eigen/Cholesky>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <random>

#include "slam_landmark_sim.hpp"  // landmark observations (support/)
#include "slam_point_sim.hpp"  // the simulated rig of the consistency tests (support/)

using namespace horopter::slam;

namespace {

constexpr int kObserved = 20;
constexpr double kDt = 1.0 / 30.0;

struct Scene {
  std::vector<Vec3> points_head;  // the first kObserved are the measured ones
};

Scene make_scene(int n) {
  std::mt19937 g(42);
  std::uniform_real_distribution<double> u(-1, 1);
  Scene s;
  for (int i = 0; i < n; ++i) {
    if (i < kObserved)
      s.points_head.emplace_back(1.0 * u(g), 0.7 * u(g), 3.0 + u(g));
    else
      s.points_head.emplace_back(3 * u(g), 3 * u(g), -2.0 - 2 * (u(g) + 1));  // behind: kept, not seen
  }
  return s;
}

Eigen::Matrix<double, 12, 12> init_cov() {
  Eigen::Matrix<double, 12, 12> P = Eigen::Matrix<double, 12, 12>::Zero();
  P.diagonal() << Vec3::Constant(4e-4), Vec3::Constant(4e-4), Vec3::Constant(2.5e-3), Vec3::Constant(2.5e-3);
  return P;
}

StereoEkf make_filter(Variant var, const Scene& s) {
  FilterOptions opt;
  opt.variant = var;
  opt.max_features = 100000;
  opt.max_failures = 1 << 30;
  StereoEkf ekf(slamtest::sim_rig(), opt, HeadState{}, init_cov());
  Mat3 S = Mat3::Identity() * 1e-3;
  S(2, 2) = 3e-2;
  // all features are initialised in front (add_feature refuses points behind
  // the head); only the first kObserved are measured, the rest are unmatched.
  for (const Vec3& p : s.points_head) (void)ekf.add_feature(Vec3(p.x(), p.y(), std::abs(p.z())), S, {}, FeatureType::Xyz);
  return ekf;
}

// true stereo projections of the observed features (static head at the origin)
std::vector<StereoObservation> observations(const StereoEkf& ekf) {
  std::vector<StereoObservation> obs;
  const StereoView rig(ekf.rig());
  for (int i = 0; i < kObserved; ++i) {
    const Feature& f = ekf.features()[i];
    const Vec3 ph = feature_position(f.type, f.y);
    StereoObservation o;
    o.id = f.id;
    o.has_left = o.has_right = true;
    o.left = rig.camera[0].project(rig.R[0].transpose() * (ph - rig.t[0])) + Vec2(0.3, -0.2);
    o.right = rig.camera[1].project(rig.R[1].transpose() * (ph - rig.t[1])) + Vec2(-0.1, 0.25);
    obs.push_back(o);
  }
  return obs;
}

void run_frame(benchmark::State& state, Variant var) {
  const int n = static_cast<int>(state.range(0));
  const Scene s = make_scene(n);
  StereoEkf ekf = make_filter(var, s);
  const auto obs = observations(ekf);
  int accepted = 0;
  for (auto _ : state) {
    ekf.predict(kDt);
    const UpdateReport r = ekf.update(obs);
    accepted = r.accepted;
    benchmark::DoNotOptimize(ekf.head_parameters().data());
  }
  state.counters["state_dim"] = ekf.state_dim();
  state.counters["rows"] = 4 * accepted;
  if (accepted != kObserved) state.SkipWithError("not all features accepted");
}

void BM_frame(benchmark::State& state) { run_frame(state, Variant::Quaternion); }
void BM_frame_error_state(benchmark::State& state) { run_frame(state, Variant::ErrorState); }

void BM_landmark_frame(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Scene s = make_scene(n);
  StereoEkf ekf = make_filter(Variant::ErrorState, s);
  const std::vector<slamtest::TrueLandmark> lm = {{"poster", Vec3(-0.5, 0.0, 3.0), Vec3(0, 0, -1)},
                                                  {"poster", Vec3(0.5, 0.0, 3.0), Vec3(0, 0, -1)},
                                                  {"sign", Vec3(0.0, -0.8, 3.2), Vec3(0.3, 0, -1).normalized()},
                                                  {"door", Vec3(1.6, 0.3, 2.6), Vec3(-1, 0, -0.4).normalized()}};
  std::mt19937 g(5);
  std::vector<LandmarkObservation> obs;
  for (const auto& l : lm) obs.push_back(slamtest::observe_landmark(l, Mat3::Identity(), Vec3::Zero(), 0.01, 0.01, g));
  (void)ekf.update_landmarks(obs);  // first sighting: the landmarks enter the state
  int accepted = 0;
  for (auto _ : state) {
    ekf.predict(kDt);
    const LandmarkUpdateReport r = ekf.update_landmarks(obs);
    accepted = r.accepted;
    benchmark::DoNotOptimize(ekf.head_parameters().data());
  }
  state.counters["state_dim"] = ekf.state_dim();
  state.counters["rows"] = 5 * accepted;
  if (accepted != 4) state.SkipWithError("not all landmarks accepted");
}

void BM_dense_frame(benchmark::State& state) {
  const Variant var = Variant::Quaternion;
  const int n_feat = static_cast<int>(state.range(0));
  const Scene s = make_scene(n_feat);
  StereoEkf ekf = make_filter(var, s);
  const auto obs = observations(ekf);
  MatX P = ekf.covariance();  // full dense n x n
  VecX x = ekf.head_parameters();
  std::vector<Feature> feats = ekf.features();
  const StereoView rig(ekf.rig());
  const int n = static_cast<int>(P.rows()), nh = head_dim(var), nf = n - nh, m = 4 * kObserved;
  const FilterOptions opt;
  const auto Qn = impulse_covariance(kDt, opt.sigma_accel, opt.sigma_alpha);
  MatX H(m, n);
  VecX nu(m);
  for (auto _ : state) {
    // same block-wise prediction: head block and head-feature cross blocks
    MatX F, G;
    x = head_predict(var, x, kDt, &F, &G);
    const MatX Phh = P.topLeftCorner(nh, nh);
    P.topLeftCorner(nh, nh) = F * Phh * F.transpose() + G * Qn * G.transpose();
    const MatX Pfh = P.bottomLeftCorner(nf, nh) * F.transpose();
    P.bottomLeftCorner(nf, nh) = Pfh;
    P.topRightCorner(nh, nf) = Pfh.transpose();
    // dense update
    H.setZero();
    for (int i = 0; i < kObserved; ++i) {
      const Feature& f = feats[i];
      const StereoPrediction p = predict_stereo(var, x, rig, f.type, f.y);
      H.block(4 * i, 0, 4, nh) = p.H_head;
      H.block(4 * i, f.offset, 4, 3) = p.H_feat;
      nu.segment<2>(4 * i) = obs[i].left - p.z.head<2>();
      nu.segment<2>(4 * i + 2) = obs[i].right - p.z.tail<2>();
    }
    const MatX PHt = P * H.transpose();
    MatX S = H * PHt;
    S.diagonal().array() += opt.sigma_pixel * opt.sigma_pixel;
    const Eigen::LLT<MatX> llt(S);
    const MatX K = llt.solve(PHt.transpose()).transpose();
    P -= (K * S) * K.transpose();
    const VecX dx = K * nu;
    x = head_correct(var, x, dx.head(nh));
    for (Feature& f : feats) f.y.head<3>() += dx.segment<3>(f.offset);
    benchmark::DoNotOptimize(P.data());
  }
  state.counters["state_dim"] = n;
  state.counters["rows"] = m;
}

// ---- ZNCC of the active search ----
// An 11x11 patch of a blurred random texture searched inside the 3-sigma
// ellipse of S = 16 I (a 12 px circle: 441 candidate windows).
cv::Mat search_texture() {
  cv::Mat img(240, 320, CV_8UC1);
  cv::RNG rng(9);
  rng.fill(img, cv::RNG::UNIFORM, 0, 256);
  cv::GaussianBlur(img, img, cv::Size(0, 0), 1.5);
  cv::normalize(img, img, 0, 255, cv::NORM_MINMAX);
  return img;
}

std::vector<double> unit_template(const Patch& p) {
  std::vector<double> t(p.pixels.begin(), p.pixels.end());
  double mean = 0, nrm = 0;
  for (double v : t) mean += v;
  mean /= static_cast<double>(t.size());
  for (double& v : t) v -= mean, nrm += v * v;
  for (double& v : t) v /= std::sqrt(nrm);
  return t;
}

// The active search's own ZNCC loop before it called stereo's (the baseline).
double own_zncc_at(const cv::Mat& img, const std::vector<double>& t, int size, int cx, int cy) {
  const int h = size / 2;
  double s = 0, s2 = 0, st = 0;
  int k = 0;
  for (int y = cy - h; y <= cy + h; ++y) {
    const std::uint8_t* row = img.ptr<std::uint8_t>(y);
    for (int x = cx - h; x <= cx + h; ++x, ++k) {
      const double v = row[x];
      s += v;
      s2 += v * v;
      st += v * t[k];
    }
  }
  const double n = static_cast<double>(size) * size;
  const double var = s2 - s * s / n;
  if (var <= 1e-9) return -1.0;
  return st / std::sqrt(var);
}

template <class Score>
void run_zncc_windows(benchmark::State& state, Score score) {
  const cv::Mat img = search_texture();
  const Patch p = *extract_patch(img, Vec2(160, 120), 5);
  const std::vector<double> t = unit_template(p);
  double best = -2;
  for (auto _ : state) {
    best = -2;
    for (int y = 108; y <= 132; ++y)
      for (int x = 148; x <= 172; ++x)
        if ((x - 160) * (x - 160) + (y - 120) * (y - 120) <= 144) best = std::max(best, score(img, t, x, y));
    benchmark::DoNotOptimize(best);
  }
  if (!(best > 0.999)) state.SkipWithError("the patch was not found");
}

void BM_shared_zncc_windows(benchmark::State& state) {
  run_zncc_windows(state, [](const cv::Mat& img, const std::vector<double>& t, int x, int y) {
    return horopter::stereo::zncc_unit_template(t.data(), img.ptr<std::uint8_t>(y - 5) + (x - 5),
                                                static_cast<std::ptrdiff_t>(img.step1()), 11)
        .value_or(-1.0);
  });
}
void BM_own_zncc_windows(benchmark::State& state) {
  run_zncc_windows(state, [](const cv::Mat& img, const std::vector<double>& t, int x, int y) {
    return own_zncc_at(img, t, 11, x, y);
  });
}

void BM_active_search(benchmark::State& state) {
  const cv::Mat img = search_texture();
  const Patch p = *extract_patch(img, Vec2(160, 120), 5);
  const Eigen::Matrix2d S = Eigen::Matrix2d::Identity() * 16.0;
  std::optional<SearchResult> r;
  for (auto _ : state) {
    r = active_search(img, p, Vec2(163.5, 118.2), S, 3.0, 0.8, 60, 0.05);
    benchmark::DoNotOptimize(r);
  }
  if (!r) state.SkipWithError("the patch was not found");
}

}  // namespace

BENCHMARK(BM_shared_zncc_windows)->Name("slam/zncc_windows")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_own_zncc_windows)->Name("baseline/own_zncc_windows")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_active_search)->Name("slam/active_search")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_frame)->Name("slam/frame")->Arg(50)->Arg(100)->Arg(200)->Arg(400)->Arg(800)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_frame_error_state)->Name("slam/frame_error_state")->Arg(50)->Arg(100)->Arg(200)->Arg(400)->Arg(800)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_landmark_frame)->Name("slam/landmark_frame")->Arg(50)->Arg(100)->Arg(200)->Arg(400)->Arg(800)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_dense_frame)->Name("baseline/dense_frame")->Arg(50)->Arg(100)->Arg(200)->Arg(400)->Arg(800)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
