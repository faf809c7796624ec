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

// The small scene with a moving object (the box becomes "crate", moved by the
// teacher motion), a directional and a keyframed point light (x = 2 + 2 t,
// intensity 0.2) and a pan actuator with one frame of delay and encoder noise.
inline std::string crate_lights_actuators_scene() {
  std::string text = small_scene(R"(,
  "lighting": {"ambient": 0.5, "lights": [{"type": "directional", "direction": [0, 0, 1], "intensity": 0.3},
     {"type": "point", "keyframes": [{"t": 0, "position": [2, 0, 2], "intensity": 0.2}, {"t": 1, "position": [4, 0, 2]}]}]},
  "actuators": {"pan": {"delay_frames": 1, "encoder_noise_deg": 0.01, "encoder_resolution_deg": 0.01}})");
  const std::string box = R"({"type": "box", "center": [3, 0.8, 0.3], "size": [0.5, 0.5, 0.6]})";
  text.replace(text.find(box), box.size(),
               R"({"type": "box", "name": "crate", "center": [0, 0, 0], "size": [0.4, 0.4, 0.4],
       "motion": {"type": "teacher", "center": [3, 0.3, 1.4], "half_extent": [0.1, 0.1, 0.1]}})");
  return text;
}

}  // namespace sim_test
