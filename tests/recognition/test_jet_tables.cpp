// The second paper's protocol (Sec. 5) on the sim's recognition set
// (docs/results.md, "Recognition: Tables 1-3"): ten objects turned by a
// teacher, training views at 4 frames/s (208 an object), test views at 10
// frames/s (487), windows cut with the ground-truth mask (recognition_set.hpp).
//
// JetTablesSmall.SvmBeatsNnc (default suite, about 40 s): all 208 training
// views, every 8th test view, 160x120 and 40x30, rho and C fixed to what the
// full run's cross-validation picks at 208 views (rho 2 at 160x120, 4 at
// 40x30; C 10). It asserts what this set shows: SVM above NNC at 160x120,
// at least 85 %, above its own 40x30 figure. It does not reach the paper's
// 95 % (87 % here), and the grey histogram floor is above the jets at every
// resolution on these objects (their grey levels differ a lot): both are
// reported in docs/results.md, not asserted.
// JetTables.PaperProtocol (label recognition_tables): every cell of Tables
// 1-3 (3 resolutions x 208/104/52/26 views x SVM/NNC/histogram) with rho and
// C cross-validated on the training views (blocked folds), the paper's
// literal frequencies (no pi) at 160x120 and the clamp policy at 40x30, both
// with 208 views; prints the tables
// and writes them to jet_tables.md in the working directory.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <numeric>
#include <random>
#include <sstream>

#include <opencv2/imgcodecs.hpp>

#include "horopter/recognition/jet_classifier.hpp"
#include "horopter/recognition/jet_evaluation.hpp"
#include "horopter/recognition/jet_similarity.hpp"
#include "recognition/recognition_set.hpp"

namespace {

using namespace horopter::recognition;
using horopter::test_support::RecognitionViews;

const std::string kTrain = std::string(HOROPTER_SIM_SCENES_DIR) + "/recognition_train.json";
const std::string kTest = std::string(HOROPTER_SIM_SCENES_DIR) + "/recognition_test.json";

bool have_meshes() { return std::filesystem::exists(std::string(HOROPTER_DATA_CACHE) + "/sim/meshes/cow.off"); }

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

cv::Mat at_resolution(const cv::Mat& w160, int w, int h) {
  if (w == w160.cols) return w160;
  cv::Mat out;
  cv::resize(w160, out, cv::Size(w, h), 0, 0, cv::INTER_AREA);
  return out;
}

struct Features {
  cv::Mat jets;        // node-normalised
  cv::Mat histograms;  // 32 bins
};

Features features_of(const RecognitionViews& v, const JetOptions& o) {
  const JetRecognizer r(o, JetClassifierKind::nnc);
  Features f;
  for (const cv::Mat& w : v.windows) {
    const cv::Mat win = at_resolution(w, o.width, o.height);
    f.jets.push_back(r.features(win));
    f.histograms.push_back(grey_histogram(win, 32));
  }
  return f;
}

/// Rows of the training views kept at `per_class` views an object: every
/// (208/per_class)-th view of each class's sequence (the same minute, a
/// lower frame rate).
std::vector<int> subsample(const RecognitionViews& v, int per_class) {
  std::map<int, std::vector<int>> by;
  for (std::size_t i = 0; i < v.labels.size(); ++i) by[v.labels[i]].push_back(static_cast<int>(i));
  std::vector<int> keep;
  for (auto& [l, idx] : by) {
    const double step = static_cast<double>(idx.size()) / per_class;
    for (int k = 0; k < per_class && k < static_cast<int>(idx.size()); ++k)
      keep.push_back(idx[static_cast<std::size_t>(k * step)]);
  }
  return keep;
}

cv::Mat rows(const cv::Mat& m, const std::vector<int>& r) {
  cv::Mat out(static_cast<int>(r.size()), m.cols, m.type());
  for (std::size_t i = 0; i < r.size(); ++i) m.row(r[i]).copyTo(out.row(static_cast<int>(i)));
  return out;
}

cv::Mat cols(const cv::Mat& m, const std::vector<int>& c) {
  cv::Mat out(m.rows, static_cast<int>(c.size()), m.type());
  for (std::size_t j = 0; j < c.size(); ++j) m.col(c[j]).copyTo(out.col(static_cast<int>(j)));
  return out;
}

std::vector<int> pick(const std::vector<int>& v, const std::vector<int>& r) {
  std::vector<int> out;
  for (const int i : r) out.push_back(v[static_cast<std::size_t>(i)]);
  return out;
}

struct Cell {
  double svm = 0, nnc = 0, hist = 0, rho = 0, c = 0, cv_accuracy = 0, svm_seconds = 0;
};

/// One cell: SVM (rho, C cross-validated unless fixed), NNC, histogram NN.
Cell run_cell(const RecognitionViews& train, const RecognitionViews& test, const Features& ftr, const Features& fte,
              const cv::Mat& d2_train, const cv::Mat& d2_test, int nodes, int per_class, bool cross_validate,
              double rho, double c) {
  const std::vector<int> keep = subsample(train, per_class);
  const std::vector<int> labels = pick(train.labels, keep);
  const cv::Mat dtr = cols(rows(d2_train, keep), keep), dte = cols(d2_test, keep);
  Cell cell;
  if (cross_validate) {
    const CrossValidation cvr =
        cross_validate_svm(dtr, labels, nodes, 4, {0.25, 0.5, 1, 2, 4, 8, 16, 32}, {1, 10, 100});
    rho = cvr.best.rho;
    c = cvr.best.c;
    cell.cv_accuracy = cvr.best.accuracy;
  }
  cell.rho = rho;
  cell.c = c;
  const auto t0 = std::chrono::steady_clock::now();
  cell.svm = accuracy(svm_predict_precomputed(dtr, labels, dte, nodes, rho, c), test.labels);
  cell.svm_seconds = seconds_since(t0);  // training and every test prediction, on the precomputed kernel
  cell.nnc = accuracy(nearest_neighbour(dte, labels), test.labels);
  cell.hist = accuracy(nearest_neighbour(l1_distances(fte.histograms, rows(ftr.histograms, keep)), labels), test.labels);
  return cell;
}

}  // namespace

