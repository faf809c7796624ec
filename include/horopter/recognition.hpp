#pragma once
/// @file
/// Umbrella header of the recognition module (docs/recognition.md): the
/// Viola–Jones cascade trainer whose cascades cv::CascadeClassifier loads.
#include "horopter/recognition/cascade_boost.hpp"
#include "horopter/recognition/cascade_features.hpp"
#include "horopter/recognition/cascade_model.hpp"
#include "horopter/recognition/cascade_samples.hpp"
#include "horopter/recognition/cascade_trainer.hpp"
#include "horopter/recognition/cascade_xml.hpp"
