#pragma once
/// @file
/// Motor<T>: a rigid motion M = T R (DESIGN.md), 8 coefficients in the null
/// basis [1, e12, e13, e23, e1∞, e2∞, e3∞, e123∞].
///
/// Motor split (the paper's Eqs. 9–12 in our signs): M = R + e∞R′ with the
/// rotor R = [1, e12, e13, e23] part and the odd "dual rotor"
/// R′ = ½ t R = r1 e1 + r2 e2 + r3 e3 + r123 e123. Since e∞ e_i = −e_i∧e∞,
/// the stored e_i∞ / e123∞ coefficients are −r_i / −r123.
///
///   M M̃ = 1  ⇔  R R̃ = 1 (Eq. 11) and R R̃′ − R′ R̃ = 0 (Eq. 12 in our signs;
///   the paper's "+" form equals t, not 0, because in its motor algebra the
///   dual unit commutes with R′). R R̃′ − R′ R̃ = −2⟨R′R̃⟩₃, and t = 2⟨R′R̃⟩₁.
///
/// Lie algebra: a twist ξ = (ρ, ω) ∈ ℝ⁶ (translation part first, as in
/// Sophus and manif) stands for the bivector Λ = −½(ω I₃ + ρ∧e∞), and
/// exp(ξ) = exp(Λ) = T_{V(ω)ρ} R_ω with V the SO(3) left Jacobian, i.e. the
/// SE(3) exponential. Jacobians follow manif's right convention:
/// M ⊕ δ = M exp(δ), J_out_in = ∂(out ⊖ out₀)/∂δ_in.
///
/// Invariant of motors made here: M M̃ = 1 (orthogonalize() restores it).

#include <cassert>
#include <cstring>
#include <type_traits>
#include <cmath>
#include <limits>
#include <numbers>

#include "horopter/cga/mv.hpp"
#include "horopter/cga/point.hpp"
#include "horopter/cga/rotor.hpp"
#include "horopter/cga/translator.hpp"
#include "horopter/cga/vec3.hpp"

namespace horopter::cga {

/// Twist ξ = (ρ, ω): translation-like part ρ, rotation vector ω.
template <class T = double>
struct Twist {
  Vec3<T> rho{};
  Vec3<T> omega{};
  constexpr T operator[](int i) const { return i < 3 ? rho[i] : omega[i - 3]; }
  constexpr T& operator[](int i) { return i < 3 ? rho[i] : omega[i - 3]; }
  friend constexpr Twist operator*(Twist a, T s) { return {a.rho * s, a.omega * s}; }
  friend constexpr Twist operator+(const Twist& a, const Twist& b) { return {a.rho + b.rho, a.omega + b.omega}; }
  friend constexpr Twist operator-(const Twist& a, const Twist& b) { return {a.rho - b.rho, a.omega - b.omega}; }
};

template <class T>
using Mat6 = Mat<T, 6, 6>;

template <class T = double>
class Motor : public Mv<T, blades::motor> {
 public:
  using Base = Mv<T, blades::motor>;
  constexpr Motor() : Base(std::array<T, 8>{T(1), T(0), T(0), T(0), T(0), T(0), T(0), T(0)}) {}
  constexpr explicit Motor(const Base& m) : Base(m) {}
  /// M = T_t R.
  constexpr Motor(const Rotor<T>& r, const Vec3<T>& t)
      : Base(static_cast<const typename Translator<T>::Base&>(Translator<T>(t)) *
             static_cast<const typename Rotor<T>::Base&>(r)) {}
  constexpr explicit Motor(const Rotor<T>& r) : Motor(r, Vec3<T>{}) {}
  constexpr explicit Motor(const Translator<T>& t) : Base(static_cast<const typename Translator<T>::Base&>(t)) {}

  /// From the rotor R and dual rotor R′ = (r1, r2, r3, r123) of M = R + e∞R′.
  static constexpr Motor from_split(const Rotor<T>& r, const std::array<T, 4>& rp) {
    return Motor(Base({r[0], r[1], r[2], r[3], -rp[0], -rp[1], -rp[2], -rp[3]}));
  }
  /// From a rotation matrix (orthonormal) and a translation: x ↦ Rx + t.
  static Motor from_matrix(const Mat3<T>& m, const Vec3<T>& t);

