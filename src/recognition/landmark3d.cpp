#include "horopter/recognition/landmark3d.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include <Eigen/Eigenvalues>

#include "horopter/detail/grey.hpp"
#include "horopter/error.hpp"
#include "horopter/recognition/detail/pair_geometry.hpp"
#include "horopter/stereo/landmark.hpp"
#include "horopter/stereo/triangulation.hpp"

namespace horopter::recognition {

namespace {

std::string num(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

}  // namespace

void validate(const LandmarkOptions& o) {
  const std::string w = "recognition::LandmarkOptions: ";
  if (!(o.box_inset >= 0 && o.box_inset < 0.5)) throw InvalidArgument(w + "box_inset must be in [0, 0.5)", {}, num(o.box_inset));
  if (!(o.sigma_px > 0 && std::isfinite(o.sigma_px))) throw InvalidArgument(w + "sigma_px must be positive", {}, num(o.sigma_px));
  if (!(o.share > 0 && o.share <= 1)) throw InvalidArgument(w + "share must be in (0, 1]", {}, num(o.share));
  if (!(o.plane_threshold > 0 && std::isfinite(o.plane_threshold)))
    throw InvalidArgument(w + "plane_threshold must be positive", {}, num(o.plane_threshold));
  if (o.ransac_iterations < 1) throw InvalidArgument(w + "ransac_iterations must be >= 1", {}, std::to_string(o.ransac_iterations));
  if (o.min_points < 3) throw InvalidArgument(w + "min_points must be >= 3", {}, std::to_string(o.min_points));
  if (!(o.min_planarity >= 1 && std::isfinite(o.min_planarity)))
    throw InvalidArgument(w + "min_planarity must be >= 1", {}, num(o.min_planarity));
  if (!(o.min_depth > 0 && o.max_depth > o.min_depth))
    throw InvalidArgument(w + "need 0 < min_depth < max_depth", {}, num(o.min_depth) + ".." + num(o.max_depth));
}

cga::Sphere<double> LandmarkEstimate::cga_sphere() const {
  stereo::CoveringSphere s;
  s.centre = centre;
  s.radius = radius;
  s.inside = inside;
  return stereo::to_cga(s);
}

cga::Plane<double> LandmarkEstimate::cga_plane() const {
  stereo::PlaneFit p;
  p.normal = normal;
  p.d = d;
  return stereo::to_cga(p);
}

// First-order covariances (points x_i with covariances Σ_i, independent).
//
// Centre of gravity c = Σ x_i / n:  δc = Σ δx_i / n,  Σ_c = Σ Σ_i / n².
//
// Radius r = |x_k − c|, x_k the point whose distance sets the radius (the
// ceil(s n)-th smallest; the order does not change under a small
// perturbation): δr = uᵀ (δx_k − δc), u = (x_k − c) / r, so with
// cov(δx_k, δc) = Σ_k / n:
//   var r = (1 − 2/n) uᵀ Σ_k u + uᵀ Σ_c u,   cov(c, r) = Σ_k u / n − Σ_c u.
//
// Plane of the inliers I (M points): p = Σ x_i / M, scatter
// S = Σ (x_i − p)(x_i − p)ᵀ with eigenpairs S e_k = λ_k e_k, λ0 < λ1 ≤ λ2,
// normal n = ±e0 (of the bias-corrected scatter, see below). Perturbation of a simple eigenvector of a symmetric
// matrix: δn = Σ_{k=1,2} e_k (e_kᵀ δS n) / (λ0 − λ_k). With
//   δS = Σ_i (δx_i − δp)(x_i − p)ᵀ + (x_i − p)(δx_i − δp)ᵀ,
//   δS n = Σ_i (δx_i − δp) ρ_i + (x_i − p) nᵀ(δx_i − δp),  ρ_i = nᵀ(x_i − p),
// the δp terms vanish because Σ_i (x_i − p) = 0 (so Σ ρ_i = 0), leaving
//   e_kᵀ δS n = Σ_i (ρ_i e_k + a_ik n)ᵀ δx_i,   a_ik = e_kᵀ (x_i − p),
//   J_i = ∂n/∂x_i = Σ_{k=1,2} e_k (ρ_i e_k + a_ik n)ᵀ / (λ0 − λ_k).
// The offset d = nᵀ p: ∂d/∂x_i = pᵀ J_i + nᵀ / M. Stacking
// G_i = [I/M; J_i; pᵀ J_i + nᵀ/M] (7 x 3), cov(p, n, d) = Σ_i G_i Σ_i G_iᵀ.
// The inlier set is held fixed (a point that crosses the RANSAC threshold
// under the noise is not modelled), and J_i's range is span(e1, e2) = n⊥:
// the normal's covariance has rank 2, as a unit vector's must.
LandmarkEstimate landmark_from_points(const std::vector<Eigen::Vector3d>& points,
                                      const std::vector<Eigen::Matrix3d>& covs, const LandmarkOptions& o) {
  const std::string where = "recognition::landmark_from_points";
  validate(o);
  if (points.size() != covs.size())
    throw InvalidArgument(where + ": one covariance per point is needed", {},
                          std::to_string(points.size()) + " points, " + std::to_string(covs.size()) + " covariances");
  if (points.size() < o.min_points)
    throw InvalidArgument(where + ": too few points for a landmark", {},
                          std::to_string(points.size()) + " < " + std::to_string(o.min_points));
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!points[i].allFinite() || !covs[i].allFinite())
      throw InvalidArgument(where + ": a point or its covariance is not finite", {}, "point " + std::to_string(i));

