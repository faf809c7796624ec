// Algebra laws on random multivectors, in double and float.
#include <gtest/gtest.h>

#include "random.hpp"

using namespace horopter::cga;
using horopter::cga::test::max_diff;
using horopter::cga::test::Rng;

template <class T>
class AlgebraLaws : public ::testing::Test {
 protected:
  static T tol() { return std::is_same_v<T, float> ? T(2e-4) : T(1e-12); }
};
using Scalars = ::testing::Types<double, float>;
TYPED_TEST_SUITE(AlgebraLaws, Scalars);

TYPED_TEST(AlgebraLaws, DenseAssociativityDistributivityReverse) {
  using T = TypeParam;
  Rng<T> rng(7);
  for (int k = 0; k < 20; ++k) {
    const auto a = rng.dense(), b = rng.dense(), c = rng.dense();
    EXPECT_LE(max_diff((a * b) * c, a * (b * c)), 10 * this->tol());
    EXPECT_LE(max_diff(a * (b + c), a * b + a * c), 10 * this->tol());
    EXPECT_LE(max_diff((a ^ b) ^ c, a ^ (b ^ c)), 10 * this->tol());
    EXPECT_LE(max_diff(~(a * b), ~b * ~a), 10 * this->tol());
    EXPECT_LE(max_diff(a * b, a.geometric_unrolled(b)), 10 * this->tol());
  }
}

TYPED_TEST(AlgebraLaws, SparseAssociativityAndReverseOfProduct) {
  using T = TypeParam;
  Rng<T> rng(8);
  for (int k = 0; k < 20; ++k) {
    const auto a = rng.template mv<blades::motor>();
    const auto b = rng.template mv<blades::vector>();
    const auto c = rng.template mv<blades::bivector>();
    EXPECT_LE(max_diff(to_dense((a * b) * c), to_dense(a * (b * c))), 10 * this->tol());
    EXPECT_LE(max_diff(to_dense(~(a * b)), to_dense(~b * ~a)), 10 * this->tol());
    // the typed product equals the dense one
    EXPECT_LE(max_diff(to_dense(a * b), to_dense(a) * to_dense(b)), 10 * this->tol());
    EXPECT_LE(max_diff(to_dense(b ^ c), to_dense(b) ^ to_dense(c)), 10 * this->tol());
    EXPECT_LE(max_diff(to_dense(b | c), to_dense(b) | to_dense(c)), 10 * this->tol());
    EXPECT_LE(max_diff(to_dense(rc(c, b)), rc(to_dense(c), to_dense(b))), 10 * this->tol());
  }
}

TYPED_TEST(AlgebraLaws, GradeRules) {
  using T = TypeParam;
  Rng<T> rng(9);
  for (int k = 0; k < 20; ++k) {
    const auto a = rng.template mv<blades::vector>();
    const auto b = rng.template mv<blades::vector>();
    const auto B = rng.template mv<blades::trivector>();
    // ab = a·b + a∧b for vectors
    const auto ab = a * b;
    EXPECT_NEAR(ab.template get<0>(), scalar_product(a, b), this->tol());
    EXPECT_LE(max_diff(to_dense(grade<2>(ab)), to_dense(a ^ b)), this->tol());
    // a⌋B = ⟨aB⟩₂, a∧B = ⟨aB⟩₄
    EXPECT_LE(max_diff(to_dense(a | B), to_dense(grade<2>(a * B))), 10 * this->tol());
    EXPECT_LE(max_diff(to_dense(a ^ B), to_dense(grade<4>(a * B))), 10 * this->tol());
    // a∧a = 0; the outer product of vectors is antisymmetric
    EXPECT_EQ(decltype(a ^ a)::size, 10);
    EXPECT_LE(max_abs(a ^ a), this->tol());
    EXPECT_LE(max_diff(to_dense(a ^ b), -to_dense(b ^ a)), this->tol());
    // conjugate = reverse ∘ involution; dual then undual is the identity
    const auto d = rng.dense();
    EXPECT_LE(max_diff(conjugate(d), ~involute(d)), this->tol());
    EXPECT_LE(max_diff(undual(dual(d)), d), 10 * this->tol());
    EXPECT_LE(max_diff(to_dense(undual(dual(B))), to_dense(B)), 10 * this->tol());
  }
}