  /// The rotor part R.
  [[nodiscard]] constexpr Rotor<T> rotor() const {
    return Rotor<T>(typename Rotor<T>::Base({(*this)[0], (*this)[1], (*this)[2], (*this)[3]}));
  }
  /// The dual rotor R′ = (r1, r2, r3, r123).
  [[nodiscard]] constexpr std::array<T, 4> dual_rotor() const {
    return {-(*this)[4], -(*this)[5], -(*this)[6], -(*this)[7]};
  }
  /// t = 2⟨R′R̃⟩₁ / (R R̃) (exact for unit motors).
  [[nodiscard]] constexpr Vec3<T> translation() const {
    const T s = (*this)[0], b12 = (*this)[1], b13 = (*this)[2], b23 = (*this)[3];
    const T r1 = -(*this)[4], r2 = -(*this)[5], r3 = -(*this)[6], q = -(*this)[7];
    const T k = T(2) / (s * s + b12 * b12 + b13 * b13 + b23 * b23);
    return {k * (r1 * s + r2 * b12 + r3 * b13 + q * b23), k * (r2 * s - r1 * b12 + r3 * b23 - q * b13),
            k * (r3 * s - r1 * b13 - r2 * b23 + q * b12)};
  }
  /// ⟨R′R̃⟩₃ as the e123 coefficient: zero for a motor (Eq. 12).
  [[nodiscard]] constexpr T trivector_defect() const {
    const T s = (*this)[0], b12 = (*this)[1], b13 = (*this)[2], b23 = (*this)[3];
    const T r1 = -(*this)[4], r2 = -(*this)[5], r3 = -(*this)[6], q = -(*this)[7];
    return q * s - r1 * b23 + r2 * b13 - r3 * b12;
  }
  [[nodiscard]] constexpr Mat3<T> rotation_matrix() const { return rotor().matrix(); }

  /// t = 2⟨R′R̃⟩₁ for a unit motor (no division; translation() divides by R R̃).
  [[nodiscard]] constexpr Vec3<T> translation_unit() const {
    const T s = (*this)[0], b12 = (*this)[1], b13 = (*this)[2], b23 = (*this)[3];
    // stored dual coefficients are −R′: t = −2 (…) with r_i = −c_i folded in
    const T c1 = (*this)[4], c2 = (*this)[5], c3 = (*this)[6], c4 = (*this)[7];
    return {T(-2) * (c1 * s + c2 * b12 + c3 * b13 + c4 * b23), T(-2) * (c2 * s - c1 * b12 + c3 * b23 - c4 * b13),
            T(-2) * (c3 * s - c1 * b13 - c2 * b23 + c4 * b12)};
  }
  /// M x M̃ for a Euclidean point x: the dedicated formula through the
  /// rotation it encodes, x' = R x R̃ + t (unit motor), with R x R̃ in the
  /// two-cross-product form x + 2w(v×x) + 2v×(v×x) of the quaternion
  /// (w, v) = (s, −b23, b13, −b12) and t = 2⟨R′R̃⟩₁.
  [[nodiscard]] constexpr Vec3<T> transform(const Vec3<T>& p) const {
    const T w = (*this)[0];
    const Vec3<T> v{-(*this)[3], (*this)[2], -(*this)[1]};
    const Vec3<T> uv = cross(v, p) * T(2);
    return p + uv * w + cross(v, uv) + translation_unit();
  }
  /// M X M̃ for a normalised conformal point, as a normalised point.
  [[nodiscard]] constexpr Point<T> transform(const Point<T>& x) const {
    const Vec3<T> y = transform(Vec3<T>{x[0], x[1], x[2]});
    return Point<T>(y);
  }

