#pragma once
/// @file
/// Umbrella header of the G(4,1) algebra core (horopter::cga). Header-only,
/// standard library only. Conventions: docs/conventions.md.
/// @defgroup cga Conformal geometric algebra G(4,1)
/// Multivectors (dense and compile-time sparse), the entities of Table 1 of
/// Petrilli-Barceló et al. (2010), meets, versors and their Lie algebra.

#include "horopter/cga/blade.hpp"
#include "horopter/cga/circle.hpp"
#include "horopter/cga/flat_point.hpp"
#include "horopter/cga/line.hpp"
#include "horopter/cga/meet.hpp"
#include "horopter/cga/motor.hpp"
#include "horopter/cga/multivector.hpp"
#include "horopter/cga/mv.hpp"
#include "horopter/cga/plane.hpp"
#include "horopter/cga/point.hpp"
#include "horopter/cga/point_pair.hpp"
#include "horopter/cga/print.hpp"
#include "horopter/cga/rotor.hpp"
#include "horopter/cga/sphere.hpp"
#include "horopter/cga/translator.hpp"
#include "horopter/cga/vec3.hpp"
#include "horopter/cga/versor.hpp"
