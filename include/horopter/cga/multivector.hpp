#pragma once
/// @file
/// Multivector<T>: the dense 32-coefficient multivector of G(4,1), for
/// generic runtime code next to the typed sparse objects.
///
/// Storage: the 32 coefficients in the **diagonal-basis bitmask order** of
/// docs/conventions.md (index 0 = scalar, bit 0 = e1, bit 1 = e2, bit 2 = e3, bit 3 =
/// e+, bit 4 = e−; index 31 = e12345), exposed by coeffs() and the
/// constructor from a std::array<T,32>. Every sparse Mv<T,S> converts to it
/// (to_dense) and back (from_dense<S>, which drops blades outside S).
///
/// The geometric product uses the isomorphism Cl(4,1) ≅ M₄(ℂ): each blade is
/// represented by a monomial 4×4 complex matrix Γ_b (products of the gamma
/// matrices γ1 = σx⊗1, γ2 = σy⊗1, γ3 = σz⊗σx, γ4 = σz⊗σy, γ5 = i σz⊗σz, which
/// square to +1, +1, +1, +1, −1 and anticommute), so
///
///     ρ(A) = Σ_b a_b Γ_b,   ρ(AB) = ρ(A) ρ(B),   a_b = ¼ Re tr(Γ_b† ρ(A)).
///
/// Each real entry of ρ(A) is a signed sum of 4 coefficients, so a product
/// costs 2×32 additions for the maps, one 4×4 complex matrix product (256
/// multiply-adds, vectorisable) and 32×4 additions back: about a quarter of
/// the 1024 multiply-adds of the blade-by-blade product. The same
/// representation gives the general inverse (4×4 complex inverse) and exp
/// (scaling and squaring). Outer product and contractions are expanded from
/// compile-time term lists like the sparse products.

#include <array>
#include <cmath>
#include <complex>
#include <cstddef>
#include <limits>
#include <optional>

#include "horopter/cga/blade.hpp"
#include "horopter/cga/detail/tables.hpp"
#include "horopter/cga/mv.hpp"

