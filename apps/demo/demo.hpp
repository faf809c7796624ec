#pragma once
/// @file
/// `horopter demo`: the end-to-end perception demo (docs/demo.md). The
/// embedded scene rendered in memory; stereo EKF SLAM (motor variant) with
/// and without the Viola-Jones landmark stage, the gaze loop that centres a
/// table object in the narrow views, the cyclopean view with the horopter,
/// jet recognition of the table's objects trained in the run; one report
/// folder (trajectories, map, landmarks, plots, summary.json, index.html).

namespace horopter::programs {

/// argv[0] names the program in messages (e.g. "horopter demo"). Exit status
/// 0: every figure inside its bound; 1: bad input or a failure (one line on
/// stderr, nothing written for bad input); 3: the run finished and wrote its
/// report, but a figure is outside its bound (each one named on stderr).
int demo(int argc, char** argv);

}  // namespace horopter::programs
