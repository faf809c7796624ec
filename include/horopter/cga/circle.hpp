#pragma once
/// @file
/// Circle<T>: the OPNS circle C = a∧b∧c (Table 1, z* = a∧b∧c), a
/// trivector; the meet of two spheres or of a plane and a sphere is one.
/// Circles are defined up to a positive scale.
///
/// Extractors, from the IPNS form K = undual(C) = λ s∧π, λ > 0 (s the sphere
/// through the circle centred in its carrier plane π = n + d e∞; see
/// docs/conventions.md):
///
///     K = c∧n + (d c − σ n)∧e∞ + e0∧n + d e0∧e∞,   σ = ½(|c|² − ρ²),
///
/// so with N = λn (the e0∧e_i part), D = λd, m = λ c×n (the Euclidean part)
/// and M = λ(d c − σ n) (the e∞ part): centre c = (D N + N × m)/|N|²,
/// ρ² = |c|² − 2d² + 2 M·N/|N|², normal N/|N|. Euclidean formulas: the
/// centre has no |c|² term (error ~ε|c|); ρ² carries the stored form's ε|c|².
///
/// Orientation (the one right-hand rule): the normal of C is that of its
/// carrier plane undual(C∧e∞), so a∧b∧c (Table 1) has the normal (b − a) ×
/// (c − a) of plane_through(a, b, c) and runs a → b → c counter-clockwise
/// seen from the normal's tip; the meets follow meet.hpp.
///
/// Round or flat: a trivector with N = 0 is a line (a circle through
/// infinity), what an inversion makes of a circle through its centre;
/// is_line() says so, and the round extractors require a round circle
/// (asserted in debug builds).

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <optional>

#include "horopter/cga/plane.hpp"
#include "horopter/cga/point.hpp"
#include "horopter/cga/sphere.hpp"

namespace horopter::cga {

template <class T = double>
class Circle : public Mv<T, blades::trivector> {
 public:
  using Base = Mv<T, blades::trivector>;
  constexpr Circle() = default;
  constexpr explicit Circle(const Base& m) : Base(m) {}

  /// The circle of centre c, normal n (its orientation; any positive length)
  /// and radius² r2 (< 0: imaginary); from_parts takes σ = ½(|c|² − r2)
  /// instead, for a caller who has it without that cancellation.
  static constexpr Circle from_centre_normal(const Vec3<T>& c, const Vec3<T>& n, T r2) {
    return from_parts(c, n, T(0.5) * (dot(c, c) - r2));
  }
  static constexpr Circle from_parts(const Vec3<T>& c, const Vec3<T>& n, T sigma) {
    const T d = dot(c, n);
    return from_ipns(cross(c, n), n, c * d - n * sigma, d);
  }
  /// The circle whose IPNS form is K = B + e0∧N + M∧e∞ + D e0∧e∞, the
  /// Euclidean bivector B given by its moment vector b (B = b I₃: b = c × n
  /// for B = c∧n). K is λ s∧π for N = λn.
  /// The dual is written out slot by slot (as in from_centre_difference):
  /// through the generic dual() GCC kept the negation of each negated sum
  /// and the result went through a temporary (tested equal to
  /// dual(k) in FastPaths.DualOfTheWedgeIsOneProduct).
  static constexpr Circle from_ipns(const Vec3<T>& b, const Vec3<T>& N, const Vec3<T>& M, T D) {
    // K = undual(C) in the null basis, slots [e12, e13, e23, e10, e20, e30, e1∞, e2∞, e3∞, e0∞]
    // = (b.z, −b.y, b.x, −N.x, −N.y, −N.z, M.x, M.y, M.z, D); its dual in the trivector slots
    // [e123, e120, e130, e230, e12∞, e13∞, e23∞, e10∞, e20∞, e30∞]:
    return Circle(Base({D, N.z, -N.y, N.x, M.z, -M.y, M.x, -b.x, -b.y, -b.z}));
  }

  /// The circle whose IPNS form is K = c∧u + e0∧u + (D c − σ u)∧e∞ + D e0∧e∞
  /// (s∧(u + D e∞) for the sphere s of centre c and σ = ½(|c|² − ρ²)), with
  /// the dual written out coefficient by coefficient. Its normal is u.
  static constexpr Circle from_centre_difference(const Vec3<T>& c, const Vec3<T>& u, T sigma, T D) {
    // dual of K in the trivector slots [e123, e120, e130, e230, e12∞, e13∞, e23∞, e10∞, e20∞, e30∞]:
    // (D, N.z, −N.y, N.x, M.z, −M.y, M.x, −b.x, −b.y, −b.z) with N = u, M = D c − σ u, b = c × u
    return Circle(Base({D, u.z, -u.y, u.x, D * c.z - sigma * u.z, sigma * u.y - D * c.y, D * c.x - sigma * u.x,
                        u.y * c.z - u.z * c.y, u.z * c.x - u.x * c.z, u.x * c.y - u.y * c.x}));
  }

  /// The IPNS form K = undual(C) (a bivector).
  [[nodiscard]] constexpr Mv<T, blades::bivector> ipns() const { return undual(base()).template project<blades::bivector>(); }

