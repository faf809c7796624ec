// horopter retina: the 2D retinotopic (cortical) map of an image, or of every
// image of a folder (paper Sec. 3.1; docs/binocular.md, "Retinotopic maps").
//
//   horopter retina (--image IMG | --images DIR) --out DIR
//       [--map wedge-dipole|log-polar] [--width 640] [--height 320]
//
// wedge-dipole: the wedge–dipole model of V1 (Eqs. 5–7) on both hemifields
// side by side (Hemifields<WedgeDipoleMap>: wedge alphas 0.3, 0.35, 0.3 for
// area 1, dipole k 40, a 2, b 0.6 x the larger image side), the fovea at the
// image centre, the cortical window fitted to the image's forward image (it
// is much wider than tall: V1 compresses the angle, so it is shown stretched
// vertically). log-polar: Eq. 4 on the modulus (SemiLogPolarMap as
// cv::warpPolar(WARP_POLAR_LOG) samples it: log radius along the columns up
// to the half diagonal, the angle along the rows).
//
// Writes DIR/<image stem>_cortical.png (the image's colours; pixels whose
// source lies outside the image are black) and DIR/retina.json (the map, its
// parameters and, per image, its size and the cortical window). Every image
// is read and mapped before anything is written; each file is written to a
// temporary name and renamed.
#include <algorithm>
#include <cctype>
#include <complex>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "image_files.hpp"
#include "horopter/binocular/cyclopean.hpp"
#include "horopter/binocular/remap.hpp"
#include "horopter/binocular/retinotopic.hpp"
#include "horopter/detail/atomic_file.hpp"
#include "horopter/detail/grey.hpp"
#include "horopter/detail/program_main.hpp"
#include "horopter/error.hpp"
#include "programs.hpp"

namespace fs = std::filesystem;
using namespace horopter;
using namespace horopter::binocular;

namespace {

/// The largest cortical image side.
constexpr int kMaxSide = 8192;

/// The images of `dir` (image_files.hpp), sorted by name.
std::vector<fs::path> images_in(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw IoError("horopter retina: --images is not a folder", dir.string());
  const std::vector<fs::path> out = horopter::cli::image_files_in(dir, "horopter retina");
  if (out.empty())
    throw IoError("horopter retina: the folder holds no image (png, jpg, jpeg, pgm, ppm, bmp, tif)", dir.string());
  return out;
}

/// One image's cortical image with its window.
struct Cortical {
  cv::Mat image;
  CorticalWindow window;
  cv::Size source;
};

/// The cortical image of `img` under `map` ("wedge-dipole" or "log-polar"), `size` pixels.
Cortical cortical_image(const cv::Mat& img, const std::string& map, cv::Size size) {
  const cv::Point2d fovea((img.cols - 1) / 2.0, (img.rows - 1) / 2.0);
  if (map == "log-polar") {
    const double max_radius = 0.5 * std::hypot(img.cols, img.rows);
    const auto m = SemiLogPolarMap<>::opencv(size.width, size.height, max_radius);
    const CorticalWindow win{0, static_cast<double>(size.width), 0, static_cast<double>(size.height)};
    return {RetinotopicRemap::of(m, img.size(), fovea, size, win, false).to_cortical(img), win, img.size()};
  }
  // the wedge–dipole model (V1), both hemifields side by side
  const Hemifields<WedgeDipoleMap<>> m{{{0.3, 0.35, 0.3, 1}, {40.0, 2.0, 0.6 * std::max(img.cols, img.rows)}}};
  const auto win = RetinotopicRemap::fit_window([m](std::complex<double> z) { return m.forward(z); }, img.size(), fovea);
  return {RetinotopicRemap::of(m, img.size(), fovea, size, win).to_cortical(img), win, img.size()};
}

}  // namespace

int horopter::programs::retina(int argc, char** argv) {
  CLI::App app{"Horopter retina: 2D retinotopic (cortical) maps of an image or of every image of a folder"};
  return horopter::detail::guarded_main<CLI::ParseError>(argv[0], app, [&]() -> int {
    fs::path image, images, out;
    std::string map = "wedge-dipole";
    int width = 640, height = 320;
    auto* one = app.add_option("--image", image, "one image");
    auto* many = app.add_option("--images", images, "a folder: every image in it (name order)");
    one->excludes(many);
    app.add_option("--out", out, "output folder (created)");
    app.add_option("--map", map, "wedge-dipole (V1, both hemifields) or log-polar")
        ->check(CLI::IsMember({"wedge-dipole", "log-polar"}))
        ->capture_default_str();
    app.add_option("--width", width, "cortical image width (px)")->capture_default_str();
    app.add_option("--height", height, "cortical image height (px)")->capture_default_str();
    app.parse(argc, argv);
    if (width < 1 || width > kMaxSide || height < 1 || height > kMaxSide)
      throw InvalidArgument("horopter retina: --width and --height must be in [1, 8192]", {},
                            std::to_string(width) + "x" + std::to_string(height));
    if (image.empty() == images.empty()) throw InvalidArgument("horopter retina: give --image or --images");
    if (out.empty()) throw InvalidArgument("horopter retina: give --out");
    const std::vector<fs::path> files = image.empty() ? images_in(images) : std::vector<fs::path>{image};
    // Every image read and mapped first: a bad one stops the run before anything is written.
    std::vector<Cortical> maps;
    std::map<std::string, fs::path> stems;  // two images of one stem would write one file
    for (const fs::path& f : files) {
      const auto [it, fresh] = stems.emplace(f.stem().string(), f);
      if (!fresh)
        throw InvalidArgument("horopter retina: two images have the same name without the extension", f.string(),
                              it->second.filename().string());
      const cv::Mat img = horopter::detail::read_image_file(f, cv::IMREAD_ANYCOLOR, "horopter retina");
      maps.push_back(cortical_image(img, map, cv::Size(width, height)));
    }
    fs::create_directories(out);
    nlohmann::json j;
    j["map"] = map;
    j["cortical_size"] = {width, height};
    if (map == "wedge-dipole")
      j["parameters"] = {{"wedge_alphas", {0.3, 0.35, 0.3}}, {"area", 1}, {"dipole_k", 40.0}, {"dipole_a", 2.0},
                         {"dipole_b", "0.6 x the larger image side"}};
    else
      j["parameters"] = {{"k", "width / ln(max_radius)"}, {"a", 1}, {"m", "height / 2 pi"},
                         {"max_radius", "half the image diagonal"}};
    j["images"] = nlohmann::json::array();
    for (std::size_t k = 0; k < files.size(); ++k) {
      const std::string name = files[k].stem().string() + "_cortical.png";
      write_image_atomic((out / name).string(), maps[k].image);
      const CorticalWindow& w = maps[k].window;
      j["images"].push_back({{"file", files[k].string()},
                             {"size", {maps[k].source.width, maps[k].source.height}},
                             {"cortical", name},
                             {"window", {w.u_min, w.u_max, w.v_min, w.v_max}}});
    }
    horopter::detail::write_stream_atomically(out / "retina.json", [&](std::ostream& o) { o << j.dump(2) << '\n'; }, true);
    std::cout << "horopter retina: " << files.size() << " image" << (files.size() == 1 ? "" : "s") << " mapped ("
              << map << ", " << width << "x" << height << "); wrote " << out.string() << "/*_cortical.png, retina.json\n";
    return 0;
  });
}
