// THE compatibility check: cascades trained here are written as OpenCV
// cascade XML, loaded by an unmodified cv::CascadeClassifier, and its
// accept/reject decisions (detectMultiScale on a window-sized image, scale 1,
// no grouping) are compared with CascadeEvaluator's on held-out windows:
// HAAR BASIC, HAAR ALL (tilted features) and LBP. The evaluator is also
// checked on OpenCV's own stock cascades.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

#include <opencv2/core/ocl.hpp>
#include <opencv2/objdetect.hpp>

#include "cascade_test_data.hpp"
#include "error_of.hpp"
#include "horopter/error.hpp"
#include "horopter/recognition/cascade_samples.hpp"
#include "horopter/recognition/cascade_trainer.hpp"
#include "horopter/recognition/cascade_xml.hpp"

using namespace horopter::recognition;
namespace fs = std::filesystem;

namespace {

// OpenCV's decision on one window: detectMultiScale at exactly the
// window's size (one scale, one position, no grouping), asking for reject
// levels so that an accepted window also gives its last stage's sum.
struct Decision {
  bool accepted = false;
  double weight = 0.0;  ///< the last stage's sum when accepted
  bool operator==(const Decision&) const = default;
};

// (The decision itself comes from the plain call: with reject levels OpenCV
// 4.6 also reports a window that its variance gate rejected, as passing a
// one-stage cascade with weight 0.)
Decision opencv_decision(cv::CascadeClassifier& cc, const cv::Mat& window) {
  std::vector<cv::Rect> found;
  cc.detectMultiScale(window, found, 1.1, 0, 0, window.size(), window.size());
  if (found.empty()) return {};
  std::vector<int> levels;
  std::vector<double> weights;
  cc.detectMultiScale(window, found, levels, weights, 1.1, 0, 0, window.size(), window.size(), true);
  if (found.size() != 1) return {true, std::nan("")};
  return {true, weights[0]};
}

Decision our_decision(CascadeEvaluator& e, const cv::Mat& window) {
  const auto n = e.model().stages.size();
  if (e.run_window(window) != static_cast<int>(n)) return {};
  return {true, e.stage_sum({0, 0}, n - 1)};
}

// Random windows of the backgrounds at random scales (held-out negatives).
std::vector<cv::Mat> background_windows(const std::vector<cv::Mat>& bgs, cv::Size win, std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<cv::Mat> out;
  while (out.size() < n) {
    const cv::Mat& b = bgs[rng() % bgs.size()];
    const int s = win.width + static_cast<int>(rng() % static_cast<unsigned>(3 * win.width));
    const int h = s * win.height / win.width;
    if (s > b.cols || h > b.rows) continue;
    const int x = static_cast<int>(rng() % static_cast<unsigned>(b.cols - s + 1));
    const int y = static_cast<int>(rng() % static_cast<unsigned>(b.rows - h + 1));
    cv::Mat w;
    cv::resize(b(cv::Rect(x, y, s, h)), w, win, 0, 0, cv::INTER_LINEAR);
    out.push_back(w);
  }
  return out;
}

struct Agreement {
  std::size_t windows = 0, agree = 0, accepted = 0;
  std::size_t same = 0;  ///< same decision and, when accepted, bit-identical stage sum
};

Agreement compare(const CascadeModel& model, cv::CascadeClassifier& cc, const std::vector<cv::Mat>& windows) {
  CascadeEvaluator ours(model);
  Agreement a;
  for (const auto& w : windows) {
    const Decision mine = our_decision(ours, w);
    const Decision theirs = opencv_decision(cc, w);
    ++a.windows;
    a.agree += mine.accepted == theirs.accepted ? 1 : 0;
    a.accepted += mine.accepted ? 1 : 0;
    a.same += mine == theirs ? 1 : 0;
  }
  return a;
}

// Every stage's decisions: the cascades made of the first k stages, written
// with write_cascade_xml and loaded by cv::CascadeClassifier, against the
// evaluator, for each k in `prefixes`.
void expect_every_stage_agrees(const CascadeModel& model, const std::vector<cv::Mat>& windows,
                               const std::vector<std::size_t>& prefixes, const std::string& name) {
  for (std::size_t k : prefixes) {
    CascadeModel m = model;
    m.stages.resize(k);
    const fs::path xml = fs::temp_directory_path() / ("horopter_cascade_prefix_" + name + ".xml");
    write_cascade_xml(m, xml);
    cv::CascadeClassifier cc;
    ASSERT_TRUE(cc.load(xml.string()));
    const Agreement a = compare(m, cc, windows);
    std::printf("[ %s, first %zu stages ] %zu/%zu accepted, same decision %zu/%zu, same stage sum too %zu/%zu\n",
                name.c_str(), k, a.accepted, a.windows, a.agree, a.windows, a.same, a.windows);
    EXPECT_EQ(a.agree, a.windows) << name << " " << k;
    EXPECT_EQ(a.same, a.windows) << name << " " << k;
    fs::remove(xml);
  }
}

void train_write_load_compare(CascadeFeatureType type, HaarMode mode, const char* name) {
  cv::ocl::setUseOpenCL(false);
  const auto bgs = cascade_test::backgrounds();
  ASSERT_GE(bgs.size(), 3u);
  const cv::Size win(16, 16);
  SampleSynthesisOptions so;
  so.window = win;
  so.seed = 11;
  const auto train_pos = synthesize_positives(cascade_test::drawn_landmark(), bgs, 80, so);
  so.seed = 12;  // held out
  const auto test_pos = synthesize_positives(cascade_test::drawn_landmark(), bgs, 150, so);
  const auto test_neg = background_windows(bgs, win, 600, 13);

  CascadeTrainingOptions opt;
  opt.type = type;
  opt.haar_mode = mode;
  opt.window = win;
  opt.stages = 4;
  opt.params.min_hit_rate = 0.99;
  opt.params.max_false_alarm = 0.4;
  opt.params.max_weak_count = 12;
  opt.negatives_per_stage = 160;
  opt.max_features = type == CascadeFeatureType::Haar ? 6000 : 0;
  NegativeSource negs(bgs, {}, 5);
  const CascadeTrainingResult res = train_cascade(train_pos, negs, opt);
  ASSERT_GE(res.model.stages.size(), 2u) << res.stopped_early;
  if (mode == HaarMode::All && type == CascadeFeatureType::Haar) {
    ASSERT_TRUE(res.model.uses_tilted()) << "the ALL cascade uses no tilted feature: the test would not cover them";
  }

  const fs::path xml = fs::temp_directory_path() / (std::string("horopter_cascade_") + name + ".xml");
  write_cascade_xml(res.model, xml);
  cv::CascadeClassifier cc;
  ASSERT_TRUE(cc.load(xml.string())) << xml;
  EXPECT_FALSE(cc.isOldFormatCascade());
  EXPECT_EQ(cc.getOriginalWindowSize(), win);
  EXPECT_EQ(cc.getFeatureType(), type == CascadeFeatureType::Haar ? 0 : 1);  // cv::FeatureEvaluator::HAAR / LBP

  // the file reads back to the same model, float for float
  const CascadeModel back = read_cascade_xml(xml);
  ASSERT_EQ(back.stages.size(), res.model.stages.size());
  for (std::size_t s = 0; s < back.stages.size(); ++s) {
    EXPECT_EQ(back.stages[s].threshold, res.model.stages[s].threshold);
    ASSERT_EQ(back.stages[s].weak.size(), res.model.stages[s].weak.size());
    for (std::size_t k = 0; k < back.stages[s].weak.size(); ++k) {
      const auto &a = back.stages[s].weak[k], &b = res.model.stages[s].weak[k];
      EXPECT_EQ(a.feature, b.feature);
      EXPECT_EQ(a.threshold, b.threshold);
      EXPECT_EQ(a.subset, b.subset);
      EXPECT_EQ(a.left, b.left);
      EXPECT_EQ(a.right, b.right);
    }
  }

  const Agreement p = compare(res.model, cc, test_pos);
  const Agreement n = compare(res.model, cc, test_neg);
  std::printf("[ %s ] %zu stages, %zu features; held-out positives: %zu/%zu accepted, negatives: %zu/%zu accepted; "
              "agreement with cv::CascadeClassifier %zu/%zu\n",
              name, res.model.stages.size(), res.model.feature_count(), p.accepted, p.windows, n.accepted, n.windows,
              p.agree + n.agree, p.windows + n.windows);
  // exact agreement, on a set where the decisions are not all the same
  EXPECT_EQ(p.agree, p.windows);
  EXPECT_EQ(n.agree, n.windows);
  EXPECT_EQ(p.same, p.windows);
  EXPECT_EQ(n.same, n.windows);
  EXPECT_GT(p.accepted, p.windows / 2);  // the cascade learnt something
  EXPECT_LT(n.accepted, n.windows / 4);
  EXPECT_GT(n.accepted + (p.windows - p.accepted), 0u);
  fs::remove(xml);
  std::vector<cv::Mat> all = test_pos;
  all.insert(all.end(), test_neg.begin(), test_neg.end());
  std::vector<std::size_t> prefixes;
  for (std::size_t k = 1; k < res.model.stages.size(); ++k) prefixes.push_back(k);
  expect_every_stage_agrees(res.model, all, prefixes, name);
}

}  // namespace

