#pragma once
/// @file
/// Motor<T>: a rigid motion M = T R, 8 coefficients in the null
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
/// Double cover: M and −M are the same rigid motion. log() returns the
/// shortest twist (θ = |ω| ∈ [0, π], from the representative with a
/// non-negative scalar part, canonical()), the same for M and −M, as manif
/// and Sophus do; so exp(log(M)) = ±M, the same motion. rminus, interpolate
/// and the log Jacobian follow that representative.
///
/// Invariant of motors made here: M M̃ = 1 (orthogonalize() restores it).
/// The rigid-motion formulas (transform, rotation_matrix, translation_unit,
/// inverse, adjoint, MotorMatrix) assume it; debug builds assert it
/// (|M M̃ − 1| <= unit_tolerance<T>()).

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

/// Largest |M M̃ − 1| (or |R R̃ − 1|) that the debug assertions of the unit
/// formulas accept: √ε, loose enough for a motor carried through a filter
/// between orthogonalisations, tight enough to catch a scaled one (2M).
template <class T>
constexpr T unit_tolerance() { return T(std::is_same_v<T, float> ? 3.5e-4 : 1.5e-8); }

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
  /// R x R̃ for a unit motor, as the rotation matrix of the quaternion
  /// (w, v) = (s, −b23, b13, −b12) applied to x: its nine entries depend on
  /// the motor only, so a loop over points computes them once and then does
  /// nine multiply-adds per point (the two-cross-product form x + 2w(v×x) +
  /// 2v×(v×x) leaves nothing to hoist: 15 operations per point).
  [[nodiscard]] constexpr Vec3<T> rotate(const Vec3<T>& p) const {
    const T w = (*this)[0], x = -(*this)[3], y = (*this)[2], z = -(*this)[1];
    const T xx = x * x, yy = y * y, zz = z * z, xy = x * y, xz = x * z, yz = y * z, wx = w * x, wy = w * y,
            wz = w * z;
    return {(T(1) - T(2) * (yy + zz)) * p.x + T(2) * (xy - wz) * p.y + T(2) * (xz + wy) * p.z,
            T(2) * (xy + wz) * p.x + (T(1) - T(2) * (xx + zz)) * p.y + T(2) * (yz - wx) * p.z,
            T(2) * (xz - wy) * p.x + T(2) * (yz + wx) * p.y + (T(1) - T(2) * (xx + yy)) * p.z};
  }
  /// M x M̃ for a Euclidean point x: x' = R x R̃ + t (unit motor, asserted in
  /// debug builds), t = 2⟨R′R̃⟩₁.
  [[nodiscard]] constexpr Vec3<T> transform(const Vec3<T>& p) const {
    assert_unit();
    return rotate(p) + translation_unit();
  }
  /// M X M̃ for a conformal point of any weight w (unit motor): the same
  /// weight, Euclidean part R X_E R̃ + w t, and the e∞ coefficient from
  /// rigidity, ½ w |y|² = X∞ + (R X_E)·t + ½ w |t|² (no division).
  [[nodiscard]] constexpr Point<T> transform(const Point<T>& x) const {
    assert_unit();
    const Vec3<T> rp = rotate(Vec3<T>{x[0], x[1], x[2]});
    const Vec3<T> t = translation_unit();
    const T wx = x.weight();
    const Vec3<T> y = rp + t * wx;
    return Point<T>(typename Point<T>::Base(
        std::array<T, 5>{y.x, y.y, y.z, wx, x[4] + dot(rp, t) + T(0.5) * wx * dot(t, t)}));
  }

  /// The representative of the same motion with a non-negative scalar part
  /// (rotation angle θ ∈ [0, π]); at θ = π exactly (scalar 0) the one whose
  /// first non-zero quaternion component (x, y, z) is positive, so that M
  /// and −M always give the same one.
  [[nodiscard]] constexpr Motor canonical() const {
    const T s = (*this)[0];
    bool flip = s < T(0);
    if (s == T(0)) {
      const T q[3] = {-(*this)[3], (*this)[2], -(*this)[1]};
      for (T c : q)
        if (c != T(0)) {
          flip = c < T(0);
          break;
        }
    }
    return flip ? Motor(-static_cast<const Base&>(*this)) : *this;
  }

  /// Debug check of the unit invariant the rigid-motion formulas assume.
  constexpr void assert_unit() const {
    assert(unit_error() <= unit_tolerance<T>() && "Motor: not a unit motor (M M~ != 1); call orthogonalize()");
  }

  friend constexpr Motor operator*(const Motor& a, const Motor& b) {
    return Motor(static_cast<const Base&>(a) * static_cast<const Base&>(b));
  }
  /// M⁻¹ = M̃ (unit motor).
  [[nodiscard]] constexpr Motor inverse() const {
    assert_unit();
    return Motor(~static_cast<const Base&>(*this));
  }
  /// max |M M̃ − 1| over the coefficients (NaN if any coefficient is NaN).
  [[nodiscard]] constexpr T unit_error() const {
    const auto mm = static_cast<const Base&>(*this) * ~static_cast<const Base&>(*this);
    T e = detail::nan_max_abs(T(0), mm.template get<0>() - T(1));
    for (int i = 1; i < decltype(mm)::size; ++i) e = detail::nan_max_abs(e, mm[i]);
    return e;
  }
};

