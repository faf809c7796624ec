#pragma once
/// @file
/// Sphere<T>: an IPNS grade-1 vector s = w(c + ½(c² − ρ²)e∞ + e0) (Table 1);
/// a point X lies on it when X·s = 0.
///
/// Round or flat: a grade-1 vector of weight w = 0 (no e0 part) is the plane
/// n + d e∞, which is what an inversion makes of a sphere through its centre.
/// Sphere<T> holds both, honestly: is_plane() says which, plane() returns the
/// plane, and the round extractors (centre, radius) require a round sphere
/// (asserted in debug builds). Imaginary spheres (ρ² < 0) are representable:
/// radius_squared() < 0 and radius() is then negative (−√|ρ²|).
/// Invariant of spheres made here: weight 1.
///
/// Accuracy far from the origin: the stored ½(|c|² − ρ²) carries |c|², so ρ²
/// read back has an error of ~ε|c|² whatever made the sphere (the radius is
/// lost beyond |c| ≈ ρ/√ε: 2.9 km for ρ = 1 m in float). sphere_through()
/// builds about one of its points, so that only this stored-form loss
/// remains (docs/conventions.md, "Accuracy far from the origin").

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "horopter/cga/plane.hpp"
#include "horopter/cga/point.hpp"
#include "horopter/error.hpp"

namespace horopter::cga {

template <class T = double>
class Sphere : public Mv<T, blades::vector> {
 public:
  using Base = Mv<T, blades::vector>;
  constexpr Sphere() = default;
  constexpr explicit Sphere(const Base& m) : Base(m) {}
  /// A plane as the flat member of the round-or-flat type (weight 0).
  constexpr explicit Sphere(const Plane<T>& p) : Base(std::array<T, 5>{p[0], p[1], p[2], T(0), p[3]}) {}

