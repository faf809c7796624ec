// The attentional cascade: bootstrapped negatives are false alarms of the
// stages so far, per-stage targets are met on the training sets, training
// stops when no background window passes any more, and bad input is
// refused. Positive-sample synthesis: sizes, determinism, the landmark is
// there, parameters checked.
#include <gtest/gtest.h>

#include <cmath>

#include "cascade_test_data.hpp"
#include "error_of.hpp"
#include "horopter/error.hpp"
#include "horopter/recognition/cascade_samples.hpp"
#include "horopter/recognition/cascade_trainer.hpp"

using namespace horopter::recognition;

namespace {

CascadeTrainingOptions small_options() {
  CascadeTrainingOptions o;
  o.window = {16, 16};
  o.stages = 3;
  o.params.min_hit_rate = 0.98;
  o.params.max_false_alarm = 0.4;
  o.params.max_weak_count = 10;
  o.negatives_per_stage = 100;
  o.max_features = 4000;
  return o;
}

}  // namespace

TEST(CascadeTrainer, StagesMeetTheirTargetsAndNegativesAreFalseAlarmsOfTheStagesBefore) {
  CASCADE_NEED_BACKGROUNDS();
  const auto bgs = cascade_test::backgrounds();
  SampleSynthesisOptions so;
  so.window = {16, 16};
  const auto pos = synthesize_positives(cascade_test::drawn_landmark(), bgs, 60, so);
  NegativeSource negs(bgs, {}, 3);
  auto opt = small_options();
  std::vector<std::size_t> seen;  // the callback gets each stage's report and the cascade so far
  opt.on_stage = [&](const StageReport& r, const CascadeModel& m) {
    EXPECT_EQ(m.stages.size(), static_cast<std::size_t>(r.stage) + 1);
    seen.push_back(m.stages.size());
  };
  const auto res = train_cascade(pos, negs, opt);
  ASSERT_EQ(res.stages.size(), 3u) << res.stopped_early;
  EXPECT_EQ(seen, (std::vector<std::size_t>{1, 2, 3}));
  double cum = 1.0;
  for (const auto& r : res.stages) {
    EXPECT_GE(r.hit_rate, opt.params.min_hit_rate);
    EXPECT_TRUE(r.false_alarm <= opt.params.max_false_alarm || r.weak_count == opt.params.max_weak_count);
    EXPECT_EQ(r.negatives, 100u);
    EXPECT_GT(r.seconds, 0.0);
    cum *= r.hit_rate;
    EXPECT_LE(r.cumulative_hit_rate, cum + 1e-12);
  }
  // bootstrapping gets harder: the stages before accept ever fewer background windows
  EXPECT_LT(res.stages[2].negative_acceptance, res.stages[0].negative_acceptance);
  EXPECT_EQ(res.stages[0].negative_acceptance > 0.9, true);  // stage 0: only the variance gate

  // what collect() returns is accepted by the cascade it was given
  CascadeModel two = res.model;
  two.stages.resize(2);
  CascadeEvaluator e(two);
  std::vector<cv::Mat> found;
  NegativeSource again(bgs, {}, 99);
  again.collect(e, 20, 100000, found);
  ASSERT_EQ(found.size(), 20u);
  for (const auto& w : found) EXPECT_EQ(e.run_window(w), 2);
}

TEST(CascadeTrainer, StopsWhenNoBackgroundWindowPassesAnyMore) {
  CASCADE_NEED_BACKGROUNDS();
  const auto bgs = cascade_test::backgrounds();
  SampleSynthesisOptions so;
  so.window = {16, 16};
  const auto pos = synthesize_positives(cascade_test::drawn_landmark(), bgs, 40, so);
  // negatives: only 60 ready-made windows; after a stage rejects most, there are not enough
  std::vector<cv::Mat> windows;
  NegativeSource cut(bgs, {}, 4);
  CascadeModel none;
  none.window = {16, 16};
  CascadeEvaluator gate(none);
  cut.collect(gate, 60, 100000, windows);
  NegativeSource negs({}, windows, 1);
  auto opt = small_options();
  opt.negatives_per_stage = 60;
  opt.stages = 5;
  const auto res = train_cascade(pos, negs, opt);
  EXPECT_LT(res.stages.size(), 5u);
  EXPECT_NE(res.stopped_early.find("bootstrapping found"), std::string::npos) << res.stopped_early;
}

