#pragma once
/// @file
/// Plane<T>: the IPNS plane π = n + d e∞ of n·x = d (Table 1 writes it as
/// N I_E − d e∞ with the bivector N; DESIGN.md uses the vector form). A point
/// X lies on it when X·π = 0. Invariant of planes made here: |n| = 1.

#include <cmath>
#include <limits>
#include <optional>

#include "horopter/cga/point.hpp"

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

/// π = n + d e∞ for n·x = d (n is normalised here).
template <class T>
Plane<T> plane(const Vec3<T>& normal, T d) {
  const T s = T(1) / norm(normal);
  return Plane<T>(typename Plane<T>::Base({normal.x * s, normal.y * s, normal.z * s, d * s}));
}

/// The plane through three points: π = dual(a∧b∧c∧e∞) (Table 1, OPNS
/// π* = e∞∧a∧b∧c), oriented so that n ∝ (b − a) × (c − a). std::nullopt for
/// collinear points.
template <class T>
std::optional<Plane<T>> plane_through(const Point<T>& a, const Point<T>& b, const Point<T>& c) {
  using B = typename Point<T>::Base;
  const auto opns = ((static_cast<const B&>(a) ^ static_cast<const B&>(b)) ^ static_cast<const B&>(c)) ^ einf<T>();
  auto p = dual(opns).template project<blades::plane>();
  const Vec3<T> n{p[0], p[1], p[2]};
  const T len = norm(n);
  const T scale = norm(a.euclidean() - b.euclidean()) * norm(a.euclidean() - c.euclidean());
  if (!(len > T(64) * std::numeric_limits<T>::epsilon() * scale)) return std::nullopt;
  const Vec3<T> ref = cross(b.euclidean() - a.euclidean(), c.euclidean() - a.euclidean());
  p *= (dot(ref, n) >= T(0) ? T(1) : T(-1)) / len;
  return Plane<T>(p);
}

using Planed = Plane<double>;
using Planef = Plane<float>;

}  // namespace horopter::cga
