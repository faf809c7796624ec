#pragma once
// A small valid scene file used by several sim tests.
#include <string>

namespace sim_test {

inline std::string small_scene(const std::string& extra_root = {}) {
  return R"({
  "seed": 5,
  "render": {"supersampling": 1},
  "sensor": {"noise_sigma": 2.0, "exposure_amplitude": 0.05, "exposure_jitter": 0.02},
  "cameras": [
    {"name": "left", "eye": "left", "width": 160, "height": 120, "fx": 130, "dist": [-0.05, 0.01, 0, 0, 0]},
    {"name": "right", "eye": "right", "width": 160, "height": 120, "fx": 131, "cx": 80.5}
  ],
  "textures": {
    "wall": {"type": "noise"},
    "poster": {"type": "blocks", "cells": 5}
  },
  "objects": [
    {"type": "room", "min": [-1, -1.5, 0], "max": [8, 1.5, 2.5], "walls": {"texture": "wall", "tile": 1.0},
     "floor": {"texture": "wall", "tile": 2.0}},
    {"type": "poster", "name": "P", "center": [7.99, 0, 1.5], "facing": [-1, 0, 0], "material": {"texture": "poster"}},
    {"type": "box", "center": [3, 0.8, 0.3], "size": [0.5, 0.5, 0.6]}
  ],
  "trajectory": {
    "fps": 10,
    "keyframes": [
      {"t": 0, "position": [0, 0, 1.5], "vergence_deg": 1.0},
      {"t": 1, "position": [1, 0, 1.5], "pan_deg": 5, "tilt_deg": -3, "fixation_distance": 3.0}
    ]
  })" + extra_root + "\n}\n";
}

}  // namespace sim_test
