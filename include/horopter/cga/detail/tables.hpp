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

/// The non-zero results of one blade pair (at most 4 in the null basis).
struct PairTerms {
  int n = 0;
  std::array<unsigned char, 4> blade{};
  std::array<double, 4> coef{};
};

/// Product P of every pair of blades (a, b) of basis B, computed once per
/// translation unit and shared by all the ProductTables (constexpr
/// evaluation is what dominates the compile time of typed GA code).
template <Product P, Basis B>
inline constexpr auto kPairTable = [] {
  std::array<PairTerms, 1024> t{};
  for (unsigned a = 0; a < 32; ++a)
    for (unsigned b = 0; b < 32; ++b) {
      PairTerms& pt = t[a * 32 + b];
      if constexpr (B == Basis::pm) {
        const int s = pm_product(P, a, b);
        if (s != 0) {
          pt.n = 1;
          pt.blade[0] = static_cast<unsigned char>(a ^ b);
          pt.coef[0] = s;
        }
      } else {
        const auto row = blade_product(P, B, a, b);
        for (unsigned k = 0; k < 32; ++k)
          if (row[k] != 0.0) {
            if (pt.n == 4) throw "more than four terms per blade pair";  // not a constant expression: fails to compile
            pt.blade[static_cast<std::size_t>(pt.n)] = static_cast<unsigned char>(k);
            pt.coef[static_cast<std::size_t>(pt.n)] = row[k];
            ++pt.n;
          }
      }
    }
  return t;
}();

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
        const PairTerms& pt = kPairTable<P, B>[set_blade(SA, i) * 32 + set_blade(SB, j)];
        for (int k = 0; k < pt.n; ++k) {
          s.set |= (BladeSet{1} << pt.blade[static_cast<std::size_t>(k)]);
          ++s.n;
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
    std::array<int, 32> slot_of{};
    for (int i = 0; i < n_slots; ++i) slot_of[set_blade(result_set, i)] = i;
    // counting sort of the terms by result slot
    std::array<int, n_slots + 1> count{};
    for (int i = 0; i < set_size(SA); ++i)
      for (int j = 0; j < set_size(SB); ++j) {
        const PairTerms& pt = kPairTable<P, B>[set_blade(SA, i) * 32 + set_blade(SB, j)];
        for (int k = 0; k < pt.n; ++k) ++count[static_cast<std::size_t>(slot_of[pt.blade[static_cast<std::size_t>(k)]] + 1)];
      }
    for (int s = 0; s < n_slots; ++s) count[static_cast<std::size_t>(s + 1)] += count[static_cast<std::size_t>(s)];
    l.offset = count;
    std::array<int, n_slots + 1> fill = count;
    for (int i = 0; i < set_size(SA); ++i)
      for (int j = 0; j < set_size(SB); ++j) {
        const PairTerms& pt = kPairTable<P, B>[set_blade(SA, i) * 32 + set_blade(SB, j)];
        for (int k = 0; k < pt.n; ++k) {
          const int slot = slot_of[pt.blade[static_cast<std::size_t>(k)]];
          l.terms[static_cast<std::size_t>(fill[static_cast<std::size_t>(slot)]++)] =
              ProductTerm{static_cast<unsigned char>(i), static_cast<unsigned char>(j), pt.coef[static_cast<std::size_t>(k)]};
        }
      }
    return l;
  }();
};

/// One result slot: Σ coef·a[ia]·b[ib] over the slot's terms. The terms are
/// constants of a static constexpr table, so the optimiser folds the ±1
/// coefficients away; indexing the table inside one fold (instead of one
/// function template per term) keeps compile times low.
template <class Tab, int Slot, class T, std::size_t... I>
constexpr T product_slot(const T* a, const T* b, std::index_sequence<I...>) {
  constexpr int off = Tab::layout.offset[Slot];
  return (... + (static_cast<T>(Tab::layout.terms[off + static_cast<int>(I)].coef) *
                 (a[Tab::layout.terms[off + static_cast<int>(I)].ia] * b[Tab::layout.terms[off + static_cast<int>(I)].ib])));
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

}  // namespace horopter::cga::detail
