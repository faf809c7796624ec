#pragma once
/// @file
/// A boosted cascade of stumps (the Viola–Jones attentional cascade of the
/// paper's landmark detector, Sec. 4.2) and its evaluator, which reproduces
/// cv::CascadeClassifier's decision on a window exactly: the variance gate,
/// float feature values, double stage sums of float leaves, and the stage
/// threshold lowered by 1e-5 when OpenCV reads it.

#include <array>
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "horopter/recognition/cascade_features.hpp"

namespace horopter::recognition {

/// A depth-1 weak classifier (stump). Haar: value < threshold -> left.
/// LBP: code c with bit c of `subset` set -> left (OpenCV's categorical split).
struct Stump {
  int feature = 0;  ///< index into the model's feature list
  float threshold = 0.f;
  std::array<std::int32_t, 8> subset{};
  float left = 0.f;
  float right = 0.f;
};

/// A stage: the sum of its stumps' leaves is compared with `threshold` (the
/// value written to the XML; OpenCV evaluates against threshold - 1e-5f).
struct CascadeStage {
  float threshold = 0.f;
  std::vector<Stump> weak;
};

/// The training parameters a cascade file records (stageParams).
struct CascadeStageParams {
  double min_hit_rate = 0.995;
  double max_false_alarm = 0.5;
  double weight_trim_rate = 0.95;
  int max_weak_count = 100;
};

/// A trained (or loaded) cascade. Only the features the stumps use are kept.
struct CascadeModel {
  CascadeFeatureType type = CascadeFeatureType::Haar;
  HaarMode haar_mode = HaarMode::Basic;  ///< recorded in featureParams (Haar only)
  cv::Size window{24, 24};
  CascadeStageParams params;
  std::vector<HaarFeature> haar;  ///< Haar cascades
  std::vector<LbpFeature> lbp;    ///< LBP cascades
  std::vector<CascadeStage> stages;

  [[nodiscard]] bool uses_tilted() const noexcept;
  [[nodiscard]] std::size_t feature_count() const noexcept {
    return type == CascadeFeatureType::Haar ? haar.size() : lbp.size();
  }
  /// @throws horopter::InvalidArgument window too small, a stump's feature
  /// index out of range, a feature outside the window, non-finite values.
  void validate() const;
};

/// The effective threshold OpenCV compares a stage sum with.
[[nodiscard]] inline float effective_stage_threshold(float written) noexcept { return written - 1e-5f; }

/// Evaluates a cascade at windows of one image, as cv::CascadeClassifier does
/// at scale 1 (no resampling).
class CascadeEvaluator {
 public:
  /// Result of run() when the Haar variance gate rejects the window.
  static constexpr int kGateRejected = -1;

  /// @throws horopter::InvalidArgument the model is invalid (validate()).
  explicit CascadeEvaluator(CascadeModel model);

  /// Computes the integral images of `gray` (CV_8UC1).
  /// @throws horopter::InvalidArgument wrong image type, empty image.
  void set_image(const cv::Mat& gray);

  /// Number of stages the window at `origin` passes (== stage count:
  /// accepted), or kGateRejected. OpenCV needs origin + window < image
  /// size + 1, i.e. the window inside the image.
  /// @throws horopter::InvalidArgument no image set, window outside the image.
  [[nodiscard]] int run(cv::Point origin) const;

  /// run() == stage count.
  [[nodiscard]] bool accepts(cv::Point origin) const { return run(origin) == static_cast<int>(model_.stages.size()); }

  /// Evaluates a window-sized image (set_image + run at (0, 0)).
  [[nodiscard]] int run_window(const cv::Mat& window);

  /// The sum of stage `stage`'s leaves at `origin` (the double OpenCV compares).
  [[nodiscard]] double stage_sum(cv::Point origin, std::size_t stage) const;

  [[nodiscard]] const CascadeModel& model() const noexcept { return model_; }

 private:
  void compile(int step);
  void check_window(cv::Point origin, const char* who) const;
  [[nodiscard]] WindowNorm norm_at(cv::Point origin) const;
  [[nodiscard]] double sum_at(const CascadeStage& stage, const int* sum, const int* tilted, float factor) const;
  CascadeModel model_;
  IntegralImages ii_;
  int step_ = -1;
  std::vector<detail::HaarOffsets> haar_;
  std::vector<detail::LbpOffsets> lbp_;
};

}  // namespace horopter::recognition
