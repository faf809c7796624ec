// Benchmarks of the Gabor-jet recognizer (docs/benchmarks.md, section "recognition: Gabor jets").
//   jets/extract_160x120        GaborJetExtractor::jets of one 160x120 window (420 points x 40
//                               kernels, float): one forward DFT, the folded product spectra, 40
//                               small inverse DFTs
//   baseline/spatial_160x120    the same jets by direct spatial convolution at the same grid points
//                               (float, the same sampled kernels truncated at 3 sigma/k, a square support)
//   jets/extract_80x60, jets/extract_40x30   the lower resolutions (32 and 16 kernels)
//   jets/predict_svm_160x120    JetRecognizer::predict of one window (jets + the RBF SVM) with a model
//                               trained on 10 classes x 40 synthetic windows; counter sv = support vectors
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include <opencv2/imgproc.hpp>
#include <opencv2/ml.hpp>

#include "horopter/recognition/gabor_jets.hpp"
#include "horopter/recognition/jet_classifier.hpp"

namespace {

using namespace horopter::recognition;

cv::Mat texture(int w, int h, unsigned seed) {
  cv::Mat img(h, w, CV_8U);
  cv::RNG rng(seed);
  rng.fill(img, cv::RNG::UNIFORM, 0, 255);
  cv::GaussianBlur(img, img, cv::Size(0, 0), 1.5);
  return img;
}

void extract(benchmark::State& state, int w, int h) {
  const GaborJetExtractor ex(JetOptions::for_window(w, h));
  const cv::Mat img = texture(w, h, 1);
  for (auto _ : state) benchmark::DoNotOptimize(ex.jets(img).data);
  state.counters["dims"] = ex.layout().dimension();
}

void BM_extract_160(benchmark::State& s) { extract(s, 160, 120); }
void BM_extract_80(benchmark::State& s) { extract(s, 80, 60); }
void BM_extract_40(benchmark::State& s) { extract(s, 40, 30); }

void BM_spatial_160(benchmark::State& state) {
  const JetLayout l = jet_layout(JetOptions::for_window(160, 120));
  const cv::Mat img = texture(160, 120, 1);
  for (auto _ : state) benchmark::DoNotOptimize(spatial_jets(img, l, 3.0, true).data);
  state.counters["dims"] = l.dimension();
}

// A grating of class c (orientation and period) with random phase and noise.
cv::Mat grating(int c, cv::RNG& rng) {
  cv::Mat img(120, 160, CV_8U);
  const double th = (c % 5) * std::numbers::pi / 5 + rng.uniform(-0.1, 0.1), period = 6 + 4 * (c / 5);
  const double ph = rng.uniform(0.0, 2 * std::numbers::pi);
  for (int y = 0; y < 120; ++y)
    for (int x = 0; x < 160; ++x)
      img.at<unsigned char>(y, x) = cv::saturate_cast<unsigned char>(
          128 + 50 * std::cos(2 * std::numbers::pi / period * (std::cos(th) * x + std::sin(th) * y) + ph) +
          rng.gaussian(25));
  return img;
}

void BM_predict_160(benchmark::State& state) {
  JetRecognizer r(JetOptions::for_window(160, 120), JetClassifierKind::svm, {4, 10});
  cv::RNG rng(2);
  cv::Mat f;
  std::vector<int> labels;
  std::vector<std::string> names;
  for (int c = 0; c < 10; ++c) {
    std::string name(1, 'c');  // piece by piece: GCC 12's false -Wrestrict (bug 105329)
    name += std::to_string(c);
    names.push_back(name);
    for (int i = 0; i < 40; ++i) {
      f.push_back(r.features(grating(c, rng)));
      labels.push_back(c);
    }
  }
  r.train(f, labels, names);
  const cv::Mat probe = grating(3, rng);
  for (auto _ : state) benchmark::DoNotOptimize(r.predict(probe));
  state.counters["train_views"] = 400;
}

}  // namespace

BENCHMARK(BM_extract_160)->Name("jets/extract_160x120")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_spatial_160)->Name("baseline/spatial_160x120")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_extract_80)->Name("jets/extract_80x60")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_extract_40)->Name("jets/extract_40x30")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_predict_160)->Name("jets/predict_svm_160x120")->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
