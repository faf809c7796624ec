#include "horopter/stereo/landmark.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "horopter/cga/eigen.hpp"
#include "horopter/error.hpp"

namespace horopter::stereo {
namespace {

void check_points(const std::vector<Eigen::Vector3d>& pts, std::size_t min_n, const char* function) {
  if (pts.size() < min_n)
    throw InvalidArgument(std::string(function) + ": too few points, at least " + std::to_string(min_n) + " are needed", {},
                          std::to_string(pts.size()));
  for (const auto& p : pts)
    if (!p.allFinite()) throw InvalidArgument(std::string(function) + ": a point is not finite");
}

/// LS plane of a subset: normal = eigenvector of the smallest eigenvalue of the scatter.
bool ls_plane(const std::vector<Eigen::Vector3d>& pts, const std::vector<std::size_t>& idx,
              PlaneFit& f) {
  if (idx.size() < 3) return false;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (auto i : idx) c += pts[i];
  c /= static_cast<double>(idx.size());
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
  for (auto i : idx) S += (pts[i] - c) * (pts[i] - c).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(S);
  const Eigen::Vector3d ev = es.eigenvalues();
  if (!(ev(1) > 1e-12 * std::max(ev(2), 1e-300))) return false;  // collinear
  Eigen::Vector3d n = es.eigenvectors().col(0).normalized();
  double d = n.dot(c);
  if (d > 0) {  // orient towards the origin (camera)
    n = -n;
    d = -d;
  }
  f.normal = n;
  f.d = d;
  f.centroid = c;
  f.inliers = idx;
  double ss = 0;
  for (auto i : idx) ss += std::pow(n.dot(pts[i]) - d, 2);
  f.rms = std::sqrt(ss / static_cast<double>(idx.size()));
  return true;
}

}  // namespace

Eigen::Vector3d centre_of_gravity(const std::vector<Eigen::Vector3d>& pts) {
  check_points(pts, 1, "centre_of_gravity");
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& p : pts) c += p;
  return c / static_cast<double>(pts.size());
}

CoveringSphere covering_sphere(const std::vector<Eigen::Vector3d>& pts, double share) {
  check_points(pts, 1, "covering_sphere");
  if (!(share > 0 && share <= 1))
    throw InvalidArgument("covering_sphere: the share must be in (0, 1]", {}, std::to_string(share));
  CoveringSphere s;
  s.centre = centre_of_gravity(pts);
  std::vector<double> dist;
  dist.reserve(pts.size());
  for (const auto& p : pts) dist.push_back((p - s.centre).norm());
  const auto k = static_cast<std::size_t>(
      std::max(1.0, std::ceil(share * static_cast<double>(pts.size()) - 1e-9)));
  std::nth_element(dist.begin(), dist.begin() + static_cast<std::ptrdiff_t>(k - 1), dist.end());
  s.radius = dist[k - 1];
  s.inside = static_cast<std::size_t>(
      std::count_if(pts.begin(), pts.end(), [&](const Eigen::Vector3d& p) { return (p - s.centre).norm() <= s.radius; }));
  return s;
}

PlaneFit fit_plane_least_squares(const std::vector<Eigen::Vector3d>& pts) {
  check_points(pts, 3, "fit_plane_least_squares");
  std::vector<std::size_t> all(pts.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  PlaneFit f;
  if (!ls_plane(pts, all, f)) throw InvalidArgument("fit_plane_least_squares: the points are collinear, no plane");
  return f;
}

PlaneFit fit_plane_robust(const std::vector<Eigen::Vector3d>& pts, double threshold,
                          int iterations, std::uint64_t seed) {
  check_points(pts, 3, "fit_plane_robust");
  if (!(threshold > 0)) throw InvalidArgument("fit_plane_robust: the inlier threshold must be positive");
  if (iterations < 1) throw InvalidArgument("fit_plane_robust: RANSAC needs at least one iteration");
  const std::size_t n = pts.size();
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, n - 1);
  std::vector<std::size_t> best, cur;
  auto select = [&](const Eigen::Vector3d& nrm, double d, std::vector<std::size_t>& out) {
    out.clear();
    for (std::size_t i = 0; i < n; ++i)
      if (std::abs(nrm.dot(pts[i]) - d) <= threshold) out.push_back(i);
  };
  for (int it = 0; it < iterations; ++it) {
    const std::size_t a = pick(rng), b = pick(rng), c = pick(rng);
    if (a == b || b == c || a == c) continue;
    Eigen::Vector3d nrm = (pts[b] - pts[a]).cross(pts[c] - pts[a]);
    const double len = nrm.norm();
    if (!(len > 1e-12 * (pts[b] - pts[a]).squaredNorm())) continue;
    nrm /= len;
    select(nrm, nrm.dot(pts[a]), cur);
    if (cur.size() > best.size()) best.swap(cur);
  }
  PlaneFit f;
  if (best.size() < 3 || !ls_plane(pts, best, f)) {
    // Degenerate draws only: fall back on all points (throws when collinear).
    return fit_plane_least_squares(pts);
  }
  select(f.normal, f.d, cur);
  PlaneFit g;
  if (cur.size() >= 3 && ls_plane(pts, cur, g)) f = g;
  return f;
}

cga::Sphere<double> to_cga(const CoveringSphere& s) { return cga::sphere(cga::to_vec3(s.centre), s.radius); }

cga::Plane<double> to_cga(const PlaneFit& p) { return cga::plane(cga::to_vec3(p.normal), p.d); }

LandmarkGeometry landmark_geometry(const std::vector<Eigen::Vector3d>& points, double share,
                                   double plane_threshold) {
  check_points(points, 3, "landmark_geometry");
  if (!(plane_threshold > 0)) throw InvalidArgument("landmark_geometry: the inlier threshold must be positive");
  LandmarkGeometry g{centre_of_gravity(points), covering_sphere(points, share), std::nullopt, {}, std::nullopt};
  g.cga_sphere = to_cga(g.sphere);
  try {
    g.plane = fit_plane_robust(points, plane_threshold);
    g.cga_plane = to_cga(*g.plane);
  } catch (const InvalidArgument&) {
    // collinear points: no plane (legitimately absent)
  }
  return g;
}

}  // namespace horopter::stereo