TEST(CascadeOpenCV, HaarBasicDecisionsEqualCvCascadeClassifier) {
  CASCADE_NEED_BACKGROUNDS();
  train_write_load_compare(CascadeFeatureType::Haar, HaarMode::Basic, "haar_basic");
}

TEST(CascadeOpenCV, HaarAllTiltedDecisionsEqualCvCascadeClassifier) {
  CASCADE_NEED_BACKGROUNDS();
  train_write_load_compare(CascadeFeatureType::Haar, HaarMode::All, "haar_all");
}

TEST(CascadeOpenCV, LbpDecisionsEqualCvCascadeClassifier) {
  CASCADE_NEED_BACKGROUNDS();
  train_write_load_compare(CascadeFeatureType::Lbp, HaarMode::Basic, "lbp");
}

// The evaluator on OpenCV's own cascades (read with read_cascade_xml), on
// windows of real images at the cascades' window sizes.
TEST(CascadeOpenCV, EvaluatorAgreesWithOpenCVOnItsStockCascades) {
  cv::ocl::setUseOpenCL(false);
  for (const char* name : {"haarcascade_frontalface_default.xml", "lbpcascade_frontalface_improved.xml"}) {
    const fs::path file = cascade_test::cache(name);
    CASCADE_NEED_DATA(file);
    CASCADE_NEED_BACKGROUNDS();
    const CascadeModel m = read_cascade_xml(file);
    cv::CascadeClassifier cc(file.string());
    ASSERT_FALSE(cc.empty());
    auto windows = background_windows(cascade_test::backgrounds(), m.window, 1500, 3);
    // and faces: the stock cascades must accept some windows for the test to mean anything
    for (const auto& f : cascade_test::lfw(true)) {
      cv::Mat w;
      cv::resize(f, w, m.window, 0, 0, m.window.width < f.cols ? cv::INTER_AREA : cv::INTER_LINEAR);
      windows.push_back(w);
    }
    cv::Mat messi = cv::imread((fs::path(HOROPTER_DATA_CACHE) / "sim/textures/messi5.jpg").string(), cv::IMREAD_GRAYSCALE);
    if (!messi.empty())
      for (int s = m.window.width; s < 3 * m.window.width; s += 3)
        for (int y = 0; y + s <= messi.rows; y += s / 3)
          for (int x = 0; x + s <= messi.cols; x += s / 3) {
            cv::Mat w;
            cv::resize(messi(cv::Rect(x, y, s, s * m.window.height / m.window.width)), w, m.window, 0, 0, cv::INTER_LINEAR);
            windows.push_back(w);
          }
    const Agreement a = compare(m, cc, windows);
    if (std::string(name).find("haar") != std::string::npos) {
      EXPECT_GT(a.accepted, 20u) << "the faces are not accepted";
    }
    // the stages one by one, through our writer: cascades of the first 1, 2, 3 and half the stages
    windows.resize(std::min<std::size_t>(windows.size(), 600));  // background windows
    for (const auto& f : cascade_test::lfw(true)) {
      cv::Mat w;
      cv::resize(f, w, m.window, 0, 0, m.window.width < f.cols ? cv::INTER_AREA : cv::INTER_LINEAR);
      windows.push_back(w);
    }
    expect_every_stage_agrees(m, windows, {1, 2, 3, m.stages.size() / 2}, name);
    std::printf("[ %s ] %zu windows, %zu accepted, same decision %zu/%zu, same stage sum too %zu/%zu\n", name,
                a.windows, a.accepted, a.agree, a.windows, a.same, a.windows);
    EXPECT_EQ(a.agree, a.windows) << name;
    EXPECT_EQ(a.same, a.windows) << name;
  }
}