TEST(JetTablesSmall, SvmBeatsNnc) {
  if (!have_meshes()) GTEST_SKIP() << "the CGAL meshes are missing: run scripts/fetch-data.sh";
  const auto t0 = std::chrono::steady_clock::now();
  const RecognitionViews train = horopter::test_support::render_recognition_views(kTrain, HOROPTER_DATA_CACHE, 1);
  const RecognitionViews test = horopter::test_support::render_recognition_views(kTest, HOROPTER_DATA_CACHE, 8);
  std::printf("rendered %zu training and %zu test windows in %.1f s\n", train.windows.size(), test.windows.size(),
              seconds_since(t0));
  ASSERT_EQ(train.classes.size(), 10u);
  ASSERT_EQ(train.windows.size(), 2080u);
  if (const char* dir = std::getenv("HOROPTER_JET_DUMP_DIR")) {  // the windows as folders for the recognize program
    for (const auto& [set, name] : {std::pair{&train, "train"}, std::pair{&test, "test"}})
      for (std::size_t i = 0; i < set->windows.size(); ++i) {
        const std::filesystem::path d =
            std::filesystem::path(dir) / name / set->classes[static_cast<std::size_t>(set->labels[i])];
        std::filesystem::create_directories(d);
        char file[32];
        std::snprintf(file, sizeof file, "%04ld.png", set->frames[i]);
        cv::imwrite((d / file).string(), set->windows[i]);
      }
  }
  if (const char* dump = std::getenv("HOROPTER_JET_MONTAGE")) {  // every 26th training view of each object
    std::vector<cv::Mat> lines;
    for (int k = 0; k < 10; ++k) {
      std::vector<cv::Mat> line;
      for (std::size_t i = 0; i < train.windows.size(); ++i)
        if (train.labels[i] == k && (line.size() < 8) && (i % 26 == 0)) line.push_back(train.windows[i]);
      cv::Mat l;
      cv::hconcat(line, l);
      lines.push_back(l);
    }
    cv::Mat all;
    cv::vconcat(lines, all);
    cv::imwrite(dump, all);
  }
  std::map<int, Cell> cells;
  for (const auto& [w, h] : {std::pair{160, 120}, std::pair{40, 30}}) {
    const JetOptions o = JetOptions::for_window(w, h);
    const Features ftr = features_of(train, o), fte = features_of(test, o);
    const int nodes = static_cast<int>(jet_layout(o).points.size());
    const cv::Mat d2tr = squared_distances(ftr.jets, ftr.jets), d2te = squared_distances(fte.jets, ftr.jets);
    cells[w] = run_cell(train, test, ftr, fte, d2tr, d2te, nodes, 208, false, w == 160 ? 2 : 4, 10);
    std::printf("%dx%d, 208 views: SVM %.1f %%  NNC %.1f %%  histogram %.1f %%  (%.1f s)\n", w, h, 100 * cells[w].svm,
                100 * cells[w].nnc, 100 * cells[w].hist, seconds_since(t0));
  }
  EXPECT_GT(cells[160].svm, cells[160].nnc);
  EXPECT_GE(cells[160].svm, 0.85);
  EXPECT_GT(cells[160].svm, cells[40].svm);
  EXPECT_GE(cells[40].nnc, 0.70);
}

