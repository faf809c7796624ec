#include "horopter/recognition/cascade_boost.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include <opencv2/core/utility.hpp>

#include "horopter/error.hpp"

namespace horopter::recognition {
namespace {

void check_windows(const std::vector<cv::Mat>& windows, const char* who) {
  if (windows.empty()) throw InvalidArgument(std::string(who) + ": no training windows");
  if (windows.size() > 65535)
    throw InvalidArgument(std::string(who) + ": at most 65535 training windows per stage", {},
                          std::to_string(windows.size()));
  const cv::Size s = windows.front().size();
  for (const auto& w : windows)
    if (w.type() != CV_8UC1 || w.size() != s || w.empty())
      throw InvalidArgument(std::string(who) + ": every window must be CV_8UC1 of the same size");
}

// Chunks of features for cv::parallel_for_; each chunk's result goes to its own slot.
constexpr int kChunks = 64;

}  // namespace

bool passes_variance_gate(const cv::Mat& window) {
  const IntegralImages ii = compute_integrals(window, false);
  return haar_window_norm(ii, {0, 0}, window.size()).accepted;
}

FeatureResponses FeatureResponses::haar(const std::vector<cv::Mat>& windows, const std::vector<HaarFeature>& pool) {
  check_windows(windows, "FeatureResponses::haar");
  const cv::Size win = windows.front().size();
  bool tilted = false;
  for (const auto& f : pool) {
    if (!fits_window(f, win)) throw InvalidArgument("FeatureResponses::haar: a feature does not fit the window");
    tilted = tilted || f.tilted;
  }
  const std::size_t S = windows.size();
  std::vector<IntegralImages> ii(S);
  std::vector<float> norm(S);
  for (std::size_t s = 0; s < S; ++s) {
    ii[s] = compute_integrals(windows[s], tilted);
    const WindowNorm n = haar_window_norm(ii[s], {0, 0}, win);
    if (!n.accepted)
      throw InvalidArgument("FeatureResponses::haar: a window fails OpenCV's variance gate (std <= 10)", {},
                            std::to_string(s));
    norm[s] = n.factor;
  }
  FeatureResponses r;
  r.type_ = CascadeFeatureType::Haar;
  r.features_ = pool.size();
  r.samples_ = S;
  r.values_.resize(pool.size() * S);
  r.order_.resize(pool.size() * S);
  const int step = win.width + 1;
  const std::size_t F = pool.size();
  std::vector<const int*> sum_of(S), tilted_of(S);
  for (std::size_t s = 0; s < S; ++s) {
    sum_of[s] = ii[s].sum.ptr<int>();
    tilted_of[s] = tilted ? ii[s].tilted.ptr<int>() : sum_of[s];
  }
  cv::parallel_for_(cv::Range(0, kChunks), [&](const cv::Range& range) {
    std::vector<std::uint16_t> idx(S);
    for (int c = range.start; c < range.end; ++c) {
      const std::size_t f0 = F * static_cast<std::size_t>(c) / kChunks, f1 = F * static_cast<std::size_t>(c + 1) / kChunks;
      for (std::size_t f = f0; f < f1; ++f) {
        const auto o = detail::compile(pool[f], step);
        float* v = r.values_.data() + f * S;
        for (std::size_t s = 0; s < S; ++s) v[s] = detail::raw_value(o, sum_of[s], tilted_of[s]) * norm[s];
        std::iota(idx.begin(), idx.end(), std::uint16_t{0});
        std::sort(idx.begin(), idx.end(), [v](std::uint16_t a, std::uint16_t b) { return v[a] < v[b] || (v[a] == v[b] && a < b); });
        std::copy(idx.begin(), idx.end(), r.order_.begin() + static_cast<std::ptrdiff_t>(f * S));
      }
    }
  });
  return r;
}

FeatureResponses FeatureResponses::lbp(const std::vector<cv::Mat>& windows, const std::vector<LbpFeature>& pool) {
  check_windows(windows, "FeatureResponses::lbp");
  const cv::Size win = windows.front().size();
  for (const auto& f : pool)
    if (!fits_window(f, win)) throw InvalidArgument("FeatureResponses::lbp: a feature does not fit the window");
  const std::size_t S = windows.size();
  std::vector<IntegralImages> ii(S);
  for (std::size_t s = 0; s < S; ++s) ii[s] = compute_integrals(windows[s], false);
  FeatureResponses r;
  r.type_ = CascadeFeatureType::Lbp;
  r.features_ = pool.size();
  r.samples_ = S;
  r.codes_.resize(pool.size() * S);
  const int step = win.width + 1;
  const std::size_t F = pool.size();
  cv::parallel_for_(cv::Range(0, kChunks), [&](const cv::Range& range) {
    for (int c = range.start; c < range.end; ++c) {
      const std::size_t f0 = F * static_cast<std::size_t>(c) / kChunks, f1 = F * static_cast<std::size_t>(c + 1) / kChunks;
      for (std::size_t f = f0; f < f1; ++f) {
        const auto o = detail::compile(pool[f], step);
        std::uint8_t* v = r.codes_.data() + f * S;
        for (std::size_t s = 0; s < S; ++s) v[s] = static_cast<std::uint8_t>(detail::code(o, ii[s].sum.ptr<int>()));
      }
    }
  });
  return r;
}

namespace {

struct Candidate {
  double score = -1.0;
  bool valid = false;
  Stump stump;
};

bool better(const Candidate& a, const Candidate& b) {  // a strictly better than b
  if (!a.valid) return false;
  if (!b.valid) return true;
  return a.score > b.score;
}

Candidate fit_ordered(const float* v, const std::uint16_t* ord, std::size_t S, const std::vector<double>& w,
                      const std::vector<int>& y, const std::vector<std::uint8_t>& active, double Wt, double St) {
  Candidate best;
  double WL = 0, SL = 0;
  bool have = false;
  float prev = 0.f;
  double bWL = 0, bSL = 0;
  float lo = 0.f, hi = 0.f;
  for (std::size_t k = 0; k < S; ++k) {
    const std::size_t s = ord[k];
    if (!active[s]) continue;
    if (have && v[s] > prev) {
      const double WR = Wt - WL, SR = St - SL;
      if (WL > 0 && WR > 0) {
        const double score = SL * SL / WL + SR * SR / WR;
        if (!best.valid || score > best.score) {
          best.valid = true;
          best.score = score;
          bWL = WL;
          bSL = SL;
          lo = prev;
          hi = v[s];
        }
      }
    }
    WL += w[s];
    SL += w[s] * y[s];
    prev = v[s];
    have = true;
  }
  if (best.valid) {
    float t = static_cast<float>((static_cast<double>(lo) + static_cast<double>(hi)) * 0.5);
    if (!(t > lo) || t > hi) t = hi;
    best.stump.threshold = t;
    best.stump.left = static_cast<float>(bSL / bWL);
    best.stump.right = static_cast<float>((St - bSL) / (Wt - bWL));
  }
  return best;
}

Candidate fit_categorical(const std::uint8_t* c, std::size_t S, const std::vector<double>& w, const std::vector<int>& y,
                          const std::vector<std::uint8_t>& active, double Wt, double St) {
  std::array<double, 256> Wc{}, Sc{};
  for (std::size_t s = 0; s < S; ++s)
    if (active[s]) {
      Wc[c[s]] += w[s];
      Sc[c[s]] += w[s] * y[s];
    }
  std::array<int, 256> cats{};
  int n = 0;
  for (int k = 0; k < 256; ++k)
    if (Wc[static_cast<std::size_t>(k)] > 0) cats[static_cast<std::size_t>(n++)] = k;
  std::sort(cats.begin(), cats.begin() + n, [&](int a, int b) {
    const double ma = Sc[static_cast<std::size_t>(a)] / Wc[static_cast<std::size_t>(a)];
    const double mb = Sc[static_cast<std::size_t>(b)] / Wc[static_cast<std::size_t>(b)];
    return ma < mb || (ma == mb && a < b);
  });
  Candidate best;
  double WL = 0, SL = 0;
  int bestk = -1;
  double bWL = 0, bSL = 0;
  for (int k = 0; k + 1 < n; ++k) {
    WL += Wc[static_cast<std::size_t>(cats[static_cast<std::size_t>(k)])];
    SL += Sc[static_cast<std::size_t>(cats[static_cast<std::size_t>(k)])];
    const double WR = Wt - WL, SR = St - SL;
    if (WL <= 0 || WR <= 0) continue;
    const double score = SL * SL / WL + SR * SR / WR;
    if (!best.valid || score > best.score) {
      best.valid = true;
      best.score = score;
      bestk = k;
      bWL = WL;
      bSL = SL;
    }
  }
  if (best.valid) {
    for (int k = 0; k <= bestk; ++k) {
      const int cat = cats[static_cast<std::size_t>(k)];
      best.stump.subset[static_cast<std::size_t>(cat >> 5)] |= static_cast<std::int32_t>(1u << (cat & 31));
    }
    best.stump.left = static_cast<float>(bSL / bWL);
    best.stump.right = static_cast<float>((St - bSL) / (Wt - bWL));
  }
  return best;
}

// The leaf a stump gives sample s of the pool responses.
float leaf_of(const FeatureResponses& r, const Stump& k, std::size_t s) {
  const auto f = static_cast<std::size_t>(k.feature);
  if (r.type() == CascadeFeatureType::Haar) return r.values(f)[s] < k.threshold ? k.left : k.right;
  const int c = r.codes(f)[s];
  return (k.subset[static_cast<std::size_t>(c >> 5)] & (1 << (c & 31))) ? k.left : k.right;
}

}  // namespace

StumpFit fit_stump(const FeatureResponses& r, const std::vector<double>& weights, const std::vector<int>& labels,
                   const std::vector<std::uint8_t>& active) {
  const std::size_t S = r.samples();
  if (weights.size() != S || labels.size() != S || active.size() != S)
    throw InvalidArgument("fit_stump: weights, labels and active flags must have one entry per sample");
  double Wt = 0, St = 0;
  for (std::size_t s = 0; s < S; ++s) {
    if (labels[s] != 1 && labels[s] != -1) throw InvalidArgument("fit_stump: labels must be +1 or -1", {}, std::to_string(labels[s]));
    if (!(weights[s] >= 0) || !std::isfinite(weights[s])) throw InvalidArgument("fit_stump: weights must be finite and >= 0");
    if (active[s]) {
      Wt += weights[s];
      St += weights[s] * labels[s];
    }
  }
  std::vector<Candidate> chunk(kChunks);
  const std::size_t F = r.features();
  cv::parallel_for_(cv::Range(0, kChunks), [&](const cv::Range& range) {
    for (int c = range.start; c < range.end; ++c) {
      const std::size_t f0 = F * static_cast<std::size_t>(c) / kChunks, f1 = F * static_cast<std::size_t>(c + 1) / kChunks;
      Candidate best;
      for (std::size_t f = f0; f < f1; ++f) {
        Candidate cand = r.type() == CascadeFeatureType::Haar
                             ? fit_ordered(r.values(f), r.order(f), S, weights, labels, active, Wt, St)
                             : fit_categorical(r.codes(f), S, weights, labels, active, Wt, St);
        cand.stump.feature = static_cast<int>(f);
        if (better(cand, best)) best = cand;
      }
      chunk[static_cast<std::size_t>(c)] = best;
    }
  });
  Candidate best;
  for (const auto& c : chunk)
    if (better(c, best)) best = c;  // chunks in feature order: ties keep the lowest index
  StumpFit out;
  out.valid = best.valid;
  out.score = best.score;
  out.stump = best.stump;
  return out;
}

std::vector<std::uint8_t> trim_weights(const std::vector<double>& weights, double rate) {
  std::vector<std::uint8_t> active(weights.size(), 1);
  if (rate >= 1.0 || weights.empty()) return active;
  std::vector<double> sorted(weights);
  std::sort(sorted.begin(), sorted.end(), std::greater<>());
  const double total = std::accumulate(sorted.begin(), sorted.end(), 0.0);
  double acc = 0;
  double cutoff = sorted.back();
  for (double w : sorted) {
    acc += w;
    if (acc >= rate * total) {
      cutoff = w;
      break;
    }
  }
  for (std::size_t i = 0; i < weights.size(); ++i) active[i] = weights[i] >= cutoff ? 1 : 0;
  return active;
}

float stage_threshold_for_hit_rate(std::vector<double> positive_sums, double min_hit_rate) {
  if (positive_sums.empty()) throw InvalidArgument("stage_threshold_for_hit_rate: no positive sums");
  std::sort(positive_sums.begin(), positive_sums.end());
  const auto n = positive_sums.size();
  // + 1e-9: (1 - 0.9) * 10 is 0.99999... in binary floating point
  auto idx = static_cast<std::size_t>((1.0 - min_hit_rate) * static_cast<double>(n) + 1e-9);
  idx = std::min(idx, n - 1);
  const double target = positive_sums[idx];
  float t = static_cast<float>(target);
  while (static_cast<double>(effective_stage_threshold(t)) > target) t = std::nextafter(t, -std::numeric_limits<float>::infinity());
  return t;
}

BoostedStage boost_stage(const FeatureResponses& r, const std::vector<int>& labels, const CascadeStageParams& params) {
  const std::size_t S = r.samples();
  if (labels.size() != S) throw InvalidArgument("boost_stage: one label per sample");
  if (!(params.min_hit_rate > 0 && params.min_hit_rate <= 1) || !(params.max_false_alarm > 0 && params.max_false_alarm <= 1) ||
      !(params.weight_trim_rate > 0 && params.weight_trim_rate <= 1) || params.max_weak_count < 1)
    throw InvalidArgument("boost_stage: min_hit_rate, max_false_alarm, weight_trim_rate in (0, 1], max_weak_count >= 1");
  std::size_t P = 0, N = 0;
  for (int y : labels) {
    if (y == 1) ++P;
    else if (y == -1) ++N;
    else throw InvalidArgument("boost_stage: labels must be +1 or -1", {}, std::to_string(y));
  }
  if (P == 0 || N == 0) throw InvalidArgument("boost_stage: needs positive and negative samples",
                                              {}, std::to_string(P) + " positives, " + std::to_string(N) + " negatives");
  std::vector<double> w(S), sums(S, 0.0);
  for (std::size_t s = 0; s < S; ++s) w[s] = labels[s] == 1 ? 0.5 / static_cast<double>(P) : 0.5 / static_cast<double>(N);
  BoostedStage out;
  std::vector<double> pos;
  for (int t = 0; t < params.max_weak_count; ++t) {
    const auto active = trim_weights(w, params.weight_trim_rate);
    const StumpFit fit = fit_stump(r, w, labels, active);
    if (!fit.valid) {
      if (t == 0) throw InvalidArgument("boost_stage: no feature separates the samples (all responses equal)");
      break;
    }
    out.stage.weak.push_back(fit.stump);
    double wsum = 0;
    for (std::size_t s = 0; s < S; ++s) {
      const float leaf = leaf_of(r, fit.stump, s);
      sums[s] += leaf;
      w[s] *= std::exp(-labels[s] * static_cast<double>(leaf));
      wsum += w[s];
    }
    for (auto& x : w) x /= wsum;
    pos.clear();
    for (std::size_t s = 0; s < S; ++s)
      if (labels[s] == 1) pos.push_back(sums[s]);
    out.stage.threshold = stage_threshold_for_hit_rate(pos, params.min_hit_rate);
    const double eff = effective_stage_threshold(out.stage.threshold);
    std::size_t hits = 0, fas = 0;
    for (std::size_t s = 0; s < S; ++s)
      if (!(sums[s] < eff)) (labels[s] == 1 ? hits : fas) += 1;
    out.hit_rate = static_cast<double>(hits) / static_cast<double>(P);
    out.false_alarm = static_cast<double>(fas) / static_cast<double>(N);
    if (out.false_alarm <= params.max_false_alarm) break;
  }
  return out;
}

}  // namespace horopter::recognition
