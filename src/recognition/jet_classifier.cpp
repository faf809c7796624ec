#include "horopter/recognition/jet_classifier.hpp"

#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <set>

#include <opencv2/ml.hpp>

#include "horopter/detail/storage_text.hpp"
#include "horopter/error.hpp"
#include "horopter/recognition/jet_evaluation.hpp"
#include "horopter/recognition/jet_similarity.hpp"

namespace horopter::recognition {

namespace {

constexpr const char* kFormatName = "horopter-jet-model";

const char* kind_name(JetClassifierKind k) { return k == JetClassifierKind::svm ? "svm" : "nnc"; }

}  // namespace

JetRecognizer::JetRecognizer(const JetOptions& options, JetClassifierKind kind, const JetSvmParameters& svm)
    : extractor_(options), kind_(kind), svm_(svm) {
  if (!(svm.rho > 0) || !std::isfinite(svm.rho) || !(svm.c > 0) || !std::isfinite(svm.c))
    throw InvalidArgument("JetRecognizer: rho and C must be finite and > 0", {},
                          std::to_string(svm.rho) + ", " + std::to_string(svm.c));
}
JetRecognizer::~JetRecognizer() = default;
JetRecognizer::JetRecognizer(JetRecognizer&&) noexcept = default;
JetRecognizer& JetRecognizer::operator=(JetRecognizer&&) noexcept = default;

cv::Mat JetRecognizer::features(const cv::Mat& window) const {
  cv::Mat f = extractor_.jets(window);
  normalize_nodes(f, static_cast<int>(layout().kernels.size()));
  return f;
}

void JetRecognizer::train(const cv::Mat& features, const std::vector<int>& labels,
                          const std::vector<std::string>& class_names) {
  if (features.type() != CV_32F || features.cols != layout().dimension() || features.rows < 1 ||
      static_cast<std::size_t>(features.rows) != labels.size())
    throw InvalidArgument("JetRecognizer::train: features must be N x " + std::to_string(layout().dimension()) +
                              " CV_32F with one label a row",
                          {}, std::to_string(features.rows) + " x " + std::to_string(features.cols));
  if (class_names.size() < 2) throw InvalidArgument("JetRecognizer::train: at least two classes are needed");
  if (!cv::checkRange(features)) throw InvalidArgument("JetRecognizer::train: a non-finite feature");
  std::set<int> seen;
  for (const int l : labels) {
    if (l < 0 || static_cast<std::size_t>(l) >= class_names.size())
      throw InvalidArgument("JetRecognizer::train: a label outside 0..classes-1", {}, std::to_string(l));
    seen.insert(l);
  }
  if (seen.size() != class_names.size())
    throw InvalidArgument("JetRecognizer::train: a class has no training view", {},
                          std::to_string(seen.size()) + " of " + std::to_string(class_names.size()));
  if (kind_ == JetClassifierKind::svm) {
    cv::Ptr<cv::ml::SVM> svm = cv::ml::SVM::create();
    svm->setType(cv::ml::SVM::C_SVC);
    svm->setKernel(cv::ml::SVM::RBF);
    svm->setGamma(rbf_gamma(svm_.rho, static_cast<int>(layout().points.size())));
    svm->setC(svm_.c);
    svm->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS, 100000, 1e-6));
    cv::Mat lab(static_cast<int>(labels.size()), 1, CV_32S);
    for (std::size_t i = 0; i < labels.size(); ++i) lab.at<int>(static_cast<int>(i)) = labels[i];
    svm->train(cv::ml::TrainData::create(features, cv::ml::ROW_SAMPLE, lab));
    model_ = svm;
  } else {
    train_features_ = features.clone();
    train_labels_ = labels;
  }
  classes_ = class_names;
  trained_ = true;
}

int JetRecognizer::predict_features(const cv::Mat& row) const {
  if (!trained_) throw InvalidArgument("JetRecognizer::predict: the recognizer is not trained");
  if (row.type() != CV_32F || row.rows != 1 || row.cols != layout().dimension())
    throw InvalidArgument("JetRecognizer::predict: the feature row must be 1 x " +
                              std::to_string(layout().dimension()) + " CV_32F (the model's layout)",
                          {}, std::to_string(row.rows) + " x " + std::to_string(row.cols));
  if (kind_ == JetClassifierKind::svm) return static_cast<int>(std::lround(model_->predict(row)));
  return nearest_neighbour(squared_distances(row.isContinuous() ? row : row.clone(), train_features_), train_labels_)
      .front();
}

