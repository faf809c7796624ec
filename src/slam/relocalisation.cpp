// Relocalisation from landmarks (declared and documented in
// horopter/slam/relocalisation.hpp).
#include "horopter/slam/relocalisation.hpp"

#include "horopter/camera/convert.hpp"
#include "horopter/slam/camera.hpp"
#include "horopter/slam/rotation.hpp"
#include "horopter/error.hpp"

#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

namespace horopter::slam {

Relocalisation align_landmarks(const std::vector<Vec3>& a, const std::vector<Vec3>& m, const std::vector<Vec3>& b,
                               const std::vector<Vec3>& n, double w) {
  const std::size_t k = a.size();
  if (k < 2 || m.size() != k || b.size() != k || n.size() != k)
    throw InvalidArgument("align_landmarks: need >= 2 pairs of equal-sized lists", {}, std::to_string(k));
  if (!(w > 0) || !std::isfinite(w)) throw InvalidArgument("align_landmarks: the normal weight must be > 0", {}, std::to_string(w));
  Vec3 abar = Vec3::Zero(), bbar = Vec3::Zero();
  for (std::size_t i = 0; i < k; ++i) {
    if (!a[i].allFinite() || !m[i].allFinite() || !b[i].allFinite() || !n[i].allFinite())
      throw InvalidArgument("align_landmarks: non-finite centre or normal", {}, std::to_string(i));
    abar += a[i] / static_cast<double>(k);
    bbar += b[i] / static_cast<double>(k);
  }
  Mat3 H = Mat3::Zero();
  for (std::size_t i = 0; i < k; ++i) H += (a[i] - abar) * (b[i] - bbar).transpose() + w * m[i] * n[i].transpose();
  const Eigen::JacobiSVD<Mat3> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Vec3 s = svd.singularValues();
  if (!(s[1] > 1e-9 * std::max(1.0, s[0])))
    throw InvalidArgument("align_landmarks: the landmarks do not fix the rotation (degenerate configuration)", {},
                          std::to_string(s[1]));
  Mat3 D = Mat3::Identity();
  D(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1.0 : 1.0;
  const Mat3 R = svd.matrixV() * D * svd.matrixU().transpose();
  const Vec3 t = bbar - R * abar;
  Relocalisation r;
  r.world_T_head = camera::motor_from_rotation<double>(R, t);
  r.matched = static_cast<int>(k);
  double ss = 0;
  for (std::size_t i = 0; i < k; ++i) {
    ss += (R * a[i] + t - b[i]).squaredNorm();
    r.max_normal_residual = std::max(r.max_normal_residual, std::acos(std::clamp((R * m[i]).dot(n[i]), -1.0, 1.0)));
  }
  r.rms_centre = std::sqrt(ss / static_cast<double>(k));
  return r;
}

std::optional<Relocalisation> relocalise(const std::vector<MapLandmark>& map,
                                         const std::vector<LandmarkObservation>& obs,
                                         const RelocalisationOptions& o) {
  for (const LandmarkObservation& z : obs) validate_landmark_observation(z, "relocalise");
  if (o.min_landmarks < 2) throw InvalidArgument("relocalise: min_landmarks must be >= 2", {}, std::to_string(o.min_landmarks));
  if (o.world_up && !(o.world_up->allFinite() && o.world_up->norm() > 0 && o.head_up.allFinite() && o.head_up.norm() > 0))
    throw InvalidArgument("relocalise: world_up and head_up must be finite non-zero vectors");
  std::optional<Relocalisation> best;
  std::vector<cga::Motord> passing;  // poses of the passing fits with best->matched pairs
  std::vector<int> assign(obs.size(), -1);  // index into map
  std::vector<char> used(map.size(), 0);
  long tried = 0;
  auto evaluate = [&] {
    std::vector<Vec3> a, m, b, n;
    for (std::size_t i = 0; i < obs.size(); ++i)
      if (assign[i] >= 0) {
        a.push_back(obs[i].centre);
        m.push_back(obs[i].normal);
        b.push_back(map[static_cast<std::size_t>(assign[i])].centre);
        n.push_back(map[static_cast<std::size_t>(assign[i])].normal());
      }
    if (static_cast<int>(a.size()) < o.min_landmarks) return;
    ++tried;
    Relocalisation r;
    try {
      r = align_landmarks(a, m, b, n, o.normal_weight);
    } catch (const InvalidArgument&) {
      return;  // degenerate assignment: not a candidate
    }
    // every pair must fit, not only the RMS
    const Mat3 R = rotation_of(r.world_T_head);
    const Vec3 t = translation_of(r.world_T_head);
    for (std::size_t i = 0; i < a.size(); ++i)
      if (!((R * a[i] + t - b[i]).norm() <= o.max_centre_residual)) return;
    if (!(r.max_normal_residual <= o.max_normal_residual)) return;
    if (o.world_up) {
      const double c = (R * o.head_up.normalized()).dot(o.world_up->normalized());
      if (!(std::acos(std::clamp(c, -1.0, 1.0)) <= o.max_tilt)) return;
    }
    if (best && r.matched < best->matched) return;
    if (best && r.matched > best->matched) passing.clear();
    passing.push_back(r.world_T_head);
    if (best && r.matched == best->matched && !(r.rms_centre < best->rms_centre)) return;
    r.landmark_ids.assign(obs.size(), -1);
    for (std::size_t i = 0; i < obs.size(); ++i)
      if (assign[i] >= 0) r.landmark_ids[i] = map[static_cast<std::size_t>(assign[i])].id;
    best = std::move(r);
  };
  const std::function<void(std::size_t)> search = [&](std::size_t i) {
    if (tried >= o.max_hypotheses) return;
    if (i == obs.size()) {
      evaluate();
      return;
    }
    search(i + 1);  // observation i unmatched
    for (std::size_t j = 0; j < map.size(); ++j)
      if (!used[j] && map[j].label == obs[i].label) {
        used[j] = 1;
        assign[i] = static_cast<int>(j);
        search(i + 1);
        assign[i] = -1;
        used[j] = 0;
      }
  };
  search(0);
  if (best) {
    best->hypotheses = tried;
    const cga::Rotord Rb_inverse = best->world_T_head.rotor().inverse();
    const Vec3 tb = translation_of(best->world_T_head);
    for (const cga::Motord& m : passing)
      if ((translation_of(m) - tb).norm() > o.ambiguity_distance ||
          cga::norm(cga::log(Rb_inverse * m.rotor())) > o.ambiguity_distance)
        best->ambiguous = true;
  }
  return best;
}

}  // namespace horopter::slam
