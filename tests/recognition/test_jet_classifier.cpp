// The jet similarity and kernel (Eqs. 9, 11) against their RBF form, the
// blocked folds, the classifiers on a synthetic set of textured windows, and
// the model files: reload, another layout, malformed and missing files.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <numbers>
#include <sstream>

#include <opencv2/imgproc.hpp>

#include "horopter/error.hpp"
#include "horopter/recognition/jet_classifier.hpp"
#include "horopter/recognition/jet_evaluation.hpp"
#include "horopter/recognition/jet_similarity.hpp"

namespace {

using namespace horopter::recognition;

// Window of class `c` (0..2): a grating of orientation 30c degrees, period
// 6 + 2c pixels, with a random phase, shift of contrast and noise.
cv::Mat synthetic_window(int c, int w, int h, cv::RNG& rng) {
  cv::Mat img(h, w, CV_8U);
  const double th = c * std::numbers::pi / 6 + rng.uniform(-0.1, 0.1), period = 6 + 2 * c;
  const double ph = rng.uniform(0.0, 2 * std::numbers::pi), amp = rng.uniform(30.0, 60.0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double v = 128 + amp * std::cos(2 * std::numbers::pi / period * (std::cos(th) * x + std::sin(th) * y) + ph) +
                       rng.gaussian(15);
      img.at<unsigned char>(y, x) = cv::saturate_cast<unsigned char>(v);
    }
  return img;
}

struct Set {
  cv::Mat features;
  std::vector<int> labels;
};

Set make_set(const JetRecognizer& r, int per_class, unsigned seed) {
  cv::RNG rng(seed);
  Set s;
  for (int c = 0; c < 3; ++c)
    for (int i = 0; i < per_class; ++i) {
      s.features.push_back(r.features(synthetic_window(c, r.layout().options.width, r.layout().options.height, rng)));
      s.labels.push_back(c);
    }
  return s;
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("horopter_jets_" + std::to_string(::getpid()) + "_" + name)).string();
}

}  // namespace

TEST(JetKernel, SimilarityByHand) {
  const float a[2] = {1, 0}, b[2] = {1, 1}, z[2] = {0, 0};
  EXPECT_NEAR(jet_similarity(a, b, 2), 1 / std::sqrt(2.0), 1e-15);
  EXPECT_EQ(jet_similarity(a, z, 2), 0.0);
  const float n[2] = {std::numeric_limits<float>::quiet_NaN(), 1};
  EXPECT_TRUE(std::isnan(jet_similarity(n, b, 2)));
  EXPECT_THROW((void)jet_similarity(a, b, 0), horopter::InvalidArgument);
}

// K_G computed node by node from the raw magnitudes (Eq. 11) equals
// exp(-rho/(2M) |A - B|^2) of the node-normalised vectors to 1e-12.
TEST(JetKernel, DirectEqualsRbfForm) {
  cv::RNG rng(5);
  const int kernels = 40, nodes = 420;
  double worst = 0;
  for (int trial = 0; trial < 6; ++trial) {
    cv::Mat a(1, kernels * nodes, CV_32F), b(1, kernels * nodes, CV_32F);
    rng.fill(a, cv::RNG::UNIFORM, 0.0, 100.0);
    if (trial % 2 == 0) {
      b = a.clone();  // near-duplicate views: a kernel value near 1
      cv::Mat noise(1, kernels * nodes, CV_32F);
      rng.fill(noise, cv::RNG::UNIFORM, 0.0, 5.0);
      b += noise;
    } else {
      rng.fill(b, cv::RNG::UNIFORM, 0.0, 100.0);
    }
    for (const double rho : {0.5, 4.0, 32.0}) {
      const double direct = jet_kernel(a, b, kernels, rho);
      cv::Mat ad, bd;
      a.convertTo(ad, CV_64F);
      b.convertTo(bd, CV_64F);
      normalize_nodes(ad, kernels);
      normalize_nodes(bd, kernels);
      const double rbf = rbf_kernel(ad, bd, rbf_gamma(rho, nodes));
      ASSERT_GT(direct, 1e-30);
      worst = std::max(worst, std::abs(direct - rbf) / direct);
      EXPECT_LE(std::abs(direct - rbf), 1e-12 * direct) << trial << " " << rho;
    }
  }
  std::printf("K_G direct vs RBF form: worst relative difference %.3g\n", worst);
  cv::Mat a(1, 80, CV_32F, cv::Scalar(1));
  EXPECT_THROW((void)jet_kernel(a, a, 3, 1.0), horopter::InvalidArgument);
  EXPECT_THROW((void)jet_kernel(a, a, 40, std::numeric_limits<double>::quiet_NaN()), horopter::InvalidArgument);
  a.at<float>(0, 3) = std::numeric_limits<float>::infinity();
  EXPECT_THROW(normalize_nodes(a, 40), horopter::InvalidArgument);
}