namespace horopter::cga {

namespace detail {

/// A monomial 4×4 complex matrix: row r has its one non-zero entry i^phase[r]
/// in column col[r].
struct Monomial {
  std::array<int, 4> col{};
  std::array<int, 4> phase{};
};

constexpr Monomial monomial_kron(const Monomial& a, const Monomial& b) {
  // 2×2 ⊗ 2×2, both given in rows 0..1
  Monomial m{};
  for (int ra = 0; ra < 2; ++ra)
    for (int rb = 0; rb < 2; ++rb) {
      m.col[ra * 2 + rb] = a.col[ra] * 2 + b.col[rb];
      m.phase[ra * 2 + rb] = (a.phase[ra] + b.phase[rb]) & 3;
    }
  return m;
}

constexpr Monomial monomial_mul(const Monomial& a, const Monomial& b) {
  Monomial m{};
  for (int r = 0; r < 4; ++r) {
    m.col[r] = b.col[a.col[r]];
    m.phase[r] = (a.phase[r] + b.phase[a.col[r]]) & 3;
  }
  return m;
}

constexpr std::array<Monomial, 32> blade_matrices() {
  const Monomial sx{{1, 0, 0, 0}, {0, 0, 0, 0}};
  const Monomial sy{{1, 0, 0, 0}, {3, 1, 0, 0}};  // [[0,−i],[i,0]]
  const Monomial sz{{0, 1, 0, 0}, {0, 2, 0, 0}};  // diag(1,−1)
  const Monomial id{{0, 1, 0, 0}, {0, 0, 0, 0}};
  std::array<Monomial, 5> g = {monomial_kron(sx, id), monomial_kron(sy, id), monomial_kron(sz, sx),
                               monomial_kron(sz, sy), monomial_kron(sz, sz)};
  for (int r = 0; r < 4; ++r) g[4].phase[r] = (g[4].phase[r] + 1) & 3;  // γ5 = i σz⊗σz
  std::array<Monomial, 32> m{};
  for (unsigned b = 0; b < 32; ++b) {
    Monomial acc{{0, 1, 2, 3}, {0, 0, 0, 0}};
    for (int v = 0; v < 5; ++v)
      if ((b >> v) & 1u) acc = monomial_mul(acc, g[v]);
    m[b] = acc;
  }
  return m;
}

/// Where coefficient b lands in the 32 reals of the matrix (16 real parts
/// then 16 imaginary parts, row-major): 4 (slot, sign) pairs per blade.
struct MatrixSlots {
  std::array<std::array<int, 4>, 32> slot{};
  std::array<std::array<int, 4>, 32> sign{};
};
constexpr MatrixSlots matrix_slots() {
  const auto m = blade_matrices();
  MatrixSlots s{};
  for (unsigned b = 0; b < 32; ++b)
    for (int r = 0; r < 4; ++r) {
      const int entry = r * 4 + m[b].col[r];
      const int ph = m[b].phase[r];
      s.slot[b][r] = (ph & 1) ? 16 + entry : entry;
      s.sign[b][r] = (ph >= 2) ? -1 : 1;
    }
  return s;
}
inline constexpr MatrixSlots kMatrixSlots = matrix_slots();

/// Inverse direction: which (blade, sign) pairs feed each matrix real.
struct SlotSources {
  std::array<std::array<int, 4>, 32> blade{};
  std::array<std::array<int, 4>, 32> sign{};
  std::array<int, 32> n{};
};
constexpr SlotSources slot_sources() {
  SlotSources s{};
  for (int b = 0; b < 32; ++b)
    for (int r = 0; r < 4; ++r) {
      const int k = kMatrixSlots.slot[b][r];
      s.blade[k][s.n[k]] = b;
      s.sign[k][s.n[k]] = kMatrixSlots.sign[b][r];
      ++s.n[k];
    }
  return s;
}
inline constexpr SlotSources kSlotSources = slot_sources();
static_assert([] {
  for (int k = 0; k < 32; ++k)
    if (kSlotSources.n[k] != 4) return false;
  return true;
}(), "every matrix real is fed by exactly four blades");

template <class T, int K, std::size_t... I>
constexpr T slot_value(const std::array<T, 32>& c, std::index_sequence<I...>) {
  return (... + (kSlotSources.sign[K][I] > 0 ? c[kSlotSources.blade[K][I]] : -c[kSlotSources.blade[K][I]]));
}

/// ρ(A) as 32 reals: re[0..15] then im[0..15], row-major.
template <class T>
constexpr std::array<T, 32> to_matrix(const std::array<T, 32>& c) {
  std::array<T, 32> m{};
  [&]<std::size_t... K>(std::index_sequence<K...>) {
    ((m[K] = slot_value<T, static_cast<int>(K)>(c, std::make_index_sequence<4>{})), ...);
  }(std::make_index_sequence<32>{});
  return m;
}

template <class T, int B, std::size_t... I>
constexpr T blade_value(const std::array<T, 32>& m, std::index_sequence<I...>) {
  return (... + (kMatrixSlots.sign[B][I] > 0 ? m[kMatrixSlots.slot[B][I]] : -m[kMatrixSlots.slot[B][I]]));
}

/// Inverse of to_matrix: a_b = ¼ Re tr(Γ_b† M).
template <class T>
constexpr std::array<T, 32> from_matrix(const std::array<T, 32>& m) {
  std::array<T, 32> c{};
  [&]<std::size_t... B>(std::index_sequence<B...>) {
    ((c[B] = T(0.25) * blade_value<T, static_cast<int>(B)>(m, std::make_index_sequence<4>{})), ...);
  }(std::make_index_sequence<32>{});
  return c;
}

/// 4×4 complex product, split real/imaginary storage (vectorises over rows).
template <class T>
constexpr std::array<T, 32> matrix_mul(const std::array<T, 32>& a, const std::array<T, 32>& b) {
  std::array<T, 32> c{};
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 4; ++k) {
      const T ar = a[r * 4 + k], ai = a[16 + r * 4 + k];
      for (int j = 0; j < 4; ++j) {
        const T br = b[k * 4 + j], bi = b[16 + k * 4 + j];
        c[r * 4 + j] += ar * br - ai * bi;
        c[16 + r * 4 + j] += ar * bi + ai * br;
      }
    }
  return c;
}

}  // namespace detail

