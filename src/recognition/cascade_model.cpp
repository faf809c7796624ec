#include "horopter/recognition/cascade_model.hpp"

#include <cmath>
#include <string>
#include <utility>

#include "horopter/error.hpp"

namespace horopter::recognition {

bool CascadeModel::uses_tilted() const noexcept {
  if (type != CascadeFeatureType::Haar) return false;
  for (const auto& f : haar)
    if (f.tilted) return true;
  return false;
}

void CascadeModel::validate() const {
  if (window.width < 3 || window.height < 3)
    throw InvalidArgument("CascadeModel::validate: the window must be at least 3x3",
                          {}, std::to_string(window.width) + "x" + std::to_string(window.height));
  const std::size_t nf = feature_count();
  for (std::size_t i = 0; i < haar.size() && type == CascadeFeatureType::Haar; ++i)
    if (!fits_window(haar[i], window))
      throw InvalidArgument("CascadeModel::validate: a Haar feature does not fit the window", {}, std::to_string(i));
  for (std::size_t i = 0; i < lbp.size() && type == CascadeFeatureType::Lbp; ++i)
    if (!fits_window(lbp[i], window))
      throw InvalidArgument("CascadeModel::validate: an LBP feature does not fit the window", {}, std::to_string(i));
  for (std::size_t s = 0; s < stages.size(); ++s) {
    if (!std::isfinite(stages[s].threshold))
      throw InvalidArgument("CascadeModel::validate: non-finite stage threshold", {}, std::to_string(s));
    if (stages[s].weak.empty())
      throw InvalidArgument("CascadeModel::validate: a stage without weak classifiers", {}, std::to_string(s));
    for (const auto& w : stages[s].weak) {
      if (w.feature < 0 || static_cast<std::size_t>(w.feature) >= nf)
        throw InvalidArgument("CascadeModel::validate: feature index out of range", {}, std::to_string(w.feature));
      if (!std::isfinite(w.threshold) || !std::isfinite(w.left) || !std::isfinite(w.right))
        throw InvalidArgument("CascadeModel::validate: non-finite stump value", {}, std::to_string(s));
    }
  }
}

CascadeEvaluator::CascadeEvaluator(CascadeModel model) : model_(std::move(model)) { model_.validate(); }

void CascadeEvaluator::compile(int step) {
  if (step == step_) return;
  step_ = step;
  haar_.clear();
  lbp_.clear();
  if (model_.type == CascadeFeatureType::Haar)
    for (const auto& f : model_.haar) haar_.push_back(detail::compile(f, step));
  else
    for (const auto& f : model_.lbp) lbp_.push_back(detail::compile(f, step));
}

void CascadeEvaluator::set_image(const cv::Mat& gray) {
  ii_ = compute_integrals(gray, model_.uses_tilted());
  compile(static_cast<int>(ii_.sum.step1()));
}

int CascadeEvaluator::run_window(const cv::Mat& window) {
  set_image(window);
  return run({0, 0});
}

double CascadeEvaluator::sum_at(const CascadeStage& st, const int* s, const int* t, float factor) const {
  // OpenCV's predictOrderedStump / predictCategoricalStump: float values and
  // leaves, the sum in a double
  double tmp = 0;
  if (model_.type == CascadeFeatureType::Haar) {
    for (const Stump& k : st.weak) {
      const float value = detail::raw_value(haar_[static_cast<std::size_t>(k.feature)], s, t) * factor;
      tmp += value < k.threshold ? k.left : k.right;
    }
  } else {
    for (const Stump& k : st.weak) {
      const int c = detail::code(lbp_[static_cast<std::size_t>(k.feature)], s);
      tmp += (k.subset[static_cast<std::size_t>(c >> 5)] & (1 << (c & 31))) ? k.left : k.right;
    }
  }
  return tmp;
}

void CascadeEvaluator::check_window(cv::Point origin, const char* who) const {
  const cv::Size w = model_.window;
  if (step_ < 0) throw InvalidArgument(std::string(who) + ": no image set (call set_image first)");
  if (origin.x < 0 || origin.y < 0 || origin.x + w.width >= ii_.sum.cols || origin.y + w.height >= ii_.sum.rows)
    throw InvalidArgument(std::string(who) + ": the window does not lie inside the image", {},
                          std::to_string(origin.x) + "," + std::to_string(origin.y));
}

WindowNorm CascadeEvaluator::norm_at(cv::Point origin) const {
  if (model_.type != CascadeFeatureType::Haar) return {true, 1.f};
  return detail::window_norm(ii_.sum.ptr<int>(origin.y) + origin.x, step_, ii_.sqsum.ptr<double>(origin.y) + origin.x,
                             static_cast<int>(ii_.sqsum.step1()), model_.window);
}

double CascadeEvaluator::stage_sum(cv::Point origin, std::size_t stage) const {
  check_window(origin, "CascadeEvaluator::stage_sum");
  if (stage >= model_.stages.size())
    throw InvalidArgument("CascadeEvaluator::stage_sum: no such stage", {}, std::to_string(stage));
  const int* s = ii_.sum.ptr<int>(origin.y) + origin.x;
  const int* t = ii_.tilted.empty() ? s : ii_.tilted.ptr<int>(origin.y) + origin.x;
  return sum_at(model_.stages[stage], s, t, norm_at(origin).factor);
}

int CascadeEvaluator::run(cv::Point origin) const {
  check_window(origin, "CascadeEvaluator::run");
  const WindowNorm n = norm_at(origin);
  if (!n.accepted) return kGateRejected;
  const int* s = ii_.sum.ptr<int>(origin.y) + origin.x;
  const int* t = ii_.tilted.empty() ? s : ii_.tilted.ptr<int>(origin.y) + origin.x;
  for (std::size_t si = 0; si < model_.stages.size(); ++si)
    if (sum_at(model_.stages[si], s, t, n.factor) < effective_stage_threshold(model_.stages[si].threshold))
      return static_cast<int>(si);
  return static_cast<int>(model_.stages.size());
}

}  // namespace horopter::recognition