TEST(JetEvaluation, BlockedFoldsAreContiguousPerClass) {
  std::vector<int> labels;
  for (int i = 0; i < 10; ++i) labels.push_back(0);
  for (int i = 0; i < 7; ++i) labels.push_back(1);
  const auto f = blocked_folds(labels, 3);
  EXPECT_EQ(f, (std::vector<int>{0, 0, 0, 0, 1, 1, 1, 2, 2, 2, 0, 0, 0, 1, 1, 2, 2}));
  EXPECT_THROW((void)blocked_folds(labels, 1), horopter::InvalidArgument);
  EXPECT_THROW((void)blocked_folds(labels, 8), horopter::InvalidArgument);
  const cv::Mat a = (cv::Mat_<float>(2, 2) << 0, 0, 3, 4), b = (cv::Mat_<float>(1, 2) << 0, 4);
  const cv::Mat d = squared_distances(a, b);
  EXPECT_NEAR(d.at<double>(0, 0), 16, 1e-6);
  EXPECT_NEAR(d.at<double>(1, 0), 9, 1e-6);
}

// The classifiers on three grating classes at 80x60 (32 kernels, 104 nodes):
// SVM and NNC recognise them; the precomputed-kernel SVM (used by the tables)
// agrees with the RBF SVM of the recognizer.
TEST(JetRecognizer, ClassifiesSyntheticGratingsAndMatchesPrecomputedSvm) {
  JetRecognizer svm(JetOptions::for_window(80, 60), JetClassifierKind::svm, {4, 10});
  const Set tr = make_set(svm, 20, 1), te = make_set(svm, 20, 2);
  svm.train(tr.features, tr.labels, {"a", "b", "c"});
  JetRecognizer nnc(JetOptions::for_window(80, 60), JetClassifierKind::nnc);
  nnc.train(tr.features, tr.labels, {"a", "b", "c"});
  std::vector<int> ps, pn;
  for (int i = 0; i < te.features.rows; ++i) {
    ps.push_back(svm.predict_features(te.features.row(i)));
    pn.push_back(nnc.predict_features(te.features.row(i)));
  }
  EXPECT_GE(accuracy(ps, te.labels), 0.95);
  EXPECT_GE(accuracy(pn, te.labels), 0.9);
  const int nodes = static_cast<int>(svm.layout().points.size());
  const std::vector<int> pp = svm_predict_precomputed(squared_distances(tr.features, tr.features), tr.labels,
                                                      squared_distances(te.features, tr.features), nodes, 4, 10);
  EXPECT_GE(accuracy(pp, ps), 0.98);
  EXPECT_EQ(nearest_neighbour(squared_distances(te.features, tr.features), tr.labels), pn);
  EXPECT_THROW((void)svm.predict_features(cv::Mat(1, 10, CV_32F, cv::Scalar(0))), horopter::InvalidArgument);
  JetRecognizer untrained(JetOptions::for_window(80, 60), JetClassifierKind::svm);
  EXPECT_THROW((void)untrained.predict_features(te.features.row(0)), horopter::InvalidArgument);
  EXPECT_THROW(untrained.train(tr.features, std::vector<int>(tr.labels.size(), 0), {"a", "b"}),
               horopter::InvalidArgument);
}

