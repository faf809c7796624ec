// horopter recognize: view-based object recognition by Gabor jets (the second
// paper's Secs. 3-5; docs/recognition.md, "The horopter recognize program").
//
//   horopter recognize train --data DIR --model OUT.yml.gz [--classifier svm|nnc]
//       [--width 160 --height 120] [--frequencies wiskott|paper_literal] [--high-frequency drop|clamp]
//       [--rho 4 --c 10 | --cross-validate [--folds 4]] [--test DIR]
//   horopter recognize test --model MODEL --data DIR [--predictions OUT.csv]
//
// DIR holds one sub-folder per class (its name is the class name) of object
// windows (PNG/JPEG/PGM, any size: resized to the model's window with
// cv::INTER_AREA). The images of a class are taken in name order, which is
// taken to be time order: --cross-validate chooses rho and C on the training
// views by blocked folds (contiguous runs of each class). Every input is read
// and checked before anything is written; the model and the predictions are
// written atomically. Progress goes to stderr, the confusion matrix (rows:
// true class, columns: predicted) and the accuracy to stdout.
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "image_files.hpp"
#include "horopter/detail/atomic_file.hpp"
#include "horopter/detail/program_main.hpp"
#include "horopter/error.hpp"
#include "horopter/recognition/jet_classifier.hpp"
#include "horopter/recognition/jet_evaluation.hpp"
#include "programs.hpp"

namespace fs = std::filesystem;
using namespace horopter;
using namespace horopter::recognition;

namespace {

struct ImageSet {
  std::vector<std::string> classes;
  std::vector<fs::path> files;
  std::vector<int> labels;
};

/// The class folders of `dir` (sorted) and their images (name order).
ImageSet scan(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw IoError("horopter recognize: not a folder", dir.string());
  ImageSet s;
  std::vector<fs::path> sub;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_directory()) sub.push_back(e.path());
  std::sort(sub.begin(), sub.end());
  for (const fs::path& d : sub) {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(d))
      if (horopter::cli::is_image_file(e)) files.push_back(e.path());
    if (files.empty()) continue;
    std::sort(files.begin(), files.end());
    s.classes.push_back(d.filename().string());
    for (const fs::path& f : files) {
      s.files.push_back(f);
      s.labels.push_back(static_cast<int>(s.classes.size()) - 1);
    }
  }
  if (s.classes.empty()) throw IoError("horopter recognize: no class sub-folder with PNG/JPEG/PGM images", dir.string());
  return s;
}

/// The node-normalised jets of every image (rows), with progress on stderr.
cv::Mat features_of(const ImageSet& s, const JetRecognizer& r, const char* what) {
  cv::Mat out;
  const auto t0 = std::chrono::steady_clock::now();
  const cv::Size size(r.layout().options.width, r.layout().options.height);
  for (std::size_t i = 0; i < s.files.size(); ++i) {
    const cv::Mat img = cv::imread(s.files[i].string(), cv::IMREAD_COLOR);
    if (img.empty()) throw IoError("horopter recognize: cannot read the image", s.files[i].string());
    cv::Mat win;
    if (img.size() == size)
      win = img;
    else
      cv::resize(img, win, size, 0, 0, cv::INTER_AREA);
    out.push_back(r.features(win));
    if ((i + 1) % 200 == 0 || i + 1 == s.files.size())
      std::cerr << what << ": " << i + 1 << " / " << s.files.size() << " images ("
                << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s)\n";
  }
  return out;
}

/// The labels of `test` in the model's classes; IoError for an unknown class.
std::vector<int> labels_in(const ImageSet& test, const std::vector<std::string>& classes, const fs::path& dir) {
  std::vector<int> map;
  for (const std::string& c : test.classes) {
    const auto it = std::find(classes.begin(), classes.end(), c);
    if (it == classes.end()) throw IoError("horopter recognize: a class folder the model does not know", dir.string(), c);
    map.push_back(static_cast<int>(it - classes.begin()));
  }
  std::vector<int> out;
  for (const int l : test.labels) out.push_back(map[static_cast<std::size_t>(l)]);
  return out;
}

