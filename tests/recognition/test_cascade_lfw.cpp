// A real-data training run (label recognition_long): a 24x24 HAAR BASIC
// cascade of 3 stages trained on the held-in half of scikit-image's LFW
// subset, written as XML and run by cv::CascadeClassifier on the held-out
// half: the same decisions as CascadeEvaluator on every window, and
// window-level figures within bounds measured with the same settings
// (docs/results.md: hit rate 0.92, false-alarm rate 0.00 on 50 + 50
// windows at 3 stages).
#include <gtest/gtest.h>

#include <filesystem>

#include <opencv2/core/ocl.hpp>
#include <opencv2/objdetect.hpp>

#include "cascade_test_data.hpp"
#include "horopter/recognition/cascade_trainer.hpp"
#include "horopter/recognition/cascade_xml.hpp"

using namespace horopter::recognition;
namespace fs = std::filesystem;

namespace {

std::vector<cv::Mat> to24(const std::vector<cv::Mat>& in) {
  std::vector<cv::Mat> out;
  for (const auto& m : in) {
    cv::Mat r;
    cv::resize(m, r, {24, 24}, 0, 0, cv::INTER_AREA);
    out.push_back(r);
  }
  return out;
}

}  // namespace

TEST(CascadeLfw, HeldOutWindowsHaarBasic) {
  CASCADE_NEED_DATA(cascade_test::cache("lfw/test/nonfaces/099.pgm"));
  CASCADE_NEED_BACKGROUNDS();
  cv::ocl::setUseOpenCL(false);
  auto pos = to24(cascade_test::lfw(true, 0, 50));
  const std::size_t n = pos.size();
  for (std::size_t i = 0; i < n; ++i) {
    cv::Mat f;
    cv::flip(pos[i], f, 1);
    pos.push_back(f);
  }
  NegativeSource negs(cascade_test::backgrounds(), to24(cascade_test::lfw(false, 0, 50)), 1);
  CascadeTrainingOptions o;
  o.window = {24, 24};
  o.stages = 3;
  o.negatives_per_stage = 300;
  const auto res = train_cascade(pos, negs, o);
  ASSERT_EQ(res.model.stages.size(), 3u) << res.stopped_early;
  const fs::path xml = fs::temp_directory_path() / "horopter_cascade_lfw.xml";
  write_cascade_xml(res.model, xml);
  cv::CascadeClassifier cc;
  ASSERT_TRUE(cc.load(xml.string()));
  fs::remove(xml);
  CascadeEvaluator ours(res.model);
  std::size_t hits = 0, fas = 0, agree = 0;
  const auto faces = to24(cascade_test::lfw(true, 50, 100)), others = to24(cascade_test::lfw(false, 50, 100));
  for (int cls = 0; cls < 2; ++cls)
    for (const auto& w : cls == 0 ? faces : others) {
      std::vector<cv::Rect> found;
      cc.detectMultiScale(w, found, 1.1, 0, 0, w.size(), w.size());
      const bool mine = ours.run_window(w) == 3;
      agree += mine == !found.empty() ? 1 : 0;
      (cls == 0 ? hits : fas) += mine ? 1 : 0;
    }
  std::printf("[ lfw ] held-out hit rate %zu/50, false alarms %zu/50, agreement %zu/100\n", hits, fas, agree);
  EXPECT_EQ(agree, 100u);
  EXPECT_GE(hits, 42u);  // 0.84 (measured 0.92)
  EXPECT_LE(fas, 5u);    // 0.10 (measured 0.00)
}