// Saved and reloaded models predict identically (SVM and NNC); a model of
// another layout is refused by load(path, expected); a missing, malformed,
// foreign or other-version file gives IoError.
TEST(JetRecognizer, ModelFilesRoundTripAndRefuseBadFiles) {
  for (const JetClassifierKind kind : {JetClassifierKind::svm, JetClassifierKind::nnc}) {
    JetRecognizer r(JetOptions::for_window(40, 30), kind, {2, 5});
    const Set tr = make_set(r, 12, 3), te = make_set(r, 15, 4);
    r.train(tr.features, tr.labels, {"a", "b", "c"});
    const std::string path = temp_path(kind == JetClassifierKind::svm ? "svm.yml.gz" : "nnc.yml");
    r.save(path);
    const JetRecognizer back = JetRecognizer::load(path, r.layout());
    EXPECT_EQ(back.class_names(), r.class_names());
    EXPECT_EQ(back.layout().description(), r.layout().description());
    EXPECT_EQ(back.svm_parameters().rho, 2.0);
    for (int i = 0; i < te.features.rows; ++i)
      EXPECT_EQ(back.predict_features(te.features.row(i)), r.predict_features(te.features.row(i))) << i;
    // another layout: 80x60, or the clamp policy at 40x30
    JetOptions other = JetOptions::for_window(40, 30);
    other.high_frequency = HighFrequencyPolicy::clamp;
    for (const JetOptions& o : {JetOptions::for_window(80, 60), other}) {
      try {
        (void)JetRecognizer::load(path, jet_layout(o));
        ADD_FAILURE() << "another layout accepted";
      } catch (const horopter::InvalidArgument& e) {
        EXPECT_NE(std::string(e.what()).find("layout differs"), std::string::npos) << e.what();
      }
    }
    std::filesystem::remove(path);
  }
  EXPECT_THROW((void)JetRecognizer::load(temp_path("missing.yml")), horopter::IoError);
  const auto write = [](const std::string& p, const std::string& text) {
    std::ofstream(p) << text;
    return p;
  };
  const std::string garbage = write(temp_path("garbage.yml"), "this is : not [ a model\n\x01\x02");
  EXPECT_THROW((void)JetRecognizer::load(garbage), horopter::IoError);
  const std::string foreign = write(temp_path("foreign.yml"), "%YAML:1.0\n---\nformat: \"something\"\nversion: 1\n");
  EXPECT_THROW((void)JetRecognizer::load(foreign), horopter::IoError);
  const std::string version =
      write(temp_path("version.yml"), "%YAML:1.0\n---\nformat: \"horopter-jet-model\"\nversion: 99\n");
  try {
    (void)JetRecognizer::load(version);
    ADD_FAILURE() << "version 99 accepted";
  } catch (const horopter::IoError& e) {
    EXPECT_NE(std::string(e.what()).find("version"), std::string::npos) << e.what();
  }
  const std::string truncated = write(temp_path("truncated.yml"),
                                      "%YAML:1.0\n---\nformat: \"horopter-jet-model\"\nversion: 1\nlayout:\n  width: 40\n");
  EXPECT_THROW((void)JetRecognizer::load(truncated), horopter::IoError);
  for (const auto& p : {garbage, foreign, version, truncated}) std::filesystem::remove(p);
}

// The fuzz corpus's malformed models (fuzz/corpus/jet_model/): a layout key
// of 1e300 (an int cast of it is undefined behaviour), stored options no
// recognizer can have, a NUL byte (OpenCV's parser crashes on some): each an
// IoError naming what is wrong, before any allocation from it.
TEST(JetRecognizer, MalformedModelKeysAreIoErrors) {
  JetRecognizer r(JetOptions::for_window(40, 30), JetClassifierKind::nnc);
  const Set tr = make_set(r, 4, 2);
  r.train(tr.features, tr.labels, {"a", "b", "c"});
  const std::string good = temp_path("good_nnc.yml");
  r.save(good);
  std::ifstream in(good);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto with = [&](const std::string& name, const std::string& from, const std::string& to) {
    std::string t = text;
    const auto at_ = t.find(from);
    EXPECT_NE(at_, std::string::npos) << from;
    if (at_ != std::string::npos) t.replace(at_, from.size(), to);
    const std::string p = temp_path(name);
    std::ofstream(p, std::ios::binary) << t;
    return p;
  };
  const auto expect_io = [](const std::string& p, const std::string& words) {
    try {
      (void)JetRecognizer::load(p);
      ADD_FAILURE() << p << " accepted";
    } catch (const horopter::IoError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
    std::filesystem::remove(p);
  };
  expect_io(with("w1e300.yml", "width: 40", "width: 1e300"), "an integer key is not an integer in range");
  expect_io(with("wfrac.yml", "width: 40", "width: 40.5"), "an integer key is not an integer in range");
  expect_io(with("wrange.yml", "width: 40", "width: 100000"), "the stored options are malformed: jet_layout: width");
  expect_io(with("nul.yml", "version: 1", std::string("version: 1\0\0", 12)), "the file is not text");
  EXPECT_NO_THROW((void)JetRecognizer::load(good));
  std::filesystem::remove(good);
}
