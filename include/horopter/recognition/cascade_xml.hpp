#pragma once
/// @file
/// OpenCV's cascade file format (the "new" format of opencv_traincascade,
/// <opencv_storage><cascade> with stageType BOOST, featureType HAAR or LBP,
/// stages of weak classifiers with internalNodes "left right featureIdx
/// threshold" (LBP: the threshold replaced by 8 subset ints) and
/// leafValues, then the features): written so that an unmodified
/// cv::CascadeClassifier loads it, and read back (also the stump cascades
/// that ship with OpenCV, e.g. haarcascade_frontalface_default.xml and
/// lbpcascade_frontalface_improved.xml).
///
/// Floats are written as the double they convert to (17 significant
/// digits), so that OpenCV's (float) cast on reading gives back the very
/// same float and the decisions of CascadeEvaluator and cv::CascadeClassifier agree.

#include <filesystem>
#include <string>

#include "horopter/recognition/cascade_model.hpp"

namespace horopter::recognition {

/// The XML text of `model`.
/// @throws horopter::InvalidArgument an invalid model (CascadeModel::validate).
[[nodiscard]] std::string cascade_xml_string(const CascadeModel& model);

/// Writes the XML file (complete or not at all: a temporary file renamed).
/// @throws horopter::InvalidArgument an invalid model; horopter::IoError the file cannot be written.
void write_cascade_xml(const CascadeModel& model, const std::filesystem::path& file);

/// Reads a stump cascade (maxDepth 1 / one internal node per weak classifier).
/// @throws horopter::IoError a missing or unreadable file, not a BOOST
/// cascade of HAAR or LBP features, the old (pre-traincascade) format,
/// trees of more than one node, a missing or malformed field, or a model
/// that fails CascadeModel::validate (the message says which).
[[nodiscard]] CascadeModel read_cascade_xml(const std::filesystem::path& file);

}  // namespace horopter::recognition