  LandmarkEstimate e;
  e.points = points;
  e.point_covs = covs;
  const double n = double(points.size());

  // Covering sphere (stereo's construction), then its covariance.
  const stereo::CoveringSphere s = stereo::covering_sphere(points, o.share);
  if (!(s.centre.z() > 0))
    throw InvalidArgument(where + ": the landmark is behind the head (centre z <= 0 in the head frame)", {}, num(s.centre.z()));
  e.centre = s.centre;
  e.radius = s.radius;
  e.inside = s.inside;
  for (const auto& C : covs) e.centre_cov += C;
  e.centre_cov /= n * n;
  std::size_t k = 0;  // the point that sets the radius (nearest distance to it)
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double gap = std::abs((points[i] - e.centre).norm() - e.radius);
    if (gap < best) {
      best = gap;
      k = i;
    }
  }
  if (e.radius > 0) {
    const Eigen::Vector3d u = (points[k] - e.centre) / e.radius;
    e.radius_var = (1 - 2 / n) * u.dot(covs[k] * u) + u.dot(e.centre_cov * u);
    e.centre_radius_cov = covs[k] * u / n - e.centre_cov * u;
  }

  // Plane (stereo's RANSAC + refit), then its covariance on the inliers.
  stereo::PlaneFit f;
  try {
    f = stereo::fit_plane_robust(points, o.plane_threshold, o.ransac_iterations, o.seed);
  } catch (const InvalidArgument& ex) {
    throw InvalidArgument(where + ": degenerate plane: " + ex.message(), {}, ex.value());
  }
  if (f.inliers.size() < o.min_points)
    throw InvalidArgument(where + ": degenerate plane: too few points within the plane threshold", {},
                          std::to_string(f.inliers.size()) + " < " + std::to_string(o.min_points));
  const double M = double(f.inliers.size());
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (auto i : f.inliers) p += points[i];
  p /= M;
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero(), noise = Eigen::Matrix3d::Zero();
  for (auto i : f.inliers) {
    S += (points[i] - p) * (points[i] - p).transpose();
    noise += covs[i];
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> data(S, Eigen::EigenvaluesOnly);
  e.planarity = data.eigenvalues()(0) > 0 ? data.eigenvalues()(1) / data.eigenvalues()(0)
                                          : std::numeric_limits<double>::infinity();
  // Bias correction: the points' noise adds E[sum (dx_i - dp)(dx_i - dp)^T]
  // = (1 - 1/M) sum Sigma_i to the scatter. Stereo noise is elongated along
  // the viewing rays, which are not along the normal of a slanted plane, so
  // the plain scatter's smallest eigenvector is tilted by a bias of second
  // order in the noise that, over many points, exceeds the normal's standard
  // deviation (by about sigma_z sqrt(M) / extent). The normal is the smallest
  // eigenvector of the corrected scatter S - (1 - 1/M) sum Sigma_i (the
  // perturbation below is the same: the correction does not depend on dx).
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(S - (1 - 1 / M) * noise);
  const Eigen::Vector3d lam = es.eigenvalues();
  if (!(e.planarity >= o.min_planarity) || !(lam(1) > lam(0)))
    throw InvalidArgument(where + ": degenerate plane: the points do not define a normal (scatter eigenvalue ratio "
                                  "lambda1/lambda0 below min_planarity)",
                          {}, num(e.planarity));
  Eigen::Vector3d nrm = es.eigenvectors().col(0);
  if (nrm.dot(p) > 0) nrm = -nrm;  // toward the egocentre, as stereo's fit
  e.normal = nrm;
  e.plane_centroid = p;
  e.d = nrm.dot(p);
  e.inliers = f.inliers;
  double ss = 0;
  for (auto i : f.inliers) ss += std::pow(nrm.dot(points[i] - p), 2);
  e.plane_rms = std::sqrt(ss / M);

  Eigen::Matrix<double, 7, 7> C = Eigen::Matrix<double, 7, 7>::Zero();
  for (auto i : f.inliers) {
    const Eigen::Vector3d q = points[i] - p;
    const double rho = nrm.dot(q);
    Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
    for (int kk = 1; kk <= 2; ++kk) {
      const Eigen::Vector3d ek = es.eigenvectors().col(kk);
      J += ek * (rho * ek + ek.dot(q) * nrm).transpose() / (lam(0) - lam(kk));
    }
    Eigen::Matrix<double, 7, 3> G;
    G.topRows<3>() = Eigen::Matrix3d::Identity() / M;
    G.middleRows<3>(3) = J;
    G.bottomRows<1>() = p.transpose() * J + nrm.transpose() / M;
    C += G * covs[i] * G.transpose();
  }
  e.plane_cov = C.topLeftCorner<6, 6>();
  e.plane_nd_cov = C.bottomRightCorner<4, 4>();
  return e;
}

LandmarkEstimate estimate_landmark(const cv::Mat& left_in, const cv::Mat& right_in, const camera::Rigd& rig,
                                   const cv::Rect& box, int d_min, int d_max, const LandmarkOptions& o) {
  const std::string where = "recognition::estimate_landmark";
  validate(o);
  check_stereo_images(left_in, right_in, rig, where);
  const cv::Mat left = horopter::detail::to_grey(left_in, where + ": the left image");
  const cv::Mat right = horopter::detail::to_grey(right_in, where + ": the right image");
  const cv::Rect full(0, 0, left.cols, left.rows);
  if (box.empty() || (box & full) != box)
    throw InvalidArgument(where + ": the left box is empty or not inside the left image", {},
                          std::to_string(box.x) + "," + std::to_string(box.y) + " " + std::to_string(box.width) + "x" +
                              std::to_string(box.height));
  if (d_max - d_min < 2)
    throw InvalidArgument(where + ": the disparity prior [d_min, d_max] must hold at least 3 values", {},
                          std::to_string(d_min) + ".." + std::to_string(d_max));
  const int dx = int(std::floor(o.box_inset * box.width)), dy = int(std::floor(o.box_inset * box.height));
  const cv::Rect roi(box.x + dx, box.y + dy, std::max(1, box.width - 2 * dx), std::max(1, box.height - 2 * dy));

  std::vector<cv::Point2f> pts = stereo::canny_points(left, roi, o.canny);
  if (o.max_canny_points > 0 && pts.size() > o.max_canny_points) {
    const std::size_t n = (pts.size() + o.max_canny_points - 1) / o.max_canny_points;
    std::size_t k = 0;
    for (std::size_t i = 0; i < pts.size(); i += n) pts[k++] = pts[i];
    pts.resize(k);
  }
  stereo::ZnccParams zp = o.zncc;
  zp.d_min = d_min;
  zp.d_max = d_max;
  const detail::PairGeometry g(rig);
  cv::Matx33d F;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) F(i, j) = g.F(i, j);
  stereo::MatchStats stats;
  std::vector<stereo::Match> matches;
  if (!pts.empty()) {
    const stereo::ZnccMatcher matcher(left, right, zp);
    matches = matcher.match_epipolar(pts, F, &stats);
  }