TYPED_TEST(AlgebraLaws, BasisFacts) {
  using T = TypeParam;
  // I² = −1 in both representations
  const auto I = pseudoscalar<T>();
  EXPECT_EQ((I * I).template get<0>(), T(-1));
  const auto Id = Multivector<T>::basis_blade(31);
  EXPECT_EQ((Id * Id)[0], T(-1));
  EXPECT_LE(max_diff(to_dense(I), Id), T(0));
  // e0·e∞ = −1, e0² = e∞² = 0, e+² = 1, e−² = −1
  EXPECT_EQ(scalar_product(e0<T>(), einf<T>()), T(-1));
  EXPECT_EQ(scalar_product(e0<T>(), e0<T>()), T(0));
  EXPECT_EQ(scalar_product(einf<T>(), einf<T>()), T(0));
  EXPECT_EQ(scalar_product(eplus<T>(), eplus<T>()), T(1));
  EXPECT_EQ(scalar_product(eminus<T>(), eminus<T>()), T(-1));
  // e0 = ½(e− − e+), e∞ = e− + e+ in the dense (e±) coefficients
  const auto d0 = to_dense(e0<T>());
  EXPECT_EQ(d0[8], T(-0.5));
  EXPECT_EQ(d0[16], T(0.5));
  const auto di = to_dense(einf<T>());
  EXPECT_EQ(di[8], T(1));
  EXPECT_EQ(di[16], T(1));
  // X·Y = −½|x − y|²
  const auto x = point(T(1), T(2), T(3)), y = point(T(-1), T(0.5), T(2));
  EXPECT_NEAR(scalar_product(static_cast<const Point<T>::Base&>(x), static_cast<const Point<T>::Base&>(y)),
              T(-0.5) * (4 + 2.25 + 1), 10 * this->tol());
}

TYPED_TEST(AlgebraLaws, DenseInverseAndExp) {
  using T = TypeParam;
  Rng<T> rng(11);
  for (int k = 0; k < 10; ++k) {
    const auto a = rng.dense();
    const auto inv = a.inverse();
    ASSERT_TRUE(inv.has_value());
    EXPECT_LE(max_diff(a * *inv, Multivector<T>::basis_blade(0)), 1e3 * this->tol());
    EXPECT_LE(max_diff(*inv * a, Multivector<T>::basis_blade(0)), 1e3 * this->tol());
  }
  // no inverse: a null vector and 1 + e1 ((1+e1)(1−e1) = 0)
  EXPECT_FALSE(to_dense(einf<T>()).inverse().has_value());
  EXPECT_FALSE((Multivector<T>::basis_blade(0) + Multivector<T>::basis_blade(1)).inverse().has_value());
  // exp of a Euclidean bivector is the rotor
  const T th = T(0.8);
  const auto B = Multivector<T>::basis_blade(3, -th / 2);  // −½θ e12
  const auto R = B.exp();
  EXPECT_NEAR(R[0], std::cos(th / 2), this->tol());
  EXPECT_NEAR(R[3], -std::sin(th / 2), this->tol());
}

// constexpr: a product of constants is evaluated at compile time.
static_assert((e1<double>() * e1<double>()).get<0>() == 1.0);
static_assert(scalar_product(e0<double>(), einf<double>()) == -1.0);
static_assert((e1<double>() * e2<double>()).get<blades::e12>() == 1.0);
static_assert((e2<double>() * e1<double>()).get<blades::e12>() == -1.0);
static_assert((pseudoscalar<double>() * pseudoscalar<double>()).get<0>() == -1.0);
static_assert([] {
  constexpr auto I = Multivector<double>::basis_blade(31);
  return (I * I)[0] == -1.0;
}());
static_assert(decltype(Mv<double, blades::motor>() * Mv<double, blades::motor>())::set == blades::motor,
              "motors are closed under the product");
static_assert(decltype(Mv<double, blades::motor>() * Mv<double, blades::motor>())::size == 8);
static_assert(detail::ProductTable<detail::Product::geometric, Basis::null, blades::motor, blades::motor>::n_terms == 48,
              "motor∘motor has 48 structurally non-zero terms in the null basis");
