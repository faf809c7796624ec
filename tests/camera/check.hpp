#pragma once
// Comparison helpers that fail on NaN, central differences, random cameras and poses.
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <string>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "horopter/camera/pinhole.hpp"
#include "horopter/cga/motor.hpp"
#include "horopter/cga/rotor.hpp"
#include "horopter/error.hpp"

namespace horopter::camera::test {

/// max |a − b| over the coefficients; +inf when a size differs or any
/// coefficient of either is NaN (so a NaN never passes a bound).
template <class A, class B>
double max_abs_diff(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return std::numeric_limits<double>::infinity();
  double m = 0;
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    for (Eigen::Index j = 0; j < a.cols(); ++j) {
      const double d = std::abs(static_cast<double>(a(i, j)) - static_cast<double>(b(i, j)));
      if (!(d <= m)) m = std::isnan(d) ? std::numeric_limits<double>::infinity() : d;
    }
  return m;
}

/// max |a| (+inf on NaN).
template <class A>
double max_abs(const Eigen::MatrixBase<A>& a) {
  return max_abs_diff(a, Eigen::Matrix<typename A::Scalar, A::RowsAtCompileTime, A::ColsAtCompileTime>::Zero(
                             a.rows(), a.cols()));
}

/// |a − b| ≤ tol coefficient-wise; fails on NaN.
template <class A, class B>
::testing::AssertionResult near(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b, double tol) {
  const double d = max_abs_diff(a, b);
  if (d <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "max |a - b| = " << d << " > " << tol << "\na =\n" << a << "\nb =\n" << b;
}

/// Distance of two poses by what they do: max over |R_a − R_b| and |t_a − t_b|
/// (M and −M are the same pose); +inf on NaN.
template <class T>
double pose_diff(const cga::Motor<T>& a, const cga::Motor<T>& b) {
  const auto Ra = a.rotation_matrix(), Rb = b.rotation_matrix();
  const auto ta = a.translation(), tb = b.translation();
  Eigen::Matrix<double, 12, 1> da, db;
  for (int i = 0; i < 9; ++i) {
    da[i] = Ra.a[static_cast<std::size_t>(i)];
    db[i] = Rb.a[static_cast<std::size_t>(i)];
  }
  for (int i = 0; i < 3; ++i) {
    da[9 + i] = ta[i];
    db[9 + i] = tb[i];
  }
  return max_abs_diff(da, db);
}

/// Central differences of f: R^n -> R^m at x, step h (per coordinate, scaled by max(1, |x_i|)).
inline Eigen::MatrixXd numdiff(const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& f,
                               const Eigen::VectorXd& x, double h = 1e-6) {
  const Eigen::VectorXd f0 = f(x);
  Eigen::MatrixXd J(f0.size(), x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double hi = h * std::fmax(1.0, std::abs(x[i]));
    Eigen::VectorXd xp = x, xm = x;
    xp[i] += hi;
    xm[i] -= hi;
    J.col(i) = (f(xp) - f(xm)) / (2 * hi);
  }
  return J;
}

/// Analytic Jacobian against central differences: max |Δ| ≤ rel · max(1, max |J|).
inline ::testing::AssertionResult jacobian_matches(const Eigen::MatrixXd& analytic, const Eigen::MatrixXd& numeric,
                                                   double rel = 1e-6) {
  const double scale = std::fmax(1.0, max_abs(analytic));
  const double d = max_abs_diff(analytic, numeric);
  if (d <= rel * scale) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "max |analytic - numeric| = " << d << " > " << rel * scale << "\nanalytic\n"
                                       << analytic << "\nnumeric\n" << numeric;
}

/// what() of the exception of type E that f throws, or "(no <E>)".
template <class E = InvalidArgument, class F>
std::string message_of(F&& f) {
  try {
    (void)f();
  } catch (const E& e) {
    return e.what();
  }
  return "(no exception)";
}

struct Rng {
  std::mt19937_64 g;
  explicit Rng(unsigned seed) : g(seed) {}
  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(g); }
  int integer(int a, int b) { return std::uniform_int_distribution<int>(a, b)(g); }
  cga::Vec3d unit3() {
    cga::Vec3d v;
    do v = {uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)};
    while (cga::squared_norm(v) < 0.01);
    return cga::normalized(v);
  }
  cga::Motord motor(double tmax, double max_angle = 3.1) {
    return cga::Motord(cga::rotor(unit3(), uniform(-max_angle, max_angle)),
                       cga::Vec3d{uniform(-tmax, tmax), uniform(-tmax, tmax), uniform(-tmax, tmax)});
  }
  /// A camera as calibrations give them: size 320..2000 px, fx = (0.5..1.5) w (a horizontal
  /// field of view of 37..90°), fy within 10 %, principal point within 10 % of the centre,
  /// distortion of real lenses (|k1| ≤ 0.4, |k2| ≤ 0.2, |p| ≤ 0.01, |k3| ≤ 0.1).
  PinholeCamerad camera(bool distorted = true, double skew = 0) {
    const int w = integer(320, 2000), h = integer(240, 1500);
    const double fx = w * uniform(0.5, 1.5), fy = fx * uniform(0.9, 1.1);
    const Intrinsics<double> k{fx, fy, (w - 1) / 2.0 + uniform(-0.1, 0.1) * w, (h - 1) / 2.0 + uniform(-0.1, 0.1) * h,
                               skew};
    Distortion<double> d;
    if (distorted)
      d = {uniform(-0.4, 0.4), uniform(-0.2, 0.2), uniform(-0.01, 0.01), uniform(-0.01, 0.01), uniform(-0.1, 0.1)};
    return PinholeCamerad(w, h, k, d);
  }
  /// A point in front of the camera whose normalised coordinates lie within |x|, |y| ≤ r, depth in [zmin, zmax].
  Eigen::Vector3d point(double r, double zmin, double zmax) {
    const double z = uniform(zmin, zmax);
    return {uniform(-r, r) * z, uniform(-r, r) * z, z};
  }
};

}  // namespace horopter::camera::test
