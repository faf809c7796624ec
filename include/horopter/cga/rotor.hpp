#pragma once
/// @file
/// Rotor<T>: R = exp(−½θB) = cos(θ/2) − sin(θ/2)B (the paper's Eq. 2), B a
/// unit Euclidean bivector. With B = e12 (axis e3) R turns e1 toward e2
/// (right hand about the axis). Coefficients [1, e12, e13, e23].
///
/// Relation to the unit quaternion q = (w, x, y, z) of the same rotation:
/// the axis a maps to the bivector a I₃ = a1 e23 − a2 e13 + a3 e12, so
///
///     R = w − z e12 + y e13 − x e23.
///
/// Invariant of rotors made here: R R̃ = 1.

#include <cmath>
#include <limits>
#include <numbers>

#include "horopter/cga/mv.hpp"
#include "horopter/cga/vec3.hpp"

namespace horopter::cga {

template <class T = double>
class Rotor : public Mv<T, blades::rotor> {
 public:
  using Base = Mv<T, blades::rotor>;
  constexpr Rotor() : Base(std::array<T, 4>{T(1), T(0), T(0), T(0)}) {}
  constexpr explicit Rotor(const Base& m) : Base(m) {}
  /// From quaternion components (w, x, y, z).
  static constexpr Rotor from_quaternion(T w, T x, T y, T z) { return Rotor(Base({w, -z, y, -x})); }

  [[nodiscard]] constexpr T scalar() const { return (*this)[0]; }
  /// Quaternion (w, x, y, z) of the same rotation.
  [[nodiscard]] constexpr std::array<T, 4> quaternion() const {
    return {(*this)[0], -(*this)[3], (*this)[2], -(*this)[1]};
  }
  /// Rotation matrix (x' = R x R̃ = M x).
  [[nodiscard]] constexpr Mat3<T> matrix() const {
    const auto [w, x, y, z] = quaternion();
    Mat3<T> m;
    m(0, 0) = 1 - 2 * (y * y + z * z); m(0, 1) = 2 * (x * y - w * z);     m(0, 2) = 2 * (x * z + w * y);
    m(1, 0) = 2 * (x * y + w * z);     m(1, 1) = 1 - 2 * (x * x + z * z); m(1, 2) = 2 * (y * z - w * x);
    m(2, 0) = 2 * (x * z - w * y);     m(2, 1) = 2 * (y * z + w * x);     m(2, 2) = 1 - 2 * (x * x + y * y);
    return m;
  }
  /// R x R̃ for a Euclidean vector (unit rotor).
  [[nodiscard]] constexpr Vec3<T> rotate(const Vec3<T>& p) const {
    const T w = (*this)[0];
    const Vec3<T> v{-(*this)[3], (*this)[2], -(*this)[1]};
    const Vec3<T> uv = cross(v, p) * T(2);
    return p + uv * w + cross(v, uv);
  }
  /// The same rotor with R R̃ = 1.
  [[nodiscard]] Rotor normalized() const {
    Rotor r = *this;
    r *= T(1) / norm(static_cast<const Base&>(*this));
    return r;
  }
  friend constexpr Rotor operator*(const Rotor& a, const Rotor& b) {
    return Rotor(static_cast<const Base&>(a) * static_cast<const Base&>(b));
  }
  [[nodiscard]] constexpr Rotor inverse() const { return Rotor(~static_cast<const Base&>(*this)); }
};

/// Rotation by `angle` (radians, right hand) about the unit `axis`.
template <class T>
Rotor<T> rotor(const Vec3<T>& axis, T angle) {
  const Vec3<T> a = normalized(axis);
  const T c = std::cos(angle / 2), s = std::sin(angle / 2);
  return Rotor<T>(typename Rotor<T>::Base({c, -s * a.z, s * a.y, -s * a.x}));
}

/// The rotor of the smallest rotation that turns direction u into
/// direction v (R u R̃ ∥ v); antiparallel vectors turn by π about an axis
/// perpendicular to u.
template <class T>
Rotor<T> rotor_between(const Vec3<T>& u, const Vec3<T>& v) {
  const Vec3<T> a = normalized(u), b = normalized(v);
  const T c = dot(a, b);
  if (c < T(-1) + T(1e3) * std::numeric_limits<T>::epsilon()) {
    const Vec3<T> other = std::fabs(a.x) < T(0.9) ? Vec3<T>{1, 0, 0} : Vec3<T>{0, 1, 0};
    return rotor(cross(a, other), std::numbers::pi_v<T>);
  }
  // R ∝ 1 + b a = (1 + a·b) − (a∧b)
  const Vec3<T> n = cross(a, b);  // a∧b = n I₃
  return Rotor<T>(typename Rotor<T>::Base({T(1) + c, -n.z, n.y, -n.x})).normalized();
}

using Rotord = Rotor<double>;
using Rotorf = Rotor<float>;

}  // namespace horopter::cga
