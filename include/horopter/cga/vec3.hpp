#pragma once
/// @file
/// Small Euclidean helpers of the algebra core (standard library only):
/// Vec3<T>, row-major Mat<T,R,C> (Jacobians), Mat3<T>.

#include <array>
#include <cmath>
#include <cstddef>

namespace horopter::cga {

/// A Euclidean 3-vector. Aggregate: Vec3<double>{1, 2, 3}.
template <class T = double>
struct Vec3 {
  T x = 0, y = 0, z = 0;

  constexpr T operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
  constexpr T& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
  constexpr Vec3& operator+=(const Vec3& o) { x += o.x; y += o.y; z += o.z; return *this; }
  constexpr Vec3& operator-=(const Vec3& o) { x -= o.x; y -= o.y; z -= o.z; return *this; }
  constexpr Vec3& operator*=(T s) { x *= s; y *= s; z *= s; return *this; }
  friend constexpr Vec3 operator+(Vec3 a, const Vec3& b) { return a += b; }
  friend constexpr Vec3 operator-(Vec3 a, const Vec3& b) { return a -= b; }
  friend constexpr Vec3 operator-(const Vec3& a) { return {-a.x, -a.y, -a.z}; }
  friend constexpr Vec3 operator*(Vec3 a, T s) { return a *= s; }
  friend constexpr Vec3 operator*(T s, Vec3 a) { return a *= s; }
  friend constexpr Vec3 operator/(Vec3 a, T s) { return a *= (T(1) / s); }
  friend constexpr bool operator==(const Vec3&, const Vec3&) = default;
};

template <class T> constexpr T dot(const Vec3<T>& a, const Vec3<T>& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
template <class T> constexpr Vec3<T> cross(const Vec3<T>& a, const Vec3<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class T> constexpr T squared_norm(const Vec3<T>& a) { return dot(a, a); }
template <class T> T norm(const Vec3<T>& a) { return std::sqrt(dot(a, a)); }
template <class T> Vec3<T> normalized(const Vec3<T>& a) { return a / norm(a); }
template <class T> bool is_finite(const Vec3<T>& a) {
  return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
}

/// Row-major R×C matrix, for Jacobians (J(i, j) = ∂out_i/∂in_j).
template <class T, int R, int C>
struct Mat {
  std::array<T, static_cast<std::size_t>(R * C)> a{};
  static constexpr int rows = R, cols = C;
  constexpr T& operator()(int i, int j) { return a[static_cast<std::size_t>(i * C + j)]; }
  constexpr T operator()(int i, int j) const { return a[static_cast<std::size_t>(i * C + j)]; }
  constexpr T* data() { return a.data(); }
  constexpr const T* data() const { return a.data(); }
  static constexpr Mat identity() {
    Mat m;
    for (int i = 0; i < (R < C ? R : C); ++i) m(i, i) = T(1);
    return m;
  }
  /// Copy a block into this matrix at (r0, c0).
  template <int R2, int C2>
  constexpr void set_block(int r0, int c0, const Mat<T, R2, C2>& b) {
    for (int i = 0; i < R2; ++i)
      for (int j = 0; j < C2; ++j) (*this)(r0 + i, c0 + j) = b(i, j);
  }
  template <int R2, int C2>
  [[nodiscard]] constexpr Mat<T, R2, C2> block(int r0, int c0) const {
    Mat<T, R2, C2> b;
    for (int i = 0; i < R2; ++i)
      for (int j = 0; j < C2; ++j) b(i, j) = (*this)(r0 + i, c0 + j);
    return b;
  }
  friend constexpr Mat operator+(Mat x, const Mat& y) {
    for (std::size_t i = 0; i < x.a.size(); ++i) x.a[i] += y.a[i];
    return x;
  }
  friend constexpr Mat operator-(Mat x, const Mat& y) {
    for (std::size_t i = 0; i < x.a.size(); ++i) x.a[i] -= y.a[i];
    return x;
  }
  friend constexpr Mat operator*(Mat x, T s) {
    for (auto& v : x.a) v *= s;
    return x;
  }
  friend constexpr Mat operator-(Mat x) {
    for (auto& v : x.a) v = -v;
    return x;
  }
};

template <class T, int R, int K, int C>
constexpr Mat<T, R, C> operator*(const Mat<T, R, K>& x, const Mat<T, K, C>& y) {
  Mat<T, R, C> r;
  for (int i = 0; i < R; ++i)
    for (int k = 0; k < K; ++k)
      for (int j = 0; j < C; ++j) r(i, j) += x(i, k) * y(k, j);
  return r;
}
template <class T, int R, int C>
constexpr Mat<T, C, R> transpose(const Mat<T, R, C>& x) {
  Mat<T, C, R> r;
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < C; ++j) r(j, i) = x(i, j);
  return r;
}

template <class T = double>
using Mat3 = Mat<T, 3, 3>;

template <class T>
constexpr Vec3<T> operator*(const Mat3<T>& m, const Vec3<T>& v) {
  return {m(0, 0) * v.x + m(0, 1) * v.y + m(0, 2) * v.z, m(1, 0) * v.x + m(1, 1) * v.y + m(1, 2) * v.z,
          m(2, 0) * v.x + m(2, 1) * v.y + m(2, 2) * v.z};
}

/// Skew matrix: hat(a) b = a × b.
template <class T>
constexpr Mat3<T> hat(const Vec3<T>& a) {
  Mat3<T> m;
  m(0, 1) = -a.z; m(0, 2) = a.y;
  m(1, 0) = a.z;  m(1, 2) = -a.x;
  m(2, 0) = -a.y; m(2, 1) = a.x;
  return m;
}

using Vec3d = Vec3<double>;
using Vec3f = Vec3<float>;

}  // namespace horopter::cga