  [[nodiscard]] constexpr T weight() const { return this->template get<blades::e0>(); }
  /// True for a flat "sphere" (a plane): weight zero relative to the
  /// Euclidean part, |w| <= 64 ε |s_E| (a sphere with centre beyond |c| ≈
  /// 1/(64ε) is a plane to the precision of T).
  [[nodiscard]] constexpr bool is_plane() const {
    const T e2 = (*this)[0] * (*this)[0] + (*this)[1] * (*this)[1] + (*this)[2] * (*this)[2];
    const T k = T(64) * std::numeric_limits<T>::epsilon();
    return weight() * weight() <= k * k * e2;
  }
  /// The plane, when is_plane(); std::nullopt for a round sphere.
  [[nodiscard]] std::optional<Plane<T>> plane() const {
    if (!is_plane()) return std::nullopt;
    const T n = norm(Vec3<T>{(*this)[0], (*this)[1], (*this)[2]});
    if (!(n > T(0))) return std::nullopt;
    const T s = T(1) / n;
    return Plane<T>(typename Plane<T>::Base({(*this)[0] * s, (*this)[1] * s, (*this)[2] * s, (*this)[4] * s}));
  }
  [[nodiscard]] constexpr Vec3<T> centre() const {
    assert(!is_plane() && "Sphere::centre: a flat sphere (plane) has no centre; see plane()");
    const T w = T(1) / weight();
    return {(*this)[0] * w, (*this)[1] * w, (*this)[2] * w};
  }
  /// ρ² = s²/w² = |c|² − 2σ (negative for an imaginary sphere).
  [[nodiscard]] constexpr T radius_squared() const {
    assert(!is_plane() && "Sphere::radius_squared: a flat sphere (plane) has no radius; see plane()");
    const T w = weight();
    return scalar_product(static_cast<const Base&>(*this), static_cast<const Base&>(*this)) / (w * w);
  }
  /// Signed radius: √ρ² for a real sphere, −√|ρ²| for an imaginary one.
  [[nodiscard]] T radius() const {
    const T r2 = radius_squared();
    return r2 >= T(0) ? std::sqrt(r2) : -std::sqrt(-r2);
  }
  [[nodiscard]] constexpr bool is_imaginary() const { return radius_squared() < T(0); }
  [[nodiscard]] constexpr Sphere normalized() const {
    assert(!is_plane() && "Sphere::normalized: a flat sphere (plane) has weight 0");
    Sphere s = *this;
    s *= T(1) / weight();
    return s;
  }
  /// The power of x with respect to the sphere, |x − c|² − ρ²: zero on it,
  /// negative inside, positive outside (= −2 X·s/(w_X w_s)), from the
  /// Euclidean parts.
  [[nodiscard]] constexpr T signed_power(const Point<T>& x) const {
    return squared_norm(x.euclidean() - centre()) - radius_squared();
  }
};

/// s = c + ½(c² − ρ²)e∞ + e0 for a real sphere of radius ρ >= 0.
/// @throws horopter::InvalidArgument for a negative or non-finite radius or a
///   non-finite centre (an imaginary sphere is sphere_r2(c, −ρ²)).
template <class T>
Sphere<T> sphere(const Vec3<T>& c, T radius) {
  if (!(radius >= T(0)) || !std::isfinite(radius))
    throw InvalidArgument("sphere: radius must be finite and >= 0 (for an imaginary sphere use sphere_r2(c, -r*r))", {},
                          std::to_string(radius));
  if (!is_finite(c)) throw InvalidArgument("sphere: centre is not finite");
  return Sphere<T>(typename Sphere<T>::Base({c.x, c.y, c.z, T(1), T(0.5) * (dot(c, c) - radius * radius)}));
}
/// s = c + ½(c² − ρ²)e∞ + e0 from ρ²; a negative ρ² gives an imaginary sphere.
/// @throws horopter::InvalidArgument for a non-finite argument.
template <class T>
Sphere<T> sphere_r2(const Vec3<T>& c, T radius_squared) {
  if (!std::isfinite(radius_squared) || !is_finite(c))
    throw InvalidArgument("sphere_r2: centre or squared radius is not finite", {}, std::to_string(radius_squared));
  return Sphere<T>(typename Sphere<T>::Base({c.x, c.y, c.z, T(1), T(0.5) * (dot(c, c) - radius_squared)}));
}

namespace detail {
/// The degeneracy rule of the constructions through points: a shape whose
/// flatness (volume / L³ for four points, twice the area / L² for three, L
/// the spread) is at most k ε (1 + R/L), R the distance of the points from
/// the origin, is degenerate: below that, the rounding of the coordinates
/// themselves (ε R) decides its shape. Scale-invariant; translation-invariant
/// for every shape that the coordinates can resolve. k = 64.
/// Compared squared and without roots: flatness² · L2^m <= τ² with
/// (1 + R/L)² L² <= 2 (L² + R²).
template <class T>
inline constexpr T kDegenerateK = T(64) * std::numeric_limits<T>::epsilon();

/// Euclidean position of a weight-w point: x/w (exact for w = 1).
template <class T>
constexpr Vec3<T> position(const Point<T>& p) {
  const T w = p.weight();
  if (w == T(1)) return {p[0], p[1], p[2]};
  return p.euclidean();
}
}  // namespace detail

/// The sphere through four points (Table 1: the dual of a∧b∧c∧d), normalised.
/// Built about a (the circumcentre of the differences by Cramer's rule, then
/// moved back), so that its error does not grow with |x|²: centre error <=
/// 32 ε (|c| + ρ), radius error <= 32 ε (ρ + |c|²/ρ) (docs/conventions.md).
/// std::nullopt when the points are coplanar by the degeneracy rule, or when
/// the stored form cannot hold the radius (ρ² <= ε |c|²).
template <class T>
std::optional<Sphere<T>> sphere_through(const Point<T>& a, const Point<T>& b, const Point<T>& c,
                                        const Point<T>& d) {
  const Vec3<T> o = detail::position(a);
  const Vec3<T> p = detail::position(b) - o, q = detail::position(c) - o, r = detail::position(d) - o;
  const Vec3<T> qr = cross(q, r), rp = cross(r, p), pq = cross(p, q);
  const T det = dot(p, qr);
  const T pp = dot(p, p), qq = dot(q, q), rr = dot(r, r);
  const T l2 = std::max(pp, std::max(qq, rr)), o2 = dot(o, o);
  constexpr T k = detail::kDegenerateK<T>;
  if (!(det * det > T(2) * k * k * (l2 + o2) * l2 * l2)) return std::nullopt;
  const Vec3<T> x = (qr * pp + rp * qq + pq * rr) * (T(0.5) / det);  // centre about a
  const T rho2 = dot(x, x);
  const Vec3<T> centre = o + x;
  if (!(rho2 > std::numeric_limits<T>::epsilon() * dot(centre, centre))) return std::nullopt;
  // ½(|c|² − ρ²) = ½|a|² + a·x, without the cancellation of |c|² − ρ²
  return Sphere<T>(typename Sphere<T>::Base({centre.x, centre.y, centre.z, T(1), T(0.5) * o2 + dot(o, x)}));
}

namespace fast {
/// The plain construction as the peers compute it: dual(a∧b∧c∧d) about the
/// global origin, not normalised, not checked (coplanar points give weight 0,
/// i.e. the plane through them; collinear ones zero). For unit-weight points
/// (what point() makes) it is evaluated as a∧(b − a)∧(c − a)∧(d − a), the
/// same multivector: the differences have no e0 part, which leaves 28
/// products instead of 70 (the e∞ parts of the differences are still
/// differences of ½|x|², so it loses ~ε|x|²/ρ far from the origin, less than
/// the term-by-term wedge but quadratically all the same).
template <class T>
constexpr Sphere<T> sphere_through(const Point<T>& a, const Point<T>& b, const Point<T>& c, const Point<T>& d) {
  using B = typename Point<T>::Base;
  if (a.weight() == T(1) && b.weight() == T(1) && c.weight() == T(1) && d.weight() == T(1)) {
    using E = Mv<T, blades::plane>;  // e1, e2, e3, e∞
    const auto diff = [&a](const Point<T>& x) { return E({x[0] - a[0], x[1] - a[1], x[2] - a[2], x[4] - a[4]}); };
    const auto t = (diff(b) ^ diff(c)) ^ diff(d);  // e123, e12∞, e13∞, e23∞
    const E ae({a[0], a[1], a[2], a[4]});
    return Sphere<T>(dual_outer(ae, t) + dual_outer(e0<T>(), t));  // a = ae + e0
  }
  const auto opns = ((static_cast<const B&>(a) ^ static_cast<const B&>(b)) ^ static_cast<const B&>(c)) ^
                    static_cast<const B&>(d);
  return Sphere<T>(dual(opns).template project<blades::vector>());
}
}  // namespace fast

using Sphered = Sphere<double>;
using Spheref = Sphere<float>;

}  // namespace horopter::cga