void JetRecognizer::save(const std::string& path) const {
  if (!trained_) throw InvalidArgument("JetRecognizer::save: the recognizer is not trained", path);
  cv::FileStorage fs;
  try {
    if (!fs.open(path, cv::FileStorage::WRITE | cv::FileStorage::BASE64))
      throw IoError("JetRecognizer::save: cannot open the file for writing", path);
    const JetOptions& o = layout().options;
    fs << "format" << kFormatName << "version" << kFormatVersion;
    fs << "layout" << "{" << "width" << o.width << "height" << o.height << "reference_width" << o.reference_width
       << "grid_step" << o.grid_step << "grid_offset_x" << o.grid_offset_x << "grid_offset_y" << o.grid_offset_y
       << "frequencies" << o.frequencies << "orientations" << o.orientations << "sigma" << o.sigma << "frequency_set"
       << (o.frequency_set == GaborFrequencies::wiskott ? "wiskott" : "paper_literal") << "high_frequency"
       << (o.high_frequency == HighFrequencyPolicy::drop ? "drop" : "clamp") << "description" << layout().description()
       << "}";
    fs << "classes" << classes_;
    fs << "classifier" << kind_name(kind_) << "rho" << svm_.rho << "c" << svm_.c;
    if (kind_ == JetClassifierKind::svm) {
      fs << "svm" << "{";
      model_->write(fs);
      fs << "}";
    } else {
      fs << "train_features" << train_features_ << "train_labels" << train_labels_;
    }
    fs.release();
  } catch (const cv::Exception& e) {
    throw IoError("JetRecognizer::save: writing failed: " + std::string(e.what()), path);
  }
}

namespace {

/// An integer key of the model file: an int node, or a real that is an
/// integer within int range (a cast of 1e300 to int is undefined behaviour).
int integer_of(const cv::FileNode& n, const char* key, const std::string& path) {
  if (n.isInt()) return static_cast<int>(n);
  const double v = n.isReal() ? static_cast<double>(n) : std::numeric_limits<double>::quiet_NaN();
  if (!(std::floor(v) == v && v >= std::numeric_limits<int>::min() && v <= std::numeric_limits<int>::max()))
    throw IoError("JetRecognizer::load: an integer key is not an integer in range", path, key);
  return static_cast<int>(v);
}

}  // namespace

