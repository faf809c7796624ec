// The simulated point observations of slam_point_sim.hpp, compiled once.
#include "slam_point_sim.hpp"

#include "horopter/detail/timing.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace slamtest {

horopter::camera::Rigd sim_rig() {
  const horopter::camera::PinholeCamerad c(640, 480, {450, 450, 320, 240}, {-0.05, 0.01});
  return horopter::camera::Rigd::from_stereo_calibration(c, c, Mat3::Identity(), Vec3(-0.12, 0, 0));
}

Eigen::Matrix<double, 12, 12> sim_initial_cov(const SimConfig& c) {
  Eigen::Matrix<double, 12, 12> P = Eigen::Matrix<double, 12, 12>::Zero();
  P.diagonal() << Vec3::Constant(c.sig_theta0 * c.sig_theta0), Vec3::Constant(c.sig_t0 * c.sig_t0),
      Vec3::Constant(c.sig_v0 * c.sig_v0), Vec3::Constant(c.sig_w0 * c.sig_w0);
  return P;
}

/// One run; returns per-frame statistics (frames entries).
std::vector<FrameStats> run_point_sim(Variant var, const SimConfig& cfg, unsigned seed) {
  std::mt19937 g(seed);
  std::normal_distribution<double> N(0, 1);
  auto n3 = [&] { return Vec3(N(g), N(g), N(g)); };
  const horopter::camera::Rigd rig = sim_rig();
  const StereoView view(rig);

  // landmarks on a shell of radius 2.5..5 m around the start
  std::vector<Vec3> L;
  std::uniform_real_distribution<double> U(0, 1);
  for (int i = 0; i < cfg.landmarks; ++i) {
    Vec3 d = n3().normalized();
    d.y() *= 0.5;  // flatter: more points near the horizon
    L.push_back(d.normalized() * (2.5 + 2.5 * U(g)));
  }
  for (Vec3& l : L) l += cfg.world_offset;
  // estimate start and truth start = estimate perturbed by the initial covariance
  HeadState est0;
  est0.world_T_head = horopter::cga::Motord(horopter::cga::Rotord(), horopter::cga::to_vec3(cfg.world_offset));
  est0.w = cfg.w0;
  est0.v = cfg.v0;
  // The truth in (t, q) form, stepped by Eq. 13 below with its own arithmetic.
  struct {
    Vec3 t;
    Vec4 q;
    Vec3 v, w;
  } tru;
  tru.q = qexp(cfg.sig_theta0 * n3());
  tru.t = cfg.world_offset + cfg.sig_t0 * n3();
  tru.v = est0.v + cfg.sig_v0 * n3();
  tru.w = est0.w + cfg.sig_w0 * n3();

  FilterOptions opt;
  opt.variant = var;
  opt.sigma_accel = cfg.sigma_accel;
  opt.sigma_alpha = cfg.sigma_alpha;
  opt.sigma_pixel = cfg.sigma_pixel;
  opt.max_features = cfg.max_map;
  opt.max_failures = 1000000;  // no spurious failures in simulation
  opt.image_border = 0;        // features count as in view up to the image edge
  StereoEkf ekf(rig, opt, est0, sim_initial_cov(cfg));

  std::vector<int> landmark_of;  // feature id -> landmark index
  auto true_head_point = [&](int li) -> Vec3 { return rotation_matrix(tru.q).transpose() * (L[li] - tru.t); };
  auto project_true = [&](int li, Vec2& zl, Vec2& zr, bool& okl, bool& okr) {
    const Vec3 ph = true_head_point(li);
    const Vec3 pl = view.R[0].transpose() * (ph - view.t[0]), pr = view.R[1].transpose() * (ph - view.t[1]);
    okl = pl.z() > 0.3 && view.camera[0].in_image(zl = view.camera[0].project(pl), 2);
    okr = pr.z() > 0.3 && view.camera[1].in_image(zr = view.camera[1].project(pr), 2);
  };
  auto in_map = [&](int li) {
    for (const Feature& f : ekf.features())
      if (landmark_of[f.id] == li) return true;
    return false;
  };
  auto add_features = [&] {
    int visible = 0;
    for (const Feature& f : ekf.features()) {
      Vec2 a, b;
      bool ol, orr;
      project_true(landmark_of[f.id], a, b, ol, orr);
      visible += ol && orr;
    }
    for (int li = 0; li < static_cast<int>(L.size()) && visible < cfg.min_visible + 4; ++li) {
      Vec2 a, b;
      bool ol, orr;
      project_true(li, a, b, ol, orr);
      if (!(ol && orr) || in_map(li)) continue;
      // make room: drop the least recently matched feature that is out of view
      if (ekf.feature_count() >= cfg.max_map) {
        const auto inview = ekf.features_in_view();
        int victim = -1;
        long oldest = 1L << 60;
        for (const Feature& f : ekf.features())
          if (std::find(inview.begin(), inview.end(), f.id) == inview.end() && f.last_matched < oldest) {
            oldest = f.last_matched;
            victim = f.id;
          }
        if (victim < 0) break;
        ekf.remove_feature(victim);
      }
      // triangulation with its first-order covariance (Fisher information of the 4 pixel rows)
      const Vec3 ph = true_head_point(li);
      Eigen::Matrix<double, 4, 3> Hp;
      const Vec3 pl = view.R[0].transpose() * (ph - view.t[0]), pr = view.R[1].transpose() * (ph - view.t[1]);
      Mat23 J;
      (void)view.camera[0].project(pl, &J);
      Hp.topRows<2>() = J * view.R[0].transpose();
      (void)view.camera[1].project(pr, &J);
      Hp.bottomRows<2>() = J * view.R[1].transpose();
      const Mat3 Sigma = (Hp.transpose() * Hp).inverse() * cfg.sigma_pixel * cfg.sigma_pixel;
      const Vec3 sample = ph + Sigma.llt().matrixL() * n3();
      const auto id = ekf.add_feature(sample, Sigma, {}, cfg.feature_type);
      if (!id) break;
      if (static_cast<int>(landmark_of.size()) <= *id) landmark_of.resize(*id + 1, -1);
      landmark_of[*id] = li;
      ++visible;
    }
  };

  add_features();
  std::vector<FrameStats> out;
  out.reserve(cfg.frames);
  const double sv = cfg.sigma_accel * cfg.dt, sw = cfg.sigma_alpha * cfg.dt;
  for (int k = 0; k < cfg.frames; ++k) {
    // truth: Eq. 13 with sampled impulses
    const Vec3 V = sv * n3(), W = sw * n3();
    tru.t += (tru.v + V) * cfg.dt;
    tru.q = qmul(tru.q, qexp((tru.w + W) * cfg.dt));
    tru.q.normalize();
    tru.v += V;
    tru.w += W;
    ekf.predict(cfg.dt);
    std::vector<StereoObservation> obs;
    const bool blackout = k >= cfg.blackout_begin && k < cfg.blackout_end;
    if (!blackout) {
      for (const Feature& f : ekf.features()) {
        StereoObservation o;
        o.id = f.id;
        project_true(landmark_of[f.id], o.left, o.right, o.has_left, o.has_right);
        if (!o.has_left && !o.has_right) continue;
        o.left += cfg.sigma_pixel * Vec2(N(g), N(g));
        o.right += cfg.sigma_pixel * Vec2(N(g), N(g));
        obs.push_back(o);
      }
    }
    const auto t0 = horopter::detail::Clock::now();
    const UpdateReport rep = ekf.update(obs);
    FrameStats s;
    s.t_update_us = horopter::detail::us_since(t0);
    s.nis = rep.nis;
    s.rows = rep.rows;
    s.too_few = rep.too_few_features;
    if (!blackout) add_features();
    const HeadState e = ekf.head();
    Eigen::Matrix<double, 6, 1> err;
    err.head<3>() = horopter::cga::to_eigen(horopter::cga::log(rotor_of(tru.q).inverse() * e.world_T_head.rotor()));
    const Vec3 e_t = translation_of(e.world_T_head);
    err.tail<3>() = e_t - tru.t;
    const Eigen::Matrix<double, 6, 6> Pe = ekf.pose_covariance();
    s.nees = err.dot(Pe.ldlt().solve(err));
    s.pos_err2 = err.tail<3>().squaredNorm();
    s.t_est = e_t;
    s.cov_trace = Pe.bottomRightCorner<3, 3>().trace();
    s.motor_err = ekf.motor_constraint_error();
    out.push_back(s);
  }
  return out;
}