  friend constexpr Motor operator*(const Motor& a, const Motor& b) {
    return Motor(static_cast<const Base&>(a) * static_cast<const Base&>(b));
  }
  /// M⁻¹ = M̃ (unit motor).
  [[nodiscard]] constexpr Motor inverse() const { return Motor(~static_cast<const Base&>(*this)); }
  /// max |M M̃ − 1| over the coefficients.
  [[nodiscard]] T unit_error() const {
    const auto mm = static_cast<const Base&>(*this) * ~static_cast<const Base&>(*this);
    T e = std::fabs(mm.template get<0>() - T(1));
    for (int i = 1; i < decltype(mm)::size; ++i) e = std::fmax(e, std::fabs(mm[i]));
    return e;
  }
};

using Motord = Motor<double>;
using Motorf = Motor<float>;

// ---------------------------------------------------------------------------
// Orthogonalisation (Eqs. 10–12, DESIGN.md)

/// Makes a perturbed motor a motor again: R ← R/‖R‖, R′ ← R′/‖R‖, then
/// R′ ← R′ − ⟨R′R̃⟩₃ R (removes the Eq. 12 defect); afterwards M M̃ = 1 up to
/// rounding and t = 2⟨R′R̃⟩₁. A unit motor is returned unchanged (up to
/// rounding). J_out_in (optional) is the 8×8 Jacobian with respect to the
/// stored coefficients [1, e12, e13, e23, e1∞, e2∞, e3∞, e123∞].
template <class T>
Motor<T> orthogonalize(const Motor<T>& m, Mat<T, 8, 8>* J_out_in = nullptr) {
  // split, with R′ = −(stored dual coefficients)
  std::array<T, 4> r{m[0], m[1], m[2], m[3]};
  std::array<T, 4> rp{-m[4], -m[5], -m[6], -m[7]};
  const T n2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3];
  const T n = std::sqrt(n2), inv = T(1) / n;
  std::array<T, 4> rn{}, ra{};
  for (int i = 0; i < 4; ++i) {
    rn[i] = r[i] * inv;
    ra[i] = rp[i] * inv;
  }
  // α = ⟨R′R̃⟩₃ (e123 coefficient) = q s − r1 b23 + r2 b13 − r3 b12, R = [s, b12, b13, b23], R′ = [r1, r2, r3, q]
  auto alpha_of = [](const std::array<T, 4>& R, const std::array<T, 4>& P) {
    return P[3] * R[0] - P[0] * R[3] + P[1] * R[2] - P[2] * R[1];
  };
  // C R = e123 R = −b23 e1 + b13 e2 − b12 e3 + s e123
  auto c_of = [](const std::array<T, 4>& R) { return std::array<T, 4>{-R[3], R[2], -R[1], R[0]}; };
  const T alpha = alpha_of(rn, ra);
  const std::array<T, 4> cr = c_of(rn);
  std::array<T, 4> rpn{};
  for (int i = 0; i < 4; ++i) rpn[i] = ra[i] - alpha * cr[i];

  if (J_out_in != nullptr) {
    // Matrices over (R, R′) with R′ in the sign of the split; converted to stored signs at the end.
    Mat<T, 4, 4> dRn_dR, dRa_dR, dRa_dRp;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        dRn_dR(i, j) = ((i == j ? T(1) : T(0)) - rn[i] * rn[j]) * inv;
        dRa_dR(i, j) = -ra[i] * rn[j] * inv;
        dRa_dRp(i, j) = (i == j ? inv : T(0));
      }
    // dα = ∂α/∂P · dRa + ∂α/∂R · dRn ; ∂α/∂P = [−b23, b13, −b12, s] = C R, ∂α/∂R = [q, −r3, r2, −r1]
    const std::array<T, 4> da_dP = cr;
    const std::array<T, 4> da_dRn{ra[3], -ra[2], ra[1], -ra[0]};
    // d(C R)/dR: C is linear: rows of c_of
    Mat<T, 4, 4> C;
    C(0, 3) = -1; C(1, 2) = 1; C(2, 1) = -1; C(3, 0) = 1;
    Mat<T, 8, 8> J;
    for (int col = 0; col < 8; ++col) {
      // column of d(rn), d(ra) for input col (R for col < 4, R′ for col >= 4)
      std::array<T, 4> drn{}, dra{};
      for (int i = 0; i < 4; ++i) {
        drn[i] = col < 4 ? dRn_dR(i, col) : T(0);
        dra[i] = col < 4 ? dRa_dR(i, col) : dRa_dRp(i, col - 4);
      }
      T dalpha = 0;
      for (int i = 0; i < 4; ++i) dalpha += da_dP[i] * dra[i] + da_dRn[i] * drn[i];
      for (int i = 0; i < 4; ++i) {
        T dcr = 0;
        for (int k = 0; k < 4; ++k) dcr += C(i, k) * drn[k];
        J(i, col) = drn[i];
        J(4 + i, col) = dra[i] - dalpha * cr[i] - alpha * dcr;
      }
    }
    // stored coefficient of the dual part = −R′: flip the signs of rows 4..7 and columns 4..7
    for (int i = 0; i < 8; ++i)
      for (int j = 0; j < 8; ++j)
        if ((i >= 4) != (j >= 4)) J(i, j) = -J(i, j);
    *J_out_in = J;
  }
  return Motor<T>::from_split(Rotor<T>(typename Rotor<T>::Base(rn)), rpn);
}

