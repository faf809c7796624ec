#pragma once
/// @file
/// Basis blades of G(4,1) and the two bases Horopter uses.
///
/// A blade is a 5-bit mask. Two bases share that mask layout:
///
/// - the **diagonal basis** (Basis::pm), the reference order (docs/conventions.md): bit 0 = e1, bit 1 = e2,
///   bit 2 = e3, bit 3 = e+, bit 4 = e−, with e1² = e2² = e3² = e+² = 1 and
///   e−² = −1. The dense Multivector<T> stores its 32 coefficients in this
///   order (index 0 = scalar, index 31 = e12345).
/// - the **null basis** (Basis::null): bit 3 = e0 = ½(e− − e+), bit 4 = e∞ =
///   e− + e+, so e0² = e∞² = 0 and e0·e∞ = −1. The sparse types (Mv<T, Set>
///   and the named entities) store this basis: a translator has 4
///   coefficients and a motor 8, instead of 7 and 12. A null blade is the outer product of its vectors in
///   increasing bit order, e.g. mask 0b11001 = e1∧e0∧e∞.
///
/// The change of basis acts blade by blade on the {e0,e∞}/{e+,e−} part only:
///
///     e0    = ½e− − ½e+          e+ = ½e∞ − e0
///     e∞    =  e− +  e+          e− = ½e∞ + e0
///     e0∧e∞ = −e+∧e−             e+∧e− = −e0∧e∞
///
/// so conversions are exact up to the rounding of one addition.
///
/// Everything here is constexpr: the product tables of the sparse types are
/// generated from these functions at compile time.

#include <array>
#include <bit>
#include <cstdint>
#include <string_view>

