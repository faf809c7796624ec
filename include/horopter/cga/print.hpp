#pragma once
/// @file
/// Printing with blade names for debugging and docs: sparse multivectors in
/// the null basis (e0, einf), the dense type in the e± basis, and to_string()
/// of either in either basis.

#include <ostream>
#include <sstream>
#include <string>

#include "horopter/cga/multivector.hpp"
#include "horopter/cga/mv.hpp"

namespace horopter::cga {

namespace detail {
template <class T>
void print_terms(std::ostream& os, const std::array<T, 32>& c, Basis basis) {
  bool first = true;
  for (unsigned b = 0; b < 32; ++b) {
    if (c[b] == T(0)) continue;
    const T v = c[b];
    if (!first) os << (v < 0 ? " - " : " + ");
    else if (v < 0) os << "-";
    os << (v < 0 ? -v : v);
    if (b != 0) os << "*" << blade_name(basis, b);
    first = false;
  }
  if (first) os << "0";
}
}  // namespace detail

/// e.g. "1*e1 + 2*e2 + 0.5*einf + 1*e0" order by mask.
template <class T, BladeSet S>
std::ostream& operator<<(std::ostream& os, const Mv<T, S>& m) {
  std::array<T, 32> c{};
  for (int i = 0; i < Mv<T, S>::size; ++i) c[detail::set_blade(S, i)] = m[i];
  detail::print_terms(os, c, Basis::null);
  return os;
}
template <class T>
std::ostream& operator<<(std::ostream& os, const Multivector<T>& m) {
  detail::print_terms(os, m.coeffs(), Basis::pm);
  return os;
}

/// Text of a multivector in the chosen basis (the dense form is converted).
template <class T, BladeSet S>
std::string to_string(const Mv<T, S>& m, Basis basis = Basis::null) {
  std::ostringstream os;
  if (basis == Basis::null) os << m;
  else os << to_dense(m);
  return os.str();
}
template <class T>
std::string to_string(const Multivector<T>& m, Basis basis = Basis::pm) {
  std::ostringstream os;
  if (basis == Basis::pm) os << m;
  else os << m.template to_sparse<blades::all>();
  return os.str();
}

}  // namespace horopter::cga
