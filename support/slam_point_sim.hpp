#pragma once
// Simulated point observations with known truth (no images) for the
// consistency tests: a stereo head moving by exactly the filter's process
// model (Eq. 13, Gaussian velocity impulses), looking at points on a shell
// around it, with pixel noise on both cameras. Data association is known.
// The bodies are compiled once, in slam_point_sim.cpp (horopter_support_slam):
// inline here, they cost every including test about 9 s of compile time.
#include "horopter/slam.hpp"

#include <random>
#include <vector>

namespace slamtest {

using namespace horopter::slam;

struct SimConfig {
  int frames = 300;
  double dt = 1.0 / 30.0;
  double sigma_accel = 0.5, sigma_alpha = 0.5;  // truth = filter process noise
  double sigma_pixel = 1.0;
  double sig_theta0 = 0.02, sig_t0 = 0.02, sig_v0 = 0.05, sig_w0 = 0.05;  // initial covariance
  int landmarks = 240;
  int max_map = 28;
  int min_visible = 10;  // add features when fewer map features are in view
  FeatureType feature_type = FeatureType::Xyz;
  int blackout_begin = -1, blackout_end = -1;  // frames without any measurement
  Vec3 v0 = Vec3(0.05, 0, 0.1), w0 = Vec3(0, 0.35, 0);  // nominal start velocities (turning about the down axis)
  Vec3 world_offset = Vec3::Zero();  // the whole world (start, landmarks) translated by this (same draws)
};

struct FrameStats {
  double nees = 0;     // 6-DoF pose NEES
  double nis = 0;      // nu^T S^-1 nu
  int rows = 0;        // measurement dimension
  double pos_err2 = 0;  // |t_est - t_true|^2
  Vec3 t_est = Vec3::Zero();  // estimated head position (world)
  double cov_trace = 0; // trace of the translation covariance
  bool too_few = false;
  double motor_err = 0;  // |M M~ - 1| (motor variant)
  double t_update_us = 0;
};

/// The stereo rig of the simulation: two identical 640x480 cameras (fx 450,
/// k1 -0.05, k2 0.01), 0.12 m baseline.
horopter::camera::Rigd sim_rig();

/// The initial covariance of the simulated start (diagonal, from c's sigmas).
Eigen::Matrix<double, 12, 12> sim_initial_cov(const SimConfig& c);

/// One run; returns per-frame statistics (frames entries).
std::vector<FrameStats> run_point_sim(Variant var, const SimConfig& cfg, unsigned seed);

struct McSummary {
  std::vector<double> mean_nees;   // per frame, averaged over runs
  std::vector<double> pooled_nis;  // per frame: sum nis / sum rows
  std::vector<int> pooled_rows;
  double mean_of_mean_nees = 0;
  double frac_nees_in = 0, frac_nis_in = 0;
  double nees_lo = 0, nees_hi = 0;
  double rmse_pos = 0;  // over all runs and frames
  double max_motor_err = 0;
  double mean_update_us = 0;
};

/// `runs` runs with seeds seed0, seed0 + 1, ...: the per-frame means and the
/// fractions of frames inside the two-sided 95 % chi^2 bounds.
McSummary monte_carlo(Variant var, const SimConfig& cfg, int runs, unsigned seed0 = 1000);

}  // namespace slamtest
