// sim_render: renders a scene file (docs/sim.md) into an image sequence with
// ground truth. Example:
//   sim_render --scene examples/sim/scenes/corridor_loop.json --out out/corridor
// The output folder must be new or empty; --overwrite replaces an earlier
// sim_render sequence in it (the files and folders a sequence is made of,
// as its info.json names them; other files stay).
//   sim_render --print-config [options]   the options as JSON (for --config FILE)
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <future>
#include <iostream>
#include <memory>
#include <string>
#include <type_traits>

#include <CLI/CLI.hpp>

#include <nlohmann/json.hpp>

#include "horopter/detail/json.hpp"
#include "horopter/detail/program_main.hpp"
#include "horopter/error.hpp"
#include "horopter/sim.hpp"

namespace {

/// The options of a render (everything but the scene and the output folder):
/// what --config reads and --print-config writes.
struct RenderConfig {
  long long seed = -1;       ///< -1: the scene file's seed
  long first = 0;            ///< first frame
  long frames = -1;          ///< frames to write (-1: all)
  long step = 1;             ///< write every step-th frame
  std::string depth = "png16";  ///< png16 (millimetres), pfm (float metres) or none
  std::string data_cache;    ///< folder for ${HOROPTER_DATA_CACHE} ("": the environment's, else the source tree's)
};

template <class P, class V>
  requires std::is_same_v<std::remove_const_t<P>, RenderConfig>
void visit_fields(P& p, V&& v) {
  v("seed", p.seed);
  v("first", p.first);
  v("frames", p.frames);
  v("step", p.step);
  v("depth", p.depth);
  v("data_cache", p.data_cache);
}

void validate(const RenderConfig& c) {
  if (c.seed < -1) throw horopter::InvalidArgument("sim_render: seed must be >= 0 (or -1: the scene's)", {}, std::to_string(c.seed));
  if (c.first < 0) throw horopter::InvalidArgument("sim_render: first must be >= 0", {}, std::to_string(c.first));
  if (c.frames == 0 || c.frames < -1)
    throw horopter::InvalidArgument("sim_render: frames must be >= 1 (or -1: all)", {}, std::to_string(c.frames));
  if (c.step < 1) throw horopter::InvalidArgument("sim_render: step must be >= 1", {}, std::to_string(c.step));
  if (c.depth != "png16" && c.depth != "pfm" && c.depth != "none")
    throw horopter::InvalidArgument("sim_render: depth must be png16, pfm or none", {}, c.depth);
}

namespace fs = std::filesystem;

/// Checks the output folder before anything is rendered: new, empty, or
/// (overwrite) an earlier sim_render sequence, whose parts are removed so that
/// no stale frame stays beside the new ground truth.
void prepare_output(const fs::path& out, bool overwrite) {
  std::error_code ec;
  if (!fs::exists(out, ec)) return;
  if (!fs::is_directory(out, ec)) throw horopter::IoError("sim_render: --out exists and is not a folder", out.string());
  if (fs::is_empty(out, ec)) return;
  if (!overwrite)
    throw horopter::IoError("sim_render: the output folder is not empty (--overwrite replaces an earlier sequence in it)",
                            out.string());
  const fs::path info_file = out / "info.json";
  std::ifstream in(info_file);
  nlohmann::json info;
  try {
    if (!in) throw std::runtime_error("missing");
    info = nlohmann::json::parse(in);
    if (!info.contains("cameras") || !info.at("cameras").is_array()) throw std::runtime_error("no cameras");
  } catch (const std::exception&) {
    throw horopter::IoError("sim_render: --overwrite: the folder does not hold a sim_render sequence (no readable info.json)",
                            out.string());
  }
  std::vector<fs::path> owned;
  for (const auto& c : info.at("cameras")) {
    if (!c.is_string()) continue;
    const std::string n = c.get<std::string>();
    if (n.empty() || n.find('/') != std::string::npos || n.find("..") != std::string::npos) continue;
    for (const std::string& d : {n, "depth_" + n, "ids_" + n}) owned.push_back(out / d);
    owned.push_back(out / ("head_T_" + n + ".txt"));
  }
  for (const char* f : {"groundtruth.txt", "joints.csv", "landmarks.csv", "lights.csv", "objects.csv", "commands.csv",
                        "events.csv", "calib.yml"})
    owned.push_back(out / f);
  for (const auto& e : fs::directory_iterator(out, ec)) {
    const std::string n = e.path().filename().string();
    if (n.rfind("calib_", 0) == 0 && e.path().extension() == ".yml") owned.push_back(e.path());
  }
  owned.push_back(info_file);  // last: a run cut short stays recognisable
  for (const auto& p : owned) {
    fs::remove_all(p, ec);
    if (ec) throw horopter::IoError("sim_render: --overwrite: cannot remove " + p.filename().string(), p.string(), ec.message());
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Render a Horopter sim scene file into stereo image folders with ground truth"};
  return horopter::detail::guarded_main<CLI::ParseError>("sim_render", app, [&]() -> int {
    // Defaults, then the --config file, then the command line.
    RenderConfig cfg;
    if (const std::string f = horopter::detail::config_argument(argc, argv); !f.empty())
      cfg = horopter::detail::options_from_text<RenderConfig>(horopter::detail::read_text_file(f, "sim_render config"),
                                                              "sim_render config", f);
    std::string scene, out, config;
    bool quiet = false, print_config = false, overwrite = false;
    app.add_option("--scene", scene, "scene file (JSON)")->check(CLI::ExistingFile);
    app.add_option("--out", out, "output folder (created)");
    app.add_option("--config", config, "options file (JSON, as --print-config writes it)");
    app.add_flag("--print-config", print_config, "print the options as JSON and exit");
    app.add_option("--seed", cfg.seed, "seed (overrides the scene file's)");
    app.add_option("--first", cfg.first, "first frame");
    app.add_option("--frames", cfg.frames, "number of frames to write (default: all)");
    app.add_option("--step", cfg.step, "write every step-th frame");
    app.add_option("--depth", cfg.depth, "depth maps: png16 (millimetres), pfm (float metres) or none");
    app.add_option("--data-cache", cfg.data_cache, "folder for ${HOROPTER_DATA_CACHE} in the scene file");
    app.add_flag("--quiet", quiet, "no progress output");
    app.add_flag("--overwrite", overwrite, "replace an earlier sim_render sequence in --out");
    app.parse(argc, argv);
    validate(cfg);
    if (print_config) {
      std::cout << horopter::detail::options_to_text(cfg);
      return 0;
    }
    if (scene.empty() || out.empty()) throw horopter::InvalidArgument("sim_render: give --scene and --out");
    horopter::sim::SceneFileOptions opt;
    opt.data_cache = cfg.data_cache;
    if (opt.data_cache.empty() && !std::getenv("HOROPTER_DATA_CACHE")) opt.data_cache = HOROPTER_DEFAULT_DATA_CACHE;
    if (cfg.seed >= 0) opt.seed = static_cast<std::uint64_t>(cfg.seed);
    horopter::sim::SimulationSpec spec = horopter::sim::load_scene_file(scene, opt);
    for (const auto& w : spec.warnings) std::cerr << "sim_render: warning: " << w << "\n";
    if (cfg.first >= spec.frames)
      throw horopter::InvalidArgument("sim_render: first is past the last frame of the scene (" + std::to_string(spec.frames) +
                                          " frames)",
                                      {}, std::to_string(cfg.first));
    prepare_output(out, overwrite);  // the inputs are checked: now the folder may change
    horopter::sim::Simulator sim(std::move(spec));
    horopter::sim::WriterOptions wo;
    wo.depth = cfg.depth == "pfm" ? horopter::sim::DepthFormat::Pfm
               : cfg.depth == "none" ? horopter::sim::DepthFormat::None
                                     : horopter::sim::DepthFormat::Png16;
    horopter::sim::SequenceWriter writer(out, sim.spec(), wo);
    const long total = sim.spec().frames;
    // Frames first, first + step, ... below total; at most cfg.frames of them.
    const long available = (total - cfg.first + cfg.step - 1) / cfg.step;
    const long count = cfg.frames < 0 ? available : std::min(available, cfg.frames);
    const long last = cfg.first + (count - 1) * cfg.step + 1;
    // Frame i is written by a background task while frame i + step renders
    // (one frame in flight; the GL context stays on this thread).
    double t_render = 0;
    long n = 0;
    std::future<void> pending;
    const auto start = std::chrono::steady_clock::now();
    for (long i = cfg.first; i < last; i += cfg.step) {
      const auto a = std::chrono::steady_clock::now();
      auto f = std::make_shared<horopter::sim::Frame>(sim.render(i));
      t_render += std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
      if (pending.valid()) pending.get();  // rethrows a write error
      pending = std::async(std::launch::async, [&writer, f] { writer.write(*f); });
      ++n;
      if (!quiet && (n % 50 == 0 || i + cfg.step >= last)) {
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::fprintf(stderr, "\rsim_render: frame %ld/%ld (render %.1f ms per frame, %.1f frames/s with writing)", i + 1,
                     total, 1e3 * t_render / n, n / wall);
      }
    }
    if (pending.valid()) pending.get();
    writer.finish();
    if (!quiet) std::fprintf(stderr, "\nsim_render: %ld frames written to %s\n", n, out.c_str());
    return 0;
  });
}
