#pragma once
/// @file
/// Training and evaluation on precomputed distances (docs/recognition.md,
/// "Classifiers"): squared distances between node-normalised jet vectors
/// (one matrix product), the jet-kernel SVM trained on the precomputed
/// kernel K_G = exp(−ρ/(2M) d²) (Eq. 11 in its RBF form), blocked
/// cross-validation of ρ and C, the nearest-neighbour classifier with the
/// summed similarity (Eq. 9 summed over the nodes) and the grey-histogram
/// nearest neighbour (the floor).
///
/// The SVM is cv::ml::SVM (C-SVC, OpenCV's port of libsvm): its multi-class
/// decision is one-against-one voting over the N(N−1)/2 pairwise machines,
/// not the arg max over N per-class sums of Eq. 10 (docs/recognition.md).

#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace horopter::recognition {

/// d²(i, j) = |a_i − b_j|² of the rows of `a` and `b` (CV_32F, one width),
/// as CV_64F (rows(a) × rows(b)), by one float matrix product
/// (|a|² + |b|² − 2 a·b, clamped at 0).
[[nodiscard]] cv::Mat squared_distances(const cv::Mat& a, const cv::Mat& b);

/// Fold of each training view for blocked cross-validation: the views of
/// each class, in their order (consecutive frames), cut into `folds`
/// contiguous blocks of near-equal size; fold f holds block f of every class.
/// InvalidArgument for folds < 2 or a class with fewer views than folds.
[[nodiscard]] std::vector<int> blocked_folds(const std::vector<int>& labels, int folds);

/// The jet-kernel SVM on precomputed distances: trains on the training
/// views (d2_train: train × train) with K = exp(−ρ/(2·nodes) d²) and C,
/// predicts the views whose distances to the training views are the rows of
/// d2_test (test × train).
[[nodiscard]] std::vector<int> svm_predict_precomputed(const cv::Mat& d2_train, const std::vector<int>& labels,
                                                       const cv::Mat& d2_test, int nodes, double rho, double c);

/// One cell of a cross-validation grid.
struct CrossValidationCell {
  double rho = 0;
  double c = 0;
  double accuracy = 0;  ///< over every held-out view of every fold
};

/// The outcome of the cross-validation: the best cell (highest accuracy;
/// ties to the smaller ρ, then the smaller C) and every cell.
struct CrossValidation {
  CrossValidationCell best;
  std::vector<CrossValidationCell> cells;
};

/// Blocked cross-validation (blocked_folds) of ρ and C on the training
/// views only (d2_train: train × train).
[[nodiscard]] CrossValidation cross_validate_svm(const cv::Mat& d2_train, const std::vector<int>& labels, int nodes,
                                                 int folds, const std::vector<double>& rhos,
                                                 const std::vector<double>& cs);

/// The nearest-neighbour classifier: the label of the training view nearest
/// to each test view (smallest entry of its row of `distances`, test ×
/// train; the first on ties). On node-normalised jets the smallest d² is the
/// largest summed similarity Σ_x S(a_x, b_x) = M − d²/2.
[[nodiscard]] std::vector<int> nearest_neighbour(const cv::Mat& distances, const std::vector<int>& train_labels);

/// The grey-level histogram (`bins` bins over 0..255, the pixels inside the
/// window's inscribed ellipse, normalised to sum 1) as a 1 × bins CV_32F row.
/// InvalidArgument for an empty window, bins outside [2, 256] or a type
/// other than 8-bit grey/BGR.
[[nodiscard]] cv::Mat grey_histogram(const cv::Mat& window, int bins);

/// L1 distances between the rows of `a` and `b` (CV_32F), CV_64F.
[[nodiscard]] cv::Mat l1_distances(const cv::Mat& a, const cv::Mat& b);

/// The share of equal entries; InvalidArgument for sizes that differ or none.
[[nodiscard]] double accuracy(const std::vector<int>& predicted, const std::vector<int>& truth);

}  // namespace horopter::recognition
