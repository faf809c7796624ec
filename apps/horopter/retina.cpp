// horopter retina: the 2D retinotopic (cortical) map of an image, or of every
// image of a folder (paper Sec. 3.1; docs/binocular.md, "Retinotopic maps").
//
//   horopter retina (--image IMG | --images DIR) --out DIR
//       [--map wedge-dipole|log-polar] [--width 640] [--height 320] [--fovea X,Y]
//       [--wedge-alphas 0.3,0.35,0.3] [--dipole-k 40] [--dipole-a 2] [--dipole-b-scale 0.6]
//
// wedge-dipole: the wedge–dipole model of V1 (Eqs. 5–7) on both hemifields
// side by side (Hemifields<WedgeDipoleMap>: wedge alphas 0.3, 0.35, 0.3 for
// area 1, dipole k 40, a 2, b 0.6 x the larger image side: the defaults of
// the options), the fovea at the image centre (or --fovea), the cortical window fitted to the image's forward image (it
// is much wider than tall: V1 compresses the angle, so it is shown stretched
// vertically). log-polar: Eq. 4 on the modulus (SemiLogPolarMap as
// cv::warpPolar(WARP_POLAR_LOG) samples it: log radius along the columns up
// to the farthest image corner from the fovea, the angle along the rows).
//
// Writes DIR/<image stem>_cortical.png (the image's colours; pixels whose
// source lies outside the image are black) and DIR/retina.json (the map, its
// parameters and, per image, its size and the cortical window). Every image
// is read and mapped before anything is written; each file is written to a
// temporary name and renamed.
#include <algorithm>
#include <cctype>
#include <cmath>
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

/// The map's parameters (the command line's; the defaults are the ones of
/// docs/binocular.md's figures).
struct RetinaParams {
  std::string map = "wedge-dipole";
  std::vector<double> fovea;                       ///< (x, y) pixels; empty: the image centre
  std::vector<double> alphas{0.3, 0.35, 0.3};      ///< the wedge shears of Eq. 7 (area 1 uses alpha1)
  double dipole_k = 40.0, dipole_a = 2.0;          ///< Eq. 5
  double dipole_b_scale = 0.6;                     ///< b = this x the larger image side
};

/// Refuses parameters the maps are not defined for.
void check_params(const RetinaParams& p) {
  auto finite_positive = [](double v) { return std::isfinite(v) && v > 0; };
  for (const double a : p.alphas)
    if (!finite_positive(a) || a > 1)
      throw InvalidArgument("horopter retina: --wedge-alphas must be in (0, 1]", {}, std::to_string(a));
  if (!finite_positive(p.dipole_k)) throw InvalidArgument("horopter retina: --dipole-k must be finite and > 0", {}, std::to_string(p.dipole_k));
  if (!finite_positive(p.dipole_a)) throw InvalidArgument("horopter retina: --dipole-a must be finite and > 0", {}, std::to_string(p.dipole_a));
  if (!finite_positive(p.dipole_b_scale))
    throw InvalidArgument("horopter retina: --dipole-b-scale must be finite and > 0", {}, std::to_string(p.dipole_b_scale));
  for (const double f : p.fovea)
    if (!std::isfinite(f)) throw InvalidArgument("horopter retina: --fovea must be finite", {}, std::to_string(f));
}

/// The fovea of `img`: the given pixel (inside the image) or the image centre.
cv::Point2d fovea_of(const cv::Mat& img, const RetinaParams& p, const fs::path& file) {
  if (p.fovea.empty()) return {(img.cols - 1) / 2.0, (img.rows - 1) / 2.0};
  const cv::Point2d f(p.fovea[0], p.fovea[1]);
  if (f.x < 0 || f.y < 0 || f.x > img.cols - 1 || f.y > img.rows - 1)
    throw InvalidArgument("horopter retina: --fovea is outside the image (" + std::to_string(img.cols) + "x" +
                              std::to_string(img.rows) + ")",
                          file.string(), std::to_string(f.x) + "," + std::to_string(f.y));
  return f;
}

/// The cortical image of `img` under the map of `p`, `size` pixels, the fovea at `fovea`.
Cortical cortical_image(const cv::Mat& img, const RetinaParams& p, cv::Size size, cv::Point2d fovea) {
  if (p.map == "log-polar") {
    // up to the farthest image corner from the fovea (the half diagonal for the centre)
    double max_radius = 0;
    for (const cv::Point2d c : {cv::Point2d(-0.5, -0.5), cv::Point2d(img.cols - 0.5, -0.5), cv::Point2d(-0.5, img.rows - 0.5),
                                cv::Point2d(img.cols - 0.5, img.rows - 0.5)})
      max_radius = std::max(max_radius, std::hypot(c.x - fovea.x, c.y - fovea.y));
    const auto m = SemiLogPolarMap<>::opencv(size.width, size.height, max_radius);
    const CorticalWindow win{0, static_cast<double>(size.width), 0, static_cast<double>(size.height)};
    return {RetinotopicRemap::of(m, img.size(), fovea, size, win, false).to_cortical(img), win, img.size()};
  }
  // the wedge–dipole model (V1), both hemifields side by side
  const Hemifields<WedgeDipoleMap<>> m{{{p.alphas[0], p.alphas[1], p.alphas[2], 1},
                                        {p.dipole_k, p.dipole_a, p.dipole_b_scale * std::max(img.cols, img.rows)}}};
  const auto win = RetinotopicRemap::fit_window([m](std::complex<double> z) { return m.forward(z); }, img.size(), fovea);
  return {RetinotopicRemap::of(m, img.size(), fovea, size, win).to_cortical(img), win, img.size()};
}

}  // namespace

