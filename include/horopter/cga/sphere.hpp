#pragma once
/// @file
/// Sphere<T>: the IPNS sphere s = c + ½(c² − ρ²)e∞ + e0 (Table 1), a point X
/// lies on it when X·s = 0. Imaginary spheres (ρ² < 0) are representable:
/// radius_squared() < 0 and radius() is then negative (−√|ρ²|).
/// Invariant of spheres made here: weight (e0 coefficient) 1.

#include <cmath>
#include <limits>
#include <optional>

#include "horopter/cga/point.hpp"

namespace horopter::cga {

template <class T = double>
class Sphere : public Mv<T, blades::vector> {
 public:
  using Base = Mv<T, blades::vector>;
  constexpr Sphere() = default;
  constexpr explicit Sphere(const Base& m) : Base(m) {}

  [[nodiscard]] constexpr T weight() const { return this->template get<blades::e0>(); }
  [[nodiscard]] constexpr Vec3<T> centre() const {
    const T w = T(1) / weight();
    return {(*this)[0] * w, (*this)[1] * w, (*this)[2] * w};
  }
  /// ρ² = s²/w² (negative for an imaginary sphere).
  [[nodiscard]] constexpr T radius_squared() const {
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
    Sphere s = *this;
    s *= T(1) / weight();
    return s;
  }
  /// X·s/w: zero on the sphere, −½(|x−c|² − ρ²) for a normalised point.
  [[nodiscard]] constexpr T signed_power(const Point<T>& x) const {
    return scalar_product(static_cast<const typename Point<T>::Base&>(x), static_cast<const Base&>(*this)) /
           (weight() * x.weight());
  }
};

/// s = c + ½(c² − ρ²)e∞ + e0. A negative `radius_squared` argument of
/// sphere_r2 gives an imaginary sphere.
template <class T>
constexpr Sphere<T> sphere(const Vec3<T>& c, T radius) {
  return Sphere<T>(typename Sphere<T>::Base({c.x, c.y, c.z, T(1), T(0.5) * (dot(c, c) - radius * radius)}));
}
template <class T>
constexpr Sphere<T> sphere_r2(const Vec3<T>& c, T radius_squared) {
  return Sphere<T>(typename Sphere<T>::Base({c.x, c.y, c.z, T(1), T(0.5) * (dot(c, c) - radius_squared)}));
}

/// The sphere through four points: s = dual(a∧b∧c∧d) (Table 1, OPNS
/// s* = a∧b∧c∧d), normalised. std::nullopt when the points are coplanar
/// (the wedge is then a plane, or zero).
template <class T>
std::optional<Sphere<T>> sphere_through(const Point<T>& a, const Point<T>& b, const Point<T>& c,
                                        const Point<T>& d) {
  using B = typename Point<T>::Base;
  const auto opns = ((static_cast<const B&>(a) ^ static_cast<const B&>(b)) ^ static_cast<const B&>(c)) ^
                    static_cast<const B&>(d);
  const Sphere<T> s(dual(opns).template project<blades::vector>());
  const T w = s.weight();
  if (!(std::fabs(w) > T(64) * std::numeric_limits<T>::epsilon() * max_abs(s))) return std::nullopt;
  return s.normalized();
}

using Sphered = Sphere<double>;
using Spheref = Sphere<float>;

}  // namespace horopter::cga