template <class T = double>
class Multivector {
 public:
  using Scalar = T;
  static constexpr Basis basis = Basis::pm;

  constexpr Multivector() = default;
  /// From the 32 coefficients in the e± bitmask order (docs/conventions.md).
  constexpr explicit Multivector(const std::array<T, 32>& c) : c_(c) {}
  /// From any sparse multivector (null basis), converted exactly up to rounding.
  template <BladeSet S>
  constexpr explicit Multivector(const Mv<T, S>& m) {
    for (int i = 0; i < Mv<T, S>::size; ++i) {
      const detail::Expansion e = detail::null_to_pm(detail::set_blade(S, i));
      for (int k = 0; k < e.n; ++k) c_[e.t[k].blade] += static_cast<T>(e.t[k].coef) * m[i];
    }
  }
  /// A single diagonal-basis blade, e.g. Multivector<>::basis_blade(0b01001) = e1∧e+.
  static constexpr Multivector basis_blade(unsigned mask, T c = T(1)) {
    Multivector m;
    m.c_[mask & 31u] = c;
    return m;
  }

  [[nodiscard]] constexpr const std::array<T, 32>& coeffs() const { return c_; }
  [[nodiscard]] constexpr std::array<T, 32>& coeffs() { return c_; }
  constexpr T operator[](int i) const { return c_[static_cast<std::size_t>(i)]; }
  constexpr T& operator[](int i) { return c_[static_cast<std::size_t>(i)]; }

  /// The sparse multivector with blade set S (null basis); blades outside S are dropped.
  template <BladeSet S>
  [[nodiscard]] constexpr Mv<T, S> to_sparse() const {
    Mv<T, S> r;
    for (unsigned b = 0; b < 32; ++b) {
      if (c_[b] == T(0)) continue;
      const detail::Expansion e = detail::pm_to_null(b);
      for (int k = 0; k < e.n; ++k)
        if (detail::set_has(S, e.t[k].blade))
          r[detail::set_index(S, e.t[k].blade)] += static_cast<T>(e.t[k].coef) * c_[b];
    }
    return r;
  }

  constexpr Multivector& operator+=(const Multivector& o) {
    for (int i = 0; i < 32; ++i) c_[i] += o.c_[i];
    return *this;
  }
  constexpr Multivector& operator-=(const Multivector& o) {
    for (int i = 0; i < 32; ++i) c_[i] -= o.c_[i];
    return *this;
  }
  constexpr Multivector& operator*=(T s) {
    for (auto& x : c_) x *= s;
    return *this;
  }
  constexpr Multivector operator-() const {
    Multivector r = *this;
    for (auto& x : r.c_) x = -x;
    return r;
  }
  friend constexpr Multivector operator+(Multivector a, const Multivector& b) { return a += b; }
  friend constexpr Multivector operator-(Multivector a, const Multivector& b) { return a -= b; }
  friend constexpr Multivector operator*(Multivector a, T s) { return a *= s; }
  friend constexpr Multivector operator*(T s, Multivector a) { return a *= s; }
  friend constexpr bool operator==(const Multivector& a, const Multivector& b) { return a.c_ == b.c_; }

