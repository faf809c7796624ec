#include "horopter/slam/evaluation.hpp"

#include "horopter/detail/atomic_file.hpp"
#include "horopter/error.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

namespace horopter::slam {

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;
constexpr double kMinSpread = 1e-6;  // m: RMS distance of the true positions to their centroid

void check_pair(const std::vector<TimedPose>& est, const std::vector<TimedPose>& truth, const char* function) {
  if (est.size() != truth.size())
    throw InvalidArgument(std::string(function) + ": the estimate and the truth differ in length", {},
                          std::to_string(est.size()) + " vs " + std::to_string(truth.size()));
  if (est.empty()) throw InvalidArgument(std::string(function) + ": no poses");
  for (std::size_t i = 0; i < est.size(); ++i) {
    if (!is_finite(est[i].world_T_head) || !is_finite(truth[i].world_T_head))
      throw InvalidArgument(std::string(function) + ": a pose is not finite", {}, "frame " + std::to_string(i));
    if (std::abs(est[i].time - truth[i].time) > 1e-6)
      throw InvalidArgument(std::string(function) + ": the time stamps differ at frame " + std::to_string(i), {},
                            std::to_string(est[i].time) + " vs " + std::to_string(truth[i].time));
  }
}

double angle_of(const Mat3& R) { return Eigen::AngleAxisd(R).angle(); }

// RPE over the pairs (i, next(i)) that exist.
template <class Next>
RelativeErrors rpe(const std::vector<TimedPose>& est, const std::vector<TimedPose>& truth, Next&& next) {
  RelativeErrors r;
  double st = 0, sr = 0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const std::size_t j = next(i);
    if (j >= truth.size()) continue;
    const cga::Motord dt = truth[i].world_T_head.inverse() * truth[j].world_T_head;
    const cga::Motord de = est[i].world_T_head.inverse() * est[j].world_T_head;
    const cga::Motord E = dt.inverse() * de;
    st += translation_of(E).squaredNorm();
    sr += std::pow(angle_of(rotation_of(E)), 2);
    ++r.pairs;
  }
  if (r.pairs > 0) {
    r.translation_rmse = std::sqrt(st / static_cast<double>(r.pairs));
    r.rotation_rmse_deg = std::sqrt(sr / static_cast<double>(r.pairs)) * kDeg;
  }
  return r;
}

}  // namespace

double ate_rmse(const std::vector<TimedPose>& est, const std::vector<TimedPose>& truth, Alignment alignment,
                double* scale) {
  check_pair(est, truth, "ate_rmse");
  const auto n = static_cast<Eigen::Index>(est.size());
  Eigen::Matrix3Xd src(3, n), dst(3, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    src.col(i) = translation_of(est[static_cast<std::size_t>(i)].world_T_head);
    dst.col(i) = translation_of(truth[static_cast<std::size_t>(i)].world_T_head);
  }
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  if (alignment != Alignment::None) {
    if (n < 3) throw InvalidArgument("ate_rmse: an alignment needs at least 3 poses", {}, std::to_string(n));
    // A similarity can shrink the estimate onto a truth that stays at one
    // point (a head turning on the spot): no scale is defined then.
    const double spread = std::sqrt((dst.colwise() - dst.rowwise().mean()).colwise().squaredNorm().mean());
    if (alignment == Alignment::Sim3 && !(spread > kMinSpread))
      throw InvalidArgument("ate_rmse: the true positions stay at one point, no Sim(3) alignment is defined", {},
                            "spread " + std::to_string(spread) + " m");
    T = Eigen::umeyama(src, dst, alignment == Alignment::Sim3);
  }
  if (scale) *scale = std::cbrt(T.topLeftCorner<3, 3>().determinant());
  const Eigen::Matrix3Xd aligned = (T.topLeftCorner<3, 3>() * src).colwise() + T.topRightCorner<3, 1>();
  return std::sqrt((aligned - dst).colwise().squaredNorm().sum() / static_cast<double>(n));
}

RelativeErrors rpe_by_distance(const std::vector<TimedPose>& est, const std::vector<TimedPose>& truth, double distance) {
  check_pair(est, truth, "rpe_by_distance");
  if (!(distance > 0)) throw InvalidArgument("rpe_by_distance: the distance must be > 0", {}, std::to_string(distance));
  std::vector<double> s(truth.size(), 0.0);  // true path length from frame 0
  for (std::size_t i = 1; i < truth.size(); ++i)
    s[i] = s[i - 1] + (translation_of(truth[i].world_T_head) - translation_of(truth[i - 1].world_T_head)).norm();
  return rpe(est, truth, [&](std::size_t i) {
    std::size_t j = i + 1;
    while (j < truth.size() && s[j] - s[i] < distance) ++j;
    return j;
  });
}

RelativeErrors rpe_by_time(const std::vector<TimedPose>& est, const std::vector<TimedPose>& truth, double interval) {
  check_pair(est, truth, "rpe_by_time");
  if (!(interval > 0)) throw InvalidArgument("rpe_by_time: the interval must be > 0", {}, std::to_string(interval));
  return rpe(est, truth, [&](std::size_t i) {
    std::size_t j = i + 1;
    // 1e-9: a frame stamped exactly `interval` later counts despite rounding.
    while (j < truth.size() && truth[j].time - truth[i].time < interval - 1e-9) ++j;
    return j;
  });
}

