#pragma once
/// @file
/// The synthetic stereo scene of the image front-end tests (test_stereo_slam,
/// test_landmark_stage): a textured fronto-parallel plane Z = kZ seen by a
/// translating parallel rig (f = kF px, baseline kB m, 640x480), so that
/// every image is an exact sub-pixel shift of one texture and the truth is
/// exact.

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "horopter/stereo/calibration.hpp"

namespace horopter::test_support::plane_scene {

inline constexpr double kF = 500, kCx = 319.5, kCy = 239.5, kB = 0.12, kZ = 2.5;

/// The parallel rig's calibration (identity R, T = (-kB, 0, 0), E and F from them).
inline horopter::stereo::StereoCalibration parallel_calibration(int w = 640, int h = 480) {
  horopter::stereo::StereoCalibration c;
  c.M1 = (cv::Mat_<double>(3, 3) << kF, 0, kCx, 0, kF, kCy, 0, 0, 1);
  c.M2 = c.M1.clone();
  c.D1 = cv::Mat::zeros(1, 5, CV_64F);
  c.D2 = cv::Mat::zeros(1, 5, CV_64F);
  c.R = cv::Mat::eye(3, 3, CV_64F);
  c.T = (cv::Mat_<double>(3, 1) << -kB, 0, 0);
  const cv::Mat Tx = (cv::Mat_<double>(3, 3) << 0, 0, 0, 0, 0, kB, 0, -kB, 0);
  c.E = Tx * c.R;
  c.F = c.M2.inv().t() * c.E * c.M1.inv();
  c.image_size = cv::Size(w, h);
  return c;
}

/// The plane's texture: seeded uniform noise, blurred (sigma 2 px), 1600x700.
inline cv::Mat texture() {
  cv::Mat img(700, 1600, CV_8UC1);
  cv::RNG rng(7);
  rng.fill(img, cv::RNG::UNIFORM, 0, 256);
  cv::GaussianBlur(img, img, cv::Size(0, 0), 2.0);
  cv::normalize(img, img, 0, 255, cv::NORM_MINMAX);
  return img;
}

/// Image of the plane Z = kZ (head frame = camera axes, identity rotation) by a
/// camera whose centre is at x = cam_x: u = f (X - cam_x) / Z + cx, and the
/// texture column of X is a = f X / Z + cx + 60.
inline cv::Mat view(const cv::Mat& tex, double cam_x) {
  const cv::Mat M = (cv::Mat_<double>(2, 3) << 1, 0, kF * cam_x / kZ + 60, 0, 1, 60);
  cv::Mat out;
  cv::warpAffine(tex, out, M, cv::Size(640, 480), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP);
  return out;
}

}  // namespace horopter::test_support::plane_scene