  /// Geometric product through the matrix representation (file comment).
  friend constexpr Multivector operator*(const Multivector& a, const Multivector& b) {
    return Multivector(
        detail::from_matrix(detail::matrix_mul(detail::to_matrix(a.c_), detail::to_matrix(b.c_))));
  }
  /// Outer product (parenthesise: see mv.hpp).
  friend constexpr Multivector operator^(const Multivector& a, const Multivector& b) {
    return a.template expanded<detail::Product::outer>(b);
  }
  /// Left contraction a⌋b (parenthesise: see mv.hpp).
  friend constexpr Multivector operator|(const Multivector& a, const Multivector& b) {
    return a.template expanded<detail::Product::left>(b);
  }
  friend constexpr Multivector lc(const Multivector& a, const Multivector& b) { return a | b; }
  friend constexpr Multivector rc(const Multivector& a, const Multivector& b) {
    return a.template expanded<detail::Product::right>(b);
  }
  friend constexpr T scalar_product(const Multivector& a, const Multivector& b) {
    T s = 0;
    for (unsigned k = 0; k < 32; ++k) s += static_cast<T>(detail::pm_product_sign(k, k)) * a.c_[k] * b.c_[k];
    return s;
  }
  /// The blade-by-blade geometric product from the compile-time term list
  /// (1024 terms, unrolled): the reference for the matrix path.
  [[nodiscard]] constexpr Multivector geometric_unrolled(const Multivector& b) const {
    return expanded<detail::Product::geometric>(b);
  }

  /// Reverse, grade involution, Clifford conjugate.
  friend constexpr Multivector operator~(const Multivector& a) { return a.signed_by_grade(detail::reverse_sign); }
  friend constexpr Multivector reverse(const Multivector& a) { return ~a; }
  friend constexpr Multivector involute(const Multivector& a) { return a.signed_by_grade(detail::involution_sign); }
  friend constexpr Multivector conjugate(const Multivector& a) { return a.signed_by_grade(detail::conjugate_sign); }
  /// ⟨A⟩_g.
  [[nodiscard]] constexpr Multivector grade(int g) const {
    Multivector r;
    for (unsigned k = 0; k < 32; ++k)
      if (detail::grade(k) == g) r.c_[k] = c_[k];
    return r;
  }
  /// dual(A) = A I⁻¹, undual(A) = A I, I = e1e2e3e+e−, I² = −1.
  friend constexpr Multivector dual(const Multivector& a) { return a * basis_blade(31, T(-1)); }
  friend constexpr Multivector undual(const Multivector& a) { return a * basis_blade(31, T(1)); }
  /// ⟨A Ã⟩₀ (signed) and √|⟨A Ã⟩₀|.
  friend constexpr T norm2(const Multivector& a) { return scalar_product(a, ~a); }
  friend T norm(const Multivector& a) { return std::sqrt(std::fabs(norm2(a))); }
  /// Versor inverse Ã/⟨AÃ⟩₀ (valid for versors and blades).
  friend constexpr Multivector versor_inverse(const Multivector& a) { return ~a * (T(1) / norm2(a)); }

  /// General inverse A⁻¹ with A A⁻¹ = A⁻¹ A = 1, where it exists (the 4×4
  /// complex matrix ρ(A) is invertible); std::nullopt otherwise (e.g. null
  /// vectors, 1 + e1).
  [[nodiscard]] std::optional<Multivector> inverse() const;

  /// exp(A) for any multivector, by scaling and squaring of ρ(A) with a
  /// Taylor series. For bivectors prefer the closed forms in exp_log.hpp.
  [[nodiscard]] Multivector exp() const;

  /// Largest absolute coefficient; NaN when any coefficient is NaN.
  [[nodiscard]] constexpr T max_abs() const {
    T m = 0;
    for (T x : c_) m = detail::nan_max_abs(m, x);
    return m;
  }

