#pragma once
/// @file
/// Umbrella header of horopter::binocular (paper Sec. 3; docs/binocular.md).
#include "horopter/binocular/calibration.hpp"
#include "horopter/binocular/coordinates.hpp"
#include "horopter/binocular/cyclopean.hpp"
#include "horopter/binocular/disparity.hpp"
#include "horopter/binocular/horopter.hpp"
#include "horopter/binocular/remap.hpp"
#include "horopter/binocular/retinotopic.hpp"
#include "horopter/binocular/rig.hpp"
#include "horopter/binocular/voxel_grid.hpp"
