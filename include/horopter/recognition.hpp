#pragma once
/// @file
/// Umbrella header of horopter::recognition (paper Secs. 4.2–4.3): cascade
/// detection on a stereo pair along the epipolar band, the 3D landmark
/// geometry with covariance, and the labelled landmark for the map.
#include "horopter/recognition/detector.hpp"
#include "horopter/recognition/landmark3d.hpp"
#include "horopter/recognition/landmark.hpp"
