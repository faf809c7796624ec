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
#include <cstdint>
#include <type_traits>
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

/// A signed blade permutation applied to a product's result, folded into its
/// table: dual (X ↦ X e12345 in the null basis, i.e. X I⁻¹) or undual
/// (X ↦ −X e12345 = X I). Each null blade maps to one blade with ±1, so
/// dual(a ∘ b) keeps the term count of a ∘ b, and the sign lands on each
/// term instead of negating a computed sum (−(x − y) is not y − x for
/// x = y in IEEE arithmetic, so the compiler must keep the negation, and a
/// loop that mixes negated and plain lanes is not vectorised across
/// iterations).
enum class Post : std::uint8_t { none, dual, undual };

/// The terms of blade pair (a, b) under product P followed by Q.
template <Product P, Basis B, Post Q>
constexpr PairTerms pair_terms(unsigned a, unsigned b) {
  const PairTerms& t = kPairTable<P, B>[a * 32 + b];
  if constexpr (Q == Post::none) {
    return t;
  } else {
    static_assert(B == Basis::null, "dual folding is defined for the null basis");
    PairTerms r = t;
    for (int k = 0; k < t.n; ++k) {
      const PairTerms& d = kPairTable<Product::geometric, B>[t.blade[static_cast<std::size_t>(k)] * 32u + 31u];
      if (d.n != 1) throw "dual of a null blade is not one blade";  // not a constant expression: fails to compile
      r.blade[static_cast<std::size_t>(k)] = d.blade[0];
      r.coef[static_cast<std::size_t>(k)] = (Q == Post::dual ? 1.0 : -1.0) * d.coef[0] * t.coef[static_cast<std::size_t>(k)];
    }
    return r;
  }
}

template <Product P, Basis B, BladeSet SA, BladeSet SB, Post Q = Post::none>
struct ProductTable {
  struct Stats {
    BladeSet set = 0;
    int n = 0;
  };
  static constexpr Stats stats = [] {
    Stats s{};
    for (int i = 0; i < set_size(SA); ++i) {
      for (int j = 0; j < set_size(SB); ++j) {
        const PairTerms pt = pair_terms<P, B, Q>(set_blade(SA, i), set_blade(SB, j));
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
        const PairTerms pt = pair_terms<P, B, Q>(set_blade(SA, i), set_blade(SB, j));
        for (int k = 0; k < pt.n; ++k) ++count[static_cast<std::size_t>(slot_of[pt.blade[static_cast<std::size_t>(k)]] + 1)];
      }
    for (int s = 0; s < n_slots; ++s) count[static_cast<std::size_t>(s + 1)] += count[static_cast<std::size_t>(s)];
    l.offset = count;
    std::array<int, n_slots + 1> fill = count;
    for (int i = 0; i < set_size(SA); ++i)
      for (int j = 0; j < set_size(SB); ++j) {
        const PairTerms pt = pair_terms<P, B, Q>(set_blade(SA, i), set_blade(SB, j));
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
template <class Tab, int Slot, class A, class B, std::size_t... I>
constexpr auto product_slot(const A& a, const B& b, std::index_sequence<I...>) {
  using T = std::remove_cvref_t<decltype(a[0])>;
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

/// The same sums returned by value, the operands taken by reference to their
/// arrays: a chain of products (a wedge, then a dual) then leaves no
/// temporary whose address is taken, so GCC keeps the intermediate in
/// registers and can vectorise a loop of such chains across iterations
/// (through a pointer to a stack temporary it cannot).
template <class Tab, class T, std::size_t NA, std::size_t NB>
constexpr std::array<T, static_cast<std::size_t>(Tab::n_slots)> expand_product(const std::array<T, NA>& a,
                                                                               const std::array<T, NB>& b) {
  return [&]<std::size_t... S>(std::index_sequence<S...>) {
    return std::array<T, sizeof...(S)>{product_slot<Tab, static_cast<int>(S)>(
        a, b, std::make_index_sequence<static_cast<std::size_t>(Tab::layout.offset[S + 1] - Tab::layout.offset[S])>{})...};
  }(std::make_index_sequence<static_cast<std::size_t>(Tab::n_slots)>{});
}

}  // namespace horopter::cga::detail