TEST(JetTables, PaperProtocol) {
  if (!have_meshes()) GTEST_SKIP() << "the CGAL meshes are missing: run scripts/fetch-data.sh";
  const auto t0 = std::chrono::steady_clock::now();
  const RecognitionViews train = horopter::test_support::render_recognition_views(kTrain, HOROPTER_DATA_CACHE, 1);
  const RecognitionViews test = horopter::test_support::render_recognition_views(kTest, HOROPTER_DATA_CACHE, 1);
  std::printf("rendered %zu training and %zu test windows in %.1f s\n", train.windows.size(), test.windows.size(),
              seconds_since(t0));
  ASSERT_EQ(train.windows.size(), 2080u);
  ASSERT_EQ(test.windows.size(), 4870u);
  std::ostringstream md;
  md << "| resolution | views | SVM % | NNC % | histogram % | rho | C | CV % | SVM train+test s |\n"
     << "|---|---|---|---|---|---|---|---|---|\n";
  struct Run {
    int w, h;
    GaborFrequencies set;
    HighFrequencyPolicy high;
  };
  const auto wk = GaborFrequencies::wiskott;
  const auto drop = HighFrequencyPolicy::drop;
  std::map<std::pair<int, int>, Cell> table;
  // The three resolutions of Tables 1-3, then two single rows at 208 views:
  // the paper's printed frequencies (no pi) at 160x120, the clamp policy at 40x30.
  for (const Run& run : {Run{160, 120, wk, drop}, Run{80, 60, wk, drop}, Run{40, 30, wk, drop},
                         Run{160, 120, GaborFrequencies::paper_literal, drop},
                         Run{40, 30, wk, HighFrequencyPolicy::clamp}}) {
    JetOptions o = JetOptions::for_window(run.w, run.h);
    o.frequency_set = run.set;
    o.high_frequency = run.high;
    const Features ftr = features_of(train, o), fte = features_of(test, o);
    const int nodes = static_cast<int>(jet_layout(o).points.size());
    const cv::Mat d2tr = squared_distances(ftr.jets, ftr.jets), d2te = squared_distances(fte.jets, ftr.jets);
    const bool literal = run.set == GaborFrequencies::paper_literal, clamp = run.high == HighFrequencyPolicy::clamp;
    const bool extra = literal || clamp;
    for (const int views : extra ? std::vector<int>{208} : std::vector<int>{208, 104, 52, 26}) {
      const Cell cell = run_cell(train, test, ftr, fte, d2tr, d2te, nodes, views, true, 0, 0);
      if (!extra) table[{run.w, views}] = cell;
      char line[256];
      std::snprintf(line, sizeof line, "| %dx%d%s | %d | %.1f | %.1f | %.1f | %g | %g | %.1f | %.1f |\n", run.w,
                    run.h, literal ? " (k without pi)" : clamp ? " (k >= pi clamped)" : "", views, 100 * cell.svm,
                    100 * cell.nnc, 100 * cell.hist, cell.rho, cell.c, 100 * cell.cv_accuracy, cell.svm_seconds);
      md << line;
      std::printf("%s  (%.0f s)\n", line, seconds_since(t0));
      std::fflush(stdout);
    }
  }
  std::ofstream("jet_tables.md") << md.str();
  std::printf("\n%s", md.str().c_str());
  // What this set shows (docs/results.md): SVM above NNC at 160x120 with
  // 208 views and at least 85 %; accuracy falls from 160x120 to 40x30 and
  // from 208 to 26 views. The paper's 95 % and a histogram floor below the
  // jets are not reached here (reported, not asserted).
  const Cell& full = table[std::pair{160, 208}];
  EXPECT_GT(full.svm, full.nnc);
  EXPECT_GE(full.svm, 0.85);
  const auto svm_at = [&](int w, int views) { return table[std::pair{w, views}].svm; };
  EXPECT_GT(full.svm, (svm_at(40, 208)));
  for (const int w : {160, 80, 40}) EXPECT_GT((svm_at(w, 208)), (svm_at(w, 26))) << w;
}