using Motord = Motor<double>;
using Motorf = Motor<float>;

// ---------------------------------------------------------------------------
// Orthogonalisation (Eqs. 10–12)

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
// SO(3) helpers: closed forms, and Taylor series below a threshold that
// depends on the scalar type.
//
// Each coefficient function f(θ) below is evaluated by its closed form
// (written with the half angle h = θ/2 where that removes a cancellation:
// 1 − cos θ = 2 sin²h, sin θ = 2 sin h cos h) for θ >= kSeriesThreshold<T>,
// and by its Taylor series to θ⁸ below it. The threshold is (10⁸ ε)^(1/10)
// (0.17 in double, 1.28 in float): there the first dropped series term,
// at most 6.3e-9 θ¹⁰ relative (the θ¹⁰ coefficient over the constant term,
// largest for Jl⁻¹), is below ε, while the cancellation left in the closed
// forms of b, c1 and c2 costs at most ~24 ε/θ² relative, so ~ε |ρ| absolute
// in V ρ and Q (their multipliers carry θ²); only c3's 360 ε/θ⁴ needs the
// high threshold.

namespace detail {

/// x^(1/n) for x > 0 in a constant expression (Newton from 1, decreasing).
constexpr double constexpr_root(double x, int n) {
  double y = 1;
  for (int it = 0; it < 400; ++it) {
    double p = 1;
    for (int k = 0; k < n - 1; ++k) p *= y;
    const double next = ((n - 1) * y + x / p) / n;
    if (next >= y) break;
    y = next;
  }
  return y;
}

/// Below this |θ| the coefficient functions use their series to θ⁸.
template <class T>
inline constexpr T kSeriesThreshold =
    static_cast<T>(constexpr_root(1e8 * static_cast<double>(std::numeric_limits<T>::epsilon()), 10));

/// sin(h)/h.
template <class T>
constexpr T sinc_series(T h2) {
  return T(1) - h2 / T(6) * (T(1) - h2 / T(20) * (T(1) - h2 / T(42) * (T(1) - h2 / T(72))));
}

/// Coefficients of V(ω) = I + a ω^ + b ω^², a = (1−cosθ)/θ² = ½ (sin h / h)²,
/// b = (θ−sinθ)/θ³; also returns cos h and sin(h)/θ for the rotor.
template <class T>
struct So3Coeffs {
  T a, b, cos_h, sin_h_over_theta;
};
template <class T>
So3Coeffs<T> so3_coeffs(T theta) {
  const T t2 = theta * theta;
  const T h = theta / 2;
  if (theta < kSeriesThreshold<T>) {
    const T sc = sinc_series(h * h);
    const T b = T(1) / T(6) - t2 / T(120) * (T(1) - t2 / T(42) * (T(1) - t2 / T(72) * (T(1) - t2 / T(110))));
    return {T(0.5) * sc * sc, b, std::cos(h), T(0.5) * sc};
  }
  const T sh = std::sin(h), ch = std::cos(h);
  const T sc = sh / h;
  return {T(0.5) * sc * sc, (theta - T(2) * sh * ch) / (t2 * theta), ch, sh / theta};
}

/// The coefficient c of Jl(ω)⁻¹ = I − ½ω^ + c ω^², c = (1 − h cot h)/θ², from
/// θ and cos h, sin h (any common positive scale).
template <class T>
T so3_jl_inverse_coeff(T theta, T cos_h, T sin_h) {
  const T t2 = theta * theta;
  if (theta < kSeriesThreshold<T>)
    return T(1) / T(12) + t2 / T(720) * (T(1) + t2 / T(42) * (T(1) + t2 / T(40) * (T(1) + t2 * T(0.025252525252525252))));
  return (T(1) - (theta / 2) * cos_h / sin_h) / t2;
}

/// Barfoot's Q(ρ, ω) block of the SE(3) left Jacobian.
template <class T>
Mat3<T> se3_q(const Vec3<T>& rho, const Vec3<T>& w) {
  const T theta = norm(w);
  const T t2 = theta * theta;
  T c1, c2, c3;
  if (theta < kSeriesThreshold<T>) {
    c1 = T(1) / T(6) - t2 / T(120) * (T(1) - t2 / T(42) * (T(1) - t2 / T(72) * (T(1) - t2 / T(110))));
    c2 = T(1) / T(24) - t2 / T(720) * (T(1) - t2 / T(56) * (T(1) - t2 / T(90) * (T(1) - t2 / T(132))));
    c3 = T(1) / T(120) - t2 / T(2520) * (T(1) - t2 / T(48) * (T(1) - t2 / T(82.5) * (T(1) - t2 / T(124.8))));
  } else {
    const T h = theta / 2, sh = std::sin(h), ch = std::cos(h);
    const T s = T(2) * sh * ch, c = T(1) - T(2) * sh * sh;
    c1 = (theta - s) / (t2 * theta);
    c2 = (theta - T(2) * sh) * (theta + T(2) * sh) / (T(2) * t2 * t2);
    c3 = (T(2) * theta - T(3) * s + theta * c) / (T(2) * t2 * t2 * theta);
  }
  const Mat3<T> W = hat(w), P = hat(rho);
  const Mat3<T> WP = W * P, PW = P * W, WPW = WP * W;
  return P * T(0.5) + (WP + PW + WPW) * c1 + (W * WP + PW * W - WPW * T(3)) * c2 + (WPW * W + W * WPW) * c3;
}

}  // namespace detail

