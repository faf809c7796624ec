#pragma once
/// @file
/// Compile-time term lists for the bilinear products of sparse multivectors.
///
/// For a product P of an operand with blade set SA by one with blade set SB
/// (both in basis B), ProductTable lists every structurally non-zero term
/// `coef · a[ia] · b[ib]` of every result blade, sorted by result slot, and
/// the result's blade set. The lists are built by constexpr loops over the
/// blade tables of blade.hpp (no recursive template metaprogramming) and
/// expanded by fold expressions over index sequences in expand_product(),
/// so each product compiles to straight-line code: no runtime table and no
/// branch per term.

#include <array>
#include <cstddef>
#include <utility>

#include "horopter/cga/blade.hpp"

namespace horopter::cga::detail {

struct ProductTerm {
  unsigned char ia = 0;  ///< storage index in the left operand
  unsigned char ib = 0;  ///< storage index in the right operand
  double coef = 0;       ///< structure constant (±1, ±½, ±2, ...)
};

template <Product P, Basis B, BladeSet SA, BladeSet SB>
struct ProductTable {
  struct Stats {
    BladeSet set = 0;
    int n = 0;
  };
  static constexpr Stats stats = [] {
    Stats s{};
    for (int i = 0; i < set_size(SA); ++i) {
      for (int j = 0; j < set_size(SB); ++j) {
        const auto row = blade_product(P, B, set_blade(SA, i), set_blade(SB, j));
        for (unsigned k = 0; k < 32; ++k) {
          if (row[k] != 0.0) {
            s.set |= (BladeSet{1} << k);
            ++s.n;
          }
        }
      }
    }
    return s;
  }();
  static constexpr BladeSet result_set = stats.set;
  static constexpr int n_terms = stats.n;
  static constexpr int n_slots = set_size(result_set);

  struct Layout {
    std::array<ProductTerm, (n_terms > 0 ? n_terms : 1)> terms{};
    std::array<int, n_slots + 1> offset{};
  };
  static constexpr Layout layout = [] {
    Layout l{};
    // counting sort of the terms by result slot
    std::array<int, n_slots + 1> count{};
    for (int i = 0; i < set_size(SA); ++i)
      for (int j = 0; j < set_size(SB); ++j) {
        const auto row = blade_product(P, B, set_blade(SA, i), set_blade(SB, j));
        for (unsigned k = 0; k < 32; ++k)
          if (row[k] != 0.0) ++count[set_index(result_set, k) + 1];
      }
    for (int s = 0; s < n_slots; ++s) count[s + 1] += count[s];
    l.offset = count;
    std::array<int, n_slots + 1> fill = count;
    for (int i = 0; i < set_size(SA); ++i)
      for (int j = 0; j < set_size(SB); ++j) {
        const auto row = blade_product(P, B, set_blade(SA, i), set_blade(SB, j));
        for (unsigned k = 0; k < 32; ++k)
          if (row[k] != 0.0) {
            const int slot = set_index(result_set, k);
            l.terms[fill[slot]++] = ProductTerm{static_cast<unsigned char>(i), static_cast<unsigned char>(j), row[k]};
          }
      }
    return l;
  }();
};

template <class Tab, int K, class T>
constexpr T product_term(const T* a, const T* b) {
  constexpr ProductTerm t = Tab::layout.terms[K];
  if constexpr (t.coef == 1.0) {
    return a[t.ia] * b[t.ib];
  } else if constexpr (t.coef == -1.0) {
    return -(a[t.ia] * b[t.ib]);
  } else {
    return static_cast<T>(t.coef) * (a[t.ia] * b[t.ib]);
  }
}

template <class Tab, int Slot, class T, std::size_t... I>
constexpr T product_slot(const T* a, const T* b, std::index_sequence<I...>) {
  return (... + product_term<Tab, Tab::layout.offset[Slot] + static_cast<int>(I)>(a, b));
}

/// r[slot] = Σ terms of that slot, for every slot of the result.
template <class Tab, class T>
constexpr void expand_product(const T* a, const T* b, T* r) {
  [&]<std::size_t... S>(std::index_sequence<S...>) {
    ((r[S] = product_slot<Tab, static_cast<int>(S)>(
          a, b, std::make_index_sequence<static_cast<std::size_t>(Tab::layout.offset[S + 1] - Tab::layout.offset[S])>{})),
     ...);
  }(std::make_index_sequence<static_cast<std::size_t>(Tab::n_slots)>{});
}

/// Change of basis for a blade set: the blades of the other basis that the
/// blades of S expand into.
constexpr BladeSet null_set_to_pm(BladeSet s) {
  BladeSet r = 0;
  for (unsigned b = 0; b < 32; ++b)
    if (set_has(s, b)) {
      const Expansion e = null_to_pm(b);
      for (int k = 0; k < e.n; ++k) r |= BladeSet{1} << e.t[k].blade;
    }
  return r;
}

}  // namespace horopter::cga::detail
