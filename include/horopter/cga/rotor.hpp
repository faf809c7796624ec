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

#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>

#include "horopter/cga/mv.hpp"
#include "horopter/cga/vec3.hpp"
#include "horopter/error.hpp"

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
  /// |R R̃ − 1| (NaN if a coefficient is NaN).
  [[nodiscard]] constexpr T unit_error() const {
    return detail::nan_max_abs(T(0), norm2(static_cast<const Base&>(*this)) - T(1));
  }
  /// Rotation matrix (x' = R x R̃ = M x), unit rotor (asserted in debug builds).
  [[nodiscard]] constexpr Mat3<T> matrix() const {
    assert(unit_error() <= T(std::is_same_v<T, float> ? 3.5e-4 : 1.5e-8) && "Rotor::matrix: not a unit rotor");
    const auto [w, x, y, z] = quaternion();
    Mat3<T> m;
    m(0, 0) = 1 - 2 * (y * y + z * z); m(0, 1) = 2 * (x * y - w * z);     m(0, 2) = 2 * (x * z + w * y);
    m(1, 0) = 2 * (x * y + w * z);     m(1, 1) = 1 - 2 * (x * x + z * z); m(1, 2) = 2 * (y * z - w * x);
    m(2, 0) = 2 * (x * z - w * y);     m(2, 1) = 2 * (y * z + w * x);     m(2, 2) = 1 - 2 * (x * x + y * y);
    return m;
  }
  /// R x R̃ for a Euclidean vector (unit rotor).
  [[nodiscard]] constexpr Vec3<T> rotate(const Vec3<T>& p) const {
    assert(unit_error() <= T(std::is_same_v<T, float> ? 3.5e-4 : 1.5e-8) && "Rotor::rotate: not a unit rotor");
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

namespace detail {
/// "(x, y, z)" with 17 significant digits, for error messages (+ 0: no "-0").
template <class T>
std::string vec_text(const Vec3<T>& v) {
  std::ostringstream os;
  os.precision(17);
  os << "(" << v.x + T(0) << ", " << v.y + T(0) << ", " << v.z + T(0) << ")";
  return os.str();
}
/// The unit vector along v, or InvalidArgument naming `what` when v is zero
/// or not finite (it then describes no direction).
template <class T>
Vec3<T> unit_direction(const Vec3<T>& v, const char* what) {
  const T n = norm(v);
  if (!(n > T(0)) || !std::isfinite(n)) throw InvalidArgument(std::string(what) + ": not a direction", {}, vec_text(v));
  return v / n;
}
}  // namespace detail

/// Rotation by `angle` (radians, right hand) about `axis` (normalised here).
/// @throws horopter::InvalidArgument for a zero or non-finite axis or a non-finite angle.
template <class T>
Rotor<T> rotor(const Vec3<T>& axis, T angle) {
  const Vec3<T> a = detail::unit_direction(axis, "rotor: axis");
  if (!std::isfinite(angle)) throw InvalidArgument("rotor: angle is not finite", {}, std::to_string(angle));
  const T c = std::cos(angle / 2), s = std::sin(angle / 2);
  return Rotor<T>(typename Rotor<T>::Base({c, -s * a.z, s * a.y, -s * a.x}));
}

/// The rotor of the smallest rotation that turns direction u into
/// direction v (R u R̃ ∥ v); antiparallel vectors turn by π about an axis
/// perpendicular to u.
/// @throws horopter::InvalidArgument when u or v is zero or not finite.
template <class T>
Rotor<T> rotor_between(const Vec3<T>& u, const Vec3<T>& v) {
  const Vec3<T> a = detail::unit_direction(u, "rotor_between: u"), b = detail::unit_direction(v, "rotor_between: v");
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