TEST(CascadeOpenCV, MalformedFilesAreIoErrors) {
  const fs::path dir = fs::temp_directory_path() / "horopter_cascade_bad";
  fs::create_directories(dir);
  auto write = [&](const std::string& n, const std::string& text) {
    const fs::path p = dir / n;
    std::FILE* f = std::fopen(p.string().c_str(), "w");
    std::fputs(text.c_str(), f);
    std::fclose(f);
    return p;
  };
  EXPECT_NE(test_util::error_of<horopter::IoError>([&] { (void)read_cascade_xml(dir / "missing.xml"); }).what.find("does not exist"),
            std::string::npos);
  (void)test_util::error_of<horopter::IoError>([&] { (void)read_cascade_xml(write("garbage.xml", "<opencv_storage><cascade>")); });
  const std::string head = "<?xml version=\"1.0\"?>\n<opencv_storage><cascade><stageType>BOOST</stageType>";
  EXPECT_NE(test_util::error_of<horopter::IoError>([&] {
              (void)read_cascade_xml(write("hog.xml", head + "<featureType>HOG</featureType></cascade></opencv_storage>"));
            }).what.find("HAAR or LBP"),
            std::string::npos);
  const std::string tree = head +
      "<featureType>HAAR</featureType><height>4</height><width>4</width><featureParams><maxCatCount>0</maxCatCount>"
      "</featureParams><stages><_><stageThreshold>0.5</stageThreshold><weakClassifiers><_>"
      "<internalNodes>1 2 0 0.5 0 -1 0 0.1 -2 -3 0 0.2</internalNodes><leafValues>1 2 3 4</leafValues></_>"
      "</weakClassifiers></_></stages><features><_><rects><_>0 0 2 2 -1.</_><_>1 0 1 2 2.</_></rects></_></features>"
      "</cascade></opencv_storage>";
  EXPECT_NE(test_util::error_of<horopter::IoError>([&] { (void)read_cascade_xml(write("tree.xml", tree)); }).what.find("only stumps"),
            std::string::npos);
  std::string outside = tree;
  outside.replace(outside.find("1 2 0 0.5 0 -1 0 0.1 -2 -3 0 0.2"), 32, "0 -1 3 0.5");
  outside.replace(outside.find("1 2 3 4"), 7, "1 2");
  EXPECT_NE(test_util::error_of<horopter::IoError>([&] { (void)read_cascade_xml(write("index.xml", outside)); }).what.find("out of range"),
            std::string::npos);
  fs::remove_all(dir);
}

