#pragma once
// Shared data of the cascade tests: background images from the data cache
// (scripts/fetch-data.sh), a drawn landmark, window sets.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace cascade_test {

inline std::filesystem::path cache(const std::string& rel) {
  return std::filesystem::path(HOROPTER_DATA_CACHE) / "recognition" / rel;
}

inline bool ci() {
  const char* c = std::getenv("CI");
  return c && std::string(c) == "true";
}

/// Missing real data: FAIL under CI=true (scripts/test.sh fetched it), otherwise SKIP (never pass).
#define CASCADE_NEED_DATA(path)                                                               \
  do {                                                                                        \
    if (!std::filesystem::exists(path)) {                                                     \
      if (::cascade_test::ci()) FAIL() << "missing test data " << (path) << " (run scripts/fetch-data.sh)"; \
      GTEST_SKIP() << "missing test data " << (path) << " (run scripts/fetch-data.sh)";       \
    }                                                                                         \
  } while (0)
#define CASCADE_NEED_BACKGROUNDS() CASCADE_NEED_DATA(::cascade_test::cache("backgrounds/brick.png"))

// The background images as `horopter landmarks` reads its --backgrounds folder:
// sorted by name, decoded as BGR and converted with cv::cvtColor.
inline std::vector<cv::Mat> backgrounds() {
  std::vector<cv::Mat> out;
  for (const char* n : {"brick.png", "building.jpg", "graf1.png", "grass.png", "gravel.png", "starry_night.jpg"}) {
    const cv::Mat bgr = cv::imread(cache(std::string("backgrounds/") + n).string(), cv::IMREAD_COLOR);
    if (bgr.empty()) continue;
    cv::Mat g;
    cv::cvtColor(bgr, g, cv::COLOR_BGR2GRAY);
    out.push_back(g);
  }
  return out;
}

// scikit-image's LFW windows (25x25): faces or non-faces, index 0..99.
inline std::vector<cv::Mat> lfw(bool faces, int from = 0, int to = 100) {
  std::vector<cv::Mat> out;
  for (int i = from; i < to; ++i) {
    char name[48];
    std::snprintf(name, sizeof name, "lfw/%s/%s/%03d.pgm", i < 50 ? "train" : "test", faces ? "faces" : "nonfaces", i);
    cv::Mat m = cv::imread(cache(name).string(), cv::IMREAD_GRAYSCALE);
    if (!m.empty()) out.push_back(m);
  }
  return out;
}

// A drawn landmark: a dark disc with a bright cross on a mid-grey square.
inline cv::Mat drawn_landmark() {
  cv::Mat m(64, 64, CV_8UC1, cv::Scalar(150));
  cv::circle(m, {32, 32}, 26, cv::Scalar(30), cv::FILLED, cv::LINE_AA);
  cv::line(m, {14, 32}, {50, 32}, cv::Scalar(240), 6, cv::LINE_AA);
  cv::line(m, {32, 14}, {32, 50}, cv::Scalar(240), 6, cv::LINE_AA);
  return m;
}

}  // namespace cascade_test