// ---------------------------------------------------------------------------
// SO(3) helpers (closed forms with series near 0)

namespace detail {

/// Coefficients of V(ω) = I + a ω^ + b ω^², a = (1−cosθ)/θ², b = (θ−sinθ)/θ³.
template <class T>
constexpr void so3_v_coeffs(T theta, T& a, T& b) {
  const T t2 = theta * theta;
  if (theta < T(1e-4)) {
    a = T(0.5) - t2 / T(24) + t2 * t2 / T(720);
    b = T(1) / T(6) - t2 / T(120) + t2 * t2 / T(5040);
  } else {
    a = (T(1) - std::cos(theta)) / t2;
    b = (theta - std::sin(theta)) / (t2 * theta);
  }
}

template <class T>
Mat3<T> so3_left_jacobian(const Vec3<T>& w) {
  T a, b;
  so3_v_coeffs(norm(w), a, b);
  const Mat3<T> W = hat(w);
  return Mat3<T>::identity() + W * a + (W * W) * b;
}

template <class T>
Mat3<T> so3_left_jacobian_inverse(const Vec3<T>& w) {
  const T theta = norm(w);
  T c;
  if (theta < T(1e-4)) {
    const T t2 = theta * theta;
    c = T(1) / T(12) + t2 / T(720) + t2 * t2 / T(30240);
  } else {
    c = (T(1) - theta * std::sin(theta) / (T(2) * (T(1) - std::cos(theta)))) / (theta * theta);
  }
  const Mat3<T> W = hat(w);
  return Mat3<T>::identity() - W * T(0.5) + (W * W) * c;
}

/// Barfoot's Q(ρ, ω) block of the SE(3) left Jacobian.
template <class T>
Mat3<T> se3_q(const Vec3<T>& rho, const Vec3<T>& w) {
  const T theta = norm(w);
  const T t2 = theta * theta;
  T c1, c2, c3;
  if (theta < T(1e-3)) {
    c1 = T(1) / T(6) - t2 / T(120) + t2 * t2 / T(5040);
    c2 = T(1) / T(24) - t2 / T(720) + t2 * t2 / T(40320);
    c3 = T(1) / T(120) - t2 / T(2520) + t2 * t2 / T(120960);
  } else {
    const T s = std::sin(theta), c = std::cos(theta);
    c1 = (theta - s) / (t2 * theta);
    c2 = (t2 + T(2) * c - T(2)) / (T(2) * t2 * t2);
    c3 = (T(2) * theta - T(3) * s + theta * c) / (T(2) * t2 * t2 * theta);
  }
  const Mat3<T> W = hat(w), P = hat(rho);
  const Mat3<T> WP = W * P, PW = P * W, WPW = WP * W;
  return P * T(0.5) + (WP + PW + WPW) * c1 + (W * WP + PW * W - WPW * T(3)) * c2 + (WPW * W + W * WPW) * c3;
}

}  // namespace detail

/// SE(3) left Jacobian Jl(ξ) in (ρ, ω) order: [[Jl(ω), Q(ρ,ω)], [0, Jl(ω)]].
template <class T>
Mat6<T> left_jacobian(const Twist<T>& xi) {
  Mat6<T> J;
  const Mat3<T> Jw = detail::so3_left_jacobian(xi.omega);
  J.set_block(0, 0, Jw);
  J.set_block(3, 3, Jw);
  J.set_block(0, 3, detail::se3_q(xi.rho, xi.omega));
  return J;
}
/// SE(3) right Jacobian Jr(ξ) = Jl(−ξ).
template <class T>
Mat6<T> right_jacobian(const Twist<T>& xi) { return left_jacobian(Twist<T>{-xi.rho, -xi.omega}); }
/// Jl(ξ)⁻¹ = [[Jl⁻¹, −Jl⁻¹ Q Jl⁻¹], [0, Jl⁻¹]].
template <class T>
Mat6<T> left_jacobian_inverse(const Twist<T>& xi) {
  Mat6<T> J;
  const Mat3<T> Ji = detail::so3_left_jacobian_inverse(xi.omega);
  J.set_block(0, 0, Ji);
  J.set_block(3, 3, Ji);
  J.set_block(0, 3, -(Ji * detail::se3_q(xi.rho, xi.omega) * Ji));
  return J;
}
template <class T>
Mat6<T> right_jacobian_inverse(const Twist<T>& xi) { return left_jacobian_inverse(Twist<T>{-xi.rho, -xi.omega}); }

