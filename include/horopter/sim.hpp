#pragma once
/// @file
/// Umbrella header of horopter::sim (synthetic binocular world with ground truth).

#include "horopter/error.hpp"
#include "horopter/sim/actuator.hpp"
#include "horopter/sim/camera.hpp"
#include "horopter/sim/head.hpp"
#include "horopter/sim/lighting.hpp"
#include "horopter/sim/mesh_io.hpp"
#include "horopter/sim/motion.hpp"
#include "horopter/sim/random.hpp"
#include "horopter/sim/renderer.hpp"
#include "horopter/sim/scene.hpp"
#include "horopter/sim/scene_file.hpp"
#include "horopter/sim/sensor.hpp"
#include "horopter/sim/simulator.hpp"
#include "horopter/sim/texture.hpp"
#include "horopter/sim/trajectory.hpp"
#include "horopter/sim/writer.hpp"
