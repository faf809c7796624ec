#pragma once
/// @file
/// Horopter spheres and circles (paper Sec. 3.2, Fig. 3; docs/frames.md,
/// "Horopter spheres and binocular coordinates").
///
/// All entities are IPNS/OPNS objects of horopter::cga in the rig's `base`
/// frame. In the head frame H the paper's construction reads:
///
/// - s0 = e0 − ½ρ0² e∞, the "unit horopter sphere" (centre the egocentre,
///   radius ρ0 = B/2; "unit" in the paper's sense, not radius 1);
/// - the linear pencil s(d) = s0 + d e3 of all spheres through the Poncelet
///   points LC, RC with centres on the forward (z) axis: centre d e3, radius
///   √(ρ0² + d²). In IPNS form e3 is the plane z = 0 (through the baseline,
///   orthogonal to the forward axis); in an arbitrary base frame it is that
///   plane π0 = f + (f·c0) e∞ (f forward, c0 the egocentre), so here
///   s(d) = s0 + d π0;
/// - horopter circles z = π_κ ∧ s(d) (Eq. of Sec. 3.2), π_κ the plane through
///   the baseline at azimuth κ (normal (0, cos κ, sin κ) in H: κ = 0 is the
///   plane y = 0, positive κ tilts it upward; π0 = π_{±π/2});
/// - the meet of two pencil spheres: s(d1) ∧ s(d2) = (d2 − d1) s0 ∧ π0, one
///   and the same circle for every pair, lying on s0. Hence the paper's
///   "z ∧ s0" vanishes identically; the Poncelet pair is regained as that
///   circle met with a plane π_κ, κ ≠ ±π/2, or as the baseline line
///   (IPNS L = π_a ∧ π_b) wedged with s0 (docs/frames.md). The paper's L ∧ s0*
///   (OPNS line, grade 3, wedged with the OPNS sphere, grade 4) is of grade
///   7 > 5 and so zero in G(4,1).
/// - the paper's radius ρi = ½(1 + δ) is a reparameterisation of the pencil
///   by radius when the baseline is the unit of length (B = 1): in general
///   ρ = ρ0 (1 + δ) ⇔ d = ρ0 √(δ(2 + δ)) (delta_to_parameter()). δ is then
///   the relative growth of the radius, not a depth (docs/binocular.md).

#include <cmath>
#include <numbers>
#include <optional>
#include <utility>

#include "horopter/binocular/rig.hpp"
#include "horopter/cga/circle.hpp"
#include "horopter/cga/line.hpp"
#include "horopter/cga/meet.hpp"
#include "horopter/cga/plane.hpp"
#include "horopter/cga/point_pair.hpp"
#include "horopter/cga/sphere.hpp"
#include "horopter/error.hpp"

namespace horopter::binocular {

using Sphered = cga::Sphere<double>;
using Planed = cga::Plane<double>;
using Circled = cga::Circle<double>;
using PointPaird = cga::PointPair<double>;
using Lined = cga::Line<double>;

/// The point pair where a circle meets a plane: undual(dual(C) ∧ π).
inline PointPaird meet_circle_plane(const Circled& c, const Planed& p) {
  const typename Circled::Base& cb = c;
  const typename Planed::Base& pb = p;
  return PointPaird(cga::undual(cga::dual(cb) ^ pb).template project<cga::blades::bivector>());
}

/// The two Euclidean points of a point pair ordered along `axis` (first =
/// smaller projection), or nullopt for an imaginary pair. `tangent_tol` as in
/// PointPair::points().
inline std::optional<std::pair<Vec3d, Vec3d>> ordered_points(const PointPaird& pp, const Vec3d& axis,
                                                             double tangent_tol = 0.0) {
  const auto pts = pp.points(tangent_tol);
  if (!pts) return std::nullopt;
  Vec3d a = pts->first.euclidean(), b = pts->second.euclidean();
  if (cga::dot(a, axis) > cga::dot(b, axis)) std::swap(a, b);
  return std::pair<Vec3d, Vec3d>(a, b);
}

/// The pencil of horopter spheres of a rig (all in the rig's base frame).
class HoropterPencil {
 public:
  explicit HoropterPencil(const StereoRig& rig) : rig_(rig) {
    s0_ = cga::sphere(rig.egocentre(), rig.half_baseline());
    const Vec3d f = rig.forward();
    pi0_ = cga::plane(f, cga::dot(f, rig.egocentre()));
  }

  [[nodiscard]] const StereoRig& rig() const { return rig_; }
  /// s0: centre the egocentre, radius ρ0 = B/2.
  [[nodiscard]] const Sphered& unit_sphere() const { return s0_; }
  /// π0, the IPNS vector that is e3 in the head frame (the plane through the
  /// baseline orthogonal to the forward axis).
  [[nodiscard]] const Planed& e3_plane() const { return pi0_; }

