// Benchmarks of horopter::sim (docs/benchmarks.md, section sim).
//   sim/render_stereo_corridor        one stereo frame (left + right, 640x480) of
//                                     examples/sim/scenes/corridor_loop.json, as the
//                                     scene file sets it up (distortion, noise), no files
//   sim/render_stereo_corridor_ss2    the same with 2x2 supersampling (the file sets 1 + 0.5 px blur)
//   sim/write_stereo_frame_png16      writing one rendered stereo frame (2 PNG images +
//                                     2 16-bit depth PNGs) with temp file + rename
//   baseline/memcpy_stereo_frame      copying the bytes of one stereo frame (colour + float depth)
// Counters: stereo_fps (wall clock) and process_cpu_ms = CPU time of all the
// process's threads per stereo frame (llvmpipe renders in its own threads;
// LP_NUM_THREADS sets how many), which depends less on what else runs.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "horopter/sim.hpp"

namespace {
using namespace horopter::sim;

SimulationSpec corridor(int supersampling) {
  SimulationSpec s = load_scene_file(std::string(HOROPTER_SIM_SCENES_DIR) + "/corridor_loop.json");
  if (supersampling > 0) s.render.supersampling = supersampling;
  return s;
}

// CPU seconds of the whole process (all threads: llvmpipe rasterises in its own threads).
double process_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

void render_stereo(benchmark::State& state, int ss) {
  Simulator sim(corridor(ss));
  long frame = 0;
  (void)sim.render_camera(sim.truth(0), 0);  // first use compiles llvmpipe's shaders
  (void)sim.render_camera(sim.truth(0), 1);
  const double cpu0 = process_cpu_seconds();
  for (auto _ : state) {
    const FrameTruth t = sim.truth(frame);
    View l = sim.render_camera(t, 0), r = sim.render_camera(t, 1);
    benchmark::DoNotOptimize(l.image.data);
    benchmark::DoNotOptimize(r.image.data);
    frame = (frame + 7) % sim.spec().frames;  // walk along the trajectory
  }
  state.counters["stereo_fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["process_cpu_ms"] = 1e3 * (process_cpu_seconds() - cpu0) / static_cast<double>(state.iterations());
}

void BM_render_stereo_corridor(benchmark::State& state) { render_stereo(state, 0); }
void BM_render_stereo_corridor_ss2(benchmark::State& state) { render_stereo(state, 2); }

void BM_write_stereo_frame(benchmark::State& state) {
  Simulator sim(corridor(0));
  const Frame f = sim.render(100);
  const auto dir = std::filesystem::temp_directory_path() / "horopter_bench_sim";
  std::filesystem::remove_all(dir);
  SequenceWriter w(dir.string(), sim.spec(), {DepthFormat::Png16});
  for (auto _ : state) w.write(f);
  std::filesystem::remove_all(dir);
}

void BM_baseline_memcpy(benchmark::State& state) {
  const std::size_t n = 2 * (640 * 480 * 3 + 640 * 480 * 4);
  std::vector<unsigned char> a(n, 1), b(n);
  for (auto _ : state) {
    std::memcpy(b.data(), a.data(), n);
    benchmark::DoNotOptimize(b.data());
  }
}

}  // namespace

BENCHMARK(BM_render_stereo_corridor)->Name("sim/render_stereo_corridor")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_render_stereo_corridor_ss2)->Name("sim/render_stereo_corridor_ss2")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_write_stereo_frame)->Name("sim/write_stereo_frame_png16")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_baseline_memcpy)->Name("baseline/memcpy_stereo_frame")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