/// Prints the confusion matrix and the accuracy; returns the predictions.
std::vector<int> evaluate(const JetRecognizer& r, const ImageSet& test, const cv::Mat& features,
                          const std::vector<int>& truth) {
  const std::size_t n = r.class_names().size();
  std::vector<int> pred;
  std::vector<std::vector<int>> confusion(n, std::vector<int>(n, 0));
  for (int i = 0; i < features.rows; ++i) {
    pred.push_back(r.predict_features(features.row(i)));
    ++confusion[static_cast<std::size_t>(truth[static_cast<std::size_t>(i)])][static_cast<std::size_t>(pred.back())];
  }
  std::size_t width = 6;
  for (const std::string& c : r.class_names()) width = std::max(width, c.size() + 1);
  std::cout << "confusion matrix (rows: true class, columns: predicted)\n" << std::setw(static_cast<int>(width)) << "";
  for (std::size_t j = 0; j < n; ++j) std::cout << std::setw(6) << j;
  std::cout << '\n';
  for (std::size_t i = 0; i < n; ++i) {
    std::cout << std::left << std::setw(static_cast<int>(width)) << r.class_names()[i] << std::right;
    for (std::size_t j = 0; j < n; ++j) std::cout << std::setw(6) << confusion[i][j];
    std::cout << "   (" << i << ")\n";
  }
  const double acc = accuracy(pred, truth);
  std::cout << "accuracy: " << std::fixed << std::setprecision(2) << 100 * acc << " % (" << test.files.size()
            << " images)\n";
  return pred;
}

void check_writable(const fs::path& out) {
  const fs::path parent = out.parent_path().empty() ? fs::path(".") : out.parent_path();
  if (!fs::is_directory(parent)) throw IoError("horopter recognize: the output's folder does not exist", out.string());
  if (fs::is_directory(out)) throw IoError("horopter recognize: the output is a folder", out.string());
}

}  // namespace