// ---------------------------------------------------------------------------
// exp / log

/// exp(ξ) = T_{V(ω)ρ} R_ω (closed form). J_M_xi: the right Jacobian Jr(ξ).
template <class T>
Motor<T> exp(const Twist<T>& xi, Mat6<T>* J_M_xi = nullptr) {
  const T theta = norm(xi.omega);
  T a, b;
  detail::so3_v_coeffs(theta, a, b);
  const Mat3<T> W = hat(xi.omega);
  const Vec3<T> t = xi.rho + (W * xi.rho) * a + (W * (W * xi.rho)) * b;
  // R = cos(θ/2) − sin(θ/2) â I₃ ; sin(θ/2)/θ with a series near 0
  const T half = theta / 2;
  const T c = std::cos(half);
  const T sinc = theta < T(1e-4) ? T(0.5) - theta * theta / T(48) : std::sin(half) / theta;
  const Vec3<T> v = xi.omega * sinc;  // quaternion vector part
  const Rotor<T> r = Rotor<T>::from_quaternion(c, v.x, v.y, v.z);
  if (J_M_xi != nullptr) *J_M_xi = right_jacobian(xi);
  return Motor<T>(r, t);
}

/// exp of a rotation vector: the rotor R_ω = exp(−½ ω I₃).
template <class T>
Rotor<T> exp_rotor(const Vec3<T>& omega) { return exp(Twist<T>{{}, omega}).rotor(); }

/// log of a rotor as a rotation vector ω with |ω| = θ ∈ [0, 2π] (θ up to
/// 2π, so that exp(log(R)) = R also for rotors near −1). For R = −1 exactly
/// the axis is e3 (any axis would do).
template <class T>
Vec3<T> log(const Rotor<T>& r) {
  const T s = r[0];
  const Vec3<T> v{-r[3], r[2], -r[1]};  // sin(θ/2) â
  const T vn = norm(v);
  const T half = std::atan2(vn, s);  // ∈ [0, π]
  // atan2 keeps θ accurate near 0, π and 2π; only vn == 0 needs a choice of axis
  if (vn == T(0)) return s >= T(0) ? Vec3<T>{} : Vec3<T>{0, 0, T(2) * std::numbers::pi_v<T>};
  return v * (T(2) * half / vn);
}

/// log(M) = ξ with exp(ξ) = M, θ ∈ [0, 2π] (DESIGN.md edge cases: a pure
/// translator gives ω = 0 and ρ = t without NaN; a rotor near −1 works; at
/// R = −1 exactly the axis is taken along t). J_xi_M: Jr(ξ)⁻¹.
template <class T>
Twist<T> log(const Motor<T>& m, Mat6<T>* J_xi_M = nullptr) {
  const Rotor<T> r = m.rotor();
  const Vec3<T> t = m.translation();
  Vec3<T> omega = log(r);
  const Vec3<T> v{-r[3], r[2], -r[1]};
  Vec3<T> rho;
  if (norm(v) == T(0) && r[0] < 0) {
    // R = −1: θ = 2π about an axis along t (e3 if t = 0). V(ω) = I along the axis, so ρ = t;
    // V⁻¹ itself is singular across the axis at θ = 2π.
    if (norm(t) > T(0)) omega = normalized(t) * (T(2) * std::numbers::pi_v<T>);
    rho = t;
  } else {
    rho = detail::so3_left_jacobian_inverse(omega) * t;
  }
  Twist<T> xi{rho, omega};
  if (J_xi_M != nullptr) *J_xi_M = right_jacobian_inverse(xi);
  return xi;
}

/// The bivector Λ = −½(ω I₃ + ρ∧e∞) of a twist, and back: exp(Λ) == exp(ξ).
template <class T>
constexpr Mv<T, blades::bivector & blades::motor> bivector(const Twist<T>& xi) {
  // ω I₃ = ω1 e23 − ω2 e13 + ω3 e12
  return Mv<T, blades::bivector & blades::motor>({-xi.omega.z / 2, xi.omega.y / 2, -xi.omega.x / 2,
                                                  -xi.rho.x / 2, -xi.rho.y / 2, -xi.rho.z / 2});
}
template <class T, BladeSet S>
  requires((S & ~(blades::bivector & blades::motor)) == 0)
