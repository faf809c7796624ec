#pragma once
/// @file
/// horopter::camera: the camera model, head frame and rig every module uses
/// (target horopter::camera; docs/camera.md).
#include "horopter/camera/convert.hpp"
#include "horopter/camera/epipolar.hpp"
#include "horopter/camera/head_frame.hpp"
#include "horopter/camera/pinhole.hpp"
#include "horopter/camera/rig.hpp"
#include "horopter/camera/sequence_files.hpp"
#include "horopter/camera/stereo_calibration.hpp"
