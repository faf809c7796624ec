#pragma once
/// @file
/// PointPair<T>: the OPNS point pair P = a∧b (Table 1, PP* = a∧b), a
/// bivector; the meet of three spheres or of a line or circle with a sphere.
///
/// P² is a scalar: (a·b)² > 0 for a real pair, 0 for a tangent (degenerate)
/// pair, < 0 for an imaginary pair. With e∞⌋P = a − b (unit weights),
///
///     (P − √P²)(e∞⌋P) = −2k a,   (P + √P²)(e∞⌋P) = −2k b,   k = −a·b,
///
/// which points() normalises (derivation in docs/conventions.md).

#include <cmath>
#include <optional>
#include <utility>

#include "horopter/cga/point.hpp"

namespace horopter::cga {

template <class T = double>
class PointPair : public Mv<T, blades::bivector> {
 public:
  using Base = Mv<T, blades::bivector>;
  constexpr PointPair() = default;
  constexpr explicit PointPair(const Base& m) : Base(m) {}

  /// P² (scalar): > 0 real, 0 tangent, < 0 imaginary.
  [[nodiscard]] constexpr T square() const { return scalar_product(base(), base()); }
  /// e∞⌋P (a vector: a − b for unit-weight points).
  [[nodiscard]] constexpr auto carrier() const { return (einf<T>() | base()).template project<blades::vector>(); }
  /// ρ² = P² / (e∞⌋P)² (half the distance between the points, squared; < 0 if imaginary).
  [[nodiscard]] constexpr T radius_squared() const {
    const auto c = carrier();
    return square() / scalar_product(c, c);
  }
  [[nodiscard]] T radius() const {
    const T r2 = radius_squared();
    return r2 >= T(0) ? std::sqrt(r2) : -std::sqrt(-r2);
  }
  [[nodiscard]] constexpr bool is_imaginary() const { return square() < T(0); }
  /// Centre (midpoint): P e∞ P, normalised.
  [[nodiscard]] constexpr Vec3<T> centre() const {
    return Point<T>(((base() * einf<T>()) * base()).template project<blades::vector>()).euclidean();
  }
  /// The two points (P = first ∧ second, up to a positive scale), or
  /// std::nullopt when the pair is imaginary, or zero (the degenerate meet of
  /// a circle lying on a sphere, say: e∞⌋P = 0). A tangent pair (P² within
  /// `tangent_tol` of zero relative to (e∞⌋P)⁴) gives the touching point
  /// twice. With c = e∞⌋P and r = √P², the vector parts of (P ∓ r)c are
  /// P⌊c ∓ r c: one right contraction, no full product. Each point is
  /// divided by its weight coefficient by coefficient, straight into the
  /// result: built from whole Points (p *= 1/w, then the pair), GCC assembles
  /// the 88-byte result on the stack from stores of other widths than the
  /// loads that copy it out, and the store-forwarding stall tripled the cost
  /// of a call it does not inline (33 against 10 ns).
  [[nodiscard]] std::optional<std::pair<Point<T>, Point<T>>> points(T tangent_tol = T(0)) const {
    const auto c = carrier();
    const T c2 = scalar_product(c, c);
    if (!(c2 > T(0))) return std::nullopt;
    T p2 = square();
    if (p2 < T(0)) {
      if (-p2 <= tangent_tol * c2 * c2) {
        p2 = T(0);
      } else {
        return std::nullopt;
      }
    }
    const T r = std::sqrt(p2);
    const auto pc = rc(base(), c).template project<blades::vector>();
    using V = typename Point<T>::Base;
    const T ia = T(1) / (pc[3] - r * c[3]), ib = T(1) / (pc[3] + r * c[3]);  // the e0 (weight) slot
    return std::optional<std::pair<Point<T>, Point<T>>>(
        std::in_place,
        Point<T>(V({(pc[0] - r * c[0]) * ia, (pc[1] - r * c[1]) * ia, (pc[2] - r * c[2]) * ia, T(1), (pc[4] - r * c[4]) * ia})),
        Point<T>(V({(pc[0] + r * c[0]) * ib, (pc[1] + r * c[1]) * ib, (pc[2] + r * c[2]) * ib, T(1), (pc[4] + r * c[4]) * ib})));
  }

 private:
  constexpr const Base& base() const { return *this; }
};

/// P = a∧b.
template <class T>
constexpr PointPair<T> point_pair(const Point<T>& a, const Point<T>& b) {
  using B = typename Point<T>::Base;
  return PointPair<T>(static_cast<const B&>(a) ^ static_cast<const B&>(b));
}

using PointPaird = PointPair<double>;

}  // namespace horopter::cga
