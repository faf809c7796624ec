// Every Jacobian of the core against central numerical differences:
// max-abs difference <= 1e-6 · max(1, max-abs entry).
#include <gtest/gtest.h>

#include "random.hpp"

using namespace horopter::cga;
using horopter::cga::test::Rng;

namespace {

template <int R, int C>
void expect_jacobian_near(const Mat<double, R, C>& analytic, const Mat<double, R, C>& numeric, const char* what) {
  // NaN in either fails (horopter::cga::test::jacobian_error keeps NaN)
  EXPECT_LE(horopter::cga::test::jacobian_error(analytic, numeric), 1e-6) << what;
}

// Step of the central differences: 1e-5 keeps truncation (~h²) and the rounding noise of
// log() (~1e-13/h) both far below the 1e-6 criterion.
constexpr double kH = 1e-5;

Twist<double> unit_twist(int k, double h) {
  Twist<double> d;
  d[k] = h;
  return d;
}
template <class F>
Mat6<double> numeric_6x6(F f) {
  Mat6<double> J;
  for (int k = 0; k < 6; ++k) {
    const Twist<double> a = f(unit_twist(k, kH)), b = f(unit_twist(k, -kH));
    for (int i = 0; i < 6; ++i) J(i, k) = (a[i] - b[i]) / (2 * kH);
  }
  return J;
}

}  // namespace

TEST(Jacobians, TransformPointWrtPointAndMotor) {
  Rng<double> rng(41);
  for (int n = 0; n < 20; ++n) {
    const auto m = rng.motor_(2);
    const Vec3d x = rng.vec3(3);
    Mat3<double> J_y_x;
    Mat<double, 3, 6> J_y_M;
    transform(m, x, &J_y_x, &J_y_M);
    Mat3<double> Nx;
    Mat<double, 3, 6> NM;
    for (int k = 0; k < 3; ++k) {
      Vec3d xp = x, xm = x;
      xp[k] += kH;
      xm[k] -= kH;
      const Vec3d d = (m.transform(xp) - m.transform(xm)) / (2 * kH);
      for (int i = 0; i < 3; ++i) Nx(i, k) = d[i];
    }
    for (int k = 0; k < 6; ++k) {
      const Vec3d d = (rplus(m, unit_twist(k, kH)).transform(x) - rplus(m, unit_twist(k, -kH)).transform(x)) / (2 * kH);
      for (int i = 0; i < 3; ++i) NM(i, k) = d[i];
    }
    expect_jacobian_near(J_y_x, Nx, "J_y_x");
    expect_jacobian_near(J_y_M, NM, "J_y_M");
  }
}

TEST(Jacobians, CompositionInverseAdjoint) {
  Rng<double> rng(42);
  for (int n = 0; n < 20; ++n) {
    const auto a = rng.motor_(2), b = rng.motor_(2);
    Mat6<double> J_C_A, J_C_B, J_inv;
    const auto c = compose(a, b, &J_C_A, &J_C_B);
    expect_jacobian_near(J_C_A, numeric_6x6([&](const Twist<double>& d) { return rminus(compose(rplus(a, d), b), c); }), "J_C_A");
    expect_jacobian_near(J_C_B, numeric_6x6([&](const Twist<double>& d) { return rminus(compose(a, rplus(b, d)), c); }), "J_C_B");
    const auto ai = inverse(a, &J_inv);
    expect_jacobian_near(J_inv, numeric_6x6([&](const Twist<double>& d) { return rminus(rplus(a, d).inverse(), ai); }), "J_inv");
    // adjoint: log(M exp(ξ) M⁻¹) = Ad(M) ξ (numerical derivative at 0)
    expect_jacobian_near(adjoint(a), numeric_6x6([&](const Twist<double>& d) { return log(a * exp(d) * a.inverse()); }), "Ad");
  }
}

