#pragma once
/// @file
/// Mv<T, Set>: a sparse multivector of G(4,1) whose blade set is a
/// compile-time parameter.
///
/// Storage: only the coefficients of the blades in Set, in increasing mask
/// order, in the **null basis** (e1, e2, e3, e0, e∞; see blade.hpp). Every
/// product computes the result's blade set at compile time and emits only the
/// structurally non-zero terms, fully unrolled (detail/tables.hpp).
///
/// Operators:
///   a * b   geometric product          a ^ b   outer product
///   a | b   left contraction a⌋b       ~a      reverse
///   lc(a,b), rc(a,b) (right contraction a⌊b), scalar_product(a,b) = ⟨ab⟩₀
///
/// **Precedence trap.** In C++ `^` and `|` bind more weakly than `*`, `+`,
/// `-` and even `==`: `a ^ b * c` is `a ^ (b * c)` and `a | b ^ c` is
/// `a | (b ^ c)`... but `a + b ^ c` is `(a + b) ^ c`. Always parenthesise
/// outer products and contractions: `(a ^ b) * c`, `(a | b) + c`.
///
/// Invariants: none beyond the blade set; the named entities (point.hpp, ...)
/// state their own.

#include <array>
#include <cmath>
#include <cstddef>
#include <type_traits>
#include <utility>

#include "horopter/cga/blade.hpp"
#include "horopter/cga/detail/tables.hpp"

namespace horopter::cga {

template <class T, BladeSet S>
class Mv;

namespace detail {
/// For each blade of set To, its storage index in set From (−1 when absent):
/// a compile-time table, so that projections and sums cost no blade search.
template <BladeSet From, BladeSet To>
inline constexpr auto kIndexMap = [] {
  std::array<int, static_cast<std::size_t>(set_size(To))> m{};
  for (int i = 0; i < set_size(To); ++i) {
    const unsigned b = set_blade(To, i);
    m[static_cast<std::size_t>(i)] = set_has(From, b) ? set_index(From, b) : -1;
  }
  return m;
}();

/// Sign (±1) per stored blade for reverse / involution / conjugation.
template <BladeSet S, int (*Sign)(int)>
inline constexpr auto kGradeSigns = [] {
  std::array<int, static_cast<std::size_t>(set_size(S))> m{};
  for (int i = 0; i < set_size(S); ++i) m[static_cast<std::size_t>(i)] = Sign(grade(set_blade(S, i)));
  return m;
}();

}  // namespace detail

template <class T, BladeSet S>
class Mv {
 public:
  using Scalar = T;
  static constexpr BladeSet set = S;
  static constexpr int size = detail::set_size(S);
  static constexpr Basis basis = Basis::null;

  constexpr Mv() = default;
  constexpr explicit Mv(const std::array<T, size>& c) : c_(c) {}

  /// Widening conversion from a multivector whose blades are all in S.
  template <BladeSet S2>
    requires((S2 & ~S) == 0 && S2 != S)
  constexpr Mv(const Mv<T, S2>& o)  // NOLINT(google-explicit-constructor)
      : c_(o.template project<S>().coeffs()) {}

  /// Keeps the blades of S2 that are in S and drops the others. Unrolled at
  /// compile time (one load or one zero per output coefficient): a loop over
  /// the index map would be vectorised into gathers from a stack copy.
  template <BladeSet S2>
  [[nodiscard]] constexpr Mv<T, S2> project() const {
    return [&]<std::size_t... I>(std::index_sequence<I...>) {
      return Mv<T, S2>(std::array<T, sizeof...(I)>{at<detail::kIndexMap<S, S2>[I]>()...});
    }(std::make_index_sequence<static_cast<std::size_t>(detail::set_size(S2))>{});
  }

  /// The coefficient in storage slot K, or 0 for K < 0 (compile-time slot).
  template <int K>
  [[nodiscard]] constexpr T at() const {
    if constexpr (K >= 0) {
      return c_[static_cast<std::size_t>(K)];
    } else {
      return T(0);
    }
  }

