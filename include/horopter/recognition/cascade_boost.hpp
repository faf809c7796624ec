#pragma once
/// @file
/// Gentle AdaBoost with stumps over precomputed feature responses: the
/// booster of one cascade stage (Viola–Jones, as trained by OpenCV's
/// traincascade with -bt GAB -maxDepth 1).
///
/// Each round fits the stump f(x) = (x < t ? a : b) (Haar) or
/// f(x) = (code in S ? a : b) (LBP) that minimises the weighted squared
/// error sum_i w_i (y_i - f(x_i))^2 with labels y in {-1, +1}; its leaves are
/// the weighted label means a = S_L / W_L, b = S_R / W_R, and the best split
/// maximises S_L^2 / W_L + S_R^2 / W_R. The weights become w_i exp(-y_i f(x_i))
/// (then normalised). Samples in the lightest (1 - weight_trim_rate) share of
/// the weight are left out of the fit of that round (weight trimming). The
/// search over features runs on every core (cv::parallel_for_); its result
/// does not depend on the number of threads.

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "horopter/recognition/cascade_features.hpp"
#include "horopter/recognition/cascade_model.hpp"

namespace horopter::recognition {

/// The responses of a pool of features on a set of training windows (all of
/// the same size): float values (Haar, normalised as OpenCV does) with each
/// feature's samples sorted by value, or 8-bit LBP codes.
class FeatureResponses {
 public:
  /// @throws horopter::InvalidArgument no windows, windows of different size
  /// or not CV_8UC1, more than 65 535 windows, a window that OpenCV's
  /// variance gate rejects (filter with passes_variance_gate first), a
  /// feature outside the window.
  static FeatureResponses haar(const std::vector<cv::Mat>& windows, const std::vector<HaarFeature>& pool);
  /// @throws horopter::InvalidArgument as haar (no variance gate for LBP).
  static FeatureResponses lbp(const std::vector<cv::Mat>& windows, const std::vector<LbpFeature>& pool);

  [[nodiscard]] CascadeFeatureType type() const noexcept { return type_; }
  [[nodiscard]] std::size_t features() const noexcept { return features_; }
  [[nodiscard]] std::size_t samples() const noexcept { return samples_; }
  /// Haar: the values of feature f on every sample, and the samples in ascending value order.
  [[nodiscard]] const float* values(std::size_t f) const { return values_.data() + f * samples_; }
  [[nodiscard]] const std::uint16_t* order(std::size_t f) const { return order_.data() + f * samples_; }
  /// LBP: the codes of feature f on every sample.
  [[nodiscard]] const std::uint8_t* codes(std::size_t f) const { return codes_.data() + f * samples_; }

 private:
  CascadeFeatureType type_ = CascadeFeatureType::Haar;
  std::size_t features_ = 0, samples_ = 0;
  std::vector<float> values_;
  std::vector<std::uint16_t> order_;
  std::vector<std::uint8_t> codes_;
};

/// Whether OpenCV's Haar variance gate lets this window through (a window of
/// grey-level standard deviation <= 10 over its inner region never is).
[[nodiscard]] bool passes_variance_gate(const cv::Mat& window);

/// The best stump of one round. `stump.feature` is the index in the pool.
struct StumpFit {
  Stump stump;
  double score = 0.0;  ///< S_L^2 / W_L + S_R^2 / W_R (larger is better)
  bool valid = false;  ///< false: no feature splits the active samples
};

/// The best Gentle AdaBoost stump over every feature, fitted on the samples
/// with active[i] != 0. Ties go to the lowest feature index.
/// @throws horopter::InvalidArgument sizes differ, a label not +-1, a negative or non-finite weight.
[[nodiscard]] StumpFit fit_stump(const FeatureResponses& r, const std::vector<double>& weights,
                                 const std::vector<int>& labels, const std::vector<std::uint8_t>& active);

/// Weight trimming: the samples whose weights make up at least `rate` of
/// the total, heaviest first (every sample of the cut-off weight is kept).
[[nodiscard]] std::vector<std::uint8_t> trim_weights(const std::vector<double>& weights, double rate);

/// The stage threshold (the value written to the XML) under which a share of
/// at most 1 - min_hit_rate of `positive_sums` falls (OpenCV's
/// traincascade rule: the sum of rank floor((1 - h) n)), with OpenCV's 1e-5
/// read-time offset accounted for.
[[nodiscard]] float stage_threshold_for_hit_rate(std::vector<double> positive_sums, double min_hit_rate);

/// One boosted stage and its figures on the training set.
struct BoostedStage {
  CascadeStage stage;  ///< stump feature indices refer to the pool
  double hit_rate = 0.0;
  double false_alarm = 0.0;
};

/// Boosts one stage: stumps are added until the false-alarm rate on the
/// negatives is at most params.max_false_alarm (with the threshold set for
/// params.min_hit_rate) or params.max_weak_count stumps are reached.
/// Initial weights: 1/(2P) for each positive, 1/(2N) for each negative.
/// @throws horopter::InvalidArgument no positive or no negative, labels not
/// +-1, sizes differ, parameters outside (0, 1] / max_weak_count < 1.
[[nodiscard]] BoostedStage boost_stage(const FeatureResponses& r, const std::vector<int>& labels,
                                       const CascadeStageParams& params);

}  // namespace horopter::recognition