int horopter::programs::retina(int argc, char** argv) {
  CLI::App app{"Horopter retina: 2D retinotopic (cortical) maps of an image or of every image of a folder"};
  return horopter::detail::guarded_main<CLI::ParseError>(argv[0], app, [&]() -> int {
    fs::path image, images, out;
    RetinaParams p;
    int width = 640, height = 320;
    auto* one = app.add_option("--image", image, "one image");
    auto* many = app.add_option("--images", images, "a folder: every image in it (name order)");
    one->excludes(many);
    app.add_option("--out", out, "output folder (created)");
    app.add_option("--map", p.map, "wedge-dipole (V1, both hemifields) or log-polar")
        ->check(CLI::IsMember({"wedge-dipole", "log-polar"}))
        ->capture_default_str();
    app.add_option("--width", width, "cortical image width (px)")->capture_default_str();
    app.add_option("--height", height, "cortical image height (px)")->capture_default_str();
    app.add_option("--fovea", p.fovea, "fovea X,Y in pixels (default: the image centre)")->expected(2)->delimiter(',');
    app.add_option("--wedge-alphas", p.alphas, "wedge-dipole: the shears alpha1,alpha2,alpha3 of Eq. 7 (V1 uses alpha1)")
        ->expected(3)->delimiter(',')->capture_default_str();
    app.add_option("--dipole-k", p.dipole_k, "wedge-dipole: k of Eq. 5")->capture_default_str();
    app.add_option("--dipole-a", p.dipole_a, "wedge-dipole: a of Eq. 5 (pixels)")->capture_default_str();
    app.add_option("--dipole-b-scale", p.dipole_b_scale, "wedge-dipole: b of Eq. 5 as a multiple of the larger image side")
        ->capture_default_str();
    app.parse(argc, argv);
    check_params(p);
    if (width < 1 || width > kMaxSide || height < 1 || height > kMaxSide)
      throw InvalidArgument("horopter retina: --width and --height must be in [1, 8192]", {},
                            std::to_string(width) + "x" + std::to_string(height));
    if (image.empty() == images.empty()) throw InvalidArgument("horopter retina: give --image or --images");
    if (out.empty()) throw InvalidArgument("horopter retina: give --out");
    const std::vector<fs::path> files = image.empty() ? images_in(images) : std::vector<fs::path>{image};
    // Every image read and mapped first: a bad one stops the run before anything is written.
    std::vector<Cortical> maps;
    std::vector<cv::Point2d> foveae;
    std::map<std::string, fs::path> stems;  // two images of one stem would write one file
    for (const fs::path& f : files) {
      const auto [it, fresh] = stems.emplace(f.stem().string(), f);
      if (!fresh)
        throw InvalidArgument("horopter retina: two images have the same name without the extension", f.string(),
                              it->second.filename().string());
      const cv::Mat img = horopter::detail::read_image_file(f, cv::IMREAD_ANYCOLOR, "horopter retina");
      const cv::Point2d fovea = fovea_of(img, p, f);
      maps.push_back(cortical_image(img, p, cv::Size(width, height), fovea));
      foveae.push_back(fovea);
    }
    fs::create_directories(out);
    nlohmann::json j;
    j["map"] = p.map;
    j["cortical_size"] = {width, height};
    if (p.map == "wedge-dipole")
      j["parameters"] = {{"wedge_alphas", p.alphas}, {"area", 1}, {"dipole_k", p.dipole_k}, {"dipole_a", p.dipole_a},
                         {"dipole_b_scale", p.dipole_b_scale}, {"dipole_b", "dipole_b_scale x the larger image side"}};
    else
      j["parameters"] = {{"k", "width / ln(max_radius)"}, {"a", 1}, {"m", "height / 2 pi"},
                         {"max_radius", "the distance from the fovea to the farthest image corner"}};
    j["images"] = nlohmann::json::array();
    for (std::size_t k = 0; k < files.size(); ++k) {
      const std::string name = files[k].stem().string() + "_cortical.png";
      write_image_atomic((out / name).string(), maps[k].image);
      const CorticalWindow& w = maps[k].window;
      j["images"].push_back({{"file", files[k].string()},
                             {"size", {maps[k].source.width, maps[k].source.height}},
                             {"cortical", name},
                             {"fovea", {foveae[k].x, foveae[k].y}},
                             {"window", {w.u_min, w.u_max, w.v_min, w.v_max}}});
    }
    horopter::detail::write_stream_atomically(out / "retina.json", [&](std::ostream& o) { o << j.dump(2) << '\n'; }, true);
    std::cout << "horopter retina: " << files.size() << " image" << (files.size() == 1 ? "" : "s") << " mapped ("
              << p.map << ", " << width << "x" << height << "); wrote " << out.string() << "/*_cortical.png, retina.json\n";
    return 0;
  });
}
