#pragma once
/// @file
/// The subcommands of the `horopter` program (main.cpp). Each one parses its
/// own command line (argc, argv) with argv[0] the name it prints in its
/// messages ("horopter sim"), inside horopter::detail::guarded_main, and
/// returns the exit status. A subcommand's source is compiled only when its
/// module is built (CMakeLists.txt beside this file).

namespace horopter::programs {

/// Renders a sim scene file into a stereo sequence folder with ground truth (sim.cpp).
int sim(int argc, char** argv);
/// Stereo calibration from chessboard pairs; ZNCC matching, triangulation, landmark geometry (stereo.cpp).
int stereo(int argc, char** argv);
/// Stereo EKF SLAM on a sequence folder: trajectory, map, plots, ATE/RPE (slam.cpp).
int slam(int argc, char** argv);
/// Viola-Jones cascades: create-samples, train, evaluate, detect; locate: 3D landmarks (landmarks.cpp).
int landmarks(int argc, char** argv);
/// Object recognition by Gabor jets: train, test on class folders (recognize.cpp).
int recognize(int argc, char** argv);
/// Cyclopean view and 3D log-polar voxel grid of a stereo pair or disparity map (visual_space.cpp).
int visual_space(int argc, char** argv);
/// 2D retinotopic (cortical) maps of an image or of every image of a folder (retina.cpp).
int retina(int argc, char** argv);
/// The whole system per frame over a sequence rendered into memory: per-stage timings, frames/s (apps/realtime).
int realtime(int argc, char** argv);

}  // namespace horopter::programs