TEST(CascadeTrainer, BadInputIsRejected) {
  const std::vector<cv::Mat> bg = {cv::Mat(64, 64, CV_8UC1, cv::Scalar(0))};
  cv::randu(bg[0], 0, 255);
  NegativeSource negs(bg);
  auto opt = small_options();
  EXPECT_NE(test_util::error_of<horopter::InvalidArgument>([&] { (void)train_cascade({}, negs, opt); }).what.find("no positive"),
            std::string::npos);
  cv::Mat wrong(20, 16, CV_8UC1);
  cv::randu(wrong, 0, 255);
  const auto e = test_util::error_of<horopter::InvalidArgument>([&] { (void)train_cascade({wrong}, negs, opt); });
  EXPECT_NE(e.what.find("window size 16x16"), std::string::npos) << e.what;
  EXPECT_NE(e.value.find("16x20"), std::string::npos) << e.value;
  const cv::Mat flat(16, 16, CV_8UC1, cv::Scalar(120));
  EXPECT_NE(test_util::error_of<horopter::InvalidArgument>([&] { (void)train_cascade({flat}, negs, opt); }).what.find("flat"),
            std::string::npos);
  auto bad = opt;
  bad.params.min_hit_rate = 1.5;
  (void)test_util::error_of<horopter::InvalidArgument>([&] { (void)train_cascade({wrong}, negs, bad); });
  bad = opt;
  bad.window = {2, 16};
  (void)test_util::error_of<horopter::InvalidArgument>([&] { (void)train_cascade({wrong}, negs, bad); });
  // no negative passes the variance gate: nothing to train the first stage on
  NegativeSource flat_negs(std::vector<cv::Mat>{cv::Mat(64, 64, CV_8UC1, cv::Scalar(3))});
  cv::Mat ok(16, 16, CV_8UC1);
  cv::randu(ok, 0, 255);
  auto few = opt;
  few.max_draws_per_negative = 2;
  EXPECT_NE(test_util::error_of<horopter::InvalidArgument>([&] { (void)train_cascade({ok}, flat_negs, few); })
                .what.find("bootstrapping found 0"),
            std::string::npos);
  (void)test_util::error_of<horopter::InvalidArgument>([&] { NegativeSource n({}, {}); });
  NegativeSource small(std::vector<cv::Mat>{cv::Mat(8, 8, CV_8UC1, cv::Scalar(3))});
  CascadeModel none;
  none.window = {16, 16};
  CascadeEvaluator ev(none);
  std::vector<cv::Mat> out;
  (void)test_util::error_of<horopter::InvalidArgument>([&] { small.collect(ev, 1, 10, out); });
}

TEST(CascadeSamples, SamplesShowTheLandmarkAndAreDeterministic) {
  CASCADE_NEED_BACKGROUNDS();
  const auto bgs = cascade_test::backgrounds();
  const cv::Mat lm = cascade_test::drawn_landmark();
  SampleSynthesisOptions so;
  so.window = {24, 20};
  so.seed = 5;
  const auto a = synthesize_positives(lm, bgs, 30, so);
  const auto b = synthesize_positives(lm, bgs, 30, so);
  ASSERT_EQ(a.size(), 30u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].size(), cv::Size(24, 20));
    ASSERT_EQ(a[i].type(), CV_8UC1);
    EXPECT_EQ(cv::norm(a[i], b[i], cv::NORM_INF), 0.0);
  }
  // without any randomness the sample is the landmark scaled to the window's centre
  SampleSynthesisOptions exact;
  exact.window = {32, 32};
  exact.fill = 1.0;
  exact.max_tilt_deg = exact.max_roll_deg = exact.scale_jitter = exact.max_shift = exact.max_offset = exact.noise_sigma = 0;
  exact.gain_min = exact.gain_max = 1.0;
  const auto s = synthesize_positives(lm, bgs, 1, exact);
  cv::Mat ref;
  cv::resize(lm, ref, {32, 32}, 0, 0, cv::INTER_AREA);
  // the inner part (away from the blended border)
  const cv::Rect inner(3, 3, 26, 26);
  EXPECT_LT(cv::norm(s[0](inner), ref(inner), cv::NORM_L1) / inner.area(), 6.0);
  // the gain and offset change the mean grey level of the landmark accordingly
  exact.gain_min = exact.gain_max = 0.5;
  const auto dark = synthesize_positives(lm, bgs, 1, exact);
  EXPECT_NEAR(cv::mean(dark[0](inner))[0], 0.5 * cv::mean(s[0](inner))[0], 3.0);
}

TEST(CascadeSamples, BadInputIsRejected) {
  const std::vector<cv::Mat> bg = {cv::Mat(30, 30, CV_8UC1, cv::Scalar(9))};
  const cv::Mat lm = cascade_test::drawn_landmark();
  SampleSynthesisOptions so;
  (void)test_util::error_of<horopter::InvalidArgument>([&] { (void)synthesize_positives(cv::Mat(), bg, 1, so); });
  (void)test_util::error_of<horopter::InvalidArgument>([&] { (void)synthesize_positives(lm, {}, 1, so); });
  (void)test_util::error_of<horopter::InvalidArgument>(
      [&] { (void)synthesize_positives(lm, {cv::Mat(10, 10, CV_8UC1, cv::Scalar(1))}, 1, so); });
  auto bad = so;
  bad.fill = 0;
  (void)test_util::error_of<horopter::InvalidArgument>([&] { (void)synthesize_positives(lm, bg, 1, bad); });
  bad = so;
  bad.gain_min = 2.0;
  (void)test_util::error_of<horopter::InvalidArgument>([&] { (void)synthesize_positives(lm, bg, 1, bad); });
  bad = so;
  bad.max_tilt_deg = 85;
  (void)test_util::error_of<horopter::InvalidArgument>([&] { (void)synthesize_positives(lm, bg, 1, bad); });
}