constexpr Twist<T> twist(const Mv<T, S>& lambda) {
  const Mv<T, blades::bivector & blades::motor> l(lambda);
  return Twist<T>{{-2 * l[3], -2 * l[4], -2 * l[5]}, {-2 * l[2], 2 * l[1], -2 * l[0]}};
}
/// exp of a bivector of the motor algebra (rotor, translator or screw generator): a motor.
template <class T, BladeSet S>
  requires((S & ~(blades::bivector & blades::motor)) == 0)
Motor<T> exp(const Mv<T, S>& lambda) { return exp(twist(lambda)); }

// ---------------------------------------------------------------------------
// Group operations with Jacobians (manif right convention)

/// Adjoint Ad(M) in (ρ, ω) order: [[R, t^ R], [0, R]]; Ad(M) ξ = log(M exp(ξ) M⁻¹).
template <class T>
Mat6<T> adjoint(const Motor<T>& m) {
  const Mat3<T> R = m.rotation_matrix();
  Mat6<T> A;
  A.set_block(0, 0, R);
  A.set_block(3, 3, R);
  A.set_block(0, 3, hat(m.translation()) * R);
  return A;
}

/// C = A B. J_C_A = Ad(B)⁻¹ = Ad(B⁻¹), J_C_B = I.
template <class T>
Motor<T> compose(const Motor<T>& a, const Motor<T>& b, Mat6<T>* J_C_A = nullptr, Mat6<T>* J_C_B = nullptr) {
  if (J_C_A != nullptr) *J_C_A = adjoint(b.inverse());
  if (J_C_B != nullptr) *J_C_B = Mat6<T>::identity();
  return a * b;
}

/// M⁻¹, J = −Ad(M).
template <class T>
Motor<T> inverse(const Motor<T>& m, Mat6<T>* J_inv_M = nullptr) {
  if (J_inv_M != nullptr) *J_inv_M = -adjoint(m);
  return m.inverse();
}

/// M ⊕ δ = M exp(δ) and M1 ⊖ M2 = log(M2⁻¹ M1).
template <class T>
Motor<T> rplus(const Motor<T>& m, const Twist<T>& d) { return m * exp(d); }
template <class T>
Twist<T> rminus(const Motor<T>& m1, const Motor<T>& m2) { return log(m2.inverse() * m1); }

/// y = M x M̃ for a Euclidean point. J_y_x = R (3×3), J_y_M = R [I | −x^]
/// (3×6, right perturbation M exp(δ)).
template <class T>
Vec3<T> transform(const Motor<T>& m, const Vec3<T>& x, Mat3<T>* J_y_x = nullptr, Mat<T, 3, 6>* J_y_M = nullptr) {
  if (J_y_x != nullptr || J_y_M != nullptr) {
    const Mat3<T> R = m.rotation_matrix();
    if (J_y_x != nullptr) *J_y_x = R;
    if (J_y_M != nullptr) {
      J_y_M->set_block(0, 0, R);
      J_y_M->set_block(0, 3, -(R * hat(x)));
    }
  }
  return m.transform(x);
}

/// Interpolation through log/exp: M(α) = M0 exp(α log(M0⁻¹ M1)), along the
/// shorter way (M0⁻¹M1 and −M0⁻¹M1 are the same motion).
template <class T>
Motor<T> interpolate(const Motor<T>& m0, const Motor<T>& m1, T alpha) {
  Motor<T> d = m0.inverse() * m1;
  if (d[0] < 0) d = Motor<T>(-static_cast<const typename Motor<T>::Base&>(d));
  return m0 * exp(log(d) * alpha);
}