JetRecognizer JetRecognizer::load(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw IoError("JetRecognizer::load: no such file", path);
  // YAML / XML are text: a NUL byte crashes OpenCV 4.6's parser (docs/fuzzing.md).
  // A .gz model is decompressed by OpenCV itself and not checked here.
  if (std::filesystem::path(path).extension() != ".gz") horopter::detail::check_storage_text(path, "JetRecognizer::load");
  cv::FileStorage fs;
  try {
    if (!fs.open(path, cv::FileStorage::READ)) throw IoError("JetRecognizer::load: cannot read the file", path);
  } catch (const cv::Exception& e) {
    throw IoError("JetRecognizer::load: not a model file (" + std::string(e.what()) + ")", path);
  }
  try {
    if (static_cast<std::string>(fs["format"]) != kFormatName)
      throw IoError("JetRecognizer::load: not a jet model file (format key missing or other)", path,
                    static_cast<std::string>(fs["format"]));
    if (fs["version"].empty() || static_cast<int>(fs["version"]) != kFormatVersion)
      throw IoError("JetRecognizer::load: unsupported model version (this code reads version " +
                        std::to_string(kFormatVersion) + ")",
                    path, fs["version"].empty() ? "none" : std::to_string(static_cast<int>(fs["version"])));
    const cv::FileNode l = fs["layout"];
    if (!l.isMap()) throw IoError("JetRecognizer::load: the layout is missing", path);
    auto need = [&](const cv::FileNode& n, const char* key) {
      if (n[key].empty()) throw IoError(std::string("JetRecognizer::load: layout key missing"), path, key);
      return n[key];
    };
    auto need_int = [&](const char* key) { return integer_of(need(l, key), key, path); };
    JetOptions o;
    o.width = need_int("width");
    o.height = need_int("height");
    o.reference_width = need_int("reference_width");
    o.grid_step = need_int("grid_step");
    o.grid_offset_x = need_int("grid_offset_x");
    o.grid_offset_y = need_int("grid_offset_y");
    o.frequencies = need_int("frequencies");
    o.orientations = need_int("orientations");
    if (!need(l, "sigma").isReal() && !need(l, "sigma").isInt())
      throw IoError("JetRecognizer::load: sigma is not a number", path);
    o.sigma = static_cast<double>(need(l, "sigma"));
    const std::string set = static_cast<std::string>(need(l, "frequency_set"));
    const std::string high = static_cast<std::string>(need(l, "high_frequency"));
    if (set != "wiskott" && set != "paper_literal") throw IoError("JetRecognizer::load: unknown frequency_set", path, set);
    if (high != "drop" && high != "clamp") throw IoError("JetRecognizer::load: unknown high_frequency", path, high);
    o.frequency_set = set == "wiskott" ? GaborFrequencies::wiskott : GaborFrequencies::paper_literal;
    o.high_frequency = high == "drop" ? HighFrequencyPolicy::drop : HighFrequencyPolicy::clamp;
    const std::string kind = static_cast<std::string>(fs["classifier"]);
    if (kind != "svm" && kind != "nnc") throw IoError("JetRecognizer::load: unknown classifier", path, kind);
    JetSvmParameters p;
    p.rho = static_cast<double>(fs["rho"]);
    p.c = static_cast<double>(fs["c"]);
    // The stored options go through the same checks as a user's: a file
    // whose options no recognizer can have is malformed.
    std::optional<JetRecognizer> made;
    try {
      made.emplace(o, kind == "svm" ? JetClassifierKind::svm : JetClassifierKind::nnc, p);
    } catch (const InvalidArgument& e) {
      throw IoError("JetRecognizer::load: the stored options are malformed: " + e.message(), path, e.value());
    }
    JetRecognizer& r = *made;
    if (static_cast<std::string>(need(l, "description")) != r.layout().description())
      throw InvalidArgument("JetRecognizer::load: the stored layout differs from the one this code derives from its "
                            "options (stored: " +
                                static_cast<std::string>(l["description"]) + "; derived: " + r.layout().description() +
                                ")",
                            path);
    fs["classes"] >> r.classes_;
    if (r.classes_.size() < 2) throw IoError("JetRecognizer::load: fewer than two classes", path);
    if (r.kind_ == JetClassifierKind::svm) {
      if (!fs["svm"].isMap()) throw IoError("JetRecognizer::load: the svm is missing", path);
      r.model_ = cv::ml::SVM::create();
      r.model_->read(fs["svm"]);
      if (!r.model_->isTrained() || r.model_->getVarCount() != r.layout().dimension())
        throw IoError("JetRecognizer::load: the svm is malformed or of another dimension", path,
                      std::to_string(r.model_->getVarCount()));
    } else {
      fs["train_features"] >> r.train_features_;
      fs["train_labels"] >> r.train_labels_;
      if (r.train_features_.type() != CV_32F || r.train_features_.cols != r.layout().dimension() ||
          static_cast<std::size_t>(r.train_features_.rows) != r.train_labels_.size() || r.train_labels_.empty())
        throw IoError("JetRecognizer::load: the training views are malformed", path);
      for (const int lab : r.train_labels_)
        if (lab < 0 || static_cast<std::size_t>(lab) >= r.classes_.size())
          throw IoError("JetRecognizer::load: a training label outside the classes", path, std::to_string(lab));
    }
    r.trained_ = true;
    return std::move(*made);
  } catch (const cv::Exception& e) {
    throw IoError("JetRecognizer::load: malformed model file (" + std::string(e.what()) + ")", path);
  }
}

JetRecognizer JetRecognizer::load(const std::string& path, const JetLayout& expected) {
  JetRecognizer r = load(path);
  if (r.layout().description() != expected.description())
    throw InvalidArgument("JetRecognizer::load: the model's feature layout differs from the expected one (model: " +
                              r.layout().description() + "; expected: " + expected.description() + ")",
                          path);
  return r;
}

}  // namespace horopter::recognition
