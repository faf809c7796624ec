#pragma once
/// @file
/// Meets (intersections). The IPNS entities (spheres, planes) and the duals
/// of the OPNS ones wedge to their intersection (s1∧s2 is their circle,
/// s1∧s2∧s3 a point pair, π∧s a circle); undual() turns the result into the
/// OPNS entity:
///
///     meet(A, B) = undual(dual(A) ∧ dual(B))      (general, through duals)
///
/// Typed overloads, with one right-handed orientation rule
/// (docs/conventions.md, "Orientation"):
///
///   sphere ∩ sphere → Circle, normal from the first centre to the second;
///                     std::nullopt for concentric (or equal) spheres
///   plane ∩ sphere  → Circle, normal = the plane's normal
///   plane ∩ plane   → Line, direction n1 × n2; std::nullopt when parallel
///   line ∩ plane    → FlatPoint; std::nullopt when parallel
///   line ∩ sphere   → PointPair (entry, exit) along the line's direction
///   circle ∩ sphere, circle ∩ plane → PointPair (p, q) with
///                     (p − c) × (q − c) along the circle's normal
///   three spheres   → PointPair (p, q) with q − p along
///                     (c2 − c1) × (c3 − c1)
///
/// An empty intersection comes back imaginary (radius_squared() < 0,
/// points() == nullopt); tangent spheres give a zero-radius circle or a
/// tangent point pair; a degenerate wedge (a circle lying on the sphere) a
/// zero point pair, whose points() is nullopt. sphere ∩ sphere is
/// computed about the first sphere's centre and moved back, so its error does
/// not grow with |x|² (the accuracy bounds of docs/conventions.md); plane ∩
/// sphere needs no local origin; cga::fast::meet is the plain wedge of each.

#include <cassert>
#include <cmath>
#include <limits>
#include <optional>

#include "horopter/cga/circle.hpp"
#include "horopter/cga/flat_point.hpp"
#include "horopter/cga/line.hpp"
#include "horopter/cga/plane.hpp"
#include "horopter/cga/point_pair.hpp"
#include "horopter/cga/sphere.hpp"