McSummary monte_carlo(Variant var, const SimConfig& cfg, int runs, unsigned seed0) {
  McSummary m;
  m.mean_nees.assign(cfg.frames, 0);
  std::vector<double> nis(cfg.frames, 0);
  m.pooled_rows.assign(cfg.frames, 0);
  double se = 0, tu = 0;
  for (int r = 0; r < runs; ++r) {
    const auto st = run_point_sim(var, cfg, seed0 + static_cast<unsigned>(r));
    for (int k = 0; k < cfg.frames; ++k) {
      m.mean_nees[k] += st[k].nees / runs;
      nis[k] += st[k].nis;
      m.pooled_rows[k] += st[k].rows;
      se += st[k].pos_err2;
      tu += st[k].t_update_us;
      m.max_motor_err = std::max(m.max_motor_err, st[k].motor_err);
    }
  }
  m.rmse_pos = std::sqrt(se / (runs * cfg.frames));
  m.mean_update_us = tu / (runs * cfg.frames);
  m.nees_lo = chi2_quantile(0.025, 6 * runs) / runs;
  m.nees_hi = chi2_quantile(0.975, 6 * runs) / runs;
  int in_nees = 0, in_nis = 0, nis_frames = 0;
  m.pooled_nis.assign(cfg.frames, 0);
  for (int k = 0; k < cfg.frames; ++k) {
    m.mean_of_mean_nees += m.mean_nees[k] / cfg.frames;
    in_nees += m.mean_nees[k] >= m.nees_lo && m.mean_nees[k] <= m.nees_hi;
    if (m.pooled_rows[k] > 0) {
      const int D = m.pooled_rows[k];
      m.pooled_nis[k] = nis[k] / D;
      ++nis_frames;
      in_nis += m.pooled_nis[k] >= chi2_quantile(0.025, D) / D && m.pooled_nis[k] <= chi2_quantile(0.975, D) / D;
    }
  }
  m.frac_nees_in = static_cast<double>(in_nees) / cfg.frames;
  m.frac_nis_in = nis_frames ? static_cast<double>(in_nis) / nis_frames : 0;
  return m;
}

}  // namespace slamtest
