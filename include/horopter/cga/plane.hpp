#pragma once
/// @file
/// Plane<T>: the IPNS plane π = n + d e∞ of n·x = d (Table 1 writes it as
/// N I_E − d e∞ with the bivector N; here the vector form). A point X lies on
/// it when X·π = 0. Orientation: n is the plane's normal (plane_through(a, b,
/// c): n ∝ (b − a) × (c − a), the right-hand rule). Invariant of planes made
/// here (not of cga::fast results): |n| = 1.

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "horopter/cga/point.hpp"
#include "horopter/error.hpp"

namespace horopter::cga {

template <class T = double>
class Plane : public Mv<T, blades::plane> {
 public:
  using Base = Mv<T, blades::plane>;
  constexpr Plane() = default;
  constexpr explicit Plane(const Base& m) : Base(m) {}

  /// Unit normal n.
  [[nodiscard]] Vec3<T> normal() const { return normalized(Vec3<T>{(*this)[0], (*this)[1], (*this)[2]}); }
  /// Distance d from the origin along n (n·x = d).
  [[nodiscard]] T distance() const {
    return (*this)[3] / norm(Vec3<T>{(*this)[0], (*this)[1], (*this)[2]});
  }
  /// Signed distance of x to the plane, n·x − d.
  [[nodiscard]] T signed_distance(const Vec3<T>& x) const { return dot(normal(), x) - distance(); }
  [[nodiscard]] Plane normalized_plane() const {
    Plane p = *this;
    p *= T(1) / norm(Vec3<T>{(*this)[0], (*this)[1], (*this)[2]});
    return p;
  }
};

/// π = n + d e∞ for n·x = d (n is normalised here, d with it).
/// @throws horopter::InvalidArgument for a zero or non-finite normal or d.
template <class T>
Plane<T> plane(const Vec3<T>& normal, T d) {
  const T n = norm(normal);
  if (!(n > T(0)) || !std::isfinite(n) || !std::isfinite(d))
    throw InvalidArgument("plane: the normal must be non-zero and finite, d finite", {}, std::to_string(n));
  const T s = T(1) / n;
  return Plane<T>(typename Plane<T>::Base({normal.x * s, normal.y * s, normal.z * s, d * s}));
}

/// The plane through three points (Table 1: the dual of e∞∧a∧b∧c), with
/// n ∝ (b − a) × (c − a). Built from the differences to a, so the normal is
/// accurate to a few ε however far the points are (d to ~ε|a|).
/// std::nullopt for collinear (or coincident) points by the degeneracy rule
/// of sphere.hpp: twice the area <= 64 ε (1 + R/L) L².
template <class T>
std::optional<Plane<T>> plane_through(const Point<T>& a, const Point<T>& b, const Point<T>& c) {
  const T wa = a.weight(), wb = b.weight(), wc = c.weight();
  const Vec3<T> o = wa == T(1) ? Vec3<T>{a[0], a[1], a[2]} : a.euclidean();
  const Vec3<T> p = (wb == T(1) ? Vec3<T>{b[0], b[1], b[2]} : b.euclidean()) - o;
  const Vec3<T> q = (wc == T(1) ? Vec3<T>{c[0], c[1], c[2]} : c.euclidean()) - o;
  const Vec3<T> n = cross(p, q);
  const T nn = dot(n, n);
  const Vec3<T> pq = p - q;
  const T l2 = std::max(dot(p, p), std::max(dot(q, q), dot(pq, pq)));
  const T k = T(64) * std::numeric_limits<T>::epsilon();
  if (!(nn > T(2) * k * k * (l2 + dot(o, o)) * l2)) return std::nullopt;
  const Vec3<T> u = n * (T(1) / std::sqrt(nn));
  return Plane<T>(typename Plane<T>::Base({u.x, u.y, u.z, dot(u, o)}));
}

namespace fast {
/// The plain construction: dual(a∧b∧c∧e∞) about the global origin, with the
/// orientation of cga::plane_through, not normalised, not checked (collinear
/// points give zero).
template <class T>
constexpr Plane<T> plane_through(const Point<T>& a, const Point<T>& b, const Point<T>& c) {
  using B = typename Point<T>::Base;
  const auto opns = ((static_cast<const B&>(a) ^ static_cast<const B&>(b)) ^ static_cast<const B&>(c)) ^ einf<T>();
  return Plane<T>(undual(opns).template project<blades::plane>());
}
}  // namespace fast

using Planed = Plane<double>;
using Planef = Plane<float>;

}  // namespace horopter::cga
