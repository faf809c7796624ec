#pragma once
/// @file
/// Umbrella header of horopter::recognition (docs/recognition.md; paper
/// Secs. 4.2–4.3): cascade detection on a stereo pair along the epipolar
/// band, the 3D landmark geometry with covariance, the labelled landmark for
/// the map, and the Viola–Jones cascade trainer whose cascades
/// cv::CascadeClassifier loads; view-based object recognition by Gabor jets
/// with the jet-kernel SVM, nearest neighbour and a histogram floor (paper
/// of the wide/narrow head, Secs. 3-5).
#include "horopter/recognition/cascade_boost.hpp"
#include "horopter/recognition/cascade_features.hpp"
#include "horopter/recognition/cascade_model.hpp"
#include "horopter/recognition/cascade_samples.hpp"
#include "horopter/recognition/cascade_trainer.hpp"
#include "horopter/recognition/cascade_xml.hpp"
#include "horopter/recognition/detector.hpp"
#include "horopter/recognition/gabor_jets.hpp"
#include "horopter/recognition/jet_classifier.hpp"
#include "horopter/recognition/jet_evaluation.hpp"
#include "horopter/recognition/jet_similarity.hpp"
#include "horopter/recognition/landmark.hpp"
#include "horopter/recognition/landmark3d.hpp"