namespace horopter::cga {

/// The general meet through duals of two OPNS multivectors.
template <class T, BladeSet A, BladeSet B>
constexpr auto meet(const Mv<T, A>& a, const Mv<T, B>& b) {
  return undual(dual(a) ^ dual(b));
}

namespace detail {
template <class X>
constexpr const typename X::Base& base(const X& x) { return x; }
/// Centre and σ = ½(|c|² − ρ²) of a round sphere, from its weight.
template <class T>
struct RoundParts {
  Vec3<T> c;
  T sigma;
};
template <class T>
constexpr RoundParts<T> round_parts(const Sphere<T>& s) {
  assert(!s.is_plane() && "meet: a flat sphere (plane); use its plane()");
  const T w = s.weight();
  if (w == T(1)) return {{s[0], s[1], s[2]}, s[4]};
  const T iw = T(1) / w;
  return {{s[0] * iw, s[1] * iw, s[2] * iw}, s[4] * iw};
}
}  // namespace detail

namespace fast {
/// The plain wedges, as the peers compute them: no check, about the global
/// origin (lose ~ε|x|² far from it), the orientation of the checked meets,
/// any positive scale.
template <class T>
constexpr Circle<T> meet(const Sphere<T>& s1, const Sphere<T>& s2) {
  return Circle<T>(dual_outer(detail::base(s1), detail::base(s2)).template project<blades::trivector>());
}
template <class T>
constexpr Circle<T> meet(const Plane<T>& p, const Sphere<T>& s) {
  return Circle<T>(undual_outer(detail::base(p), detail::base(s)).template project<blades::trivector>());
}
template <class T>
constexpr Line<T> meet(const Plane<T>& p1, const Plane<T>& p2) {
  return Line<T>(undual(detail::base(p2) ^ detail::base(p1)).template project<blades::line>());
}
template <class T>
constexpr FlatPoint<T> meet(const Line<T>& l, const Plane<T>& p) {
  return FlatPoint<T>(undual(dual(detail::base(l)) ^ detail::base(p)).template project<blades::flat_point>());
}
}  // namespace fast

/// Circle where two spheres meet (normal from c1 toward c2), about c1:
/// s1∧s2 = s1∧(s2 − s1) with, for normalised spheres, s2 − s1 = u + D e∞,
/// u = c2 − c1 and D = σ2 − σ1 (both differences, exact for nearby spheres),
/// so the wedge
///
///     K = c1∧u + e0∧u + (D c1 − σ1 u)∧e∞ + D e0∧e∞
///
/// has no |c|² cancellation beyond the spheres' own σ: 12 products, the
/// dual's signs written into each coefficient (no negated sum). Spheres of
/// weight other than 1 are normalised first (the only division). std::nullopt for
/// concentric spheres (|u|² <= 3 (64 ε)² |c1|²), whose meet is no circle.
template <class T>
constexpr std::optional<Circle<T>> meet(const Sphere<T>& s1, const Sphere<T>& s2) {
  const detail::RoundParts<T> a = detail::round_parts(s1), b = detail::round_parts(s2);
  const Vec3<T> u = b.c - a.c;
  constexpr T k64 = T(64) * std::numeric_limits<T>::epsilon();
  if (!(dot(u, u) > T(3) * k64 * k64 * dot(a.c, a.c))) return std::nullopt;
  return Circle<T>::from_centre_difference(a.c, u, a.sigma, b.sigma - a.sigma);
}

/// Circle where a plane meets a sphere (normal = the plane's normal): the
/// wedge s∧π = c∧n + (d c − σ n)∧e∞ + e0∧n + d e0∧e∞ itself, whose every
/// coefficient is one product or a difference of two (no |c|² cancellation
/// beyond the sphere's own σ), so it needs no local origin.
template <class T>
constexpr Circle<T> meet(const Plane<T>& p, const Sphere<T>& s) {
  return fast::meet(p, s);
}
template <class T>
constexpr Circle<T> meet(const Sphere<T>& s, const Plane<T>& p) { return meet(p, s); }

/// Point pair where a circle meets a sphere: −undual(dual(C)∧s), ordered as
/// the file comment says.
template <class T>
constexpr PointPair<T> meet(const Circle<T>& c, const Sphere<T>& s) {
  return PointPair<T>(-undual(dual(detail::base(c)) ^ detail::base(s)).template project<blades::bivector>());
}
/// Point pair where a circle meets a plane: −undual(dual(C)∧π).
template <class T>
constexpr PointPair<T> meet(const Circle<T>& c, const Plane<T>& p) {
  return PointPair<T>(-undual(dual(detail::base(c)) ^ detail::base(p)).template project<blades::bivector>());
}
/// Point pair where a line meets a sphere: (entry, exit) along the line.
template <class T>
constexpr PointPair<T> meet(const Line<T>& l, const Sphere<T>& s) {
  return PointPair<T>(-undual(dual(detail::base(l)) ^ detail::base(s)).template project<blades::bivector>());
}
/// Point pair where three spheres meet: undual(s1∧s2∧s3).
template <class T>
constexpr PointPair<T> meet(const Sphere<T>& s1, const Sphere<T>& s2, const Sphere<T>& s3) {
  return PointPair<T>(
      undual((detail::base(s1) ^ detail::base(s2)) ^ detail::base(s3)).template project<blades::bivector>());
}
/// Line where two planes meet, direction n1 × n2, from the Plücker
/// coordinates directly (u = n1 × n2, a point p on it, moment p × u).
/// std::nullopt for parallel planes (|u| <= 64 ε |n1||n2|).
template <class T>
constexpr std::optional<Line<T>> meet(const Plane<T>& p1, const Plane<T>& p2) {
  const Vec3<T> n1{p1[0], p1[1], p1[2]}, n2{p2[0], p2[1], p2[2]};
  const T d1 = p1[3], d2 = p2[3];
  const Vec3<T> u = cross(n1, n2);
  const T uu = dot(u, u), a1 = dot(n1, n1), a2 = dot(n2, n2), a12 = dot(n1, n2);
  constexpr T k64 = T(64) * std::numeric_limits<T>::epsilon();
  if (!(uu > k64 * k64 * a1 * a2)) return std::nullopt;
  const Vec3<T> p = (n1 * (d1 * a2 - d2 * a12) + n2 * (d2 * a1 - d1 * a12)) * (T(1) / uu);
  return Line<T>::from_plucker(u, cross(p, u));
}
/// Flat point where a line meets a plane: undual(dual(L)∧π). std::nullopt
/// when the line is parallel to the plane (weight <= 64 ε |u||n|).
template <class T>
constexpr std::optional<FlatPoint<T>> meet(const Line<T>& l, const Plane<T>& p) {
  const FlatPoint<T> f = fast::meet(l, p);
  const Vec3<T> u = l.direction_raw(), n{p[0], p[1], p[2]};
  constexpr T k64 = T(64) * std::numeric_limits<T>::epsilon();
  if (!(f.weight() * f.weight() > k64 * k64 * dot(u, u) * dot(n, n))) return std::nullopt;
  return f;
}

}  // namespace horopter::cga