/// SO(3) left Jacobian of the rotation vector ω, θ = |ω| (Solà, Deray,
/// Atchuthan, "A micro Lie theory for state estimation in robotics", 2018,
/// Eq. 145):
///
///     Jl(ω) = I + (1 − cos θ)/θ² ω^ + (θ − sin θ)/θ³ ω^²,
///
/// so that Exp(ω + δ) ≈ Exp(Jl(ω) δ) Exp(ω); it is also the V(ω) of the SE(3)
/// exponential, t = Jl(ω) ρ. Series to θ⁸ below detail::kSeriesThreshold.
template <class T>
Mat3<T> so3_left_jacobian(const Vec3<T>& omega) {
  const detail::So3Coeffs<T> k = detail::so3_coeffs(norm(omega));
  const Mat3<T> W = hat(omega);
  return Mat3<T>::identity() + W * k.a + (W * W) * k.b;
}
/// SO(3) right Jacobian Jr(ω) = Jl(−ω) = Jl(ω)ᵀ (Solà et al., Eq. 143):
/// Exp(ω + δ) ≈ Exp(ω) Exp(Jr(ω) δ).
template <class T>
Mat3<T> so3_right_jacobian(const Vec3<T>& omega) { return so3_left_jacobian(-omega); }
/// Jl(ω)⁻¹ = I − ½ ω^ + (1/θ² − (1 + cos θ)/(2θ sin θ)) ω^² (Solà et al.,
/// Eq. 146; the coefficient as (1 − (θ/2) cot(θ/2))/θ², series below the
/// threshold). Singular at θ = 2π.
template <class T>
Mat3<T> so3_left_jacobian_inverse(const Vec3<T>& omega) {
  const T theta = norm(omega);
  const T c = detail::so3_jl_inverse_coeff(theta, std::cos(theta / 2), std::sin(theta / 2));
  const Mat3<T> W = hat(omega);
  return Mat3<T>::identity() - W * T(0.5) + (W * W) * c;
}
/// Jr(ω)⁻¹ = Jl(−ω)⁻¹.
template <class T>
Mat3<T> so3_right_jacobian_inverse(const Vec3<T>& omega) { return so3_left_jacobian_inverse(-omega); }