template <class T>
Motor<T> Motor<T>::from_matrix(const Mat3<T>& m, const Vec3<T>& t) {
  // Shepperd's method for the quaternion of a rotation matrix
  const T tr = m(0, 0) + m(1, 1) + m(2, 2);
  T w, x, y, z;
  if (tr > m(0, 0) && tr > m(1, 1) && tr > m(2, 2)) {
    const T s = std::sqrt(T(1) + tr) * T(2);
    w = s / 4; x = (m(2, 1) - m(1, 2)) / s; y = (m(0, 2) - m(2, 0)) / s; z = (m(1, 0) - m(0, 1)) / s;
  } else if (m(0, 0) > m(1, 1) && m(0, 0) > m(2, 2)) {
    const T s = std::sqrt(T(1) + m(0, 0) - m(1, 1) - m(2, 2)) * T(2);
    w = (m(2, 1) - m(1, 2)) / s; x = s / 4; y = (m(0, 1) + m(1, 0)) / s; z = (m(0, 2) + m(2, 0)) / s;
  } else if (m(1, 1) > m(2, 2)) {
    const T s = std::sqrt(T(1) + m(1, 1) - m(0, 0) - m(2, 2)) * T(2);
    w = (m(0, 2) - m(2, 0)) / s; x = (m(0, 1) + m(1, 0)) / s; y = s / 4; z = (m(1, 2) + m(2, 1)) / s;
  } else {
    const T s = std::sqrt(T(1) + m(2, 2) - m(0, 0) - m(1, 1)) * T(2);
    w = (m(1, 0) - m(0, 1)) / s; x = (m(0, 2) + m(2, 0)) / s; y = (m(1, 2) + m(2, 1)) / s; z = s / 4;
  }
  return Motor(Rotor<T>::from_quaternion(w, x, y, z).normalized(), t);
}

/// A motor converted once for applying to many points: x' = R x + t, with
/// the conformal e∞ coefficient ½|x'|² (DESIGN.md: the batch form that
/// matches a 3×4 matrix).
template <class T = double>
struct MotorMatrix {
  Mat3<T> r;
  Vec3<T> t;
  explicit MotorMatrix(const Motor<T>& m) : r(m.rotation_matrix()), t(m.translation_unit()) {}
  [[nodiscard]] constexpr Vec3<T> operator()(const Vec3<T>& x) const { return r * x + t; }
  [[nodiscard]] constexpr Point<T> operator()(const Point<T>& x) const {
    return Point<T>(r * Vec3<T>{x[0], x[1], x[2]} + t);
  }
};

namespace detail {
#if defined(__GNUC__)
/// 4 doubles in one register (GCC/Clang vector extension; portable code below).
typedef double v4d __attribute__((vector_size(32)));
#endif
}  // namespace detail

/// Applies one motor to n normalised points: out[i] = M in[i] M̃ (the batch
/// form: the motor is converted to a 3×4 matrix once). The e∞ coefficient
/// uses that a rigid motion keeps lengths: ½|Rx + t|² = ½|x|² + x·(Rᵀt) +
/// ½|t|², with ½|x|² the input's own e∞ coefficient (points have weight 1).
/// So the output coefficients (e1, e2, e3, e∞) are one affine map of the
/// input's (x, y, z, e∞), e0 = 1: for double with GCC/Clang each point is
/// four broadcast multiply-adds on one 4-wide register, as many as Eigen's
/// Isometry3d × Vector3d.
template <class T>
void transform_points(const Motor<T>& m, const Point<T>* in, Point<T>* out, std::size_t n) {
  const MotorMatrix<T> mm(m);
#if defined(__GNUC__)
  if constexpr (std::is_same_v<T, double>) {
    using detail::v4d;
    static_assert(sizeof(Point<double>) == 5 * sizeof(double));
    const Vec3<double> u = transpose(mm.r) * mm.t;
    const v4d c0{mm.r(0, 0), mm.r(1, 0), mm.r(2, 0), u.x};
    const v4d c1{mm.r(0, 1), mm.r(1, 1), mm.r(2, 1), u.y};
    const v4d c2{mm.r(0, 2), mm.r(1, 2), mm.r(2, 2), u.z};
    const v4d c4{0.0, 0.0, 0.0, 1.0};
    const v4d t4{mm.t.x, mm.t.y, mm.t.z, 0.5 * dot(mm.t, mm.t)};
    for (std::size_t i = 0; i < n; ++i) {
      const double* p = in[i].data();
      const v4d y = c0 * p[0] + c1 * p[1] + c2 * p[2] + c4 * p[4] + t4;  // [x′, y′, z′, e∞′]
      double* o = out[i].data();
      std::memcpy(o, &y, sizeof(y));  // o[3] holds e∞′ for a moment
      o[4] = y[3];
      o[3] = 1.0;
    }
    return;
  }
#endif
  for (std::size_t i = 0; i < n; ++i) out[i] = mm(in[i]);
}

}  // namespace horopter::cga
