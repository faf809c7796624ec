#pragma once
// Random multivectors and geometry for the cga tests (fixed seeds), and the
// comparison helpers every cga test uses.
//
// Every helper here returns NaN as soon as one compared value is NaN (and
// +inf for an infinite difference), so `EXPECT_LE(max_diff(a, b), tol)`
// fails on a NaN result: a max over |a − b| written with std::fmax would
// drop the NaN and pass (ComparisonHelpers.FailOnNaN proves they do not).
#include <array>
#include <cmath>
#include <limits>
#include <random>

#include "horopter/cga.hpp"

namespace horopter::cga::test {

template <class T>
struct Rng {
  std::mt19937_64 gen;
  explicit Rng(unsigned seed) : gen(seed) {}
  T uniform(T a = T(-1), T b = T(1)) { return std::uniform_real_distribution<T>(a, b)(gen); }
  Vec3<T> vec3(T s = T(1)) { return {uniform(-s, s), uniform(-s, s), uniform(-s, s)}; }
  Vec3<T> unit3() {
    Vec3<T> v;
    do v = vec3(); while (squared_norm(v) < T(0.01));
    return normalized(v);
  }
  template <BladeSet S>
  Mv<T, S> mv() {
    Mv<T, S> m;
    for (int i = 0; i < Mv<T, S>::size; ++i) m[i] = uniform();
    return m;
  }
  Multivector<T> dense() {
    std::array<T, 32> c{};
    for (auto& x : c) x = uniform();
    return Multivector<T>(c);
  }
  Rotor<T> rotor_() { return rotor(unit3(), uniform(T(-3), T(3))); }
  Motor<T> motor_(T s = T(2)) { return Motor<T>(rotor_(), vec3(s)); }
};

/// max(m, x) that keeps a NaN once it has seen one.
template <class T>
constexpr T nan_max(T m, T x) {
  return (x > m || x != x) ? x : m;
}
/// max over i of |a[i] − b[i]| for n values, NaN if any is NaN.
template <class T, class A, class B>
T max_abs_diff(const A& a, const B& b, int n) {
  T m = 0;
  for (int i = 0; i < n; ++i) {
    const T d = std::fabs(a[i] - b[i]);
    if (d != d) return std::numeric_limits<T>::quiet_NaN();
    m = nan_max(m, d);
  }
  return m;
}

template <class T, BladeSet S>
T max_diff(const Mv<T, S>& a, const Mv<T, S>& b) { return max_abs_diff<T>(a, b, Mv<T, S>::size); }
template <class T>
T max_diff(const Multivector<T>& a, const Multivector<T>& b) { return max_abs_diff<T>(a, b, 32); }
template <class T>
T max_diff(const Vec3<T>& a, const Vec3<T>& b) { return max_abs_diff<T>(a, b, 3); }
template <class T, int R, int C>
T max_diff(const Mat<T, R, C>& a, const Mat<T, R, C>& b) { return max_abs_diff<T>(a.a, b.a, R * C); }
template <class T>
T max_diff(const Twist<T>& a, const Twist<T>& b) { return max_abs_diff<T>(a, b, 6); }

/// Largest |entry| of a matrix, NaN if any entry is NaN.
template <class T, int R, int C>
T max_entry(const Mat<T, R, C>& a) {
  T m = 0;
  for (T x : a.a) m = nan_max(m, std::fabs(x));
  return m;
}

/// The Jacobian criterion of the cga tests: max |analytic − numeric| relative
/// to max(1, max |analytic|); NaN when either holds a NaN.
template <class T, int R, int C>
T jacobian_error(const Mat<T, R, C>& analytic, const Mat<T, R, C>& numeric) {
  return max_diff(analytic, numeric) / nan_max(T(1), max_entry(analytic));
}

/// Distance between two rigid motions (not between coefficients: M and −M are
/// the same motion): max over the rotation-matrix entries and the translation.
template <class T>
T motion_diff(const Motor<T>& a, const Motor<T>& b) {
  return nan_max(max_diff(a.rotation_matrix(), b.rotation_matrix()), max_diff(a.translation(), b.translation()));
}

}  // namespace horopter::cga::test