TEST(Jacobians, ExpAndLogRightAndLeft) {
  Rng<double> rng(43);
  for (int n = 0; n < 30; ++n) {
    // include small angles (series branches) and large ones
    const double scale = n < 5 ? 1e-5 : (n < 10 ? 1e-2 : 1.5);
    const Twist<double> xi{rng.vec3(2), rng.vec3(scale)};
    Mat6<double> Jr;
    const auto m = exp(xi, &Jr);
    // right: exp(ξ + δ) ≈ exp(ξ) exp(Jr δ)
    expect_jacobian_near(Jr, numeric_6x6([&](const Twist<double>& d) { return rminus(exp(xi + d), m); }), "Jr");
    // left: exp(ξ + δ) ≈ exp(Jl δ) exp(ξ)
    expect_jacobian_near(left_jacobian(xi),
                         numeric_6x6([&](const Twist<double>& d) { return log(exp(xi + d) * m.inverse()); }), "Jl");
    // log: J = Jr⁻¹
    Mat6<double> Jlog;
    log(m, &Jlog);
    Mat6<double> Nlog;
    for (int k = 0; k < 6; ++k) {
      const Twist<double> a = log(rplus(m, unit_twist(k, kH))), b = log(rplus(m, unit_twist(k, -kH)));
      for (int i = 0; i < 6; ++i) Nlog(i, k) = (a[i] - b[i]) / (2 * kH);
    }
    expect_jacobian_near(Jlog, Nlog, ("Jlog n=" + std::to_string(n) + " theta=" + std::to_string(norm(xi.omega))).c_str());
    // inverses are inverses
    const auto I1 = right_jacobian(xi) * right_jacobian_inverse(xi);
    const auto I2 = left_jacobian(xi) * left_jacobian_inverse(xi);
    expect_jacobian_near(I1, Mat6<double>::identity(), "Jr Jr^-1");
    expect_jacobian_near(I2, Mat6<double>::identity(), "Jl Jl^-1");
  }
}

// The public SO(3) Jacobians against the rotors' own numerical derivatives:
// Exp(ω + δ) ≈ Exp(Jl δ) Exp(ω) ≈ Exp(ω) Exp(Jr δ), small and large angles,
// both signs of the rotation.
TEST(Jacobians, So3LeftAndRightJacobians) {
  Rng<double> rng(45);
  for (int n = 0; n < 30; ++n) {
    const double scale = n < 5 ? 1e-5 : (n < 10 ? 1e-2 : 1.5);
    const Vec3d w = rng.vec3(scale) * (n % 2 == 0 ? 1.0 : -1.0);
    const Rotor<double> r = exp_rotor(w);
    Mat3<double> Nl, Nr;
    for (int k = 0; k < 3; ++k) {
      Vec3d d{};
      d[k] = kH;
      const Vec3d l = (log(exp_rotor(w + d) * r.inverse()) - log(exp_rotor(w - d) * r.inverse())) / (2 * kH);
      const Vec3d g = (log(r.inverse() * exp_rotor(w + d)) - log(r.inverse() * exp_rotor(w - d))) / (2 * kH);
      for (int i = 0; i < 3; ++i) {
        Nl(i, k) = l[i];
        Nr(i, k) = g[i];
      }
    }
    const Mat3<double> Jl = so3_left_jacobian(w), Jr = so3_right_jacobian(w);
    expect_jacobian_near(Jl, Nl, "so3 Jl");
    expect_jacobian_near(Jr, Nr, "so3 Jr");
    expect_jacobian_near(Jr, transpose(Jl), "Jr = Jl^T");
    expect_jacobian_near(Jl * so3_left_jacobian_inverse(w), Mat3<double>::identity(), "Jl Jl^-1");
    expect_jacobian_near(Jr * so3_right_jacobian_inverse(w), Mat3<double>::identity(), "Jr Jr^-1");
    // the SE(3) Jacobian's diagonal blocks are these
    const Mat6<double> J6 = left_jacobian(Twist<double>{rng.vec3(1), w});
    Mat3<double> b;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) b(i, j) = J6(i + 3, j + 3);
    expect_jacobian_near(b, Jl, "Jl block of the SE(3) Jl");
  }
}

TEST(Jacobians, Orthogonalisation) {
  Rng<double> rng(44);
  for (int n = 0; n < 20; ++n) {
    Motor<double> p = rng.motor_(2);
    for (int i = 0; i < 8; ++i) p[i] += rng.uniform(-0.1, 0.1);
    Mat<double, 8, 8> J;
    orthogonalize(p, &J);
    Mat<double, 8, 8> N;
    for (int k = 0; k < 8; ++k) {
      Motor<double> a = p, b = p;
      a[k] += kH;
      b[k] -= kH;
      const auto oa = orthogonalize(a), ob = orthogonalize(b);
      for (int i = 0; i < 8; ++i) N(i, k) = (oa[i] - ob[i]) / (2 * kH);
    }
    expect_jacobian_near(J, N, "J_ortho");
  }
}