TrajectoryErrors evaluate_trajectory(const std::vector<TimedPose>& est, const std::vector<TimedPose>& truth) {
  check_pair(est, truth, "evaluate_trajectory");
  TrajectoryErrors e;
  e.poses = est.size();
  double rot = 0;
  for (std::size_t i = 0; i < est.size(); ++i) {
    if (i > 0) e.path_length += (translation_of(truth[i].world_T_head) - translation_of(truth[i - 1].world_T_head)).norm();
    rot += std::pow(angle_of(rotation_of(truth[i].world_T_head.inverse() * est[i].world_T_head)), 2);
  }
  e.rotation_rmse_deg = std::sqrt(rot / static_cast<double>(est.size())) * kDeg;
  e.final_position_error = (translation_of(est.back().world_T_head) - translation_of(truth.back().world_T_head)).norm();
  e.ate_rmse = ate_rmse(est, truth, Alignment::None);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  e.ate_se3_rmse = e.ate_sim3_rmse = e.sim3_scale = nan;
  if (est.size() >= 3) {
    e.ate_se3_rmse = ate_rmse(est, truth, Alignment::SE3);
    try {
      e.ate_sim3_rmse = ate_rmse(est, truth, Alignment::Sim3, &e.sim3_scale);
    } catch (const InvalidArgument&) {
      e.sim3_scale = nan;  // the truth stays at one point: no scale
    }
  }
  e.rpe_1m = rpe_by_distance(est, truth, 1.0);
  e.rpe_1s = rpe_by_time(est, truth, 1.0);
  return e;
}

std::string to_json(const TrajectoryErrors& e) {
  char buf[1024];
  // %.9g, or null for an undefined figure (NaN).
  auto num = [](double v) {
    if (std::isnan(v)) return std::string("null");
    char b[64];
    std::snprintf(b, sizeof b, "%.9g", v);
    return std::string(b);
  };
  auto rel = [](const RelativeErrors& r) {
    char b[256];
    std::snprintf(b, sizeof b, "{\"pairs\": %zu, \"translation_rmse_m\": %.9g, \"rotation_rmse_deg\": %.9g}", r.pairs,
                  r.translation_rmse, r.rotation_rmse_deg);
    return std::string(b);
  };
  std::snprintf(buf, sizeof buf,
                "{\n  \"poses\": %zu,\n  \"path_length_m\": %.9g,\n  \"ate_rmse_m\": %.9g,\n  \"ate_rmse_percent_of_path\": %s,\n"
                "  \"ate_se3_rmse_m\": %s,\n  \"ate_sim3_rmse_m\": %s,\n  \"sim3_scale\": %s,\n"
                "  \"rotation_rmse_deg\": %.9g,\n  \"final_position_error_m\": %.9g,\n",
                e.poses, e.path_length, e.ate_rmse,
                num(e.path_length > 0 ? 100 * e.ate_rmse / e.path_length : std::numeric_limits<double>::quiet_NaN()).c_str(),
                num(e.ate_se3_rmse).c_str(), num(e.ate_sim3_rmse).c_str(), num(e.sim3_scale).c_str(), e.rotation_rmse_deg,
                e.final_position_error);
  return std::string(buf) + "  \"rpe_1m\": " + rel(e.rpe_1m) + ",\n  \"rpe_1s\": " + rel(e.rpe_1s) + "\n}\n";
}

void write_evaluation(const std::filesystem::path& file, const TrajectoryErrors& errors) {
  const std::string s = to_json(errors);
  horopter::detail::write_stream_atomically(file, [&](std::ostream& os) { os << s; });
}

std::optional<EncoderErrors> compare_with_encoders(const std::vector<TimedPose>& est, const std::vector<TimedPose>& truth,
                                                   const std::vector<JointSample>& joints, double* base_turn_deg) {
  check_pair(est, truth, "compare_with_encoders");
  if (joints.size() != truth.size())
    throw InvalidArgument("compare_with_encoders: the joints and the truth differ in length", {},
                          std::to_string(joints.size()) + " vs " + std::to_string(truth.size()));
  auto base_R_head = [](const JointSample& j) {
    return Mat3(Eigen::AngleAxisd(j.pan, Vec3::UnitY()) * Eigen::AngleAxisd(j.tilt, Vec3::UnitX()));
  };
  const Mat3 world_R_base = rotation_of(truth[0].world_T_head) * base_R_head(joints[0]).transpose();
  double turn = 0, sp = 0, st = 0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const Mat3 wRb = rotation_of(truth[i].world_T_head) * base_R_head(joints[i]).transpose();
    turn = std::max(turn, angle_of(world_R_base.transpose() * wRb));
    const Mat3 B = world_R_base.transpose() * rotation_of(est[i].world_T_head);  // base_R_head of the estimate
    const double tilt = std::atan2(-B(1, 2), B(1, 1)), pan = std::atan2(-B(2, 0), B(0, 0));
    sp += std::pow(pan - joints[i].pan, 2);
    st += std::pow(tilt - joints[i].tilt, 2);
  }
  if (base_turn_deg) *base_turn_deg = turn * kDeg;
  if (turn > 1e-6) return std::nullopt;
  const auto n = static_cast<double>(truth.size());
  return EncoderErrors{std::sqrt(sp / n) * kDeg, std::sqrt(st / n) * kDeg, truth.size()};
}

}  // namespace horopter::slam