  /// Coefficient of null blade `blade` (0 when the blade is not stored).
  [[nodiscard]] constexpr T get(unsigned blade) const {
    return detail::set_has(S, blade) ? c_[detail::set_index(S, blade)] : T(0);
  }
  template <unsigned Blade>
  [[nodiscard]] constexpr T get() const {
    if constexpr (detail::set_has(S, Blade)) {
      return c_[detail::set_index(S, Blade)];
    } else {
      return T(0);
    }
  }
  template <unsigned Blade>
    requires(detail::set_has(S, Blade))
  constexpr T& ref() {
    return c_[detail::set_index(S, Blade)];
  }

  [[nodiscard]] constexpr const std::array<T, size>& coeffs() const { return c_; }
  [[nodiscard]] constexpr std::array<T, size>& coeffs() { return c_; }
  [[nodiscard]] constexpr const T* data() const { return c_.data(); }
  constexpr T* data() { return c_.data(); }
  constexpr T operator[](int i) const { return c_[static_cast<std::size_t>(i)]; }
  constexpr T& operator[](int i) { return c_[static_cast<std::size_t>(i)]; }

  /// Convert the scalar type.
  template <class U>
  [[nodiscard]] constexpr Mv<U, S> cast() const {
    Mv<U, S> r;
    for (int i = 0; i < size; ++i) r[i] = static_cast<U>(c_[static_cast<std::size_t>(i)]);
    return r;
  }

  constexpr Mv& operator+=(const Mv& o) {
    for (int i = 0; i < size; ++i) c_[i] += o.c_[i];
    return *this;
  }
  constexpr Mv& operator-=(const Mv& o) {
    for (int i = 0; i < size; ++i) c_[i] -= o.c_[i];
    return *this;
  }
  constexpr Mv& operator*=(T s) {
    for (auto& x : c_) x *= s;
    return *this;
  }
  constexpr Mv& operator/=(T s) { return *this *= (T(1) / s); }
  constexpr Mv operator-() const {
    Mv r = *this;
    for (auto& x : r.c_) x = -x;
    return r;
  }

