#pragma once
/// @file
/// The attentional cascade of Viola and Jones (the landmark detector of the
/// paper, Sec. 4.2), trained the way opencv_traincascade does it: stage
/// after stage is boosted (Gentle AdaBoost, cascade_boost.hpp) until its
/// false-alarm rate is at most max_false_alarm with its threshold set for
/// min_hit_rate; each stage trains on the positives the stages so far still
/// accept and on negatives bootstrapped from background images: windows at
/// random positions and scales that the stages so far accept (false alarms).

#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "horopter/recognition/cascade_model.hpp"

namespace horopter::recognition {

/// Where negatives come from: first a list of ready-made windows (each tried
/// once per stage, in order), then windows cut from background images at a
/// uniformly random position and a log-uniformly random scale (window size
/// from the cascade's window up to the image's size), resized to the
/// window with bilinear interpolation (as cv::CascadeClassifier resizes the
/// image). Deterministic for a given seed.
class NegativeSource {
 public:
  /// @param backgrounds grey or colour images (converted to grey).
  /// @param windows ready-made negative windows (grey or colour).
  /// @throws horopter::InvalidArgument neither backgrounds nor windows, an empty image.
  NegativeSource(std::vector<cv::Mat> backgrounds, std::vector<cv::Mat> windows = {}, std::uint64_t seed = 1);

  /// Appends to `out` up to `count` windows of the evaluator's window size
  /// that it accepts (pass all of its stages), drawing at most `max_draws`
  /// random windows (ready-made windows not counted).
  /// @return the number of windows looked at (ready-made and random).
  /// @throws horopter::InvalidArgument a background smaller than the window, a
  /// ready-made window of another size.
  std::size_t collect(CascadeEvaluator& evaluator, std::size_t count, std::size_t max_draws, std::vector<cv::Mat>& out);

 private:
  std::vector<cv::Mat> backgrounds_;
  std::vector<cv::Mat> windows_;
  std::mt19937_64 rng_;
};

/// Figures of one trained stage (on its training sets).
struct StageReport {
  int stage = 0;
  int weak_count = 0;
  std::size_t positives = 0;      ///< positives it was trained on (accepted by the stages before)
  std::size_t negatives = 0;      ///< negatives it was trained on
  double hit_rate = 0.0;          ///< share of its positives it accepts
  double false_alarm = 0.0;       ///< share of its negatives it accepts
  double cumulative_hit_rate = 0.0;  ///< share of all positives the cascade so far accepts
  double negative_acceptance = 0.0;  ///< share of looked-at negative windows the stages before accepted
  std::size_t features = 0;       ///< size of the feature pool searched
  double seconds = 0.0;           ///< wall time of the stage (bootstrapping + boosting)
  double seconds_boosting = 0.0;  ///< of which feature responses + boosting
};

/// Options of train_cascade (opencv_traincascade's names in brackets).
struct CascadeTrainingOptions {
  CascadeFeatureType type = CascadeFeatureType::Haar;  ///< [-featureType]
  HaarMode haar_mode = HaarMode::Basic;                ///< [-mode]
  cv::Size window{24, 24};                             ///< [-w -h]
  int stages = 10;                                     ///< [-numStages]
  CascadeStageParams params;  ///< [-minHitRate -maxFalseAlarmRate -weightTrimRate -maxWeakCount]
  std::size_t negatives_per_stage = 0;  ///< [-numNeg]; 0: twice the number of positives
  std::size_t max_draws_per_negative = 2000;  ///< bootstrapping gives up after negatives_per_stage times this
  std::size_t max_features = 0;  ///< 0: every feature; else a random subset of this size per stage
  std::uint64_t seed = 1;
  /// Called after every stage with its figures and the cascade so far
  /// (progress output; `horopter landmarks train` writes the XML there, so that an
  /// interrupted training keeps its stages).
  std::function<void(const StageReport&, const CascadeModel&)> on_stage;
};

struct CascadeTrainingResult {
  CascadeModel model;
  std::vector<StageReport> stages;
  std::size_t positives_gated = 0;  ///< Haar positives dropped: OpenCV's variance gate rejects them
  /// Why training ended early ("" when every requested stage was trained).
  std::string stopped_early;
};

/// Trains a cascade. Positives are windows of exactly options.window.
/// Training ends early (stopped_early says why) when bootstrapping cannot
/// find enough negatives, i.e. the cascade already rejects (nearly) all
/// background windows, or when no positive remains.
/// @throws horopter::InvalidArgument no positives, a positive of another
/// size, a window smaller than 3x3 or with more than 66 000 pixels, bad
/// parameters, every Haar positive rejected by the variance gate, no
/// negative found for the first stage.
[[nodiscard]] CascadeTrainingResult train_cascade(const std::vector<cv::Mat>& positives, NegativeSource& negatives,
                                                  const CascadeTrainingOptions& options);

}  // namespace horopter::recognition
