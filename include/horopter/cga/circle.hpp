#pragma once
/// @file
/// Circle<T>: the OPNS circle C = a∧b∧c (Table 1, z* = a∧b∧c), a
/// trivector; the meet of two spheres or of a plane and a sphere is one.
///
/// Extractors: centre = C e∞ C (normalised; Table 1's s_z = (e∞·z)z is the
/// same idea for the IPNS form), ρ² = −C² / (e∞⌋C)² (negative for imaginary
/// circles), carrier plane C∧e∞ (OPNS) whose dual is the IPNS plane.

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

  [[nodiscard]] constexpr Vec3<T> centre() const {
    return Point<T>(((base() * einf<T>()) * base()).template project<blades::vector>()).euclidean();
  }
  /// ρ² = −C²/(e∞⌋C)² (< 0 for an imaginary circle).
  [[nodiscard]] constexpr T radius_squared() const {
    const auto c = einf<T>() | base();
    return -scalar_product(base(), base()) / scalar_product(c, c);
  }
  [[nodiscard]] T radius() const {
    const T r2 = radius_squared();
    return r2 >= T(0) ? std::sqrt(r2) : -std::sqrt(-r2);
  }
  [[nodiscard]] constexpr bool is_imaginary() const { return radius_squared() < T(0); }
  /// The plane of the circle (IPNS, unit normal; orientation follows C).
  [[nodiscard]] Plane<T> carrier_plane() const {
    return Plane<T>(dual(base() ^ einf<T>()).template project<blades::plane>()).normalized_plane();
  }
  [[nodiscard]] Vec3<T> normal() const { return carrier_plane().normal(); }
  /// The IPNS sphere with the same centre and radius.
  [[nodiscard]] Sphere<T> sphere() const { return sphere_r2(centre(), radius_squared()); }

 private:
  constexpr const Base& base() const { return *this; }
};

/// C = a∧b∧c. std::nullopt for collinear points (then it is a line).
template <class T>
std::optional<Circle<T>> circle_through(const Point<T>& a, const Point<T>& b, const Point<T>& c) {
  using B = typename Point<T>::Base;
  const Circle<T> z(((static_cast<const B&>(a) ^ static_cast<const B&>(b)) ^ static_cast<const B&>(c)));
  // collinear points: a∧b∧c is then a line, which contains e∞ (C∧e∞ = 0)
  const auto flat = static_cast<const typename Circle<T>::Base&>(z) ^ einf<T>();
  const T scale = std::fmax(max_abs(z), T(1));
  if (!(max_abs(flat) > T(64) * std::numeric_limits<T>::epsilon() * scale)) return std::nullopt;
  return z;
}

using Circled = Circle<double>;

}  // namespace horopter::cga
