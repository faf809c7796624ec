#pragma once
/// @file
/// Translator<T>: T = exp(−½ t e∞) = 1 − ½ t e∞ moves points by +t
/// (the paper's Eq. 2 writes 1 + ½ e t, the same element since
/// t e∞ = −e∞ t). Coefficients [1, e1∞, e2∞, e3∞] = [1, −½t].

#include "horopter/cga/mv.hpp"
#include "horopter/cga/vec3.hpp"

namespace horopter::cga {

template <class T = double>
class Translator : public Mv<T, blades::translator> {
 public:
  using Base = Mv<T, blades::translator>;
  constexpr Translator() : Base(std::array<T, 4>{T(1), T(0), T(0), T(0)}) {}
  constexpr explicit Translator(const Base& m) : Base(m) {}
  constexpr explicit Translator(const Vec3<T>& t) : Base(std::array<T, 4>{T(1), -t.x / 2, -t.y / 2, -t.z / 2}) {}
  /// The translation t (for a translator with scalar part 1).
  [[nodiscard]] constexpr Vec3<T> translation() const {
    const T s = T(-2) / (*this)[0];
    return {(*this)[1] * s, (*this)[2] * s, (*this)[3] * s};
  }
  [[nodiscard]] constexpr Translator inverse() const { return Translator(~static_cast<const Base&>(*this)); }
};

template <class T>
constexpr Translator<T> translator(const Vec3<T>& t) { return Translator<T>(t); }

using Translatord = Translator<double>;

}  // namespace horopter::cga
