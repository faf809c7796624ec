#pragma once
/// @file
/// Images between NumPy and OpenCV (docs/python.md, "Images"): the stereo,
/// sim and slam bindings share these two conversions.

#include <opencv2/core.hpp>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <utility>

namespace horopter::python {

namespace py = pybind11;

/// An image as a cv::Mat sharing the array's memory (made C-contiguous first
/// when it is not); the returned array keeps that memory alive. Grey: shape
/// (H, W), dtype uint8, uint16, float32 or float64; with `colour`, also
/// (H, W, 3) uint8 (BGR, OpenCV's order).
/// @throws horopter::InvalidArgument "func: argument 'arg' must be ..." with what was got.
std::pair<cv::Mat, py::array> image_of(py::handle obj, const char* func, const char* arg, bool colour = false);

/// A NumPy copy of a CV_8UC1 / CV_8UC3 / CV_16UC1 / CV_32FC1 / CV_64FC1 image:
/// shape (H, W) or (H, W, 3), the matching dtype.
py::array to_numpy(const cv::Mat& m);

}  // namespace horopter::python