  std::vector<Eigen::Vector3d> X_head;
  std::vector<Eigen::Matrix3d> cov_head;
  std::vector<cv::Point2f> lp, rp;
  for (const stereo::Match& m : matches) {
    const auto X = stereo::triangulate_dlt(g.Pl, g.Pr, Eigen::Vector2d(m.left.x, m.left.y), Eigen::Vector2d(m.right.x, m.right.y),
                                           o.sigma_px);
    if (!X || !X->X.allFinite() || !X->cov.allFinite()) continue;
    const double zl = X->X.z(), zr = (g.R * X->X + g.t).z();
    if (!(zl >= o.min_depth && zl <= o.max_depth && zr >= o.min_depth && zr <= o.max_depth)) continue;
    X_head.push_back(g.head_R_left * X->X + g.head_t_left);
    cov_head.push_back(g.head_R_left * X->cov * g.head_R_left.transpose());
    lp.push_back(m.left);
    rp.push_back(m.right);
  }
  if (X_head.size() < o.min_points)
    throw InvalidArgument(where + ": too few matched points in the box for a landmark (Canny points " +
                              std::to_string(pts.size()) + ", ZNCC matches " + std::to_string(matches.size()) + ")",
                          {}, std::to_string(X_head.size()) + " < " + std::to_string(o.min_points));
  LandmarkEstimate e = landmark_from_points(X_head, cov_head, o);
  e.left_pixels = std::move(lp);
  e.right_pixels = std::move(rp);
  e.canny_points = pts.size();
  e.match_stats = stats;
  return e;
}

LandmarkEstimate estimate_landmark(const cv::Mat& left, const cv::Mat& right, const camera::Rigd& rig,
                                   const StereoDetection& pair, const LandmarkOptions& o) {
  return estimate_landmark(left, right, rig, pair.left.box, pair.d_min, pair.d_max, o);
}

}  // namespace horopter::recognition
