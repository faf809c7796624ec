#pragma once
/// @file
/// PointPair<T>: the OPNS point pair P = a∧b (Table 1, PP* = a∧b), a
/// bivector; the meet of three spheres or of a line or circle with a sphere.
///
/// P² is a scalar: (a·b)² > 0 for a real pair, 0 for a tangent (degenerate)
/// pair, < 0 for an imaginary pair. With e∞⌋P = a − b (unit weights),
///
///     (P − √P²)(e∞⌋P) = −2k a,   (P + √P²)(e∞⌋P) = −2k b,   k = −a·b;
///
/// points() computes the same two points from the coefficients about the
/// pair's centre instead (derivation in docs/conventions.md).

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
  /// Centre (midpoint), from the pair's coefficients (see points()): no
  /// product, one division; real, tangent and imaginary pairs alike.
  [[nodiscard]] constexpr Vec3<T> centre() const {
    const Parts k = parts();
    return (cross(k.beta, k.d) - k.d * k.s) * (T(1) / dot(k.d, k.d));
  }
  /// The two points (P = first ∧ second, up to a positive scale), or
  /// std::nullopt when the pair is imaginary, or zero (the degenerate meet of
  /// a circle lying on a sphere, say: e∞⌋P = 0). A tangent pair (P² within
  /// `tangent_tol` of zero relative to (e∞⌋P)⁴) gives the touching point
  /// twice.
  ///
  /// Read about the pair's own centre, not the origin. For P = λ a∧b with
  /// a, b of Euclidean positions x, y (weight 1), midpoint M and
  /// h = ½(x − y), the coefficients are
  ///
  ///     P = λ [x∧y + (x − y)∧e0 + m∧e∞ + S e0∧e∞],
  ///     D = λ(x − y) = e∞⌋P's Euclidean part,  β = λ x×y = D×M,
  ///     S = ½λ(|y|² − |x|²) = −D·M,  m = λ(½|y|²x − ½|x|²y),
  ///
  /// so M = (β×D − S D)/|D|² (β×D = |D|²M − (D·M)D) and, with
  /// P² = S² − |β|² + 2 D·m = λ²|x − y|⁴/4, the points are M ± (√P²/|D|²) D
  /// (the sign of λ picks the order), weight 1 and e∞ = ½|·|² exactly.
  /// One division, one square root, no product of the algebra. The centre
  /// costs ~ε|M|; the half-distance ρ comes from P² alone, and P holds ρ² only
  /// as the part of m·D beyond |M|²|D|² (m = (|M|² + ρ²)D/2 − (M·D)M), so a
  /// correctly rounded P fixes ρ to ~ε|M|²/ρ (ρ² to ~ε|M|²) and no evaluation
  /// does better: in float, points 0.5 m apart are lost near 1 km. The
  /// global-origin reading (P ∓ √P²)⌊(e∞⌋P) lost 9e-5 m at 10 km instead.
  [[nodiscard]] std::optional<std::pair<Point<T>, Point<T>>> points(T tangent_tol = T(0)) const {
    const Parts k = parts();
    const T c2 = dot(k.d, k.d);
    if (!(c2 > T(0))) return std::nullopt;
    T p2 = k.s * k.s - dot(k.beta, k.beta) + T(2) * dot(k.d, k.m);
    if (p2 < T(0)) {
      if (-p2 <= tangent_tol * c2 * c2) {
        p2 = T(0);
      } else {
        return std::nullopt;
      }
    }
    const T ic = T(1) / c2;
    const Vec3<T> mid = (cross(k.beta, k.d) - k.d * k.s) * ic;
    const Vec3<T> h = k.d * (std::sqrt(p2) * ic);
    const Vec3<T> a = mid + h, b = mid - h;
    using V = typename Point<T>::Base;
    return std::optional<std::pair<Point<T>, Point<T>>>(
        std::in_place, Point<T>(V({a.x, a.y, a.z, T(1), T(0.5) * dot(a, a)})),
        Point<T>(V({b.x, b.y, b.z, T(1), T(0.5) * dot(b, b)})));
  }

 private:
  /// The coefficients by blade (e12, e13, e23, e10, e20, e30, e1∞, e2∞, e3∞,
  /// e0∞) as the vectors of points(): β = (e23, −e13, e12), D, m, S.
  struct Parts {
    Vec3<T> beta, d, m;
    T s;
  };
  constexpr Parts parts() const {
    const Base& p = *this;
    return {{p[2], -p[1], p[0]}, {p[3], p[4], p[5]}, {p[6], p[7], p[8]}, p[9]};
  }
  constexpr const Base& base() const { return *this; }
};

/// P = a∧b. For points of weight 1 (what point() makes) the coefficients of
/// PointPair::points() are written from e = y − x about a: β = x×e, D = −e,
/// S = x·e + ½|e|², m = S x − ½|x|² e (the same multivector; each
/// coefficient to a few ε of its own size, where the term-by-term wedge
/// subtracts products of size |x|³). Other weights: the wedge.
template <class T>
constexpr PointPair<T> point_pair(const Point<T>& a, const Point<T>& b) {
  using B = typename Point<T>::Base;
  if (a.weight() == T(1) && b.weight() == T(1)) {
    const Vec3<T> x{a[0], a[1], a[2]};
    const Vec3<T> e = Vec3<T>{b[0], b[1], b[2]} - x;
    const Vec3<T> beta = cross(x, e);
    const T s = dot(x, e) + T(0.5) * dot(e, e);
    const Vec3<T> m = x * s - e * a[4];
    using P = typename PointPair<T>::Base;
    return PointPair<T>(P({beta.z, -beta.y, beta.x, -e.x, -e.y, -e.z, m.x, m.y, m.z, s}));
  }
  return PointPair<T>(static_cast<const B&>(a) ^ static_cast<const B&>(b));
}

using PointPaird = PointPair<double>;

}  // namespace horopter::cga