  /// s(d) = s0 + d e3: centre egocentre + d·forward, radius √(ρ0² + d²).
  [[nodiscard]] Sphered sphere(double d) const {
    const typename Sphered::Base& s = s0_;
    typename Sphered::Base r = s;
    // π0 = n + δ e∞ widened to the vector blades [e1, e2, e3, e0, e∞]
    r[0] += d * pi0_[0];
    r[1] += d * pi0_[1];
    r[2] += d * pi0_[2];
    r[4] += d * pi0_[3];
    return Sphered(r);
  }
  /// Radius of s(d), √(ρ0² + d²) (closed form, for checks).
  [[nodiscard]] double radius(double d) const { return std::hypot(rig_.half_baseline(), d); }

  /// The parameter d of the pencil sphere through p (base frame):
  /// d = (|p − c0|² − ρ0²) / (2 z_H(p)). std::nullopt when p lies on the plane
  /// π0 (z_H = 0 to 1e-14·B): then either every sphere (p on s0) or none
  /// passes through it. Throws InvalidArgument for a non-finite p.
  [[nodiscard]] std::optional<double> parameter_through(const Vec3d& p) const {
    if (!cga::is_finite(p)) throw InvalidArgument("HoropterPencil::parameter_through: point is not finite");
    const Vec3d q = p - rig_.egocentre();
    const double z = cga::dot(q, rig_.forward());
    if (!(std::fabs(z) > 1e-14 * rig_.baseline())) return std::nullopt;
    const double r0 = rig_.half_baseline();
    return (cga::dot(q, q) - r0 * r0) / (2.0 * z);
  }
  /// The pencil sphere through p and its parameter (nullopt as above).
  [[nodiscard]] std::optional<std::pair<Sphered, double>> sphere_through(const Vec3d& p) const {
    const auto d = parameter_through(p);
    if (!d) return std::nullopt;
    return std::pair<Sphered, double>(sphere(*d), *d);
  }

  /// The paper's ρi = ½(1 + δ) generalised to ρ = ρ0(1 + δ), δ ≥ 0: the
  /// forward sphere of that radius has d = ρ0 √(δ(2 + δ)).
  [[nodiscard]] double delta_to_parameter(double delta) const {
    if (!(delta >= 0)) throw InvalidArgument("HoropterPencil::delta_to_parameter: delta must be >= 0");
    return rig_.half_baseline() * std::sqrt(delta * (2.0 + delta));
  }

  /// π_κ: the plane through the baseline at azimuth κ (normal (0, cos κ,
  /// sin κ) in the head frame).
  [[nodiscard]] Planed azimuth_plane(double kappa) const {
    const Vec3d n = rig_.head_y() * std::cos(kappa) + rig_.forward() * std::sin(kappa);
    return cga::plane(n, cga::dot(n, rig_.egocentre()));
  }
  /// The horopter circle z = π_κ ∧ s(d) (OPNS: undual of the wedge).
  [[nodiscard]] Circled horopter_circle(double kappa, double d) const {
    return cga::meet(azimuth_plane(kappa), sphere(d));
  }
  /// The Vieth–Müller circle: through LC, RC and the fixation point (in the
  /// plane of the three). nullopt when the rig has no fixation point.
  [[nodiscard]] std::optional<Circled> vieth_mueller_circle() const {
    const auto f = rig_.fixation_point();
    if (!f) return std::nullopt;
    return cga::circle_through(cga::point(rig_.left_centre()), cga::point(rig_.right_centre()), cga::point(*f));
  }
  /// The meet of two horopter spheres (OPNS circle; the plain wedge: two
  /// distinct pencil spheres are never concentric).
  [[nodiscard]] static Circled meet(const Sphered& a, const Sphered& b) { return cga::fast::meet(a, b); }
  /// s0 ∧ e3 as an OPNS circle: the circle every pair of pencil spheres meets in.
  [[nodiscard]] Circled pencil_circle() const { return cga::meet(pi0_, s0_); }

  /// The paper's "meet of z = s(d1) ∧ s(d2) with s0" — degenerate: the
  /// result is zero up to rounding (returned for inspection).
  [[nodiscard]] PointPaird paper_circle_meet_s0(double d1, double d2) const {
    return cga::meet(meet(sphere(d1), sphere(d2)), s0_);
  }
  /// Poncelet pair, way 1: meet of s(d1) ∧ s(d2) with π_κ (κ ≠ ±π/2).
  [[nodiscard]] PointPaird poncelet_from_circle(double d1, double d2, double kappa) const {
    return meet_circle_plane(meet(sphere(d1), sphere(d2)), azimuth_plane(kappa));
  }
  /// Poncelet pair, way 2: the baseline line in IPNS form L = π_a ∧ π_b (two
  /// planes through the baseline) wedged with s0: undual(L ∧ s0).
  [[nodiscard]] PointPaird poncelet_from_line(double kappa_a = 0.0, double kappa_b = 0.5 * std::numbers::pi) const {
    const Lined l = cga::fast::meet(azimuth_plane(kappa_a), azimuth_plane(kappa_b));
    return cga::meet(l, s0_);
  }
  /// LC and RC from a Poncelet point pair, ordered left then right; nullopt
  /// when the pair is imaginary.
  [[nodiscard]] std::optional<std::pair<Vec3d, Vec3d>> poncelet_points(const PointPaird& pp) const {
    return ordered_points(pp, rig_.head_x());
  }

 private:
  StereoRig rig_;
  Sphered s0_;
  Planed pi0_;
};

}  // namespace horopter::binocular
