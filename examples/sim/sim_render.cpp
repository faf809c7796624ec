// sim_render: renders a scene file (docs/sim.md) into an image sequence with
// ground truth. Example:
//   sim_render --scene examples/sim/scenes/corridor_loop.json --out out/corridor
#include <chrono>
#include <future>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "horopter/error.hpp"
#include "horopter/sim.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Render a Horopter sim scene file into stereo image folders with ground truth"};
  std::string scene, out, depth = "png16", cache;
  long first = 0, count = -1, step = 1;
  std::uint64_t seed = 0;
  bool quiet = false;
  app.add_option("--scene", scene, "scene file (JSON)")->required()->check(CLI::ExistingFile);
  app.add_option("--out", out, "output folder (created)")->required();
  auto* seed_opt = app.add_option("--seed", seed, "seed (overrides the scene file's)");
  app.add_option("--first", first, "first frame")->check(CLI::NonNegativeNumber);
  app.add_option("--frames", count, "number of frames to write (default: all)");
  app.add_option("--step", step, "write every step-th frame")->check(CLI::PositiveNumber);
  app.add_option("--depth", depth, "depth maps: png16 (millimetres), pfm (float metres) or none")
      ->check(CLI::IsMember({"png16", "pfm", "none"}));
  app.add_option("--data-cache", cache, "folder for ${HOROPTER_DATA_CACHE} in the scene file");
  app.add_flag("--quiet", quiet, "no progress output");
  CLI11_PARSE(app, argc, argv);
  try {
    horopter::sim::SceneFileOptions opt;
    opt.data_cache = cache;
    if (opt.data_cache.empty() && !std::getenv("HOROPTER_DATA_CACHE")) opt.data_cache = HOROPTER_DEFAULT_DATA_CACHE;
    if (*seed_opt) opt.seed = seed;
    horopter::sim::SimulationSpec spec = horopter::sim::load_scene_file(scene, opt);
    for (const auto& w : spec.warnings) std::cerr << "sim_render: warning: " << w << "\n";
    horopter::sim::Simulator sim(std::move(spec));
    horopter::sim::WriterOptions wo;
    wo.depth = depth == "pfm" ? horopter::sim::DepthFormat::Pfm
               : depth == "none" ? horopter::sim::DepthFormat::None
                                 : horopter::sim::DepthFormat::Png16;
    horopter::sim::SequenceWriter writer(out, sim.spec(), wo);
    const long total = sim.spec().frames;
    const long last = count < 0 ? total : std::min(total, first + count * step);
    // Frame i is written by a background task while frame i + step renders
    // (one frame in flight; the GL context stays on this thread).
    double t_render = 0;
    long n = 0;
    std::future<void> pending;
    const auto start = std::chrono::steady_clock::now();
    for (long i = first; i < last; i += step) {
      const auto a = std::chrono::steady_clock::now();
      auto f = std::make_shared<horopter::sim::Frame>(sim.render(i));
      t_render += std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
      if (pending.valid()) pending.get();  // rethrows a write error
      pending = std::async(std::launch::async, [&writer, f] { writer.write(*f); });
      ++n;
      if (!quiet && (n % 50 == 0 || i + step >= last)) {
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::fprintf(stderr, "\rsim_render: frame %ld/%ld (render %.1f ms per frame, %.1f frames/s with writing)", i + 1,
                     total, 1e3 * t_render / n, n / wall);
      }
    }
    if (pending.valid()) pending.get();
    writer.finish();
    if (!quiet) std::fprintf(stderr, "\nsim_render: %ld frames written to %s\n", n, out.c_str());
  } catch (const horopter::Error& e) {
    std::cerr << "sim_render: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