namespace {

/// numpy.random.RandomState(seed).permutation(n) (the legacy Mersenne
/// Twister seeded by init_genrand, Fisher-Yates from the end with
/// rejection-sampled masked draws), reimplemented.
std::vector<int> numpy_permutation(int n, std::uint32_t seed) {
  std::mt19937 mt(seed);
  std::vector<int> a(static_cast<std::size_t>(n));
  std::iota(a.begin(), a.end(), 0);
  for (int i = n - 1; i >= 1; --i) {
    std::uint32_t mask = static_cast<std::uint32_t>(i);
    for (const int sh : {1, 2, 4, 8, 16}) mask |= mask >> sh;
    std::uint32_t v = 0;
    do v = static_cast<std::uint32_t>(mt()) & mask;
    while (v > static_cast<std::uint32_t>(i));
    std::swap(a[static_cast<std::size_t>(i)], a[v]);
  }
  return a;
}

/// digits.py's deskew of a 20x20 digit.
cv::Mat deskew(const cv::Mat& img) {
  const cv::Moments m = cv::moments(img);
  if (std::abs(m.mu02) < 1e-2) return img.clone();
  const double skew = m.mu11 / m.mu02;
  const cv::Matx23d M(1, skew, -0.5 * 20 * skew, 0, 1, 0);
  cv::Mat out;
  cv::warpAffine(img, out, cv::Mat(M), cv::Size(20, 20), cv::WARP_INVERSE_MAP | cv::INTER_LINEAR);
  return out;
}

}  // namespace

// OpenCV's digits.png (opencv-doc: 5000 handwritten digits, 20x20, 500 a
// class), split as OpenCV's digits.py sample (RandomState(321) permutation,
// first 90 % training, the rest test), deskewed as the sample does, then
// upsampled x3 (bilinear) to 60x60 and centred on an 80x60 window (10 black
// columns each side): jets at 80x60 (104 points x 32 kernels).
TEST(JetDigits, OpenCvDigitsSplit) {
  const std::string path = "/usr/share/doc/opencv-doc/examples/data/digits.png";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "opencv-doc is not installed (" << path << ")";
  const std::vector<int> perm = numpy_permutation(5000, 321);
  // numpy 1.24.2 (Debian python3-numpy) prints for RandomState(321).permutation(5000):
  // [2041, 2607, 4675, 4629, ..., 2847, 4220]
  EXPECT_EQ((std::vector<int>{perm[0], perm[1], perm[2], perm[3], perm[4998], perm[4999]}),
            (std::vector<int>{2041, 2607, 4675, 4629, 2847, 4220}));
  const cv::Mat sheet = cv::imread(path, cv::IMREAD_GRAYSCALE);
  ASSERT_EQ(sheet.cols, 2000);
  ASSERT_EQ(sheet.rows, 1000);
  JetOptions o = JetOptions::for_window(80, 60);
  const JetRecognizer r(o, JetClassifierKind::nnc);
  cv::Mat feats, hists;
  std::vector<int> labels;
  for (const int idx : perm) {
    const int row = idx / 100, col = idx % 100;
    const cv::Mat digit = deskew(sheet(cv::Rect(col * 20, row * 20, 20, 20)));
    cv::Mat up, win;
    cv::resize(digit, up, cv::Size(60, 60), 0, 0, cv::INTER_LINEAR);
    cv::copyMakeBorder(up, win, 0, 0, 10, 10, cv::BORDER_CONSTANT, cv::Scalar(0));
    feats.push_back(r.features(win));
    hists.push_back(grey_histogram(win, 32));
    labels.push_back(row / 5);
  }
  const int n_train = 4500;
  std::vector<int> tr(n_train), te(5000 - n_train);
  std::iota(tr.begin(), tr.end(), 0);
  std::iota(te.begin(), te.end(), n_train);
  const cv::Mat ftr = rows(feats, tr), fte = rows(feats, te);
  const std::vector<int> ltr = pick(labels, tr), lte = pick(labels, te);
  const int nodes = static_cast<int>(r.layout().points.size());
  const cv::Mat d2tr = squared_distances(ftr, ftr), d2te = squared_distances(fte, ftr);
  const CrossValidation cvr = cross_validate_svm(d2tr, ltr, nodes, 4, {1, 2, 4, 8}, {1, 10});
  const double svm = accuracy(svm_predict_precomputed(d2tr, ltr, d2te, nodes, cvr.best.rho, cvr.best.c), lte);
  const double nnc = accuracy(nearest_neighbour(d2te, ltr), lte);
  const double hist = accuracy(nearest_neighbour(l1_distances(rows(hists, te), rows(hists, tr)), ltr), lte);
  std::printf("digits (4500 train / 500 test): SVM %.1f %% (error %.1f %%, rho %g, C %g, CV %.1f %%)  NNC %.1f %%  "
              "histogram %.1f %%\n",
              100 * svm, 100 * (1 - svm), cvr.best.rho, cvr.best.c, 100 * cvr.best.accuracy, 100 * nnc, 100 * hist);
  EXPECT_GE(svm, 0.95);
  EXPECT_GT(svm, hist + 0.2);
}
