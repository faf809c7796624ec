#pragma once
/// @file
/// Umbrella header of horopter::stereo (paper Sec. 4.3): calibration,
/// rectification, points of interest, ZNCC epipolar matching, triangulation
/// with covariance and landmark geometry.
#include "horopter/stereo/calibration.hpp"
#include "horopter/stereo/rectification.hpp"
#include "horopter/stereo/features.hpp"
#include "horopter/stereo/zncc.hpp"
#include "horopter/stereo/zncc_score.hpp"
#include "horopter/stereo/triangulation.hpp"
#include "horopter/stereo/landmark.hpp"