 private:
  std::array<T, size> c_{};
};

/// The scalar 1 and named unit blades (null basis), for building expressions.
template <class T = double>
constexpr Mv<T, blades::scalar> one() { return Mv<T, blades::scalar>({T(1)}); }
template <unsigned Blade, class T = double>
constexpr Mv<T, blades::bit(Blade)> blade(T c = T(1)) { return Mv<T, blades::bit(Blade)>({c}); }
template <class T = double> constexpr auto e1() { return blade<blades::e1, T>(); }
template <class T = double> constexpr auto e2() { return blade<blades::e2, T>(); }
template <class T = double> constexpr auto e3() { return blade<blades::e3, T>(); }
template <class T = double> constexpr auto e0() { return blade<blades::e0, T>(); }
template <class T = double> constexpr auto einf() { return blade<blades::einf, T>(); }
/// e+ = ½e∞ − e0 and e− = ½e∞ + e0, in the null basis.
template <class T = double> constexpr Mv<T, blades::bit(8) | blades::bit(16)> eplus() {
  return Mv<T, blades::bit(8) | blades::bit(16)>({T(-1), T(0.5)});
}
template <class T = double> constexpr Mv<T, blades::bit(8) | blades::bit(16)> eminus() {
  return Mv<T, blades::bit(8) | blades::bit(16)>({T(1), T(0.5)});
}
/// Pseudoscalar I = e1e2e3e+e− = −e1∧e2∧e3∧e0∧e∞.
template <class T = double> constexpr auto pseudoscalar() { return blade<31u, T>(T(-1)); }

// ---------------------------------------------------------------------------
// Linear operations

namespace detail {
/// a ± b over the union of the blade sets, unrolled at compile time.
template <int Sign, class T, BladeSet A, BladeSet B>
constexpr Mv<T, A | B> add(const Mv<T, A>& a, const Mv<T, B>& b) {
  return [&]<std::size_t... I>(std::index_sequence<I...>) {
    if constexpr (Sign > 0) {
      return Mv<T, A | B>(std::array<T, sizeof...(I)>{
          (a.template at<kIndexMap<A, A | B>[I]>() + b.template at<kIndexMap<B, A | B>[I]>())...});
    } else {
      return Mv<T, A | B>(std::array<T, sizeof...(I)>{
          (a.template at<kIndexMap<A, A | B>[I]>() - b.template at<kIndexMap<B, A | B>[I]>())...});
    }
  }(std::make_index_sequence<static_cast<std::size_t>(set_size(A | B))>{});
}
}  // namespace detail

template <class T, BladeSet A, BladeSet B>
constexpr Mv<T, A | B> operator+(const Mv<T, A>& a, const Mv<T, B>& b) { return detail::add<1>(a, b); }
template <class T, BladeSet A, BladeSet B>
constexpr Mv<T, A | B> operator-(const Mv<T, A>& a, const Mv<T, B>& b) { return detail::add<-1>(a, b); }
template <class T, BladeSet S>
constexpr Mv<T, S> operator*(const Mv<T, S>& a, T s) {
  Mv<T, S> r = a;
  r *= s;
  return r;
}
template <class T, BladeSet S>
constexpr Mv<T, S> operator*(T s, const Mv<T, S>& a) { return a * s; }
template <class T, BladeSet S>
constexpr Mv<T, S> operator/(const Mv<T, S>& a, T s) { return a * (T(1) / s); }
template <class T, BladeSet S>
constexpr bool operator==(const Mv<T, S>& a, const Mv<T, S>& b) { return a.coeffs() == b.coeffs(); }

// ---------------------------------------------------------------------------
// Bilinear products

namespace detail {
template <Product P, class T, BladeSet A, BladeSet B, Post Q = Post::none>
constexpr auto product(const Mv<T, A>& a, const Mv<T, B>& b) {
  using Tab = ProductTable<P, Basis::null, A, B, Q>;
  if constexpr (Tab::n_slots > 0) {
    return Mv<T, Tab::result_set>(expand_product<Tab>(a.coeffs(), b.coeffs()));
  } else {
    return Mv<T, Tab::result_set>();
  }
}
}  // namespace detail

/// Geometric product.
template <class T, BladeSet A, BladeSet B>
constexpr auto operator*(const Mv<T, A>& a, const Mv<T, B>& b) {
  return detail::product<detail::Product::geometric>(a, b);
}
/// Outer product a∧b (parenthesise: see the file comment).
template <class T, BladeSet A, BladeSet B>
constexpr auto operator^(const Mv<T, A>& a, const Mv<T, B>& b) {
  return detail::product<detail::Product::outer>(a, b);
}
/// Left contraction a⌋b (parenthesise: see the file comment).
template <class T, BladeSet A, BladeSet B>
constexpr auto operator|(const Mv<T, A>& a, const Mv<T, B>& b) {
  return detail::product<detail::Product::left>(a, b);
}
template <class T, BladeSet A, BladeSet B>
constexpr auto lc(const Mv<T, A>& a, const Mv<T, B>& b) {
  return detail::product<detail::Product::left>(a, b);
}
/// Right contraction a⌊b.
template <class T, BladeSet A, BladeSet B>
constexpr auto rc(const Mv<T, A>& a, const Mv<T, B>& b) {
  return detail::product<detail::Product::right>(a, b);
}
/// Scalar product ⟨ab⟩₀.
template <class T, BladeSet A, BladeSet B>
constexpr T scalar_product(const Mv<T, A>& a, const Mv<T, B>& b) {
  return detail::product<detail::Product::scalar>(a, b).template get<0>();
}

// ---------------------------------------------------------------------------
// Unary operations

namespace detail {
template <class T, BladeSet S, int (*Sign)(int)>
constexpr Mv<T, S> grade_signs(const Mv<T, S>& a) {
  Mv<T, S> r = a;
  constexpr auto signs = kGradeSigns<S, Sign>;
  for (int i = 0; i < Mv<T, S>::size; ++i)
    if (signs[static_cast<std::size_t>(i)] < 0) r[i] = -r[i];
  return r;
}
}  // namespace detail

/// Reverse X̃ (grades 2 and 3 change sign).
template <class T, BladeSet S>
constexpr Mv<T, S> operator~(const Mv<T, S>& a) { return detail::grade_signs<T, S, detail::reverse_sign>(a); }
template <class T, BladeSet S>
constexpr Mv<T, S> reverse(const Mv<T, S>& a) { return ~a; }
/// Grade involution X̂ (odd grades change sign).
template <class T, BladeSet S>
constexpr Mv<T, S> involute(const Mv<T, S>& a) { return detail::grade_signs<T, S, detail::involution_sign>(a); }
/// Clifford conjugate (grades 1, 2 and 5 change sign).
template <class T, BladeSet S>
constexpr Mv<T, S> conjugate(const Mv<T, S>& a) { return detail::grade_signs<T, S, detail::conjugate_sign>(a); }

/// Grade projection ⟨X⟩_G.
template <int G, class T, BladeSet S>
constexpr Mv<T, S & detail::grade_set(G)> grade(const Mv<T, S>& a) {
  return a.template project<S & detail::grade_set(G)>();
}

/// dual(A) = A I⁻¹ (docs/conventions.md); I⁻¹ = −I.
template <class T, BladeSet S>
constexpr auto dual(const Mv<T, S>& a) { return a * blade<31u, T>(T(1)); }
/// undual(A) = A I.
template <class T, BladeSet S>
constexpr auto undual(const Mv<T, S>& a) { return a * pseudoscalar<T>(); }

/// dual(a ∧ b) and undual(a ∧ b) as one product: the dual's signs folded
/// into the wedge's terms (detail::Post), the same numbers up to the sign of
/// a zero. Use them where a loop of meets should vectorise.
template <class T, BladeSet A, BladeSet B>
constexpr auto dual_outer(const Mv<T, A>& a, const Mv<T, B>& b) {
  return detail::product<detail::Product::outer, T, A, B, detail::Post::dual>(a, b);
}
template <class T, BladeSet A, BladeSet B>
constexpr auto undual_outer(const Mv<T, A>& a, const Mv<T, B>& b) {
  return detail::product<detail::Product::outer, T, A, B, detail::Post::undual>(a, b);
}

/// Squared norm ⟨X X̃⟩₀. Signed: negative for imaginary rounds and for
/// vectors with a dominant e− part.
template <class T, BladeSet S>
constexpr T norm2(const Mv<T, S>& a) { return scalar_product(a, ~a); }
/// norm(X) = √|⟨X X̃⟩₀|.
template <class T, BladeSet S>
T norm(const Mv<T, S>& a) { using std::abs, std::sqrt; return sqrt(abs(norm2(a))); }

/// Versor (and blade) inverse X⁻¹ = X̃ / ⟨X X̃⟩₀. Valid when X X̃ is a scalar,
/// i.e. for versors and blades; use Multivector<T>::inverse() otherwise.
template <class T, BladeSet S>
constexpr Mv<T, S> versor_inverse(const Mv<T, S>& a) { return ~a / norm2(a); }

namespace detail {
/// max(m, |x|) that keeps a NaN once it has seen one (std::fmax drops NaN).
template <class T>
constexpr T nan_max_abs(T m, T x) {
  const T a = x < T(0) ? -x : x;
  return (a > m || a != a) ? a : m;
}
}  // namespace detail

/// Largest absolute coefficient (for tolerances in tests and checks); NaN
/// when any coefficient is NaN, so `max_abs(x) <= tol` rejects a NaN.
template <class T, BladeSet S>
constexpr T max_abs(const Mv<T, S>& a) {
  T m = 0;
  for (int i = 0; i < Mv<T, S>::size; ++i) m = detail::nan_max_abs(m, a[i]);
  return m;
}

/// True when every coefficient is finite.
template <class T, BladeSet S>
bool is_finite(const Mv<T, S>& a) {
  for (int i = 0; i < Mv<T, S>::size; ++i)
    if (!std::isfinite(a[i])) return false;
  return true;
}

}  // namespace horopter::cga