// Found by fuzzing (fuzz/corpus/cascade_xml/, stereo_calibration/): numbers
// converted to int without a range check (a feature index of 1e300:
// undefined behaviour), and NUL bytes, on which OpenCV 4.6's FileStorage
// parser crashes, are IoErrors before any conversion or parse.
TEST(CascadeOpenCV, OutOfRangeNumbersAndNulBytesAreIoErrors) {
  const fs::path dir = fs::temp_directory_path() / "horopter_cascade_fuzz";
  fs::create_directories(dir);
  auto what_of = [&](const std::string& text) {
    const fs::path p = dir / "c.xml";
    { std::ofstream(p, std::ios::binary) << text; }
    return test_util::error_of<horopter::IoError>([&] { (void)read_cascade_xml(p); }).what;
  };
  const std::string cascade =
      "<?xml version=\"1.0\"?>\n<opencv_storage><cascade><stageType>BOOST</stageType>"
      "<featureType>HAAR</featureType><height>4</height><width>4</width><featureParams><maxCatCount>0</maxCatCount>"
      "</featureParams><stages><_><stageThreshold>0.5</stageThreshold><weakClassifiers><_>"
      "<internalNodes>0 -1 0 0.1</internalNodes><leafValues>1 2</leafValues></_>"
      "</weakClassifiers></_></stages><features><_><rects><_>0 0 2 2 -1.</_><_>1 0 1 2 2.</_></rects></_></features>"
      "</cascade></opencv_storage>";
  std::string big = cascade;
  big.replace(big.find("0 -1 0 0.1"), 10, "0 -1 1e300 0.1");
  EXPECT_EQ(what_of(big).rfind("read_cascade_xml: 'internalNodes' holds a value that is not an integer of int range (", 0), 0u)
      << what_of(big);
  std::string rect = cascade;
  rect.replace(rect.find("0 0 2 2 -1."), 11, "0 0 1e20 2 -1.");
  EXPECT_EQ(what_of(rect).rfind("read_cascade_xml: 'rects' holds a value that is not an integer of int range (", 0), 0u);
  std::string nul = cascade;
  nul[30] = '\0';
  EXPECT_EQ(what_of(nul).rfind("read_cascade_xml: the file is not text (a NUL byte at offset 30)", 0), 0u) << what_of(nul);
  fs::remove_all(dir);
}