/// SE(3) left Jacobian Jl(ξ) in (ρ, ω) order: [[Jl(ω), Q(ρ,ω)], [0, Jl(ω)]].
template <class T>
Mat6<T> left_jacobian(const Twist<T>& xi) {
  Mat6<T> J;
  const Mat3<T> Jw = so3_left_jacobian(xi.omega);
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
  const Mat3<T> Ji = so3_left_jacobian_inverse(xi.omega);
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
/// For |ω| > π the result has a negative scalar part (the same motion as the
/// shortest twist's); log(exp(ξ)) is the shortest twist of that motion.
template <class T>
Motor<T> exp(const Twist<T>& xi, Mat6<T>* J_M_xi = nullptr) {
  const T theta = norm(xi.omega);
  const detail::So3Coeffs<T> k = detail::so3_coeffs(theta);
  const Vec3<T> wr = cross(xi.omega, xi.rho);
  const Vec3<T> t = xi.rho + wr * k.a + cross(xi.omega, wr) * k.b;
  // R = cos(θ/2) − sin(θ/2) â I₃: quaternion (cos h, (sin h/θ) ω)
  const Vec3<T> v = xi.omega * k.sin_h_over_theta;
  const Rotor<T> r = Rotor<T>::from_quaternion(k.cos_h, v.x, v.y, v.z);
  if (J_M_xi != nullptr) *J_M_xi = right_jacobian(xi);
  return Motor<T>(r, t);
}

/// exp of a rotation vector: the rotor R_ω = exp(−½ ω I₃).
template <class T>
Rotor<T> exp_rotor(const Vec3<T>& omega) { return exp(Twist<T>{{}, omega}).rotor(); }

namespace detail {
/// The rotation vector of the rotor [s, b12, b13, b23] taken with s >= 0:
/// θ = 2 atan2(|v|, s) ∈ [0, π], ω = θ v/|v| (v = sin(θ/2) â, any common
/// scale). Also returns θ, and |v| and s for the Jl⁻¹ coefficient.
template <class T>
struct RotorLog {
  Vec3<T> omega;
  T theta, sin_h, cos_h;
};
template <class T>
RotorLog<T> rotor_log(T s, const Vec3<T>& v) {
  const T vn = norm(v);
  const T theta = T(2) * std::atan2(vn, s);
  // θ/|v| = 2 atan2(|v|, s)/|v| stays finite as |v| -> 0 (it tends to 2/s)
  const Vec3<T> omega = vn > T(0) ? v * (theta / vn) : Vec3<T>{};
  return {omega, theta, vn, s};
}
}  // namespace detail

/// log of a rotor: the shortest rotation vector ω, |ω| = θ ∈ [0, π], the same
/// for R and −R (exp_rotor(log(R)) = ±R).
template <class T>
Vec3<T> log(const Rotor<T>& r) {
  const Motor<T> m = Motor<T>(r).canonical();
  return detail::rotor_log(m[0], Vec3<T>{-m[3], m[2], -m[1]}).omega;
}

/// log(M) = ξ, the shortest twist of the motion: θ = |ω| ∈ [0, π], the same
/// for M and −M, finite everywhere (a pure translator gives ω = 0, ρ = t);
/// exp(log(M)) = ±M. J_xi_M: Jr(ξ)⁻¹ at that ξ.
template <class T>
Twist<T> log(const Motor<T>& m_in, Mat6<T>* J_xi_M = nullptr) {
  const Motor<T> m = m_in.canonical();
  const Vec3<T> t = m.translation();
  const detail::RotorLog<T> rl = detail::rotor_log(m[0], Vec3<T>{-m[3], m[2], -m[1]});
  // ρ = Jl(ω)⁻¹ t = t − ½ ω×t + c ω×(ω×t)
  const T c = detail::so3_jl_inverse_coeff(rl.theta, rl.cos_h, rl.sin_h);
  const Vec3<T> wt = cross(rl.omega, t);
  Twist<T> xi{t - wt * T(0.5) + cross(rl.omega, wt) * c, rl.omega};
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
/// shortest screw (log's representative: M1 and −M1 give the same motions);
/// M(0) = M0, M(1) = ±M1.
template <class T>
Motor<T> interpolate(const Motor<T>& m0, const Motor<T>& m1, T alpha) {
  return m0 * exp(log(m0.inverse() * m1) * alpha);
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
  // the representative with a non-negative scalar part (as log() uses)
  const T sign = w < T(0) ? T(-1) : T(1);
  return Motor(Rotor<T>::from_quaternion(sign * w, sign * x, sign * y, sign * z).normalized(), t);
}

/// A motor converted once for applying to many points: x' = R x + t, with
/// the conformal e∞ coefficient ½|x'|² (the batch form, like a 3×4 matrix).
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

/// Applies one motor to n Euclidean points, out[i] = R in[i] + t (the same
/// motion as M x M̃): the batch form for positions. The motor is converted
/// once (MotorMatrix), then each point is the work of Eigen's
/// Isometry3d × Vector3d: nine multiply-adds and three additions. in and
/// out may be the same array (each point is read before it is written).
template <class T>
void transform_points(const Motor<T>& m, const Vec3<T>* in, Vec3<T>* out, std::size_t n) {
  const MotorMatrix<T> mm(m);
  for (std::size_t i = 0; i < n; ++i) out[i] = mm(in[i]);
}

/// The same for points stored as three coordinate arrays (structure of
/// arrays): out_x[i], out_y[i], out_z[i] = R (x[i], y[i], z[i]) + t. Each
/// coordinate is a contiguous run, so the loop vectorises across points (4
/// doubles per AVX2 register, 8 with AVX-512). The outputs may be the inputs.
template <class T>
void transform_points(const Motor<T>& m, const T* x, const T* y, const T* z, T* out_x, T* out_y, T* out_z,
                      std::size_t n) {
  const MotorMatrix<T> mm(m);
  const T r00 = mm.r(0, 0), r01 = mm.r(0, 1), r02 = mm.r(0, 2), r10 = mm.r(1, 0), r11 = mm.r(1, 1),
          r12 = mm.r(1, 2), r20 = mm.r(2, 0), r21 = mm.r(2, 1), r22 = mm.r(2, 2);
  const T tx = mm.t.x, ty = mm.t.y, tz = mm.t.z;
  for (std::size_t i = 0; i < n; ++i) {
    const T a = x[i], b = y[i], c = z[i];
    out_x[i] = r00 * a + r01 * b + r02 * c + tx;
    out_y[i] = r10 * a + r11 * b + r12 * c + ty;
    out_z[i] = r20 * a + r21 * b + r22 * c + tz;
  }
}

}  // namespace horopter::cga
