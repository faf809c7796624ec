// horopter sim: renders a scene file (docs/sim.md) into an image sequence with
// ground truth. Example:
//   horopter sim --scene examples/sim/scenes/corridor_loop.json --out out/corridor
// The output folder must be new or empty; --overwrite replaces an earlier
// horopter sim sequence in it (the files and folders a sequence is made of,
// as its info.json names them; other files stay).
//   horopter sim --print-config [options]   the options as JSON (for --config FILE)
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

#include "horopter/detail/frame_count.hpp"
#include "horopter/detail/json.hpp"
#include "horopter/detail/program_main.hpp"
#include "horopter/error.hpp"
#include "horopter/sim.hpp"
#include "programs.hpp"
#include "progress.hpp"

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
  if (c.seed < -1) throw horopter::InvalidArgument("horopter sim: seed must be >= 0 (or -1: the scene's)", {}, std::to_string(c.seed));
  if (c.first < 0) throw horopter::InvalidArgument("horopter sim: first must be >= 0", {}, std::to_string(c.first));
  horopter::detail::check_frame_count(c.frames, "horopter sim: frames");
  if (c.step < 1) throw horopter::InvalidArgument("horopter sim: step must be >= 1", {}, std::to_string(c.step));
  if (c.depth != "png16" && c.depth != "pfm" && c.depth != "none")
    throw horopter::InvalidArgument("horopter sim: depth must be png16, pfm or none", {}, c.depth);
}

namespace fs = std::filesystem;

/// Checks the output folder before anything is rendered: new, empty, or
/// (overwrite) an earlier horopter sim sequence, whose parts are removed so that
/// no stale frame stays beside the new ground truth.
void prepare_output(const fs::path& out, bool overwrite) {
  std::error_code ec;
  if (!fs::exists(out, ec)) return;
  if (!fs::is_directory(out, ec)) throw horopter::IoError("horopter sim: --out exists and is not a folder", out.string());
  if (fs::is_empty(out, ec)) return;
  if (!overwrite)
    throw horopter::IoError("horopter sim: the output folder is not empty (--overwrite replaces an earlier sequence in it)",
                            out.string());
  const fs::path info_file = out / "info.json";
  std::ifstream in(info_file);
  nlohmann::json info;
  try {
    if (!in) throw std::runtime_error("missing");
    info = nlohmann::json::parse(in);
    if (!info.contains("cameras") || !info.at("cameras").is_array()) throw std::runtime_error("no cameras");
  } catch (const std::exception&) {
    throw horopter::IoError("horopter sim: --overwrite: the folder does not hold a horopter sim sequence (no readable info.json)",
                            out.string());
  }
  std::vector<std::string> cameras;
  for (const auto& c : info.at("cameras")) {
    if (!c.is_string()) continue;
    const std::string n = c.get<std::string>();
    if (n.empty() || n.find('/') != std::string::npos || n.find("..") != std::string::npos) continue;
    cameras.push_back(n);
  }
  std::vector<fs::path> owned;  // info.json last: a run cut short stays recognisable
  for (const std::string& e : horopter::sim::SequenceWriter::entries(cameras)) owned.push_back(out / e);
  for (const auto& p : owned) {
    fs::remove_all(p, ec);
    if (ec) throw horopter::IoError("horopter sim: --overwrite: cannot remove " + p.filename().string(), p.string(), ec.message());
  }
}

}  // namespace

int horopter::programs::sim(int argc, char** argv) {
  CLI::App app{"Render a Horopter sim scene file into stereo image folders with ground truth"};
  return horopter::detail::guarded_main<CLI::ParseError>(argv[0], app, [&]() -> int {
    // Defaults, then the --config file, then the command line.
    RenderConfig cfg;
    if (const std::string f = horopter::detail::config_argument(argc, argv); !f.empty())
      cfg = horopter::detail::options_from_text<RenderConfig>(horopter::detail::read_text_file(f, "horopter sim config"),
                                                              "horopter sim config", f);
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
    app.add_flag("--quiet", quiet, "no progress output (frames done, rate, ETA on stderr)");
    app.add_flag("--overwrite", overwrite, "replace an earlier horopter sim sequence in --out");
    app.parse(argc, argv);
    validate(cfg);
    if (print_config) {
      std::cout << horopter::detail::options_to_text(cfg);
      return 0;
    }
    if (scene.empty() || out.empty()) throw horopter::InvalidArgument("horopter sim: give --scene and --out");
    horopter::sim::SceneFileOptions opt;
    opt.data_cache = cfg.data_cache;
    if (opt.data_cache.empty() && !std::getenv("HOROPTER_DATA_CACHE")) opt.data_cache = HOROPTER_DEFAULT_DATA_CACHE;
    if (cfg.seed >= 0) opt.seed = static_cast<std::uint64_t>(cfg.seed);
    horopter::sim::SimulationSpec spec = horopter::sim::load_scene_file(scene, opt);
    for (const auto& w : spec.warnings) std::cerr << "horopter sim: warning: " << w << "\n";
    if (cfg.first >= spec.frames)
      throw horopter::InvalidArgument("horopter sim: first is past the last frame of the scene (" + std::to_string(spec.frames) +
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
    std::future<void> pending;
    horopter::cli::Progress progress(argv[0], count, "frames", quiet, std::cerr);
    for (long i = cfg.first; i < last; i += cfg.step) {
      const auto a = std::chrono::steady_clock::now();
      auto f = std::make_shared<horopter::sim::Frame>(sim.render(i));
      t_render += std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
      if (pending.valid()) pending.get();  // rethrows a write error
      pending = std::async(std::launch::async, [&writer, f] { writer.write(*f); });
      progress.step();
    }
    if (pending.valid()) pending.get();
    writer.finish();
    char note[96];
    std::snprintf(note, sizeof note, "; render %.1f ms per frame", 1e3 * t_render / static_cast<double>(progress.done()));
    progress.finish(std::string(note) + "; written to " + out);
    return 0;
  });
}
