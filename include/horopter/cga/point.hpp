#pragma once
/// @file
/// Point<T>: a conformal point X = x + ½x²e∞ + e0 (the paper's Eq. 1).
///
/// Stored as a grade-1 Mv in the null basis: coefficients [e1, e2, e3, e0, e∞].
/// Invariant: points made by point(), normalized() and the versor functions
/// have weight w = −X·e∞ = 1 (the e0 coefficient). X·Y = −½|x − y|² for
/// normalised points.

#include <cassert>
#include <cmath>

#include "horopter/cga/mv.hpp"
#include "horopter/cga/vec3.hpp"

namespace horopter::cga {

template <class T = double>
class Point : public Mv<T, blades::vector> {
 public:
  using Base = Mv<T, blades::vector>;
  constexpr Point() : Base(std::array<T, 5>{T(0), T(0), T(0), T(1), T(0)}) {}
  /// From any conformal vector (not renormalised: call normalized()).
  constexpr explicit Point(const Base& m) : Base(m) {}
  /// The conformal point of x.
  constexpr explicit Point(const Vec3<T>& x)
      : Base(std::array<T, 5>{x.x, x.y, x.z, T(1), T(0.5) * dot(x, x)}) {}

  /// Weight w = −X·e∞ (1 for normalised points).
  [[nodiscard]] constexpr T weight() const { return this->template get<blades::e0>(); }
  /// Euclidean position x (divides by the weight; a point at infinity, weight
  /// 0, has none: asserted in debug builds).
  [[nodiscard]] constexpr Vec3<T> euclidean() const {
    assert(weight() != T(0) && "Point::euclidean: a point at infinity (weight 0)");
    const T w = T(1) / weight();
    return {(*this)[0] * w, (*this)[1] * w, (*this)[2] * w};
  }
  /// The same point with weight 1.
  [[nodiscard]] constexpr Point normalized() const {
    Point p = *this;
    p *= T(1) / weight();
    return p;
  }
  /// Squared distance to another point (both of any non-zero weight), from
  /// the Euclidean parts: |x − y|² to rounding of |x − y|², however far from
  /// the origin (−2X·Y/(w_X w_Y) would lose ε|x|²).
  [[nodiscard]] constexpr T squared_distance(const Point& o) const { return squared_norm(euclidean() - o.euclidean()); }
};

/// X = x + ½x²e∞ + e0.
template <class T>
constexpr Point<T> point(const Vec3<T>& x) { return Point<T>(x); }
template <class T>
constexpr Point<T> point(T x, T y, T z) { return Point<T>(Vec3<T>{x, y, z}); }

using Pointd = Point<double>;
using Pointf = Point<float>;

}  // namespace horopter::cga
