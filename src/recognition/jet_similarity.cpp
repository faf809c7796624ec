#include "horopter/recognition/jet_similarity.hpp"

#include <cmath>
#include <string>

#include "horopter/error.hpp"

namespace horopter::recognition {

double jet_similarity(const float* a, const float* b, int n) {
  if (n < 1) throw InvalidArgument("jet_similarity: n must be >= 1", {}, std::to_string(n));
  double ab = 0, aa = 0, bb = 0;
  for (int i = 0; i < n; ++i) {
    ab += static_cast<double>(a[i]) * b[i];
    aa += static_cast<double>(a[i]) * a[i];
    bb += static_cast<double>(b[i]) * b[i];
  }
  if (aa == 0 || bb == 0) return 0;
  return ab / std::sqrt(aa * bb);
}

double jet_kernel(const cv::Mat& a, const cv::Mat& b, int kernels, double rho) {
  if (a.type() != CV_32F || b.type() != CV_32F || a.rows != 1 || b.rows != 1 || a.cols != b.cols)
    throw InvalidArgument("jet_kernel: the rows must be 1 x n CV_32F of one size", {},
                          std::to_string(a.cols) + " vs " + std::to_string(b.cols));
  if (kernels < 1 || a.cols % kernels != 0)
    throw InvalidArgument("jet_kernel: the row size must be a multiple of the kernel count", {},
                          std::to_string(kernels));
  if (!std::isfinite(rho) || rho < 0) throw InvalidArgument("jet_kernel: rho must be finite and >= 0", {}, std::to_string(rho));
  const int m = a.cols / kernels;
  double sum = 0;
  for (int x = 0; x < m; ++x) sum += 1 - jet_similarity(a.ptr<float>() + x * kernels, b.ptr<float>() + x * kernels, kernels);
  return std::exp(-rho / m * sum);
}

namespace {

template <class T>
void normalize_rows(cv::Mat& features, int kernels) {
  const T uniform = static_cast<T>(1 / std::sqrt(static_cast<double>(kernels)));
  for (int r = 0; r < features.rows; ++r) {
    T* row = features.ptr<T>(r);
    for (int x = 0; x < features.cols; x += kernels) {
      double nn = 0;
      for (int k = 0; k < kernels; ++k) nn += static_cast<double>(row[x + k]) * row[x + k];
      if (!std::isfinite(nn)) throw InvalidArgument("normalize_nodes: a non-finite coefficient", {}, std::to_string(r));
      const double s = nn > 0 ? 1 / std::sqrt(nn) : 0;
      for (int k = 0; k < kernels; ++k) row[x + k] = nn > 0 ? static_cast<T>(row[x + k] * s) : uniform;
    }
  }
}

template <class T>
double squared_distance(const cv::Mat& a, const cv::Mat& b) {
  const T* p = a.ptr<T>();
  const T* q = b.ptr<T>();
  double d = 0;
  for (std::size_t i = 0; i < a.total(); ++i)
    d += (static_cast<double>(p[i]) - q[i]) * (static_cast<double>(p[i]) - q[i]);
  return d;
}

}  // namespace

void normalize_nodes(cv::Mat& features, int kernels) {
  if ((features.type() != CV_32F && features.type() != CV_64F) || !features.isContinuous() || kernels < 1 ||
      features.cols % kernels != 0)
    throw InvalidArgument("normalize_nodes: features must be continuous CV_32F/CV_64F with a multiple of kernels columns",
                          {}, std::to_string(features.cols) + " / " + std::to_string(kernels));
  if (features.type() == CV_32F)
    normalize_rows<float>(features, kernels);
  else
    normalize_rows<double>(features, kernels);
}

double rbf_gamma(double rho, int nodes) {
  if (nodes < 1) throw InvalidArgument("rbf_gamma: nodes must be >= 1", {}, std::to_string(nodes));
  return rho / (2.0 * nodes);
}

double rbf_kernel(const cv::Mat& a, const cv::Mat& b, double gamma) {
  if (a.type() != b.type() || (a.type() != CV_32F && a.type() != CV_64F) || a.total() != b.total() ||
      !a.isContinuous() || !b.isContinuous())
    throw InvalidArgument("rbf_kernel: the rows must be continuous CV_32F or CV_64F of one type and size");
  return std::exp(-gamma * (a.type() == CV_32F ? squared_distance<float>(a, b) : squared_distance<double>(a, b)));
}

}  // namespace horopter::recognition
