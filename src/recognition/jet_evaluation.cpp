#include "horopter/recognition/jet_evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include <Eigen/Core>
#include <opencv2/imgproc.hpp>
#include <opencv2/ml.hpp>

#include "horopter/error.hpp"

namespace horopter::recognition {

namespace {

using RowMatrixF = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

void check_features(const cv::Mat& m, const char* who) {
  if (m.empty() || m.type() != CV_32F || !m.isContinuous())
    throw InvalidArgument(std::string(who) + ": features must be a non-empty continuous CV_32F matrix");
}

/// The precomputed kernel for cv::ml::SVM: a sample is one number, its
/// index; index i >= 0 is training view i, index -1-t is test view t.
class PrecomputedKernel : public cv::ml::SVM::Kernel {
 public:
  PrecomputedKernel(const cv::Mat& k_train, const cv::Mat& k_test) : train_(k_train), test_(k_test) {}
  int getType() const override { return cv::ml::SVM::CUSTOM; }
  void calc(int vcount, int n, const float* vecs, const float* another, float* results) override {
    const int b = static_cast<int>(another[0]);
    for (int v = 0; v < vcount; ++v) {
      const int a = static_cast<int>(vecs[v * n]);
      results[v] = b >= 0 ? train_.at<float>(a, b) : test_.at<float>(-1 - b, a);
    }
  }

 private:
  cv::Mat train_, test_;
};

cv::Mat kernel_of(const cv::Mat& d2, double gamma) {
  cv::Mat k;
  cv::Mat scaled = d2 * (-gamma);
  cv::exp(scaled, k);
  k.convertTo(k, CV_32F);
  return k;
}

}  // namespace

cv::Mat squared_distances(const cv::Mat& a, const cv::Mat& b) {
  check_features(a, "squared_distances");
  check_features(b, "squared_distances");
  if (a.cols != b.cols)
    throw InvalidArgument("squared_distances: the rows differ in width", {},
                          std::to_string(a.cols) + " vs " + std::to_string(b.cols));
  const Eigen::Map<const RowMatrixF> ea(a.ptr<float>(), a.rows, a.cols), eb(b.ptr<float>(), b.rows, b.cols);
  const RowMatrixF dot = ea * eb.transpose();
  const Eigen::VectorXd na = ea.cast<double>().rowwise().squaredNorm(), nb = eb.cast<double>().rowwise().squaredNorm();
  cv::Mat d(a.rows, b.rows, CV_64F);
  for (int i = 0; i < a.rows; ++i)
    for (int j = 0; j < b.rows; ++j) d.at<double>(i, j) = std::max(0.0, na(i) + nb(j) - 2.0 * dot(i, j));
  return d;
}

std::vector<int> blocked_folds(const std::vector<int>& labels, int folds) {
  if (folds < 2) throw InvalidArgument("blocked_folds: folds must be >= 2", {}, std::to_string(folds));
  std::map<int, std::vector<std::size_t>> by_class;
  for (std::size_t i = 0; i < labels.size(); ++i) by_class[labels[i]].push_back(i);
  std::vector<int> fold(labels.size(), 0);
  for (const auto& [label, idx] : by_class) {
    const std::size_t n = idx.size();
    if (n < static_cast<std::size_t>(folds))
      throw InvalidArgument("blocked_folds: a class has fewer views than folds", {},
                            "class " + std::to_string(label) + ": " + std::to_string(n));
    for (std::size_t r = 0; r < n; ++r) fold[idx[r]] = static_cast<int>(r * static_cast<std::size_t>(folds) / n);
  }
  return fold;
}

std::vector<int> svm_predict_precomputed(const cv::Mat& d2_train, const std::vector<int>& labels,
                                         const cv::Mat& d2_test, int nodes, double rho, double c) {
  const int n = d2_train.rows;
  if (d2_train.type() != CV_64F || d2_train.cols != n || static_cast<std::size_t>(n) != labels.size() ||
      d2_test.type() != CV_64F || (d2_test.rows > 0 && d2_test.cols != n))
    throw InvalidArgument("svm_predict_precomputed: distance matrices of another size or type than the labels");
  if (!(rho > 0) || !std::isfinite(rho) || !(c > 0) || !std::isfinite(c))
    throw InvalidArgument("svm_predict_precomputed: rho and C must be finite and > 0");
  const double gamma = rho / (2.0 * nodes);
  cv::Ptr<cv::ml::SVM> svm = cv::ml::SVM::create();
  svm->setType(cv::ml::SVM::C_SVC);
  svm->setC(c);
  svm->setCustomKernel(cv::makePtr<PrecomputedKernel>(kernel_of(d2_train, gamma), kernel_of(d2_test, gamma)));
  svm->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS, 100000, 1e-6));
  cv::Mat idx(n, 1, CV_32F), lab(n, 1, CV_32S);
  for (int i = 0; i < n; ++i) {
    idx.at<float>(i) = static_cast<float>(i);
    lab.at<int>(i) = labels[static_cast<std::size_t>(i)];
  }
  svm->train(cv::ml::TrainData::create(idx, cv::ml::ROW_SAMPLE, lab));
  std::vector<int> out(static_cast<std::size_t>(d2_test.rows));
  cv::Mat q(1, 1, CV_32F);
  for (int t = 0; t < d2_test.rows; ++t) {
    q.at<float>(0) = static_cast<float>(-1 - t);
    out[static_cast<std::size_t>(t)] = static_cast<int>(std::lround(svm->predict(q)));
  }
  return out;
}

