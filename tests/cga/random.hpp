#pragma once
// Random multivectors and geometry for the cga tests (fixed seeds).
#include <array>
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

template <class T, BladeSet S>
T max_diff(const Mv<T, S>& a, const Mv<T, S>& b) {
  T m = 0;
  for (int i = 0; i < Mv<T, S>::size; ++i) m = std::fmax(m, std::fabs(a[i] - b[i]));
  return m;
}
template <class T>
T max_diff(const Multivector<T>& a, const Multivector<T>& b) { return (a - b).max_abs(); }
template <class T>
T max_diff(const Vec3<T>& a, const Vec3<T>& b) {
  return std::fmax(std::fabs(a.x - b.x), std::fmax(std::fabs(a.y - b.y), std::fabs(a.z - b.z)));
}

}  // namespace horopter::cga::test
