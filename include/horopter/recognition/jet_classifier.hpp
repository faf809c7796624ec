#pragma once
/// @file
/// The jet recognizer (docs/recognition.md, "Jet recognizer and model
/// files"): Gabor jets of a normalised window (gabor_jets.hpp), each node's
/// magnitudes scaled to unit length, classified by the jet-kernel SVM
/// (cv::ml::SVM, C-SVC with the RBF kernel exp(−γ|A − B|²), γ = ρ/(2M):
/// K_G of Eq. 11) or by the nearest-neighbour classifier with the summed
/// similarity of Eq. 9. Saved to and loaded from a model file that carries
/// a format version and the feature layout.

#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "horopter/recognition/gabor_jets.hpp"

namespace cv::ml {
class SVM;
}

namespace horopter::recognition {

/// Which classifier a JetRecognizer uses.
enum class JetClassifierKind {
  svm,  ///< the jet-kernel SVM
  nnc,  ///< nearest neighbour, summed similarity (Eq. 9); keeps every training view
};

/// Parameters of the jet-kernel SVM.
struct JetSvmParameters {
  double rho = 4;  ///< ρ of Eq. 11
  double c = 10;   ///< the soft-margin constant C
};

class JetRecognizer {
 public:
  /// The model file's format version (docs/recognition.md).
  static constexpr int kFormatVersion = 1;

  JetRecognizer(const JetOptions& options, JetClassifierKind kind, const JetSvmParameters& svm = {});
  ~JetRecognizer();
  JetRecognizer(JetRecognizer&&) noexcept;
  JetRecognizer& operator=(JetRecognizer&&) noexcept;

  [[nodiscard]] const JetLayout& layout() const noexcept { return extractor_.layout(); }
  [[nodiscard]] const GaborJetExtractor& extractor() const noexcept { return extractor_; }
  [[nodiscard]] JetClassifierKind kind() const noexcept { return kind_; }
  [[nodiscard]] const JetSvmParameters& svm_parameters() const noexcept { return svm_; }
  [[nodiscard]] const std::vector<std::string>& class_names() const noexcept { return classes_; }
  [[nodiscard]] bool trained() const noexcept { return trained_; }

  /// The node-normalised jets of a window (1 × dimension, CV_32F).
  [[nodiscard]] cv::Mat features(const cv::Mat& window) const;

  /// Trains on node-normalised feature rows (N × dimension, CV_32F), labels
  /// in 0..classes−1, one name per class. InvalidArgument for sizes that
  /// differ, a label out of range, a class without views, non-finite features.
  void train(const cv::Mat& features, const std::vector<int>& labels, const std::vector<std::string>& class_names);

  /// The class of one feature row / one window. InvalidArgument when not
  /// trained or for a row of another dimension.
  [[nodiscard]] int predict_features(const cv::Mat& row) const;
  [[nodiscard]] int predict(const cv::Mat& window) const { return predict_features(features(window)); }

  /// Writes the model (cv::FileStorage, YAML; ".gz" compresses): format
  /// name and version, the layout's options and description, the classes,
  /// the classifier. IoError when the file cannot be written.
  void save(const std::string& path) const;
  /// Reads a model; IoError for a missing, unreadable or malformed file
  /// (a NUL byte in a .yml, integer keys that are not integers in range,
  /// stored options no recognizer can have) or another format version;
  /// InvalidArgument when the stored layout does not match the one this code
  /// derives from the stored options.
  [[nodiscard]] static JetRecognizer load(const std::string& path);
  /// As load(path), and InvalidArgument when the model's layout differs
  /// from `expected` (features of another resolution, grid or kernel set).
  [[nodiscard]] static JetRecognizer load(const std::string& path, const JetLayout& expected);

 private:
  GaborJetExtractor extractor_;
  JetClassifierKind kind_;
  JetSvmParameters svm_;
  std::vector<std::string> classes_;
  bool trained_ = false;
  cv::Ptr<cv::ml::SVM> model_;
  cv::Mat train_features_;      ///< nnc: the training views
  std::vector<int> train_labels_;
};

}  // namespace horopter::recognition