  /// True when the trivector is a line: |N| <= 64 ε |(m, D)| = 64 ε λ|c| (a
  /// circle centred beyond |c| ≈ 1/(64ε) is a line to the precision of T).
  [[nodiscard]] constexpr bool is_line() const {
    const Parts p = parts();
    const T k = T(64) * std::numeric_limits<T>::epsilon();
    return dot(p.N, p.N) <= k * k * (dot(p.m, p.m) + p.D * p.D);
  }
  [[nodiscard]] constexpr Vec3<T> centre() const {
    const Parts p = parts();
    assert(!is_line() && "Circle::centre: a flat circle (line) has no centre");
    return (p.N * p.D + cross(p.N, p.m)) * (T(1) / dot(p.N, p.N));
  }
  /// ρ² = |c|² − 2d² + 2 M·N/|N|² (< 0 for an imaginary circle).
  [[nodiscard]] constexpr T radius_squared() const {
    const Parts p = parts();
    assert(!is_line() && "Circle::radius_squared: a flat circle (line) has no radius");
    const T inv = T(1) / dot(p.N, p.N);
    const Vec3<T> c = (p.N * p.D + cross(p.N, p.m)) * inv;
    const T d2 = p.D * p.D * inv;
    return dot(c, c) - T(2) * d2 + T(2) * dot(p.M, p.N) * inv;
  }
  [[nodiscard]] T radius() const {
    const T r2 = radius_squared();
    return r2 >= T(0) ? std::sqrt(r2) : -std::sqrt(-r2);
  }
  [[nodiscard]] constexpr bool is_imaginary() const { return radius_squared() < T(0); }
  /// The plane of the circle (IPNS, unit normal = normal()).
  [[nodiscard]] Plane<T> carrier_plane() const {
    const Parts p = parts();
    const T s = T(1) / norm(p.N);
    return Plane<T>(typename Plane<T>::Base({p.N.x * s, p.N.y * s, p.N.z * s, p.D * s}));
  }
  /// The unit normal: the circle runs counter-clockwise seen from its tip.
  [[nodiscard]] Vec3<T> normal() const { return normalized(parts().N); }
  /// The IPNS sphere with the same centre and radius.
  [[nodiscard]] Sphere<T> sphere() const { return sphere_r2(centre(), radius_squared()); }

 private:
  struct Parts {
    Vec3<T> N, m, M;
    T D;
  };
  constexpr Parts parts() const {
    const auto k = ipns();
    return {{-k[3], -k[4], -k[5]}, {k[2], -k[1], k[0]}, {k[6], k[7], k[8]}, k[9]};
  }
  constexpr const Base& base() const { return *this; }
};

/// The circle through three points, oriented a → b → c (normal ∝ (b − a) ×
/// (c − a)). Built about a and moved back, without a division: with p = b − a,
/// q = c − a, n = p × q and μ = 2|n|², the circumcentre about a is X/μ,
/// X = (n × p)|q|² + (q × n)|p|², the circle passes through a (σ = 0 about
/// a), and moving it by a gives μK with B = C∧n, N = μn, D = μ(n·a),
/// M = (n·a)C − Σn, where C = X + μa = μc and Σ = X·a + ½μ|a|² = μσ.
/// Centre error <= 32 ε (|c| + ρ), radius error <= 32 ε (ρ + |c|²/ρ).
/// std::nullopt for collinear or coincident points (the degeneracy rule of
/// sphere.hpp), or when the stored form cannot hold the radius (ρ² <= ε|c|²).
template <class T>
std::optional<Circle<T>> circle_through(const Point<T>& a, const Point<T>& b, const Point<T>& c) {
  const Vec3<T> o = detail::position(a);
  const Vec3<T> p = detail::position(b) - o, q = detail::position(c) - o;
  const Vec3<T> n = cross(p, q);
  const T nn = dot(n, n), pp = dot(p, p), qq = dot(q, q);
  const Vec3<T> pq = p - q;
  const T l2 = std::max(pp, std::max(qq, dot(pq, pq))), o2 = dot(o, o);
  constexpr T k = detail::kDegenerateK<T>;
  if (!(nn > T(2) * k * k * (l2 + o2) * l2)) return std::nullopt;
  const T mu = T(2) * nn;
  const Vec3<T> x = cross(n, p) * qq + cross(q, n) * pp;  // μ × the centre about a
  const Vec3<T> cs = x + o * mu;                           // μ × the centre
  if (!(dot(x, x) > std::numeric_limits<T>::epsilon() * dot(cs, cs))) return std::nullopt;
  const T no = dot(n, o);
  const T sig = dot(x, o) + T(0.5) * mu * o2;
  return Circle<T>::from_ipns(cross(cs, n), n * mu, cs * no - n * sig, mu * no);
}

namespace fast {
/// The plain construction a∧b∧c (Table 1; the orientation of
/// cga::circle_through; not normalised, not checked: collinear points give
/// a line).
template <class T>
constexpr Circle<T> circle_through(const Point<T>& a, const Point<T>& b, const Point<T>& c) {
  using B = typename Point<T>::Base;
  return Circle<T>((static_cast<const B&>(a) ^ static_cast<const B&>(b)) ^ static_cast<const B&>(c));
}
}  // namespace fast

using Circled = Circle<double>;
using Circlef = Circle<float>;

}  // namespace horopter::cga
