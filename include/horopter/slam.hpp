#pragma once
/// @file
/// Umbrella header of horopter::slam (stereo EKF SLAM, paper Sec. 4.1 and 4.4).
#include "horopter/slam/active_search.hpp"
#include "horopter/slam/camera.hpp"
#include "horopter/slam/evaluation.hpp"
#include "horopter/slam/feature_model.hpp"
#include "horopter/slam/head_model.hpp"
#include "horopter/slam/io.hpp"
#include "horopter/slam/landmark_model.hpp"
#include "horopter/slam/motor.hpp"
#include "horopter/slam/options.hpp"
#include "horopter/slam/relocalisation.hpp"
#include "horopter/slam/rotation.hpp"
#include "horopter/slam/sequence.hpp"
#include "horopter/slam/stereo_ekf.hpp"
#include "horopter/slam/stereo_slam.hpp"
