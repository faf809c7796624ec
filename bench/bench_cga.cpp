// Microbenchmarks of the algebra core, each paired with a baseline in the
// same binary: names cga/<op> and baseline/<op>. Each benchmark walks an
// array of random inputs (the same for an op and its baseline) and keeps its
// results with benchmark::DoNotOptimize; time is per operation.
//
//   ./build/bench/bench_cga --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//   ./build/bench/bench_cga --benchmark_format=json
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "horopter/cga.hpp"
#include "horopter/cga/eigen.hpp"

using namespace horopter::cga;

namespace {

constexpr std::size_t kN = 1024;  // inputs per array (fits in L1/L2)
constexpr std::size_t kBatch = 10000;

struct Inputs {
  std::vector<Motor<double>> motors;
  std::vector<Eigen::Quaterniond> quats;
  std::vector<Eigen::Vector3d> trans;
  std::vector<Eigen::Isometry3d> isos;
  std::vector<Point<double>> points;
  std::vector<Eigen::Vector3d> vecs;
  std::vector<Vec3d> xs;              // the same points as Vec3d
  std::vector<double> sx, sy, sz;     // and as three coordinate arrays
  std::vector<Sphere<double>> spheres;
  std::vector<Plane<double>> planes;
  std::vector<PointPair<double>> pairs;
  std::vector<Twist<double>> twists;
  std::vector<Multivector<double>> dense;
  Inputs() {
    std::mt19937_64 g(1);
    std::uniform_real_distribution<double> u(-1, 1);
    auto v3 = [&](double s) { return Vec3d{s * u(g), s * u(g), s * u(g)}; };
    for (std::size_t i = 0; i < kBatch; ++i) {
      const Vec3d axis = normalized(v3(1) + Vec3d{0, 0, 1e-3});
      const Motor<double> m(rotor(axis, 3 * u(g)), v3(2));
      motors.push_back(m);
      quats.push_back(to_eigen(m.rotor()));
      trans.push_back(to_eigen(m.translation()));
      isos.push_back(to_isometry(m));
      const Vec3d x = v3(3);
      points.push_back(point(x));
      vecs.push_back(to_eigen(x));
      xs.push_back(x);
      sx.push_back(x.x);
      sy.push_back(x.y);
      sz.push_back(x.z);
      spheres.push_back(sphere(v3(1), 1.0 + 0.5 * u(g)));
      planes.push_back(plane(normalized(v3(1) + Vec3d{0, 0, 1e-3}), 0.5 * u(g)));
      pairs.push_back(point_pair(point(v3(2)), point(v3(2))));
      twists.push_back(log(m));
      if (dense.size() < kN) {
        std::array<double, 32> c{};
        for (auto& x2 : c) x2 = u(g);
        dense.emplace_back(c);
      }
    }
  }
};
const Inputs& inputs() {
  static const Inputs in;
  return in;
}

// ---- motor composition ----------------------------------------------------
void cga_motor_compose(benchmark::State& st) {
  const auto& in = inputs();
  std::vector<Motor<double>> out(kN);
  for (auto _ : st) {
    for (std::size_t i = 0; i < kN; ++i) out[i] = in.motors[i] * in.motors[i + 1];
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  st.SetItemsProcessed(static_cast<int64_t>(st.iterations() * kN));
}
void baseline_quat_translation_compose(benchmark::State& st) {
  const auto& in = inputs();
  std::vector<Eigen::Quaterniond> q(kN);
  std::vector<Eigen::Vector3d> t(kN);
  for (auto _ : st) {
    for (std::size_t i = 0; i < kN; ++i) {
      q[i] = in.quats[i] * in.quats[i + 1];
      t[i] = in.trans[i] + in.quats[i] * in.trans[i + 1];
    }
    benchmark::DoNotOptimize(q.data());
    benchmark::DoNotOptimize(t.data());
    benchmark::ClobberMemory();
  }
  st.SetItemsProcessed(static_cast<int64_t>(st.iterations() * kN));
}
void baseline_isometry_compose(benchmark::State& st) {
  const auto& in = inputs();
  std::vector<Eigen::Isometry3d> out(kN);
  for (auto _ : st) {
    for (std::size_t i = 0; i < kN; ++i) out[i] = in.isos[i] * in.isos[i + 1];
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  st.SetItemsProcessed(static_cast<int64_t>(st.iterations() * kN));
}

// ---- one motor applied to an array of points, the dedicated formula per point
void cga_motor_apply_point(benchmark::State& st) {
  const auto& in = inputs();
  std::vector<Point<double>> out(kN);
  std::size_t k = 0;
  for (auto _ : st) {
    const Motor<double> m = in.motors[k++ % kN];  // a local: cannot alias the output
    for (std::size_t i = 0; i < kN; ++i) out[i] = m.transform(in.points[i]);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  st.SetItemsProcessed(static_cast<int64_t>(st.iterations() * kN));
}
void baseline_quat_apply_point(benchmark::State& st) {
  const auto& in = inputs();
  std::vector<Eigen::Vector3d> out(kN);
  std::size_t k = 0;
  for (auto _ : st) {
    // references: Eigen's fastest form here (a local copy of q is several times slower with g++ 12)
    const Eigen::Quaterniond& q = in.quats[k % kN];
    const Eigen::Vector3d& t = in.trans[k++ % kN];
    for (std::size_t i = 0; i < kN; ++i) out[i] = q * in.vecs[i] + t;
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  st.SetItemsProcessed(static_cast<int64_t>(st.iterations() * kN));
}
/// A different motor for every point (nothing to hoist), for context.
void cga_motor_apply_point_varying(benchmark::State& st) {
  const auto& in = inputs();
  std::vector<Point<double>> out(kN);
  for (auto _ : st) {
    for (std::size_t i = 0; i < kN; ++i) out[i] = in.motors[i].transform(in.points[i]);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  st.SetItemsProcessed(static_cast<int64_t>(st.iterations() * kN));
}
void baseline_quat_apply_point_varying(benchmark::State& st) {
  const auto& in = inputs();
  std::vector<Eigen::Vector3d> out(kN);
  for (auto _ : st) {
    for (std::size_t i = 0; i < kN; ++i) out[i] = in.quats[i] * in.vecs[i] + in.trans[i];
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  st.SetItemsProcessed(static_cast<int64_t>(st.iterations() * kN));
}
/// The generic sandwich M X M̃ through the compile-time products, for context.
void cga_motor_apply_point_sandwich(benchmark::State& st) {
  const auto& in = inputs();
  std::vector<Point<double>> out(kN);
  for (auto _ : st) {
    for (std::size_t i = 0; i < kN; ++i) out[i] = apply(in.motors[i], in.points[i]);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  st.SetItemsProcessed(static_cast<int64_t>(st.iterations() * kN));
}

// ---- one motor applied to 1e4 points ----------------------------------------
void cga_motor_apply_point_batch(benchmark::State& st) {
  const auto& in = inputs();
  std::vector<Point<double>> out(kBatch);
  std::size_t k = 0;
  for (auto _ : st) {
    transform_points(in.motors[k++ % kN], in.points.data(), out.data(), kBatch);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  st.SetItemsProcessed(static_cast<int64_t>(st.iterations() * kBatch));
}
// The Euclidean batch forms: Vec3 in, Vec3 out (Isometry3d's work), and
// three coordinate arrays.
void cga_motor_apply_point_batch_vec3(benchmark::State& st) {
  const auto& in = inputs();
  std::vector<Vec3d> out(kBatch);
  std::size_t k = 0;
  for (auto _ : st) {
    transform_points(in.motors[k++ % kN], in.xs.data(), out.data(), kBatch);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  st.SetItemsProcessed(static_cast<int64_t>(st.iterations() * kBatch));
}
void cga_motor_apply_point_batch_soa(benchmark::State& st) {
  const auto& in = inputs();
  std::vector<double> ox(kBatch), oy(kBatch), oz(kBatch);
  std::size_t k = 0;
  for (auto _ : st) {
    transform_points(in.motors[k++ % kN], in.sx.data(), in.sy.data(), in.sz.data(), ox.data(), oy.data(), oz.data(),
                     kBatch);
    benchmark::DoNotOptimize(ox.data());
    benchmark::DoNotOptimize(oy.data());
    benchmark::DoNotOptimize(oz.data());
    benchmark::ClobberMemory();
  }
  st.SetItemsProcessed(static_cast<int64_t>(st.iterations() * kBatch));
}
void baseline_isometry_apply_point_batch(benchmark::State& st) {
  const auto& in = inputs();
  std::vector<Eigen::Vector3d> out(kBatch);
  std::size_t k = 0;
  for (auto _ : st) {
    const Eigen::Isometry3d iso = in.isos[k++ % kN];
    for (std::size_t i = 0; i < kBatch; ++i) out[i] = iso * in.vecs[i];
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  st.SetItemsProcessed(static_cast<int64_t>(st.iterations() * kBatch));
}

// ---- dense geometric product ------------------------------------------------
struct DenseTable {
  std::array<int, 1024> idx{};
  std::array<double, 1024> sign{};
  DenseTable() {
    for (unsigned i = 0; i < 32; ++i)
      for (unsigned j = 0; j < 32; ++j) {
        idx[i * 32 + j] = static_cast<int>(i ^ j);
        sign[i * 32 + j] = detail::pm_product_sign(i, j);
      }
  }
};
void cga_dense_geometric(benchmark::State& st) {
  const auto& in = inputs();
  std::vector<Multivector<double>> out(kN - 1);
  for (auto _ : st) {
    for (std::size_t i = 0; i + 1 < kN; ++i) out[i] = in.dense[i] * in.dense[i + 1];
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  st.SetItemsProcessed(static_cast<int64_t>(st.iterations() * (kN - 1)));
}
void baseline_dense_table_geometric(benchmark::State& st) {
  // this exact baseline: precomputed runtime arrays of result index and sign
  // for all 32×32 blade pairs, one loop over the 1024 pairs doing r[idx] += sign·a[i]·b[j]
  const auto& in = inputs();
  static const DenseTable tab;
  std::vector<std::array<double, 32>> out(kN - 1);
  for (auto _ : st) {
    for (std::size_t n = 0; n + 1 < kN; ++n) {
      const auto& a = in.dense[n].coeffs();
      const auto& b = in.dense[n + 1].coeffs();
      std::array<double, 32> r{};
      for (int p = 0; p < 1024; ++p) r[static_cast<std::size_t>(tab.idx[p])] += tab.sign[p] * a[p >> 5] * b[p & 31];
      out[n] = r;
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  st.SetItemsProcessed(static_cast<int64_t>(st.iterations() * (kN - 1)));
}
/// The 1024-term unrolled product from the compile-time term list, for context.
void cga_dense_geometric_unrolled(benchmark::State& st) {
  const auto& in = inputs();
  std::vector<Multivector<double>> out(kN - 1);
  for (auto _ : st) {
    for (std::size_t i = 0; i + 1 < kN; ++i) out[i] = in.dense[i].geometric_unrolled(in.dense[i + 1]);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  st.SetItemsProcessed(static_cast<int64_t>(st.iterations() * (kN - 1)));
}

// ---- entities -------------------------------------------------------------------
// Each construction twice: the checked one about a local origin (what users
// call) and its cga::fast plain wedge about the global origin (the peers'
// formula); docs/benchmarks.md pairs them (target local <= 1.3x fast).
template <class Out, class F>
void run_ops(benchmark::State& st, std::vector<Out>& out, F f) {
  for (auto _ : st) {
    for (std::size_t i = 0; i < kN; ++i) f(i);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  st.SetItemsProcessed(static_cast<int64_t>(st.iterations() * kN));
}
// The same constructions one at a time: each result passes through
// benchmark::DoNotOptimize before the next is computed, which keeps GCC
// from vectorising the loop across iterations (it does for the branch-free
// fast forms, not for the checked ones with an optional result): the cost
// of one call in scalar code, for the checked and the fast form alike.
template <class F>
void run_each(benchmark::State& st, F f) {
  for (auto _ : st) {
    for (std::size_t i = 0; i < kN; ++i) {
      auto r = f(i);
      benchmark::DoNotOptimize(r);
    }
  }
  st.SetItemsProcessed(static_cast<int64_t>(st.iterations() * kN));
}
#define HOROPTER_BENCH_EACH(name, expr)                                  \
  void name(benchmark::State& st) {                                      \
    const auto& in = inputs();                                           \
    run_each(st, [&](std::size_t i) { return expr; });                   \
  }
HOROPTER_BENCH_EACH(each_sphere, sphere_through(in.points[i], in.points[i + 1], in.points[i + 2], in.points[i + 3]))
HOROPTER_BENCH_EACH(each_sphere_fast,
                    fast::sphere_through(in.points[i], in.points[i + 1], in.points[i + 2], in.points[i + 3]))
HOROPTER_BENCH_EACH(each_circle, circle_through(in.points[i], in.points[i + 1], in.points[i + 2]))
HOROPTER_BENCH_EACH(each_circle_fast, fast::circle_through(in.points[i], in.points[i + 1], in.points[i + 2]))
HOROPTER_BENCH_EACH(each_plane, plane_through(in.points[i], in.points[i + 1], in.points[i + 2]))
HOROPTER_BENCH_EACH(each_plane_fast, fast::plane_through(in.points[i], in.points[i + 1], in.points[i + 2]))
HOROPTER_BENCH_EACH(each_meet_ss, meet(in.spheres[i], in.spheres[i + 1]))
HOROPTER_BENCH_EACH(each_meet_ss_fast, fast::meet(in.spheres[i], in.spheres[i + 1]))
HOROPTER_BENCH_EACH(each_meet_ps, meet(in.planes[i], in.spheres[i]))
HOROPTER_BENCH_EACH(each_meet_ps_fast, fast::meet(in.planes[i], in.spheres[i]))
HOROPTER_BENCH_EACH(each_point_pair_points, in.pairs[i].points())
#undef HOROPTER_BENCH_EACH

void cga_sphere_from_points(benchmark::State& st) {
  const auto& in = inputs();
  std::vector<std::optional<Sphere<double>>> out(kN);
  run_ops(st, out, [&](std::size_t i) {
    out[i] = sphere_through(in.points[i], in.points[i + 1], in.points[i + 2], in.points[i + 3]);
  });
}
void cga_sphere_from_points_fast(benchmark::State& st) {
  const auto& in = inputs();
  std::vector<Sphere<double>> out(kN);
  run_ops(st, out, [&](std::size_t i) {
    out[i] = fast::sphere_through(in.points[i], in.points[i + 1], in.points[i + 2], in.points[i + 3]);
  });
}
// The term-by-term wedges, as the peers write them (what cga::fast computed
// before it took differences / folded the dual): context for both.
void cga_sphere_from_points_wedge(benchmark::State& st) {
  const auto& in = inputs();
  using B = Point<double>::Base;
  std::vector<Sphere<double>> out(kN);
  run_ops(st, out, [&](std::size_t i) {
    const B& a = in.points[i];
    const B& b = in.points[i + 1];
    const B& c = in.points[i + 2];
    const B& d = in.points[i + 3];
    out[i] = Sphere<double>(dual(((a ^ b) ^ c) ^ d).project<blades::vector>());
  });
}
void cga_meet_sphere_sphere_wedge(benchmark::State& st) {
  const auto& in = inputs();
  using B = Sphere<double>::Base;
  std::vector<Circle<double>> out(kN);
  run_ops(st, out, [&](std::size_t i) {
    out[i] = Circle<double>(dual(B(in.spheres[i]) ^ B(in.spheres[i + 1])).project<blades::trivector>());
  });
}
void cga_circle_from_points(benchmark::State& st) {
  const auto& in = inputs();
  std::vector<std::optional<Circle<double>>> out(kN);
  run_ops(st, out, [&](std::size_t i) {
    out[i] = circle_through(in.points[i], in.points[i + 1], in.points[i + 2]);
  });
}
void cga_circle_from_points_fast(benchmark::State& st) {
  const auto& in = inputs();
  std::vector<Circle<double>> out(kN);
  run_ops(st, out, [&](std::size_t i) {
    out[i] = fast::circle_through(in.points[i], in.points[i + 1], in.points[i + 2]);
  });
}
void cga_plane_from_points(benchmark::State& st) {
  const auto& in = inputs();
  std::vector<std::optional<Plane<double>>> out(kN);
  run_ops(st, out, [&](std::size_t i) {
    out[i] = plane_through(in.points[i], in.points[i + 1], in.points[i + 2]);
  });
}
void cga_plane_from_points_fast(benchmark::State& st) {
  const auto& in = inputs();
  std::vector<Plane<double>> out(kN);
  run_ops(st, out, [&](std::size_t i) {
    out[i] = fast::plane_through(in.points[i], in.points[i + 1], in.points[i + 2]);
  });
}
void cga_meet_sphere_sphere(benchmark::State& st) {
  const auto& in = inputs();
  std::vector<std::optional<Circle<double>>> out(kN);
  run_ops(st, out, [&](std::size_t i) {
    out[i] = meet(in.spheres[i], in.spheres[i + 1]);
  });
}
void cga_meet_sphere_sphere_fast(benchmark::State& st) {
  const auto& in = inputs();
  std::vector<Circle<double>> out(kN);
  run_ops(st, out, [&](std::size_t i) {
    out[i] = fast::meet(in.spheres[i], in.spheres[i + 1]);
  });
}
void cga_meet_plane_sphere(benchmark::State& st) {
  const auto& in = inputs();
  std::vector<Circle<double>> out(kN);
  run_ops(st, out, [&](std::size_t i) {
    out[i] = meet(in.planes[i], in.spheres[i]);
  });
}
void cga_meet_plane_sphere_fast(benchmark::State& st) {
  const auto& in = inputs();
  std::vector<Circle<double>> out(kN);
  run_ops(st, out, [&](std::size_t i) {
    out[i] = fast::meet(in.planes[i], in.spheres[i]);
  });
}
void cga_point_pair_points(benchmark::State& st) {
  const auto& in = inputs();
  std::vector<std::optional<std::pair<Point<double>, Point<double>>>> out(kN);
  for (auto _ : st) {
    for (std::size_t i = 0; i < kN; ++i) out[i] = in.pairs[i].points();
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  st.SetItemsProcessed(static_cast<int64_t>(st.iterations() * kN));
}
// The same call where the compiler does not inline it (as in a program that
// calls points() from several places).
[[gnu::noinline]] std::optional<std::pair<Point<double>, Point<double>>> points_call(const PointPair<double>& p) {
  return p.points();
}
void cga_point_pair_points_call(benchmark::State& st) {
  const auto& in = inputs();
  std::vector<std::optional<std::pair<Point<double>, Point<double>>>> out(kN);
  for (auto _ : st) {
    for (std::size_t i = 0; i < kN; ++i) out[i] = points_call(in.pairs[i]);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  st.SetItemsProcessed(static_cast<int64_t>(st.iterations() * kN));
}
void cga_motor_log(benchmark::State& st) {
  const auto& in = inputs();
  std::vector<Twist<double>> out(kN);
  for (auto _ : st) {
    for (std::size_t i = 0; i < kN; ++i) out[i] = log(in.motors[i]);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  st.SetItemsProcessed(static_cast<int64_t>(st.iterations() * kN));
}
void cga_motor_exp(benchmark::State& st) {
  const auto& in = inputs();
  std::vector<Motor<double>> out(kN);
  for (auto _ : st) {
    for (std::size_t i = 0; i < kN; ++i) out[i] = exp(in.twists[i]);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  st.SetItemsProcessed(static_cast<int64_t>(st.iterations() * kN));
}

}  // namespace

// ---- the Python package's baselines (bench/bench_python.py) -----------------
// The C++ side of horopter.cga's batch call Motor.apply_points at N = 1e5: an
// (N, 3) float64 row-major array in, a newly allocated (N, 3) array out, the
// motor as a 3x4 matrix once (MotorMatrix), the loop of the binding.
void cga_transform_points_new_array(benchmark::State& st) {
  const std::size_t n = static_cast<std::size_t>(st.range(0));
  std::vector<double> x(3 * n);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::sin(0.37 * static_cast<double>(i)) * 100.0;
  const auto& in = inputs();
  std::size_t k = 0;
  for (auto _ : st) {
    const MotorMatrix<double> mm(in.motors[k++ % kN]);
    std::unique_ptr<double[]> y(new double[3 * n]);
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3d r = mm(Vec3d{x[3 * i], x[3 * i + 1], x[3 * i + 2]});
      y[3 * i] = r.x;
      y[3 * i + 1] = r.y;
      y[3 * i + 2] = r.z;
    }
    benchmark::DoNotOptimize(y.get());
    benchmark::ClobberMemory();
  }
  st.SetItemsProcessed(static_cast<int64_t>(st.iterations()) * st.range(0));
}
// One meet of two spheres per iteration, the same two spheres each time (what
// one call horopter.cga.meet(s1, s2) from Python computes).
void cga_meet_sphere_sphere_one(benchmark::State& st) {
  Sphere<double> s1 = sphere(Vec3d{0.1, 0.2, 0.3}, 1.0), s2 = sphere(Vec3d{1.0, 0.5, -0.2}, 1.3);
  for (auto _ : st) {
    benchmark::DoNotOptimize(s1);
    benchmark::DoNotOptimize(s2);
    auto c = meet(s1, s2);
    benchmark::DoNotOptimize(c);
  }
}

BENCHMARK(cga_motor_compose)->Name("cga/motor_compose");
BENCHMARK(baseline_quat_translation_compose)->Name("baseline/quat_translation_compose");
BENCHMARK(baseline_isometry_compose)->Name("baseline/isometry_compose");
BENCHMARK(cga_motor_apply_point)->Name("cga/motor_apply_point");
BENCHMARK(baseline_quat_apply_point)->Name("baseline/quat_apply_point");
BENCHMARK(cga_motor_apply_point_varying)->Name("cga/motor_apply_point_varying");
BENCHMARK(baseline_quat_apply_point_varying)->Name("baseline/quat_apply_point_varying");
BENCHMARK(cga_motor_apply_point_sandwich)->Name("cga/motor_apply_point_sandwich");
BENCHMARK(cga_motor_apply_point_batch)->Name("cga/motor_apply_point_batch");
BENCHMARK(cga_motor_apply_point_batch_vec3)->Name("cga/motor_apply_point_batch_vec3");
BENCHMARK(cga_motor_apply_point_batch_soa)->Name("cga/motor_apply_point_batch_soa");
BENCHMARK(baseline_isometry_apply_point_batch)->Name("baseline/isometry_apply_point_batch");
BENCHMARK(cga_dense_geometric)->Name("cga/dense_geometric");
BENCHMARK(baseline_dense_table_geometric)->Name("baseline/dense_table_geometric");
BENCHMARK(cga_dense_geometric_unrolled)->Name("cga/dense_geometric_unrolled");
BENCHMARK(cga_sphere_from_points)->Name("cga/sphere_from_points");
BENCHMARK(cga_sphere_from_points_fast)->Name("cga/sphere_from_points_fast");
BENCHMARK(cga_sphere_from_points_wedge)->Name("cga/sphere_from_points_wedge");
BENCHMARK(cga_circle_from_points)->Name("cga/circle_from_points");
BENCHMARK(cga_circle_from_points_fast)->Name("cga/circle_from_points_fast");
BENCHMARK(cga_plane_from_points)->Name("cga/plane_from_points");
BENCHMARK(cga_plane_from_points_fast)->Name("cga/plane_from_points_fast");
BENCHMARK(cga_meet_sphere_sphere)->Name("cga/meet_sphere_sphere");
BENCHMARK(cga_meet_sphere_sphere_fast)->Name("cga/meet_sphere_sphere_fast");
BENCHMARK(cga_meet_sphere_sphere_wedge)->Name("cga/meet_sphere_sphere_wedge");
BENCHMARK(cga_meet_plane_sphere)->Name("cga/meet_plane_sphere");
BENCHMARK(cga_meet_plane_sphere_fast)->Name("cga/meet_plane_sphere_fast");
BENCHMARK(each_sphere)->Name("cga/each/sphere_from_points");
BENCHMARK(each_sphere_fast)->Name("cga/each/sphere_from_points_fast");
BENCHMARK(each_circle)->Name("cga/each/circle_from_points");
BENCHMARK(each_circle_fast)->Name("cga/each/circle_from_points_fast");
BENCHMARK(each_plane)->Name("cga/each/plane_from_points");
BENCHMARK(each_plane_fast)->Name("cga/each/plane_from_points_fast");
BENCHMARK(each_meet_ss)->Name("cga/each/meet_sphere_sphere");
BENCHMARK(each_meet_ss_fast)->Name("cga/each/meet_sphere_sphere_fast");
BENCHMARK(each_meet_ps)->Name("cga/each/meet_plane_sphere");
BENCHMARK(each_meet_ps_fast)->Name("cga/each/meet_plane_sphere_fast");
BENCHMARK(each_point_pair_points)->Name("cga/each/point_pair_points");
BENCHMARK(cga_point_pair_points)->Name("cga/point_pair_points");
BENCHMARK(cga_point_pair_points_call)->Name("cga/point_pair_points_call");
BENCHMARK(cga_motor_log)->Name("cga/motor_log");
BENCHMARK(cga_motor_exp)->Name("cga/motor_exp");

BENCHMARK(cga_transform_points_new_array)->Arg(100000)->Name("cga/transform_points_new_array");
BENCHMARK(cga_meet_sphere_sphere_one)->Name("cga/meet_sphere_sphere_one");

BENCHMARK_MAIN();
