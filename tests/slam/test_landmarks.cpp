// Landmarks in the EKF (landmark_model.hpp, StereoEkf::update_landmarks):
// the measurement's Jacobians against central differences, the tangent
// basis, a simulated head (analytic observations from a true pose plus
// noise) re-sighting landmarks after 2 s without them, association of two
// same-label posters 1 m apart, bad observations, the map file's landmark
// rows (round trip, the old version 3 layout, malformed rows).
#include "horopter/slam.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <limits>
#include <numbers>
#include <random>
#include <unistd.h>

#include "numdiff.hpp"
#include "poses.hpp"
#include "slam_landmark_sim.hpp"
#include "slam_point_sim.hpp"

using namespace horopter::slam;
using slamtest::jacobian_matches;
using slamtest::numdiff;
using slamtest::so3_exp;
using slamtest::so3_log;
namespace cga = horopter::cga;
namespace fs = std::filesystem;

namespace {

const Variant kVariants[] = {Variant::Quaternion, Variant::ErrorState, Variant::Motor};

VecX boxplus(Variant var, const VecX& x, const VecX& d) {
  if (var == Variant::ErrorState) return head_correct(var, x, d);
  return x + d;
}

HeadState random_head(std::mt19937& g) {
  std::normal_distribution<double> n(0, 1);
  HeadState h;
  const Vec3 t = Vec3(n(g), n(g), n(g)) * 0.5 + Vec3(40, -25, 12);  // far from the origin
  h.world_T_head = cga::Motord(rotor_of(qexp(Vec3(n(g), n(g), n(g)) * 0.6)), cga::to_vec3(t));
  h.v = Vec3(n(g), n(g), n(g)) * 0.3;
  h.w = Vec3(n(g), n(g), n(g)) * 0.4;
  return h;
}

// A landmark observation z seen from head h: centre ph, normal nh (head frame).
LandmarkObservation make_obs(const Vec3& ph, const Vec3& nh, double sc = 0.01, double sn = 0.01) {
  LandmarkObservation z;
  z.label = "poster";
  z.centre = ph;
  z.normal = nh.normalized();
  const Mat32 B = tangent_basis(z.normal);
  z.covariance.setZero();
  z.covariance.topLeftCorner<3, 3>() = sc * sc * Mat3::Identity();
  z.covariance.bottomRightCorner<3, 3>() = sn * sn * B * B.transpose();
  return z;
}

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("horopter_slam_landmarks_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d / name;
}

StereoEkf identity_filter(Variant var = Variant::ErrorState) {
  FilterOptions opt;
  opt.variant = var;
  Eigen::Matrix<double, 12, 12> P0 = Eigen::Matrix<double, 12, 12>::Zero();
  P0.diagonal() << Vec3::Constant(1e-4), Vec3::Constant(1e-4), Vec3::Constant(2.5e-3), Vec3::Constant(2.5e-3);
  return StereoEkf(slamtest::sim_rig(), opt, HeadState{}, P0);
}

bool same_bits(const MatX& a, const MatX& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

}  // namespace

TEST(SlamLandmarks, TangentBasisAndRetraction) {
  std::mt19937 g(3);
  std::normal_distribution<double> n(0, 1);
  std::vector<Vec3> normals = {Vec3::UnitX(), -Vec3::UnitX(), Vec3(-0.5, 0.1, 0.2).normalized(), Vec3::UnitZ()};
  for (int i = 0; i < 20; ++i) normals.push_back(Vec3(n(g), n(g), n(g)).normalized());
  for (const Vec3& nn : normals) {
    const Mat3 Q = normal_frame(nn);
    EXPECT_LT((Q.transpose() * Q - Mat3::Identity()).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_NEAR(Q.determinant(), 1.0, 1e-14);
    EXPECT_LT((Q.col(0).cross(Q.col(1)) - nn).norm(), 1e-14);
    // the retraction turns the normal by |delta| toward Q_12 delta, and keeps Q a rotation
    const Eigen::Vector2d delta(0.03, -0.02);
    const Mat3 Q2 = retract_frame(Q, delta);
    EXPECT_NEAR(std::acos(std::clamp(Q2.col(2).dot(nn), -1.0, 1.0)), delta.norm(), 1e-12);
    const Vec3 dir = (Q2.col(2) - nn.dot(Q2.col(2)) * nn).normalized();
    EXPECT_LT((dir - (Q.leftCols<2>() * delta).normalized()).norm(), 1e-12);
    EXPECT_LT((Q2.transpose() * Q2 - Mat3::Identity()).cwiseAbs().maxCoeff(), 1e-14);
  }
}

TEST(SlamLandmarks, MeasurementJacobians) {
  std::mt19937 g(11);
  std::normal_distribution<double> n(0, 1);
  for (Variant var : kVariants) {
    for (int trial = 0; trial < 4; ++trial) {
      const HeadState h = random_head(g);
      const VecX x = head_to_params(var, h);
      const Mat3 R = rotation_of(h.world_T_head);
      // landmark 2.5 m ahead of the head, its normal roughly toward the head
      const Vec3 ph(0.3 * n(g), 0.2 * n(g), 2.5 + 0.3 * n(g));
      const Vec3 nh = (-ph.normalized() + 0.3 * Vec3(n(g), n(g), n(g))).normalized();
      const Vec3 cw = R * ph + translation_of(h.world_T_head);
      const Mat3 Qw = normal_frame(R * nh);
      // an observation a little off the prediction (both signs of the residual occur)
      const LandmarkObservation z = make_obs(ph + 0.02 * Vec3(n(g), n(g), n(g)),
                                             so3_exp(0.02 * Vec3(n(g), n(g), n(g))) * nh);
      const LandmarkLinearisation L = linearise_landmark(var, x, cw, Qw, z);
      EXPECT_LT((L.centre_head - ph).norm(), 1e-9);
      EXPECT_LT((L.normal_head - nh).norm(), 1e-12);
      const MatX Hh = numdiff([&](const VecX& d) -> VecX {
        return -linearise_landmark(var, boxplus(var, x, d), cw, Qw, z).nu;
      }, head_dim(var));
      EXPECT_TRUE(jacobian_matches(L.H_head, Hh)) << to_string(var);
      const MatX Hl = numdiff([&](const VecX& d) -> VecX {
        return -linearise_landmark(var, x, cw + d.head<3>(), retract_frame(Qw, d.tail<2>()), z).nu;
      }, kLandmarkDim);
      EXPECT_TRUE(jacobian_matches(L.H_lmk, Hl)) << to_string(var);
      // R = T Sigma T^T: the centre block is Sigma's, the normal block sn^2 I (B_z^T B_z = I)
      EXPECT_LT((L.R.topLeftCorner<3, 3>() - 1e-4 * Mat3::Identity()).cwiseAbs().maxCoeff(), 1e-18);
      EXPECT_LT((L.R.bottomRightCorner<2, 2>() - 1e-4 * Eigen::Matrix2d::Identity()).cwiseAbs().maxCoeff(), 1e-18);

      // first sighting: world state and its Jacobians
      Vec3 c0;
      Mat3 Q0;
      Eigen::Matrix<double, 5, Eigen::Dynamic> Jh;
      Eigen::Matrix<double, 5, 6> Jz;
      landmark_from_observation(var, x, z, c0, Q0, &Jh, &Jz);
      EXPECT_LT((c0 - (R * z.centre + translation_of(h.world_T_head))).norm(), 1e-12);
      EXPECT_LT((Q0.col(2) - R * z.normal).norm(), 1e-12);
      auto state = [&](const Vec3& c, const Mat3& Q) -> VecX {  // (c - c0, Q0_12^T n): the tangent coordinates
        VecX y(5);
        y.head<3>() = c - c0;
        y.tail<2>() = Q0.leftCols<2>().transpose() * Q.col(2);
        return y;
      };
      const MatX Jhn = numdiff([&](const VecX& d) -> VecX {
        Vec3 c;
        Mat3 Q;
        landmark_from_observation(var, boxplus(var, x, d), z, c, Q);
        return state(c, Q);
      }, head_dim(var));
      EXPECT_TRUE(jacobian_matches(Jh, Jhn)) << to_string(var);
      const MatX Jzn = numdiff([&](const VecX& d) -> VecX {
        LandmarkObservation zz = z;
        zz.centre += d.head<3>();
        zz.normal += d.tail<3>();  // landmark_from_observation renormalises R n
        Vec3 c;
        Mat3 Q;
        landmark_from_observation(var, x, zz, c, Q);
        return state(c, Q);
      }, 6);
      // only the tangent part of a normal perturbation counts: compare on it
      Eigen::Matrix<double, 6, 6> Pt = Eigen::Matrix<double, 6, 6>::Identity();
      Pt.bottomRightCorner<3, 3>() -= z.normal * z.normal.transpose();
      EXPECT_TRUE(jacobian_matches(Jz * Pt, Jzn * Pt)) << to_string(var);
    }
  }
}

// The simulated head: three landmarks on a wall 3 m ahead (two "poster"s 1 m
// apart and a "sign"), seen in frames 0..9, lost in frames 10..39 (1 s), seen
// again from frame 40. 50 Monte Carlo runs with fixed seeds, each variant.
TEST(SlamLandmarks, ResightingShrinksPoseCovarianceWithConsistentNees) {
  const std::vector<slamtest::TrueLandmark> wall = {
      {"poster", Vec3(-0.5, 0.0, 3.0), Vec3(0, 0, -1)},
      {"poster", Vec3(0.5, 0.0, 3.0), Vec3(0, 0, -1)},
      {"sign", Vec3(0.0, -0.8, 3.2), Vec3(0.3, 0, -1).normalized()}};
  // Head noise: translation drifts (0.5 m/s^2), rotation less (0.1 rad/s^2),
  // so that 1 s without landmarks leaves the pose uncertain to ~0.1 m but
  // still far below the posters' spacing (nearest-neighbour association).
  const double dt = 1.0 / 30, sa = 0.5, sw = 0.1, sc = 0.01, sn = 0.01;
  const int frames = 60, lost_begin = 10, resight = 40, runs = 50;
  for (Variant var : kVariants) {
    std::vector<double> mean_nees(frames, 0.0), ratio(runs, 0.0);
    int wrong_association = 0, gated = 0, resighted = 0;
    for (int run = 0; run < runs; ++run) {
      std::mt19937 g(1000 + run);
      std::normal_distribution<double> N(0, 1);
      const Vec3 offset(40, -25, 12);  // far from the origin
      std::vector<slamtest::TrueLandmark> lm = wall;
      for (auto& l : lm) l.centre += offset;
      HeadState est;
      est.world_T_head = cga::Motord(cga::Rotord(), cga::to_vec3(offset));
      Eigen::Matrix<double, 12, 12> P0 = Eigen::Matrix<double, 12, 12>::Zero();
      const double st = 0.01, sth = 0.01, sv = 0.05, sww = 0.05;
      P0.diagonal() << Vec3::Constant(sth * sth), Vec3::Constant(st * st), Vec3::Constant(sv * sv),
          Vec3::Constant(sww * sww);
      HeadState tru = est;
      const Vec4 q0 = qexp(sth * Vec3(N(g), N(g), N(g)));
      tru.world_T_head = cga::Motord(rotor_of(q0), cga::to_vec3(Vec3(offset + st * Vec3(N(g), N(g), N(g)))));
      tru.v = est.v + sv * Vec3(N(g), N(g), N(g));
      tru.w = est.w + sww * Vec3(N(g), N(g), N(g));
      FilterOptions opt;
      opt.variant = var;
      opt.sigma_accel = sa;
      opt.sigma_alpha = sw;
      StereoEkf ekf(slamtest::sim_rig(), opt, est, P0);
      std::vector<int> id_of(lm.size(), -1);
      double trace_before = 0;
      for (int k = 0; k < frames; ++k) {
        slamtest::step_true_head(tru, dt, sa, sw, g);
        ekf.predict(dt);
        if (k < lost_begin || k >= resight) {
          std::vector<LandmarkObservation> obs;
          for (const auto& l : lm)
            obs.push_back(slamtest::observe_landmark(l, rotation_of(tru.world_T_head), translation_of(tru.world_T_head),
                                                     sc, sn, g));
          const LandmarkUpdateReport rep = ekf.update_landmarks(obs);
          for (std::size_t i = 0; i < lm.size(); ++i) {
            if (k == 0) {
              id_of[i] = rep.landmark_ids[i];
            } else if (rep.landmark_ids[i] == -1) {
              ++gated;  // outside the 0.999 gate: expected for 0.1 % of the observations
            } else if (rep.landmark_ids[i] != id_of[i]) {
              ++wrong_association;
            }
            if (k == resight && rep.landmark_ids[i] == id_of[i]) ++resighted;
          }
        }
        const Eigen::Matrix<double, 6, 6> Pe = ekf.pose_covariance();
        const Eigen::Matrix<double, 6, 1> e = slamtest::pose_error(ekf.head(), tru);
        mean_nees[k] += e.dot(Pe.ldlt().solve(e)) / runs;
        if (k == resight - 1) trace_before = Pe.bottomRightCorner<3, 3>().trace();
        if (k == resight + 9) ratio[run] = Pe.bottomRightCorner<3, 3>().trace() / trace_before;
      }
      EXPECT_EQ(ekf.landmark_count(), 3);
    }
    const double lo = chi2_quantile(0.025, 6 * runs) / runs, hi = chi2_quantile(0.975, 6 * runs) / runs;
    int in = 0;
    double mean = 0;
    for (double v : mean_nees) {
      in += v >= lo && v <= hi;
      mean += v / frames;
    }
    const double worst_ratio = *std::max_element(ratio.begin(), ratio.end());
    std::printf("[%s] trace ratio 10 frames after the re-sighting: worst %.4f; mean NEES %.3f, at frame %d %.3f, "
                "frames in [%.2f, %.2f]: %d of %d\n",
                to_string(var), worst_ratio, mean, resight + 9, mean_nees[resight + 9], lo, hi, in, frames);
    std::printf("[%s] wrong associations %d, gated out %d of %d, re-sighted at the first frame back %d of %d\n",
                to_string(var), wrong_association, gated, runs * 29 * 3, resighted, runs * 3);
    EXPECT_EQ(wrong_association, 0) << to_string(var);
    EXPECT_LE(gated, runs * 29 * 3 / 200) << to_string(var);  // <= 0.5 %
    EXPECT_EQ(resighted, runs * 3) << to_string(var);
    EXPECT_LE(worst_ratio, 0.5) << to_string(var);
    EXPECT_GE(mean_nees[resight + 9], lo) << to_string(var);
    EXPECT_LE(mean_nees[resight + 9], hi) << to_string(var);
    EXPECT_GE(in, frames * 9 / 10) << to_string(var);
  }
}

TEST(SlamLandmarks, SameLabelPostersOneMetreApartAreToldApart) {
  StereoEkf ekf = identity_filter();
  const Vec3 a(-0.5, 0.0, 3.0), b(0.5, 0.0, 3.0), n(0, 0, -1);
  // poster A alone: a new landmark
  LandmarkUpdateReport r = ekf.update_landmarks({make_obs(a, n)});
  ASSERT_EQ(r.added, 1);
  const int id_a = r.landmark_ids[0];
  // poster B, same label, 1 m away: not A, a new landmark
  r = ekf.update_landmarks({make_obs(b, n)});
  EXPECT_EQ(r.accepted, 0);
  ASSERT_EQ(r.added, 1);
  const int id_b = r.landmark_ids[0];
  EXPECT_NE(id_a, id_b);
  EXPECT_GT(r.distances[0], chi2_quantile(ekf.options().landmark_new_probability, 5));
  // B's measurement is far from A's prediction, A's own is near
  EXPECT_GT(ekf.landmark_distance2(id_a, make_obs(b, n)), 1000.0);
  EXPECT_LT(ekf.landmark_distance2(id_a, make_obs(a + Vec3(0.005, 0, 0), n)), chi2_quantile(0.999, 5));
  // both seen, listed B first: each goes to its own landmark
  ekf.predict(1.0 / 30);
  r = ekf.update_landmarks({make_obs(b + Vec3(0.004, -0.003, 0.002), n), make_obs(a + Vec3(-0.002, 0.003, 0.001), n)});
  EXPECT_EQ(r.accepted, 2);
  EXPECT_EQ(r.added, 0);
  EXPECT_EQ(r.landmark_ids[0], id_b);
  EXPECT_EQ(r.landmark_ids[1], id_a);
  EXPECT_EQ(r.rows, 10);
  EXPECT_EQ(ekf.landmark_count(), 2);
  // a landmark of another label at A's place is not A
  LandmarkObservation sign = make_obs(a, n);
  sign.label = "sign";
  r = ekf.update_landmarks({sign});
  EXPECT_EQ(r.added, 1);
  EXPECT_EQ(ekf.landmark_count(), 3);
  // between the gate and the new-landmark quantile: ambiguous, dropped (no update, no landmark)
  const MatX P = ekf.covariance();
  // an offset along y found by bisection so that d2 is midway
  const double gate = chi2_quantile(0.999, 5), fresh = chi2_quantile(ekf.options().landmark_new_probability, 5);
  double lo = 0, hi = 0.5;
  for (int it = 0; it < 60; ++it) {
    const double u = 0.5 * (lo + hi);
    (ekf.landmark_distance2(id_a, make_obs(a + Vec3(0, u, 0), n)) < 0.5 * (gate + fresh) ? lo : hi) = u;
  }
  const LandmarkObservation mid = make_obs(a + Vec3(0, lo, 0), n);
  const double d2 = ekf.landmark_distance2(id_a, mid);
  std::printf("ambiguous offset %.4f m, d2 %.3f between %.3f and %.3f\n", lo, d2, gate, fresh);
  ASSERT_GT(d2, chi2_quantile(0.999, 5));
  ASSERT_LT(d2, chi2_quantile(ekf.options().landmark_new_probability, 5));
  r = ekf.update_landmarks({mid});
  EXPECT_EQ(r.rejected, 1);
  EXPECT_EQ(r.landmark_ids[0], -1);
  EXPECT_EQ(ekf.landmark_count(), 3);
  EXPECT_TRUE(same_bits(P, ekf.covariance()));
}

TEST(SlamLandmarks, BadObservationsLeaveTheFilterUnchanged) {
  StereoEkf ekf = identity_filter();
  ASSERT_TRUE(ekf.add_landmark(make_obs(Vec3(0, 0, 3), Vec3(0, 0, -1))));
  ekf.predict(1.0 / 30);
  const FilterSnapshot before = ekf.snapshot();
  const LandmarkObservation good = make_obs(Vec3(0.001, 0, 3.0), Vec3(0, 0, -1));
  auto expect_rejected = [&](const LandmarkObservation& bad, const char* what) {
    try {
      (void)ekf.update_landmarks({good, bad});
      ADD_FAILURE() << "no error for " << what;
    } catch (const horopter::InvalidArgument& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
    const FilterSnapshot after = ekf.snapshot();
    EXPECT_TRUE(same_bits(before.head, after.head));
    EXPECT_TRUE(same_bits(before.covariance, after.covariance));
    EXPECT_EQ(after.landmarks.size(), before.landmarks.size());
    EXPECT_TRUE(same_bits(after.landmarks[0].centre, before.landmarks[0].centre));
    EXPECT_TRUE(same_bits(after.landmarks[0].frame, before.landmarks[0].frame));
    EXPECT_THROW((void)ekf.add_landmark(bad), horopter::InvalidArgument);
    EXPECT_EQ(ekf.landmark_count(), 1);
  };
  expect_rejected(make_obs(Vec3(0, 0, -2), Vec3(0, 0, 1)), "behind the head");
  expect_rejected(make_obs(Vec3(0.3, 0, 0), Vec3(0, 0, -1)), "behind the head");  // z = 0
  LandmarkObservation nan_cov = good;
  nan_cov.covariance(4, 4) = std::numeric_limits<double>::quiet_NaN();
  expect_rejected(nan_cov, "non-finite");
  LandmarkObservation nan_centre = good;
  nan_centre.centre.x() = std::numeric_limits<double>::quiet_NaN();
  expect_rejected(nan_centre, "non-finite");
  LandmarkObservation long_normal = good;
  long_normal.normal *= 1.01;
  expect_rejected(long_normal, "not a unit vector");
  LandmarkObservation zero_normal_cov = good;
  zero_normal_cov.covariance.bottomRightCorner<3, 3>().setZero();
  expect_rejected(zero_normal_cov, "not positive definite");
  LandmarkObservation unlabelled = good;
  unlabelled.label.clear();
  expect_rejected(unlabelled, "no label");
  LandmarkObservation skewed = good;
  skewed.covariance(0, 1) = 1e-3;
  expect_rejected(skewed, "not symmetric");
}

TEST(SlamLandmarks, FeatureRemovalKeepsLandmarkBlocks) {
  StereoEkf ekf = identity_filter();
  const int f0 = *ekf.add_feature(Vec3(0.2, 0.1, 2.0), 1e-4 * Mat3::Identity());
  const int l0 = *ekf.add_landmark(make_obs(Vec3(0, 0, 3), Vec3(0, 0, -1)));
  const int f1 = *ekf.add_feature(Vec3(-0.2, 0.1, 2.5), 1e-4 * Mat3::Identity());
  ASSERT_EQ(ekf.state_dim(), 12 + 3 + 5 + 3);
  const Eigen::Matrix<double, 5, 5> Pl = ekf.landmark_covariance(l0);
  const MatX P = ekf.covariance();
  ekf.remove_feature(f0);
  EXPECT_EQ(ekf.find_landmark(l0)->offset, 12);
  EXPECT_EQ(ekf.find_feature(f1)->offset, 17);
  EXPECT_TRUE(same_bits(ekf.landmark_covariance(l0), Pl));
  EXPECT_TRUE(same_bits(ekf.covariance().block(17, 12, 3, 5), P.block(20, 15, 3, 5)));
  // the snapshot with interleaved blocks resumes
  const StereoEkf copy(slamtest::sim_rig(), ekf.options(), ekf.snapshot());
  EXPECT_TRUE(same_bits(copy.covariance(), ekf.covariance()));
  // and so does its map file (features without patches included)
  const std::string path = scratch("interleaved.bin").string();
  save_map(path, ekf);
  const FilterSnapshot loaded = load_map(path);
  EXPECT_TRUE(same_bits(loaded.covariance, ekf.covariance()));
  ASSERT_EQ(loaded.features.size(), 1u);
  EXPECT_EQ(loaded.features[0].patch.size, 0);
  EXPECT_EQ(loaded.landmarks[0].offset, 12);
  ekf.remove_landmark(l0);
  EXPECT_EQ(ekf.find_feature(f1)->offset, 12);
  EXPECT_THROW(ekf.remove_landmark(l0), horopter::InvalidArgument);
}

namespace {
template <class T>
void put(std::ostream& os, const T& v) {
  os.write(reinterpret_cast<const char*>(&v), sizeof(T));
}
}  // namespace

TEST(SlamLandmarks, MapFileRoundTripOldVersionAndMalformedRows) {
  StereoEkf ekf = identity_filter(Variant::Motor);
  Patch patch;  // 1 x 1: the byte offsets of the malformed-row cases below count its pixel
  patch.size = 1;
  patch.pixels = {77};
  ASSERT_TRUE(ekf.add_feature(Vec3(0.2, 0.1, 2.0), 1e-4 * Mat3::Identity(), patch));
  ASSERT_TRUE(ekf.add_landmark(make_obs(Vec3(-0.5, 0, 3), Vec3(0, 0, -1))));
  LandmarkObservation z = make_obs(Vec3(0.5, 0.1, 3.1), Vec3(0.2, 0, -1).normalized());
  z.label = "fire exit sign";
  ASSERT_TRUE(ekf.add_landmark(z));
  ekf.predict(1.0 / 30);
  ekf.update_landmarks({make_obs(Vec3(-0.49, 0, 3), Vec3(0, 0, -1))});
  const std::string path = scratch("map_v4.bin").string();
  save_map(path, ekf);
  const FilterSnapshot s = load_map(path);
  const FilterSnapshot e = ekf.snapshot();
  ASSERT_EQ(s.landmarks.size(), 2u);
  EXPECT_EQ(s.next_landmark_id, 2);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(s.landmarks[k].id, e.landmarks[k].id);
    EXPECT_EQ(s.landmarks[k].label, e.landmarks[k].label);
    EXPECT_EQ(s.landmarks[k].offset, e.landmarks[k].offset);
    EXPECT_EQ(s.landmarks[k].times_matched, e.landmarks[k].times_matched);
    EXPECT_EQ(s.landmarks[k].last_matched, e.landmarks[k].last_matched);
    EXPECT_TRUE(same_bits(s.landmarks[k].centre, e.landmarks[k].centre));
    EXPECT_TRUE(same_bits(s.landmarks[k].frame, e.landmarks[k].frame));
  }
  EXPECT_EQ(s.landmarks[0].times_matched, 1);
  EXPECT_EQ(s.landmarks[1].label, "fire exit sign");
  EXPECT_TRUE(same_bits(s.covariance, e.covariance));
  const StereoEkf resumed(slamtest::sim_rig(), ekf.options(), s);
  EXPECT_EQ(resumed.landmark_count(), 2);

  // version 3 layout written by hand: one Xyz feature with a patch pose, no landmarks
  {
    const std::string old = scratch("map_v3.bin").string();
    std::ofstream os(old, std::ios::binary);
    const char magic[] = "HOROPTER-SLAM-MAP";
    os.write(magic, sizeof(magic));
    put(os, std::uint32_t{3});
    put(os, std::int32_t{1});  // ErrorState
    put(os, std::int64_t{7});
    put(os, std::int32_t{1});
    put(os, std::int32_t{13});
    const double head[13] = {1, 2, 3, 1, 0, 0, 0, 0.1, 0, 0, 0, 0, 0.2};
    for (double v : head) put(os, v);
    put(os, std::int32_t{1});
    put(os, std::int32_t{0});   // id
    put(os, std::int32_t{0});   // Xyz
    put(os, std::int32_t{12});  // offset
    for (int i = 0; i < 6; ++i) put(os, i < 3 ? 4.0 + i : 0.0);
    put(os, std::int32_t{0});
    put(os, std::int32_t{3});
    put(os, std::int64_t{5});
    put(os, std::int32_t{1});  // patch 1x1
    os.put(static_cast<char>(200));
    put(os, 0.0);
    put(os, 0.0);
    put(os, std::int32_t{1});
    const double motor[8] = {1, 0, 0, 0, 0, 0, 0, 0};
    for (double v : motor) put(os, v);
    put(os, std::int32_t{15});
    for (int i = 0; i < 15; ++i)
      for (int j = 0; j < 15; ++j) put(os, i == j ? 1e-3 * (i + 1) : 0.0);
    os.close();
    const FilterSnapshot o = load_map(old);
    EXPECT_EQ(o.frame, 7);
    ASSERT_EQ(o.features.size(), 1u);
    EXPECT_EQ(o.features[0].y[2], 6.0);
    EXPECT_EQ(o.features[0].times_matched, 3);
    EXPECT_TRUE(o.landmarks.empty());
    EXPECT_EQ(o.next_landmark_id, 0);
    EXPECT_EQ(o.covariance(14, 14), 1.5e-2);
    const StereoEkf f(slamtest::sim_rig(), FilterOptions{}, o);
    EXPECT_EQ(f.landmark_count(), 0);
    EXPECT_EQ(f.feature_count(), 1);
  }

  // malformed landmark rows: IoError, and a filter is left as it was
  std::ifstream is(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(is)), {});
  // the first landmark row: after magic, version, variant, frame, next id, head, the feature (5x5 patch: none here)
  const std::size_t head_bytes = 18 + 4 + 4 + 8 + 4 + 4 + 8 * 14;
  const std::size_t feature_bytes = 4 + (4 + 4 + 4 + 48 + 4 + 4 + 8 + 4 + 1 + 16 + 4);
  const std::size_t lm = head_bytes + feature_bytes;  // the landmark count
  std::int32_t count = 0;
  std::memcpy(&count, bytes.data() + lm, 4);
  ASSERT_EQ(count, 2);
  const std::size_t row = lm + 8;  // id, label length, label...
  auto corrupt = [&](std::size_t at, const std::string& with, const char* what) {
    std::string b = bytes;
    b.replace(at, with.size(), with);
    const std::string p = scratch("bad.bin").string();
    std::ofstream(p, std::ios::binary) << b;
    const FilterSnapshot ref = ekf.snapshot();
    try {
      StereoEkf other(slamtest::sim_rig(), ekf.options(), load_map(p));
      ADD_FAILURE() << "loaded a map with " << what;
    } catch (const horopter::IoError& err) {
      EXPECT_NE(std::string(err.what()).find(what), std::string::npos) << err.what();
    }
    EXPECT_TRUE(same_bits(ekf.snapshot().covariance, ref.covariance));
  };
  auto i32 = [](std::int32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
  auto f64 = [](double v) { return std::string(reinterpret_cast<const char*>(&v), 8); };
  corrupt(lm, i32(-1), "bad landmark count");
  corrupt(row, i32(5), "bad landmark id");
  corrupt(row + 4, i32(0), "label length");
  corrupt(row + 8, std::string(1, '\n'), "control character");
  const std::size_t label0 = 6;  // "poster"
  const std::size_t centre = row + 8 + label0 + 4;
  corrupt(centre, f64(std::numeric_limits<double>::quiet_NaN()), "not finite");
  corrupt(centre + 24, f64(2.0), "not a rotation");
  corrupt(row + 8 + label0, i32(13), "offset");
  {
    std::string b = bytes.substr(0, centre + 10);  // truncated inside a row
    const std::string p = scratch("short.bin").string();
    std::ofstream(p, std::ios::binary) << b;
    EXPECT_THROW((void)load_map(p), horopter::IoError);
  }
}

TEST(SlamLandmarks, KidnappedHeadRelocalisedFromLandmarksAlone) {
  const Vec3 offset(40, -25, 12);
  std::vector<slamtest::TrueLandmark> lm = {{"poster", Vec3(-0.5, 0.0, 3.0), Vec3(0, 0, -1)},
                                            {"poster", Vec3(0.5, 0.0, 3.0), Vec3(0, 0, -1)},
                                            {"sign", Vec3(0.0, -0.8, 3.2), Vec3(0.3, 0, -1).normalized()},
                                            {"door", Vec3(1.6, 0.3, 2.6), Vec3(-1, 0, -0.4).normalized()}};
  for (auto& l : lm) l.centre += offset;
  for (double sign : {1.0, -1.0}) {
    std::mt19937 g(sign > 0 ? 7 : 8);
    // the map: 10 frames seeing every landmark from the start pose
    HeadState start;
    start.world_T_head = cga::Motord(cga::Rotord(), cga::to_vec3(offset));
    Eigen::Matrix<double, 12, 12> P0 = Eigen::Matrix<double, 12, 12>::Zero();
    P0.diagonal() << Vec3::Constant(1e-6), Vec3::Constant(1e-6), Vec3::Constant(1e-6), Vec3::Constant(1e-6);
    FilterOptions opt;
    opt.sigma_accel = 0.1;
    opt.sigma_alpha = 0.1;
    StereoEkf ekf(slamtest::sim_rig(), opt, start, P0);
    std::vector<int> ids;
    for (int k = 0; k < 10; ++k) {
      ekf.predict(1.0 / 30);
      std::vector<LandmarkObservation> obs;
      for (const auto& l : lm) obs.push_back(slamtest::observe_landmark(l, Mat3::Identity(), offset, 0.01, 0.01, g));
      const LandmarkUpdateReport r = ekf.update_landmarks(obs);
      if (k == 0) ids = r.landmark_ids;
    }
    ASSERT_EQ(ekf.landmark_count(), 4);
    // kidnapped: 1.6 m away, turned 35 degrees (both signs) about the vertical and 8 about x
    const Mat3 R = so3_exp(Vec3(0, sign * 35.0 * std::numbers::pi / 180, 0)) * so3_exp(Vec3(0.14, 0, 0));
    const Vec3 t = offset + Vec3(sign * 1.2, 0.1, -1.0);
    // from the two same-label posters alone, then from all four
    for (std::size_t count : {std::size_t{2}, std::size_t{4}}) {
      std::vector<LandmarkObservation> obs;
      for (std::size_t i = 0; i < count; ++i) obs.push_back(slamtest::observe_landmark(lm[i], R, t, 0.01, 0.01, g));
      if (count == 2) {
        // two same-label posters sharing a normal: both assignments fit exactly (the swap is the
        // head turned 180 degrees about the normal); without a prior the fix says so
        const std::optional<Relocalisation> bare = relocalise(ekf.landmarks(), obs);
        ASSERT_TRUE(bare.has_value());
        EXPECT_TRUE(bare->ambiguous);
      }
      RelocalisationOptions ro;
      ro.world_up = -Vec3::UnitY();  // the upright prior (gravity): the start head's up
      const std::optional<Relocalisation> fix = relocalise(ekf.landmarks(), obs, ro);
      ASSERT_TRUE(fix.has_value()) << count;
      EXPECT_FALSE(fix->ambiguous) << count;
      for (std::size_t i = 0; i < count; ++i) EXPECT_EQ(fix->landmark_ids[i], ids[i]) << count;  // posters not swapped
      const double pos_err = (translation_of(fix->world_T_head) - t).norm();
      const double rot_err = so3_log(R.transpose() * rotation_of(fix->world_T_head)).norm();
      std::printf("kidnap (sign %+.0f, %zu landmarks): position error %.4f m, rotation error %.3f deg, %ld hypotheses\n",
                  sign, count, pos_err, rot_err * 180 / std::numbers::pi, fix->hypotheses);
      EXPECT_LT(pos_err, 0.10);
      EXPECT_LT(rot_err, 3.0 * std::numbers::pi / 180);
      if (count == 4) {
        // the filter restarted at the fix, then updated with the same observations
        Eigen::Matrix<double, 12, 12> Pk = Eigen::Matrix<double, 12, 12>::Zero();
        Pk.diagonal() << Vec3::Constant(0.05 * 0.05), Vec3::Constant(0.1 * 0.1), Vec3::Constant(0.01), Vec3::Constant(0.01);
        ekf.reset_head(fix->world_T_head, Pk);
        const LandmarkUpdateReport r = ekf.update_landmarks(obs);
        EXPECT_EQ(r.accepted, 4);
        EXPECT_EQ(r.landmark_ids, std::vector<int>(ids.begin(), ids.begin() + 4));
        HeadState tru;
        tru.world_T_head = slamtest::pose(R, t);
        const Eigen::Matrix<double, 6, 1> e1 = slamtest::pose_error(ekf.head(), tru);
        const double nees = e1.dot(ekf.pose_covariance().ldlt().solve(e1));
        // then 30 frames of the (static) kidnapped head seeing the four landmarks
        for (int k = 0; k < 30; ++k) {
          ekf.predict(1.0 / 30);
          std::vector<LandmarkObservation> more;
          for (const auto& l : lm) more.push_back(slamtest::observe_landmark(l, R, t, 0.01, 0.01, g));
          const LandmarkUpdateReport rk = ekf.update_landmarks(more);
          EXPECT_EQ(rk.landmark_ids, std::vector<int>(ids.begin(), ids.begin() + 4));
        }
        const HeadState h = ekf.head();
        const double pe = (translation_of(h.world_T_head) - t).norm(),
                     re = so3_log(R.transpose() * rotation_of(h.world_T_head)).norm();
        std::printf("  filter: NEES after the first update %.2f; after 30 frames %.4f m, %.3f deg\n", nees, pe,
                    re * 180 / std::numbers::pi);
        EXPECT_LT(nees, chi2_quantile(0.999, 6));
        EXPECT_LT(pe, 0.05);
        EXPECT_LT(re, 1.0 * std::numbers::pi / 180);
      }
    }
  }
  // degenerate: two centres along x, both normals along x -> the rotation about x is free
  EXPECT_THROW((void)align_landmarks({Vec3(0, 0, 3), Vec3(1, 0, 3)}, {Vec3::UnitX(), Vec3::UnitX()},
                                     {Vec3(0, 0, 3), Vec3(1, 0, 3)}, {Vec3::UnitX(), Vec3::UnitX()}),
               horopter::InvalidArgument);
  // an observation behind the head is refused as the filter refuses it
  EXPECT_THROW((void)relocalise({}, {make_obs(Vec3(0, 0, -1), Vec3(0, 0, 1))}), horopter::InvalidArgument);
  EXPECT_FALSE(relocalise({}, {make_obs(Vec3(0, 0, 2), Vec3(0, 0, -1))}).has_value());
}

// The landmarks CSV (write_landmarks_csv): one row per map landmark with the
// world centre and normal of its sighting (the head at the identity: world =
// head frame), the centre's standard deviations from its covariance block,
// and the sightings; a second, re-sighted landmark counts its match.
TEST(SlamLandmarks, LandmarksCsvHoldsCentreNormalSigmaAndSightings) {
  StereoEkf ekf = identity_filter();
  const Vec3 a(-0.5, 0.25, 3.0), b(1.5, -0.25, 4.0), n(0, 0, -1);
  ASSERT_EQ(ekf.update_landmarks({make_obs(a, n)}).added, 1);
  ASSERT_EQ(ekf.update_landmarks({make_obs(b, Vec3(-0.6, 0, -0.8))}).added, 1);
  ASSERT_EQ(ekf.update_landmarks({make_obs(b, Vec3(-0.6, 0, -0.8))}).accepted, 1);
  const fs::path file = scratch("landmarks.csv");
  write_landmarks_csv(file.string(), ekf);
  std::ifstream in(file);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line, "id,label,cx,cy,cz,nx,ny,nz,sigma_cx,sigma_cy,sigma_cz,times_matched,last_matched");
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    ASSERT_EQ(cells.size(), 13u) << line;
    rows.push_back(cells);
  }
  ASSERT_EQ(rows.size(), 2u);
  const Vec3 truth[2] = {a, b}, normal[2] = {n, Vec3(-0.6, 0, -0.8)};
  for (std::size_t k = 0; k < 2; ++k) {
    const auto& r = rows[k];
    const MapLandmark& l = ekf.landmarks()[k];
    EXPECT_EQ(std::stoi(r[0]), l.id);
    EXPECT_EQ(r[1], "poster");
    for (int i = 0; i < 3; ++i) {
      // the first sighting's centre (the second's agrees with it: the same point)
      EXPECT_NEAR(std::stod(r[2 + static_cast<std::size_t>(i)]), truth[k][i], 1e-6) << k << ' ' << i;
      EXPECT_NEAR(std::stod(r[5 + static_cast<std::size_t>(i)]), normal[k][i], 1e-6) << k << ' ' << i;
      const double sigma = std::stod(r[8 + static_cast<std::size_t>(i)]);
      EXPECT_NEAR(sigma, std::sqrt(ekf.landmark_covariance(l.id)(i, i)), 1e-8 * sigma);
      // the head's position sigma (1e-2 m) and the sighting's (1e-2 m) combined, more from the head's rotation
      EXPECT_GT(sigma, 0.01);
      EXPECT_LT(sigma, 0.2);
    }
    EXPECT_EQ(std::stoi(r[11]), k == 0 ? 0 : 1);
  }
}
