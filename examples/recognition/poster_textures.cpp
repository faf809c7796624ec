// poster_textures: writes the texture of every landmark poster of a sim scene
// file as an image (the positives' source for a poster cascade), exactly as
// the renderer draws it: the scene file is read with the sim's reader (same
// seed, so procedural textures are the rendered ones) and each poster's
// texture is the texture of the triangles drawn at its corners.
//
//   poster_textures --scene examples/sim/scenes/long_tour.json --out DIR [--data-cache DIR]
//
// Writes DIR/<name>.png (BGR, top row = the poster's top edge c0-c1) for the
// first poster of each distinct texture and prints "name texture-index
// width height [same as NAME]" per poster; posters sharing a texture (e.g.
// T1 and T2) are written once, under the first one's name.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "horopter/detail/program_main.hpp"
#include "horopter/error.hpp"
#include "horopter/sim/scene_file.hpp"

namespace fs = std::filesystem;

namespace {

// Texture index of the batch holding a triangle with a vertex at each of
// three of the poster's corners (the two triangles of its quad), or -1.
int poster_texture(const horopter::sim::Scene& scene, const horopter::sim::Landmark& l) {
  const auto at = [&](const horopter::sim::Vertex& v) {
    for (const auto& c : l.corners)
      if ((Eigen::Vector3d(v.x, v.y, v.z) - c).norm() < 1e-4) return true;
    return false;
  };
  const auto& batches = l.object < 0 ? scene.batches() : scene.objects()[static_cast<std::size_t>(l.object)].batches;
  for (const auto& b : batches)
    for (std::size_t i = 0; i + 2 < b.vertices.size(); i += 3)
      if (at(b.vertices[i]) && at(b.vertices[i + 1]) && at(b.vertices[i + 2])) return b.texture;
  return -1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Write the landmark posters' textures of a sim scene file as images"};
  return horopter::detail::guarded_main<CLI::ParseError>("poster_textures", app, [&]() -> int {
    std::string scene, out, data_cache;
    app.add_option("--scene", scene, "scene file (JSON)")->required()->check(CLI::ExistingFile);
    app.add_option("--out", out, "output folder (must exist)")->required();
    app.add_option("--data-cache", data_cache, "folder for ${HOROPTER_DATA_CACHE} in the scene file");
    app.parse(argc, argv);
    std::error_code ec;
    if (!fs::is_directory(out, ec)) throw horopter::IoError("poster_textures: the output folder does not exist", out);
    horopter::sim::SceneFileOptions opt;
    opt.data_cache = data_cache;
    const horopter::sim::SimulationSpec spec = horopter::sim::load_scene_file(scene, opt);
    for (const auto& w : spec.warnings) std::cerr << "poster_textures: warning: " << w << "\n";
    if (spec.scene.landmarks().empty()) throw horopter::InvalidArgument("poster_textures: the scene has no poster", scene);
    std::map<int, std::string> written;
    for (const auto& l : spec.scene.landmarks()) {
      const int t = poster_texture(spec.scene, l);
      if (t < 0) throw horopter::InvalidArgument("poster_textures: no textured quad at the poster's corners", l.name);
      const cv::Mat& rgb = spec.scene.textures()[static_cast<std::size_t>(t)];
      std::cout << l.name << " " << t << " " << rgb.cols << " " << rgb.rows;
      if (const auto it = written.find(t); it != written.end()) {
        std::cout << " same as " << it->second << "\n";
        continue;
      }
      cv::Mat bgr;
      cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
      const fs::path file = fs::path(out) / (l.name + ".png");
      if (!cv::imwrite(file.string(), bgr)) throw horopter::IoError("poster_textures: cannot write", file.string());
      written[t] = l.name;
      std::cout << "\n";
    }
    return 0;
  });
}