namespace horopter::cga {

/// Which basis a blade mask refers to.
enum class Basis : std::uint8_t { pm, null };

/// A set of blades: bit k set <=> blade with mask k is present.
using BladeSet = std::uint32_t;

namespace detail {

/// Grade of a blade (number of basis vectors).
constexpr int grade(unsigned blade) { return std::popcount(blade); }

/// Sign of reordering the product of basis blades a*b into canonical order
/// (number of transpositions needed), ignoring the metric.
constexpr int reorder_sign(unsigned a, unsigned b) {
  a >>= 1;
  int swaps = 0;
  while (a != 0) {
    swaps += std::popcount(a & b);
    a >>= 1;
  }
  return (swaps & 1) ? -1 : 1;
}

/// Geometric product of two diagonal-basis blades: sign (±1) of the result
/// blade a^b, including e−² = −1.
constexpr int pm_product_sign(unsigned a, unsigned b) {
  int s = reorder_sign(a, b);
  if ((a & b & 16u) != 0) s = -s;  // e−e− = −1
  return s;
}

/// A blade with a coefficient (used for basis expansions and term lists).
struct BladeTerm {
  unsigned blade = 0;
  double coef = 0;
};

/// Up to two blades: the expansion of one blade in the other basis.
struct Expansion {
  std::array<BladeTerm, 2> t{};
  int n = 0;
};

/// Null blade -> diagonal blades (see the file comment).
constexpr Expansion null_to_pm(unsigned blade) {
  const unsigned e = blade & 7u;
  switch (blade >> 3) {
    case 0: return {{{{e, 1.0}, {0, 0}}}, 1};
    case 1: return {{{{e | 16u, 0.5}, {e | 8u, -0.5}}}, 2};   // e0 = ½e− − ½e+
    case 2: return {{{{e | 16u, 1.0}, {e | 8u, 1.0}}}, 2};    // e∞ = e− + e+
    default: return {{{{e | 24u, -1.0}, {0, 0}}}, 1};         // e0∧e∞ = −e+∧e−
  }
}

/// Diagonal blade -> null blades (see the file comment).
constexpr Expansion pm_to_null(unsigned blade) {
  const unsigned e = blade & 7u;
  switch (blade >> 3) {
    case 0: return {{{{e, 1.0}, {0, 0}}}, 1};
    case 1: return {{{{e | 16u, 0.5}, {e | 8u, -1.0}}}, 2};   // e+ = ½e∞ − e0
    case 2: return {{{{e | 16u, 0.5}, {e | 8u, 1.0}}}, 2};    // e− = ½e∞ + e0
    default: return {{{{e | 24u, -1.0}, {0, 0}}}, 1};         // e+∧e− = −e0∧e∞
  }
}

/// The bilinear products, defined blade by blade in the diagonal basis:
/// geometric, outer (A∧B = ⟨AB⟩_{a+b}), left contraction (A⌋B = ⟨AB⟩_{b−a},
/// zero when a > b), right contraction (A⌊B = ⟨AB⟩_{a−b}), scalar (⟨AB⟩₀).
enum class Product : std::uint8_t { geometric, outer, left, right, scalar };

/// Product of two diagonal blades: coefficient (0, ±1) of blade a^b.
constexpr int pm_product(Product p, unsigned a, unsigned b) {
  const unsigned r = a ^ b;
  const int ga = grade(a), gb = grade(b), gr = grade(r);
  bool keep = true;
  switch (p) {
    case Product::geometric: keep = true; break;
    case Product::outer: keep = gr == ga + gb; break;
    case Product::left: keep = gr == gb - ga; break;
    case Product::right: keep = gr == ga - gb; break;
    case Product::scalar: keep = gr == 0; break;
  }
  return keep ? pm_product_sign(a, b) : 0;
}

/// All products of two blades of basis B, as a dense array over result blades.
constexpr std::array<double, 32> blade_product(Product p, Basis basis, unsigned a, unsigned b) {
  std::array<double, 32> out{};
  if (basis == Basis::pm) {
    out[a ^ b] = pm_product(p, a, b);
    return out;
  }
  const Expansion ea = null_to_pm(a), eb = null_to_pm(b);
  for (int i = 0; i < ea.n; ++i) {
    for (int j = 0; j < eb.n; ++j) {
      const int s = pm_product(p, ea.t[i].blade, eb.t[j].blade);
      if (s == 0) continue;
      const double c = s * ea.t[i].coef * eb.t[j].coef;
      const Expansion er = pm_to_null(ea.t[i].blade ^ eb.t[j].blade);
      for (int k = 0; k < er.n; ++k) out[er.t[k].blade] += c * er.t[k].coef;
    }
  }
  return out;
}

/// Sign that reverse (~), grade involution (^) and Clifford conjugation apply
/// to a blade of grade g.
constexpr int reverse_sign(int g) { return ((g * (g - 1) / 2) & 1) ? -1 : 1; }
constexpr int involution_sign(int g) { return (g & 1) ? -1 : 1; }
constexpr int conjugate_sign(int g) { return reverse_sign(g) * involution_sign(g); }

/// Number of blades of a set, and the storage index of blade k in it.
constexpr int set_size(BladeSet s) { return std::popcount(s); }
constexpr int set_index(BladeSet s, unsigned k) {
  return std::popcount(s & ((k == 0) ? 0u : ((1u << k) - 1u)));
}
constexpr bool set_has(BladeSet s, unsigned k) { return ((s >> k) & 1u) != 0; }

/// The k-th blade (in increasing mask order) of a set.
constexpr unsigned set_blade(BladeSet s, int k) {
  for (unsigned b = 0; b < 32; ++b) {
    if (set_has(s, b)) {
      if (k == 0) return b;
      --k;
    }
  }
  return 0;
}

/// Blades of a given grade.
constexpr BladeSet grade_set(int g) {
  BladeSet s = 0;
  for (unsigned b = 0; b < 32; ++b)
    if (grade(b) == g) s |= (1u << b);
  return s;
}

}  // namespace detail

/// Named blade sets of the null basis (bit 3 = e0, bit 4 = e∞).
namespace blades {
inline constexpr unsigned e1 = 1, e2 = 2, e3 = 4, e0 = 8, einf = 16;
inline constexpr unsigned e12 = e1 | e2, e13 = e1 | e3, e23 = e2 | e3, e123 = e1 | e2 | e3;
inline constexpr unsigned e1inf = e1 | einf, e2inf = e2 | einf, e3inf = e3 | einf, e123inf = e123 | einf;
inline constexpr unsigned e0inf = e0 | einf;
inline constexpr unsigned e12inf = e12 | einf, e13inf = e13 | einf, e23inf = e23 | einf;
constexpr BladeSet bit(unsigned b) { return BladeSet{1} << b; }
inline constexpr BladeSet all = 0xFFFFFFFFu;
inline constexpr BladeSet scalar = bit(0);
inline constexpr BladeSet vector = detail::grade_set(1);
inline constexpr BladeSet bivector = detail::grade_set(2);
inline constexpr BladeSet trivector = detail::grade_set(3);
inline constexpr BladeSet quadvector = detail::grade_set(4);
inline constexpr BladeSet pseudoscalar = bit(31);
inline constexpr BladeSet even = scalar | bivector | quadvector;
inline constexpr BladeSet odd = vector | trivector | pseudoscalar;
inline constexpr BladeSet euclidean_vector = bit(e1) | bit(e2) | bit(e3);
inline constexpr BladeSet rotor = scalar | bit(e12) | bit(e13) | bit(e23);
inline constexpr BladeSet translator = scalar | bit(e1inf) | bit(e2inf) | bit(e3inf);
inline constexpr BladeSet motor = rotor | bit(e1inf) | bit(e2inf) | bit(e3inf) | bit(e123inf);
inline constexpr BladeSet dilator = scalar | bit(e0inf);
inline constexpr BladeSet transversor = scalar | bit(e1 | e0) | bit(e2 | e0) | bit(e3 | e0);
inline constexpr BladeSet plane = euclidean_vector | bit(einf);
inline constexpr BladeSet flat_point = bit(e1inf) | bit(e2inf) | bit(e3inf) | bit(e0inf);
inline constexpr BladeSet line = bit(e12 | einf) | bit(e13 | einf) | bit(e23 | einf) | bit(e1 | e0 | einf) |
                                 bit(e2 | e0 | einf) | bit(e3 | e0 | einf);
}  // namespace blades

namespace detail {
/// Names of the 32 blades, in each basis.
constexpr std::string_view blade_name(Basis basis, unsigned b) {
  constexpr std::array<std::string_view, 32> pm = {
      "1",      "e1",     "e2",     "e12",    "e3",     "e13",    "e23",     "e123",
      "e+",     "e1+",    "e2+",    "e12+",   "e3+",    "e13+",   "e23+",    "e123+",
      "e-",     "e1-",    "e2-",    "e12-",   "e3-",    "e13-",   "e23-",    "e123-",
      "e+-",    "e1+-",   "e2+-",   "e12+-",  "e3+-",   "e13+-",  "e23+-",   "e123+-"};
  constexpr std::array<std::string_view, 32> nl = {
      "1",      "e1",     "e2",     "e12",    "e3",     "e13",    "e23",     "e123",
      "e0",     "e10",    "e20",    "e120",   "e30",    "e130",   "e230",    "e1230",
      "einf",   "e1inf",  "e2inf",  "e12inf", "e3inf",  "e13inf", "e23inf",  "e123inf",
      "e0inf",  "e10inf", "e20inf", "e120inf","e30inf", "e130inf","e230inf", "e1230inf"};
  return basis == Basis::pm ? pm[b & 31u] : nl[b & 31u];
}
}  // namespace detail

}  // namespace horopter::cga