CrossValidation cross_validate_svm(const cv::Mat& d2_train, const std::vector<int>& labels, int nodes, int folds,
                                   const std::vector<double>& rhos, const std::vector<double>& cs) {
  if (rhos.empty() || cs.empty()) throw InvalidArgument("cross_validate_svm: empty grid of rho or C");
  const std::vector<int> fold = blocked_folds(labels, folds);
  CrossValidation cv_out;
  for (const double rho : rhos)
    for (const double c : cs) {
      std::size_t right = 0, total = 0;
      for (int f = 0; f < folds; ++f) {
        std::vector<int> tr, te;
        for (std::size_t i = 0; i < labels.size(); ++i) (fold[i] == f ? te : tr).push_back(static_cast<int>(i));
        cv::Mat dtr(static_cast<int>(tr.size()), static_cast<int>(tr.size()), CV_64F);
        cv::Mat dte(static_cast<int>(te.size()), static_cast<int>(tr.size()), CV_64F);
        std::vector<int> ltr;
        for (std::size_t i = 0; i < tr.size(); ++i) {
          ltr.push_back(labels[static_cast<std::size_t>(tr[i])]);
          for (std::size_t j = 0; j < tr.size(); ++j)
            dtr.at<double>(static_cast<int>(i), static_cast<int>(j)) = d2_train.at<double>(tr[i], tr[j]);
        }
        for (std::size_t i = 0; i < te.size(); ++i)
          for (std::size_t j = 0; j < tr.size(); ++j)
            dte.at<double>(static_cast<int>(i), static_cast<int>(j)) = d2_train.at<double>(te[i], tr[j]);
        const std::vector<int> p = svm_predict_precomputed(dtr, ltr, dte, nodes, rho, c);
        for (std::size_t i = 0; i < te.size(); ++i) right += p[i] == labels[static_cast<std::size_t>(te[i])] ? 1 : 0;
        total += te.size();
      }
      const CrossValidationCell cell{rho, c, static_cast<double>(right) / static_cast<double>(total)};
      cv_out.cells.push_back(cell);
      if (cv_out.cells.size() == 1 || cell.accuracy > cv_out.best.accuracy) cv_out.best = cell;
    }
  return cv_out;
}

std::vector<int> nearest_neighbour(const cv::Mat& distances, const std::vector<int>& train_labels) {
  if (distances.type() != CV_64F || static_cast<std::size_t>(distances.cols) != train_labels.size() ||
      distances.cols == 0)
    throw InvalidArgument("nearest_neighbour: distances (CV_64F) must have one column per training label");
  std::vector<int> out(static_cast<std::size_t>(distances.rows));
  for (int t = 0; t < distances.rows; ++t) {
    const double* r = distances.ptr<double>(t);
    int best = 0;
    for (int j = 1; j < distances.cols; ++j)
      if (r[j] < r[best]) best = j;
    if (!std::isfinite(r[best])) throw InvalidArgument("nearest_neighbour: a non-finite distance", {}, std::to_string(t));
    out[static_cast<std::size_t>(t)] = train_labels[static_cast<std::size_t>(best)];
  }
  return out;
}

cv::Mat grey_histogram(const cv::Mat& window, int bins) {
  if (window.empty()) throw InvalidArgument("grey_histogram: empty window");
  if (bins < 2 || bins > 256) throw InvalidArgument("grey_histogram: bins must be in [2, 256]", {}, std::to_string(bins));
  cv::Mat grey;
  if (window.type() == CV_8UC3)
    cv::cvtColor(window, grey, cv::COLOR_BGR2GRAY);
  else if (window.type() == CV_8UC1)
    grey = window;
  else
    throw InvalidArgument("grey_histogram: the window must be 8-bit grey or BGR", {}, std::to_string(window.type()));
  cv::Mat h = cv::Mat::zeros(1, bins, CV_32F);
  const double cx = (grey.cols - 1) / 2.0, cy = (grey.rows - 1) / 2.0, a = grey.cols / 2.0, b = grey.rows / 2.0;
  int n = 0;
  for (int y = 0; y < grey.rows; ++y)
    for (int x = 0; x < grey.cols; ++x) {
      const double u = (x - cx) / a, v = (y - cy) / b;
      if (u * u + v * v > 1) continue;
      h.at<float>(0, grey.at<unsigned char>(y, x) * bins / 256) += 1;
      ++n;
    }
  if (n > 0) h /= n;
  return h;
}

cv::Mat l1_distances(const cv::Mat& a, const cv::Mat& b) {
  check_features(a, "l1_distances");
  check_features(b, "l1_distances");
  if (a.cols != b.cols) throw InvalidArgument("l1_distances: the rows differ in width");
  cv::Mat d(a.rows, b.rows, CV_64F);
  for (int i = 0; i < a.rows; ++i)
    for (int j = 0; j < b.rows; ++j) d.at<double>(i, j) = cv::norm(a.row(i), b.row(j), cv::NORM_L1);
  return d;
}

double accuracy(const std::vector<int>& predicted, const std::vector<int>& truth) {
  if (predicted.size() != truth.size() || truth.empty())
    throw InvalidArgument("accuracy: sizes differ or are zero", {},
                          std::to_string(predicted.size()) + " vs " + std::to_string(truth.size()));
  std::size_t right = 0;
  for (std::size_t i = 0; i < truth.size(); ++i) right += predicted[i] == truth[i] ? 1 : 0;
  return static_cast<double>(right) / static_cast<double>(truth.size());
}

}  // namespace horopter::recognition
