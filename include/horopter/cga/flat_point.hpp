#pragma once
/// @file
/// FlatPoint<T>: the OPNS flat point F = x∧e∞ = x_E∧e∞ + w e0∧e∞ (what a
/// line meets a plane in). Coefficients [e1∞, e2∞, e3∞, e0∞].

#include "horopter/cga/point.hpp"

namespace horopter::cga {

template <class T = double>
class FlatPoint : public Mv<T, blades::flat_point> {
 public:
  using Base = Mv<T, blades::flat_point>;
  constexpr FlatPoint() = default;
  constexpr explicit FlatPoint(const Base& m) : Base(m) {}
  /// Weight (the e0∧e∞ coefficient); zero for a point at infinity (parallel line and plane).
  [[nodiscard]] constexpr T weight() const { return (*this)[3]; }
  [[nodiscard]] constexpr Vec3<T> euclidean() const {
    const T w = T(1) / weight();
    return {(*this)[0] * w, (*this)[1] * w, (*this)[2] * w};
  }
};

template <class T>
constexpr FlatPoint<T> flat_point(const Vec3<T>& x) {
  return FlatPoint<T>(typename FlatPoint<T>::Base({x.x, x.y, x.z, T(1)}));
}

using FlatPointd = FlatPoint<double>;

}  // namespace horopter::cga