 private:
  template <detail::Product P>
  constexpr Multivector expanded(const Multivector& b) const {
    using Tab = detail::ProductTable<P, Basis::pm, blades::all, blades::all>;
    std::array<T, Tab::n_slots> r{};
    detail::expand_product<Tab>(c_.data(), b.c_.data(), r.data());
    Multivector out;
    for (int i = 0; i < Tab::n_slots; ++i) out.c_[detail::set_blade(Tab::result_set, i)] = r[i];
    return out;
  }
  constexpr Multivector signed_by_grade(int (*sign)(int)) const {
    Multivector r = *this;
    for (unsigned k = 0; k < 32; ++k)
      if (sign(detail::grade(k)) < 0) r.c_[k] = -r.c_[k];
    return r;
  }
  std::array<T, 32> c_{};
};

/// Sparse -> dense.
template <class T, BladeSet S>
constexpr Multivector<T> to_dense(const Mv<T, S>& m) { return Multivector<T>(m); }
/// Dense -> sparse with blade set S (blades outside S dropped).
template <BladeSet S, class T>
constexpr Mv<T, S> from_dense(const Multivector<T>& m) { return m.template to_sparse<S>(); }

template <class T>
std::optional<Multivector<T>> Multivector<T>::inverse() const {
  using C = std::complex<T>;
  const std::array<T, 32> m = detail::to_matrix(c_);
  std::array<std::array<C, 8>, 4> a{};  // [ρ(A) | 1]
  T scale = 0;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) {
      a[r][c] = C(m[r * 4 + c], m[16 + r * 4 + c]);
      scale = detail::nan_max_abs(scale, std::abs(a[r][c]));
      a[r][4 + c] = (r == c) ? C(1) : C(0);
    }
  if (!(scale > T(0)) || !std::isfinite(scale)) return std::nullopt;
  for (int col = 0; col < 4; ++col) {
    int piv = col;
    for (int r = col + 1; r < 4; ++r)
      if (std::abs(a[r][col]) > std::abs(a[piv][col])) piv = r;
    if (std::abs(a[piv][col]) <= scale * T(64) * std::numeric_limits<T>::epsilon()) return std::nullopt;
    std::swap(a[piv], a[col]);
    const C inv = C(1) / a[col][col];
    for (int c = 0; c < 8; ++c) a[col][c] *= inv;
    for (int r = 0; r < 4; ++r) {
      if (r == col) continue;
      const C f = a[r][col];
      for (int c = 0; c < 8; ++c) a[r][c] -= f * a[col][c];
    }
  }
  std::array<T, 32> im{};
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) {
      im[r * 4 + c] = a[r][4 + c].real();
      im[16 + r * 4 + c] = a[r][4 + c].imag();
    }
  return Multivector(detail::from_matrix(im));
}

template <class T>
Multivector<T> Multivector<T>::exp() const {
  // ρ(A) / 2^s has norm <= ½; Taylor to 18 terms; square s times.
  std::array<T, 32> m = detail::to_matrix(c_);
  T nrm = 0;
  for (T x : m) nrm += std::fabs(x);
  int s = 0;
  while (nrm > T(0.5) && s < 64) {
    nrm *= T(0.5);
    ++s;
  }
  const T f = std::ldexp(T(1), -s);
  for (T& x : m) x *= f;
  std::array<T, 32> sum{}, term{};
  for (int r = 0; r < 4; ++r) sum[r * 5] = term[r * 5] = T(1);
  for (int k = 1; k <= 18; ++k) {
    term = detail::matrix_mul(term, m);
    for (T& x : term) x /= static_cast<T>(k);
    for (int i = 0; i < 32; ++i) sum[i] += term[i];
  }
  for (int i = 0; i < s; ++i) sum = detail::matrix_mul(sum, sum);
  return Multivector(detail::from_matrix(sum));
}

using Multivectord = Multivector<double>;
using Multivectorf = Multivector<float>;

}  // namespace horopter::cga