int horopter::programs::recognize(int argc, char** argv) {
  CLI::App app{"object recognition by Gabor jets: jet-kernel SVM or nearest neighbour (folders of object windows)"};
  app.require_subcommand(1, 1);
  auto* tr = app.add_subcommand("train", "Train a model on DIR (one sub-folder per class)");
  fs::path data, model_path, test_dir, predictions;
  std::string classifier = "svm", frequencies = "wiskott", high = "drop";
  JetOptions opt;
  JetSvmParameters svm;
  bool cross = false;
  int folds = 4;
  tr->add_option("--data", data, "Training folder (one sub-folder per class)")->required();
  tr->add_option("--model", model_path, "Model file to write (.yml, .yml.gz)")->required();
  tr->add_option("--classifier", classifier, "svm or nnc")->check(CLI::IsMember({"svm", "nnc"}))->capture_default_str();
  tr->add_option("--width", opt.width, "Window width")->capture_default_str();
  tr->add_option("--height", opt.height, "Window height")->capture_default_str();
  tr->add_option("--frequencies", frequencies, "wiskott (k = 2^-(nu+2)/2 pi) or paper_literal (no pi)")
      ->check(CLI::IsMember({"wiskott", "paper_literal"}))
      ->capture_default_str();
  tr->add_option("--high-frequency", high, "drop or clamp kernels with k >= pi")
      ->check(CLI::IsMember({"drop", "clamp"}))
      ->capture_default_str();
  tr->add_option("--rho", svm.rho, "rho of the jet kernel (Eq. 11)")->capture_default_str();
  tr->add_option("--c", svm.c, "the SVM's C")->capture_default_str();
  tr->add_flag("--cross-validate", cross, "Choose rho and C by blocked cross-validation on the training views");
  tr->add_option("--folds", folds, "Folds of the cross-validation")->check(CLI::Range(2, 20))->capture_default_str();
  tr->add_option("--test", test_dir, "Test folder evaluated after training");
  auto* te = app.add_subcommand("test", "Test a model on DIR (one sub-folder per class)");
  te->add_option("--model", model_path, "Model file")->required();
  te->add_option("--data", data, "Test folder (one sub-folder per class)")->required();
  te->add_option("--predictions", predictions, "CSV of file,true,predicted to write");
  return horopter::detail::guarded_main<CLI::ParseError>(argv[0], app, [&]() -> int {
    app.parse(argc, argv);
    if (tr->parsed()) {
      opt.frequency_set = frequencies == "wiskott" ? GaborFrequencies::wiskott : GaborFrequencies::paper_literal;
      opt.high_frequency = high == "drop" ? HighFrequencyPolicy::drop : HighFrequencyPolicy::clamp;
      // every input first: the layout, the folders, every image; then the output's folder
      JetRecognizer probe(opt, JetClassifierKind::nnc, svm);
      const ImageSet train = scan(data);
      if (train.classes.size() < 2) throw IoError("horopter recognize: at least two class folders are needed", data.string());
      std::optional<ImageSet> test;
      if (!test_dir.empty()) test = scan(test_dir);
      check_writable(model_path);
      std::cerr << "training: " << train.files.size() << " images of " << train.classes.size() << " classes; layout "
                << probe.layout().points.size() << " points x " << probe.layout().kernels.size() << " kernels\n";
      const cv::Mat f = features_of(train, probe, "training features");
      if (cross && classifier == "svm") {
        const cv::Mat d2 = squared_distances(f, f);
        const CrossValidation cvr = cross_validate_svm(d2, train.labels, static_cast<int>(probe.layout().points.size()),
                                                       folds, {0.25, 0.5, 1, 2, 4, 8, 16, 32}, {1, 10, 100});
        std::cout << "cross-validation (" << folds << " blocked folds): rho C accuracy\n";
        for (const auto& c : cvr.cells) std::cout << "  " << c.rho << ' ' << c.c << ' ' << 100 * c.accuracy << " %\n";
        svm.rho = cvr.best.rho;
        svm.c = cvr.best.c;
        std::cout << "chosen: rho " << svm.rho << ", C " << svm.c << '\n';
      }
      JetRecognizer r(opt, classifier == "svm" ? JetClassifierKind::svm : JetClassifierKind::nnc, svm);
      const auto t0 = std::chrono::steady_clock::now();
      r.train(f, train.labels, train.classes);
      std::cerr << "trained in " << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()
                << " s\n";
      // the test set is read (and checked) before the model is written
      cv::Mat ft;
      std::vector<int> truth;
      if (test) {
        truth = labels_in(*test, r.class_names(), test_dir);
        ft = features_of(*test, r, "test features");
      }
      detail::write_atomically(model_path, [&](const fs::path& tmp) {
        r.save(tmp.string());
        return true;
      });
      std::cout << "wrote " << model_path.string() << '\n';
      if (test) (void)evaluate(r, *test, ft, truth);
      return 0;
    }
    // test
    const JetRecognizer r = JetRecognizer::load(model_path.string());
    const ImageSet test = scan(data);
    const std::vector<int> truth = labels_in(test, r.class_names(), data);
    if (!predictions.empty()) check_writable(predictions);
    const cv::Mat f = features_of(test, r, "test features");
    const std::vector<int> pred = evaluate(r, test, f, truth);
    if (!predictions.empty()) {
      detail::write_stream_atomically(predictions, [&](std::ostream& o) {
        o << "file,true,predicted\n";
        for (std::size_t i = 0; i < pred.size(); ++i)
          o << test.files[i].string() << ',' << r.class_names()[static_cast<std::size_t>(truth[i])] << ','
            << r.class_names()[static_cast<std::size_t>(pred[i])] << '\n';
      });
      std::cout << "wrote " << predictions.string() << '\n';
    }
    return 0;
  });
}
