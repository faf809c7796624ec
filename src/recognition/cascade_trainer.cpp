#include "horopter/recognition/cascade_trainer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <sstream>
#include <unordered_map>
#include <utility>

#include <opencv2/imgproc.hpp>

#include "horopter/detail/grey.hpp"
#include "horopter/error.hpp"
#include "horopter/recognition/cascade_boost.hpp"

namespace horopter::recognition {

NegativeSource::NegativeSource(std::vector<cv::Mat> backgrounds, std::vector<cv::Mat> windows, std::uint64_t seed)
    : rng_(seed) {
  if (backgrounds.empty() && windows.empty())
    throw InvalidArgument("NegativeSource: needs background images or negative windows");
  for (auto& b : backgrounds) backgrounds_.push_back(horopter::detail::to_grey(b, "NegativeSource"));
  for (auto& w : windows) windows_.push_back(horopter::detail::to_grey(w, "NegativeSource"));
  for (const auto& m : backgrounds_)
    if (m.depth() != CV_8U) throw InvalidArgument("NegativeSource: background images must be 8-bit");
  for (const auto& m : windows_)
    if (m.depth() != CV_8U) throw InvalidArgument("NegativeSource: negative windows must be 8-bit");
}

std::size_t NegativeSource::collect(CascadeEvaluator& evaluator, std::size_t count, std::size_t max_draws,
                                    std::vector<cv::Mat>& out) {
  const cv::Size win = evaluator.model().window;
  const int all = static_cast<int>(evaluator.model().stages.size());
  std::size_t added = 0, looked = 0;
  for (const auto& w : windows_) {
    if (added >= count) return looked;
    if (w.size() != win)
      throw InvalidArgument("NegativeSource::collect: a negative window does not have the cascade's window size", {},
                            std::to_string(w.cols) + "x" + std::to_string(w.rows));
    ++looked;
    if (evaluator.run_window(w) == all) {
      out.push_back(w.clone());
      ++added;
    }
  }
  if (backgrounds_.empty()) return looked;
  for (const auto& b : backgrounds_)
    if (b.cols < win.width || b.rows < win.height)
      throw InvalidArgument("NegativeSource::collect: a background image is smaller than the window", {},
                            std::to_string(b.cols) + "x" + std::to_string(b.rows));
  std::uniform_int_distribution<std::size_t> pick(0, backgrounds_.size() - 1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  cv::Mat patch;
  for (std::size_t d = 0; d < max_draws && added < count; ++d) {
    const cv::Mat& b = backgrounds_[pick(rng_)];
    const double smax = std::min(static_cast<double>(b.cols) / win.width, static_cast<double>(b.rows) / win.height);
    const double s = std::exp(unit(rng_) * std::log(smax));
    const int ww = std::clamp(static_cast<int>(std::lround(win.width * s)), win.width, b.cols);
    const int hh = std::clamp(static_cast<int>(std::lround(win.height * s)), win.height, b.rows);
    const int x = static_cast<int>(unit(rng_) * (b.cols - ww + 1)), y = static_cast<int>(unit(rng_) * (b.rows - hh + 1));
    const cv::Mat roi = b(cv::Rect(std::min(x, b.cols - ww), std::min(y, b.rows - hh), ww, hh));
    if (roi.size() == win)
      roi.copyTo(patch);
    else
      cv::resize(roi, patch, win, 0, 0, cv::INTER_LINEAR);
    ++looked;
    if (evaluator.run_window(patch) == all) {
      out.push_back(patch.clone());
      ++added;
    }
  }
  return looked;
}

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

void check_options(const CascadeTrainingOptions& o) {
  if (o.window.width < 3 || o.window.height < 3 || o.window.area() > 66000)
    throw InvalidArgument("train_cascade: the window must be at least 3x3 and at most 66 000 pixels", {},
                          std::to_string(o.window.width) + "x" + std::to_string(o.window.height));
  if (o.stages < 1) throw InvalidArgument("train_cascade: stages must be >= 1", {}, std::to_string(o.stages));
  const auto& p = o.params;
  if (!(p.min_hit_rate > 0 && p.min_hit_rate <= 1)) throw InvalidArgument("train_cascade: min_hit_rate must be in (0, 1]", {}, std::to_string(p.min_hit_rate));
  if (!(p.max_false_alarm > 0 && p.max_false_alarm < 1)) throw InvalidArgument("train_cascade: max_false_alarm must be in (0, 1)", {}, std::to_string(p.max_false_alarm));
  if (!(p.weight_trim_rate > 0 && p.weight_trim_rate <= 1)) throw InvalidArgument("train_cascade: weight_trim_rate must be in (0, 1]", {}, std::to_string(p.weight_trim_rate));
  if (p.max_weak_count < 1) throw InvalidArgument("train_cascade: max_weak_count must be >= 1", {}, std::to_string(p.max_weak_count));
}

}  // namespace

CascadeTrainingResult train_cascade(const std::vector<cv::Mat>& positives, NegativeSource& negatives,
                                    const CascadeTrainingOptions& options) {
  check_options(options);
  if (positives.empty()) throw InvalidArgument("train_cascade: the training set has no positive sample");
  const cv::Size win = options.window;
  const bool haar = options.type == CascadeFeatureType::Haar;
  CascadeTrainingResult result;
  std::vector<cv::Mat> pos;
  for (std::size_t i = 0; i < positives.size(); ++i) {
    cv::Mat g = horopter::detail::to_grey(positives[i], "train_cascade");
    if (g.size() != win || g.depth() != CV_8U)
      throw InvalidArgument("train_cascade: a positive sample is not an 8-bit image of the window size " +
                                std::to_string(win.width) + "x" + std::to_string(win.height),
                            {}, "sample " + std::to_string(i) + ": " + std::to_string(g.cols) + "x" + std::to_string(g.rows));
    if (haar && !passes_variance_gate(g)) {
      ++result.positives_gated;
      continue;
    }
    pos.push_back(g);
  }
  if (pos.empty())
    throw InvalidArgument("train_cascade: every positive is flat (grey-level std <= 10), which OpenCV's Haar evaluator rejects");

  std::vector<HaarFeature> haar_pool;
  std::vector<LbpFeature> lbp_pool;
  if (haar)
    haar_pool = generate_haar_features(win, options.haar_mode);
  else
    lbp_pool = generate_lbp_features(win);
  const std::size_t pool_size = haar ? haar_pool.size() : lbp_pool.size();

  CascadeModel& model = result.model;
  model.type = options.type;
  model.haar_mode = options.haar_mode;
  model.window = win;
  model.params = options.params;
  std::unordered_map<std::size_t, int> compact;  // pool index -> model feature index

  const std::size_t nneg = options.negatives_per_stage > 0 ? options.negatives_per_stage : 2 * positives.size();
  std::mt19937_64 rng(options.seed ^ 0x9e3779b97f4a7c15ULL);
  for (int k = 0; k < options.stages; ++k) {
    const auto t0 = Clock::now();
    CascadeEvaluator eval(model);
    std::vector<cv::Mat> stage_pos;
    for (const auto& p : pos)
      if (eval.run_window(p) == k) stage_pos.push_back(p);
    if (stage_pos.empty()) {
      result.stopped_early = "no positive sample passes the stages so far";
      break;
    }
    std::vector<cv::Mat> stage_neg;
    const std::size_t looked = negatives.collect(eval, nneg, nneg * options.max_draws_per_negative, stage_neg);
    if (stage_neg.size() < nneg) {
      std::ostringstream why;
      why << "bootstrapping found " << stage_neg.size() << " of " << nneg << " negatives in " << looked
          << " windows: the cascade of " << k << " stages rejects (nearly) every background window";
      if (k == 0) throw InvalidArgument("train_cascade: " + why.str());
      result.stopped_early = why.str();
      break;
    }
    // the feature pool of this stage
    std::vector<std::size_t> subset(pool_size);
    std::iota(subset.begin(), subset.end(), std::size_t{0});
    if (options.max_features > 0 && options.max_features < pool_size) {
      for (std::size_t i = 0; i < options.max_features; ++i) {
        std::uniform_int_distribution<std::size_t> d(i, pool_size - 1);
        std::swap(subset[i], subset[d(rng)]);
      }
      subset.resize(options.max_features);
      std::sort(subset.begin(), subset.end());
    }
    std::vector<cv::Mat> windows = stage_pos;
    windows.insert(windows.end(), stage_neg.begin(), stage_neg.end());
    std::vector<int> labels(stage_pos.size(), 1);
    labels.resize(windows.size(), -1);
    const auto tb = Clock::now();
    FeatureResponses responses;
    if (haar) {
      std::vector<HaarFeature> sub;
      sub.reserve(subset.size());
      for (std::size_t i : subset) sub.push_back(haar_pool[i]);
      responses = FeatureResponses::haar(windows, sub);
    } else {
      std::vector<LbpFeature> sub;
      sub.reserve(subset.size());
      for (std::size_t i : subset) sub.push_back(lbp_pool[i]);
      responses = FeatureResponses::lbp(windows, sub);
    }
    BoostedStage boosted = boost_stage(responses, labels, options.params);
    for (Stump& s : boosted.stage.weak) {
      const std::size_t g = subset[static_cast<std::size_t>(s.feature)];
      auto it = compact.find(g);
      if (it == compact.end()) {
        const int idx = static_cast<int>(haar ? model.haar.size() : model.lbp.size());
        if (haar)
          model.haar.push_back(haar_pool[g]);
        else
          model.lbp.push_back(lbp_pool[g]);
        it = compact.emplace(g, idx).first;
      }
      s.feature = it->second;
    }
    model.stages.push_back(std::move(boosted.stage));
    StageReport r;
    r.stage = k;
    r.weak_count = static_cast<int>(model.stages.back().weak.size());
    r.positives = stage_pos.size();
    r.negatives = stage_neg.size();
    r.hit_rate = boosted.hit_rate;
    r.false_alarm = boosted.false_alarm;
    r.cumulative_hit_rate = static_cast<double>(stage_pos.size()) * boosted.hit_rate / static_cast<double>(positives.size());
    r.negative_acceptance = looked > 0 ? static_cast<double>(stage_neg.size()) / static_cast<double>(looked) : 0.0;
    r.features = subset.size();
    r.seconds_boosting = seconds_since(tb);
    r.seconds = seconds_since(t0);
    result.stages.push_back(r);
    if (options.on_stage) options.on_stage(r, model);
  }
  return result;
}

}  // namespace horopter::recognition
