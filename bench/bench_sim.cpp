// Benchmarks of horopter::sim (docs/benchmarks.md, section sim).
//   sim/render_stereo_corridor        one stereo frame (left + right, 640x480) of
//                                     examples/sim/scenes/corridor_loop.json, as the
//                                     scene file sets it up (distortion, noise), no files
//   sim/render_stereo_corridor_ss2    the same with 2x2 supersampling (the file sets 1 + 0.5 px blur)
//   sim/render_stereo_table_objects   one stereo frame of table_cup.json: 7-8 tracked objects (one
//                                     turned by a teacher), two lights, the id image and every
//                                     object's silhouette pass; compare with render_stereo_corridor
//   sim/render_four_cameras_foveation one frame of all four cameras (wide + narrow per eye) of
//                                     foveation_moving_object.json (a moving ball); counter frames_fps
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

SimulationSpec scene(const std::string& file, int supersampling) {
  SimulationSpec s = load_scene_file(std::string(HOROPTER_SIM_SCENES_DIR) + "/" + file);
  if (supersampling > 0) s.render.supersampling = supersampling;
  return s;
}
SimulationSpec corridor(int supersampling) { return scene("corridor_loop.json", supersampling); }

// CPU seconds of the whole process (all threads: llvmpipe rasterises in its own threads).
double process_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// Renders `cameras` cameras (0 = all) per iteration, walking along the trajectory.
void render_frames(benchmark::State& state, SimulationSpec spec, int cameras) {
  Simulator sim(std::move(spec));
  const int n = cameras > 0 ? cameras : static_cast<int>(sim.spec().cameras.size());
  long frame = 0;
  for (int c = 0; c < n; ++c) (void)sim.render_camera(sim.truth(0), c);  // first use compiles llvmpipe's shaders
  const double cpu0 = process_cpu_seconds();
  for (auto _ : state) {
    const FrameTruth t = sim.truth(frame);
    for (int c = 0; c < n; ++c) {
      View v = sim.render_camera(t, c);
      benchmark::DoNotOptimize(v.image.data);
    }
    frame = (frame + 7) % sim.spec().frames;  // walk along the trajectory
  }
  state.counters[n == 2 ? "stereo_fps" : "frames_fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["process_cpu_ms"] = 1e3 * (process_cpu_seconds() - cpu0) / static_cast<double>(state.iterations());
}

void BM_render_stereo_corridor(benchmark::State& state) { render_frames(state, corridor(0), 2); }
void BM_render_stereo_corridor_ss2(benchmark::State& state) { render_frames(state, corridor(2), 2); }
void BM_render_stereo_table_objects(benchmark::State& state) { render_frames(state, scene("table_cup.json", 0), 2); }
void BM_render_four_cameras_foveation(benchmark::State& state) {
  render_frames(state, scene("foveation_moving_object.json", 0), 0);
}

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
BENCHMARK(BM_render_stereo_table_objects)->Name("sim/render_stereo_table_objects")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_render_four_cameras_foveation)->Name("sim/render_four_cameras_foveation")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_write_stereo_frame)->Name("sim/write_stereo_frame_png16")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_baseline_memcpy)->Name("baseline/memcpy_stereo_frame")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
