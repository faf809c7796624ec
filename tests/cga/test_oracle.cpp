// The ganja.js reference results (tests/data/ganja_g41.json), through the
// dense type and through the sparse types (null basis), to 1e-12.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "horopter/cga.hpp"
#include "random.hpp"

using namespace horopter::cga;

namespace {

struct Case {
  std::string op;
  std::array<double, 32> a{}, b{}, r{};
};

std::vector<Case> load_cases() {
  const std::string path = std::string(HOROPTER_TEST_DATA_DIR) + "/ganja_g41.json";
  std::ifstream f(path);
  if (!f) throw std::runtime_error("missing " + path);
  const auto j = nlohmann::json::parse(f);
  std::vector<Case> out;
  for (const auto& c : j.at("cases")) {
    Case k;
    k.op = c.at("op").get<std::string>();
    k.a = c.at("a").get<std::array<double, 32>>();
    if (c.contains("b")) k.b = c.at("b").get<std::array<double, 32>>();
    k.r = c.at("result").get<std::array<double, 32>>();
    out.push_back(k);
  }
  return out;
}

double max_err(const Multivector<double>& m, const std::array<double, 32>& r) {
  return horopter::cga::test::max_abs_diff<double>(m, r, 32);  // NaN fails
}

Multivector<double> dense_op(const std::string& op, const Multivector<double>& a, const Multivector<double>& b) {
  if (op == "geometric") return a * b;
  if (op == "outer") return a ^ b;
  if (op == "left_contraction") return a | b;
  if (op == "reverse") return ~a;
  if (op == "involute") return involute(a);
  if (op == "conjugate") return conjugate(a);
  throw std::runtime_error("unknown op " + op);
}

// Sparse path: the full-set Mv in the null basis.
using Full = Mv<double, blades::all>;
Multivector<double> sparse_op(const std::string& op, const Full& a, const Full& b) {
  if (op == "geometric") return to_dense(a * b);
  if (op == "outer") return to_dense(a ^ b);
  if (op == "left_contraction") return to_dense(a | b);
  if (op == "reverse") return to_dense(~a);
  if (op == "involute") return to_dense(involute(a));
  if (op == "conjugate") return to_dense(conjugate(a));
  throw std::runtime_error("unknown op " + op);
}

}  // namespace

TEST(Oracle, AllSixHundredCasesDenseAndSparse) {
  const auto cases = load_cases();
  ASSERT_EQ(cases.size(), 600u);
  int n_geo = 0;
  for (const auto& c : cases) {
    const Multivector<double> a(c.a), b(c.b);
    EXPECT_LE(max_err(dense_op(c.op, a, b), c.r), 1e-12) << c.op;
    EXPECT_LE(max_err(sparse_op(c.op, a.to_sparse<blades::all>(), b.to_sparse<blades::all>()), c.r), 1e-12)
        << c.op;
    if (c.op == "geometric") {
      ++n_geo;
      EXPECT_LE(max_err(a.geometric_unrolled(b), c.r), 1e-12);
    }
  }
  EXPECT_EQ(n_geo, 100);
}

TEST(Oracle, TypedSparseProductsMatch) {
  // Each case's operands go through the smallest sparse type that holds
  // them (one grade, or the even or odd part): the result sets of those
  // typed products are computed at compile time and must drop no term.
  constexpr std::array<BladeSet, 6> kinds = {detail::grade_set(1), detail::grade_set(2), detail::grade_set(3),
                                             detail::grade_set(4), blades::even, blades::odd};
  auto kind_of = [&](const std::array<double, 32>& pm) {
    const auto m = Multivector<double>(pm).to_sparse<blades::all>();
    for (int k = 0; k < 6; ++k) {
      bool ok = true;
      for (unsigned b = 0; b < 32; ++b)
        if (!detail::set_has(kinds[static_cast<std::size_t>(k)], b) && m.get(b) != 0.0) ok = false;
      if (ok) return k;
    }
    return -1;
  };
  int used = 0;
  for (const auto& c : load_cases()) {
    if (c.op != "geometric" && c.op != "outer" && c.op != "left_contraction") continue;
    const int ka = kind_of(c.a), kb = kind_of(c.b);
    if (ka < 0 || kb < 0) continue;
    const Multivector<double> a(c.a), b(c.b);
    Multivector<double> r;
    bool done = false;
    [&]<std::size_t... I>(std::index_sequence<I...>) {
      auto one = [&]<std::size_t IA, std::size_t IB>() {
        if (done || static_cast<int>(IA) != ka || static_cast<int>(IB) != kb) return;
        const auto sa = a.to_sparse<kinds[IA]>();
        const auto sb = b.to_sparse<kinds[IB]>();
        if (c.op == "geometric") r = to_dense(sa * sb);
        if (c.op == "outer") r = to_dense(sa ^ sb);
        if (c.op == "left_contraction") r = to_dense(sa | sb);
        done = true;
      };
      (
          [&]<std::size_t IA>() {
            [&]<std::size_t... J>(std::index_sequence<J...>) { (one.template operator()<IA, J>(), ...); }(
                std::make_index_sequence<6>{});
          }.template operator()<I>(),
          ...);
    }(std::make_index_sequence<6>{});
    ASSERT_TRUE(done);
    EXPECT_LE(max_err(r, c.r), 1e-12) << c.op << " kinds " << ka << "," << kb;
    ++used;
  }
  EXPECT_GE(used, 40);  // 42 of the 300 binary cases have grade-restricted operands
}
