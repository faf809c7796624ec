// The demo's report folder: trajectories (TUM), map (PLY), landmark spheres
// (JSON, CSV), plots (PNG, drawn with OpenCV), summary.json with every
// figure beside its bound, index.html with the plots and an offline 3D view
// (Debian's libjs-three copied next to it).
#include "demo_internal.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

#include <Eigen/Eigenvalues>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "horopter/binocular/cyclopean.hpp"
#include "horopter/detail/atomic_file.hpp"
#include "horopter/detail/json.hpp"
#include "horopter/error.hpp"

namespace horopter::demo {

namespace fs = std::filesystem;
using OJson = nlohmann::ordered_json;

bool Figure::ok() const { return std::isfinite(value) && (upper ? value <= bound : value >= bound); }

namespace {

double position_trace(const Eigen::Matrix<double, 6, 6>& P) { return P.bottomRightCorner<3, 3>().trace(); }

/// 3 sigma along the largest axis of a landmark's centre covariance (m).
double sphere_radius(const slam::StereoEkf& ekf, int id) {
  const Eigen::Matrix3d P = ekf.landmark_covariance(id).topLeftCorner<3, 3>();
  return 3 * std::sqrt(std::max(0.0, Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(P).eigenvalues().maxCoeff()));
}

void write_png(const fs::path& path, const cv::Mat& image) { binocular::write_image_atomic(path.string(), image); }

void write_text(const fs::path& path, const std::string& text) {
  detail::write_stream_atomically(path, [&](std::ostream& o) { o << text; }, true);
}

// --- plots ---

struct Series {
  std::string name;
  cv::Scalar colour;
  std::vector<double> x, y;
};

std::string tick_label(double v) {
  std::ostringstream s;
  s << std::setprecision(3) << v;
  return s.str();
}

/// A named vertical marker of a plot (a solid line with its name at the top).
struct Marker {
  double x = 0;
  std::string name;
  cv::Scalar colour;
};

/// A line plot (white background, axes with ticks, legend); log_y draws
/// log10 of the values (positive ones) with decade ticks; vlines are
/// dashed vertical markers (x values), hline a horizontal reference, markers
/// solid named vertical lines (events: a kidnap, a relocalisation).
cv::Mat line_plot(const std::string& title, const std::string& xlabel, const std::string& ylabel,
                  const std::vector<Series>& series, bool log_y, const std::vector<double>& vlines = {},
                  std::optional<double> hline = std::nullopt, const std::string& hline_name = "",
                  const std::vector<Marker>& markers = {}) {
  const int W = 900, H = 480, L = 90, R = 20, T = 40, B = 60;
  cv::Mat img(H, W, CV_8UC3, cv::Scalar::all(255));
  auto ty = [&](double y) { return log_y ? std::log10(y) : y; };
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const auto& s : series)
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.y[i]) || (log_y && !(s.y[i] > 0))) continue;
      x0 = std::min(x0, s.x[i]);
      x1 = std::max(x1, s.x[i]);
      y0 = std::min(y0, ty(s.y[i]));
      y1 = std::max(y1, ty(s.y[i]));
    }
  if (hline && (!log_y || *hline > 0)) {
    y0 = std::min(y0, ty(*hline));
    y1 = std::max(y1, ty(*hline));
  }
  if (!(x1 > x0)) x1 = x0 + 1;
  if (log_y) {
    y0 = std::floor(y0);
    y1 = std::ceil(y1);
  } else {
    y0 = std::min(y0, 0.0);
  }
  if (!(y1 > y0)) y1 = y0 + 1;
  auto px = [&](double x) { return L + (x - x0) / (x1 - x0) * (W - L - R); };
  auto py = [&](double y) { return H - B - (ty(y) - y0) / (y1 - y0) * (H - T - B); };
  const cv::Scalar grey(200, 200, 200), black(0, 0, 0);
  // ticks
  for (int k = 0; k <= 5; ++k) {
    const double x = x0 + (x1 - x0) * k / 5.0;
    cv::line(img, {static_cast<int>(px(x)), T}, {static_cast<int>(px(x)), H - B}, grey, 1);
    cv::putText(img, tick_label(x), {static_cast<int>(px(x)) - 15, H - B + 20}, cv::FONT_HERSHEY_SIMPLEX, 0.45, black, 1,
                cv::LINE_AA);
  }
  const int ny = log_y ? static_cast<int>(y1 - y0) : 5;
  for (int k = 0; k <= ny; ++k) {
    const double yt = y0 + (y1 - y0) * k / ny;
    const double yv = log_y ? std::pow(10.0, yt) : yt;
    const int y = static_cast<int>(py(yv));
    cv::line(img, {L, y}, {W - R, y}, grey, 1);
    cv::putText(img, tick_label(yv), {5, y + 5}, cv::FONT_HERSHEY_SIMPLEX, 0.45, black, 1, cv::LINE_AA);
  }
  cv::rectangle(img, {L, T}, {W - R, H - B}, black, 1);
  for (const double v : vlines)
    for (int y = T; y < H - B; y += 8)
      cv::line(img, {static_cast<int>(px(v)), y}, {static_cast<int>(px(v)), std::min(y + 4, H - B)},
               cv::Scalar(0, 140, 0), 1);
  for (std::size_t k = 0; k < markers.size(); ++k) {
    const int x = static_cast<int>(px(markers[k].x));
    cv::line(img, {x, T}, {x, H - B}, markers[k].colour, 2);
    cv::putText(img, markers[k].name, {x + 4, T + 16 + 16 * static_cast<int>(k % 3)}, cv::FONT_HERSHEY_SIMPLEX, 0.45,
                markers[k].colour, 1, cv::LINE_AA);
  }
  if (hline && (!log_y || *hline > 0)) {
    cv::line(img, {L, static_cast<int>(py(*hline))}, {W - R, static_cast<int>(py(*hline))}, cv::Scalar(0, 0, 200), 1,
             cv::LINE_AA);
    cv::putText(img, hline_name, {W - R - 220, static_cast<int>(py(*hline)) - 6}, cv::FONT_HERSHEY_SIMPLEX, 0.45,
                cv::Scalar(0, 0, 200), 1, cv::LINE_AA);
  }
  for (const auto& s : series) {
    std::vector<cv::Point> pts;
    auto flush = [&] {
      if (pts.size() > 1) cv::polylines(img, pts, false, s.colour, 2, cv::LINE_AA);
      pts.clear();
    };
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.y[i]) || (log_y && !(s.y[i] > 0))) {
        flush();
        continue;
      }
      pts.emplace_back(static_cast<int>(px(s.x[i])), static_cast<int>(py(s.y[i])));
    }
    flush();
  }
  int ly = T + 20;  // the legend, top right
  for (const auto& s : series) {
    cv::line(img, {W - R - 250, ly - 5}, {W - R - 220, ly - 5}, s.colour, 3);
    cv::putText(img, s.name, {W - R - 213, ly}, cv::FONT_HERSHEY_SIMPLEX, 0.5, black, 1, cv::LINE_AA);
    ly += 20;
  }
  cv::putText(img, title, {L, 25}, cv::FONT_HERSHEY_SIMPLEX, 0.6, black, 1, cv::LINE_AA);
  cv::putText(img, xlabel, {W / 2 - 40, H - 15}, cv::FONT_HERSHEY_SIMPLEX, 0.5, black, 1, cv::LINE_AA);
  cv::putText(img, ylabel, {5, T - 10 > 12 ? T - 10 : 12}, cv::FONT_HERSHEY_SIMPLEX, 0.45, black, 1, cv::LINE_AA);
  return img;
}

/// The confusion matrix: rows true class, columns predicted; cells shaded by
/// the row's share, with the counts.
cv::Mat confusion_plot(const RecognitionResult& r) {
  const int n = static_cast<int>(r.classes.size()), cell = 90, L = 110, T = 70;
  cv::Mat img(T + n * cell + 30, std::max(L + n * cell + 20, 560), CV_8UC3, cv::Scalar::all(255));
  const cv::Scalar black(0, 0, 0);
  for (int i = 0; i < n; ++i) {
    int row = 0;
    for (int j = 0; j < n; ++j) row += r.confusion[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
    for (int j = 0; j < n; ++j) {
      const int c = r.confusion[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
      const double share = row > 0 ? static_cast<double>(c) / row : 0;
      const cv::Rect box(L + j * cell, T + i * cell, cell, cell);
      const cv::Scalar fill = i == j ? cv::Scalar(255 - 155 * share, 255 - 55 * share, 255 - 155 * share)
                                     : cv::Scalar(255 - 155 * share, 255 - 155 * share, 255);
      cv::rectangle(img, box, fill, cv::FILLED);
      cv::rectangle(img, box, black, 1);
      cv::putText(img, std::to_string(c), {box.x + cell / 2 - 12, box.y + cell / 2 + 8}, cv::FONT_HERSHEY_SIMPLEX, 0.8,
                  black, 2, cv::LINE_AA);
    }
    cv::putText(img, r.classes[static_cast<std::size_t>(i)], {8, T + i * cell + cell / 2 + 5}, cv::FONT_HERSHEY_SIMPLEX,
                0.55, black, 1, cv::LINE_AA);
    cv::putText(img, r.classes[static_cast<std::size_t>(i)], {L + i * cell + 10, T - 10}, cv::FONT_HERSHEY_SIMPLEX,
                0.55, black, 1, cv::LINE_AA);
  }
  std::ostringstream t;
  t << "accuracy " << std::fixed << std::setprecision(1) << 100 * r.accuracy << " % of " << r.test_views
    << " test windows (rows: true, columns: predicted)";
  cv::putText(img, t.str(), {8, 25}, cv::FONT_HERSHEY_SIMPLEX, 0.5, black, 1, cv::LINE_AA);
  return img;
}

/// The kidnaps' markers (the first black frame, the first frame after them)
/// and the relocalisations (time axis: the truth's clock, which jumps at a kidnap).
std::vector<Marker> event_markers(const TourResult& t) {
  std::vector<Marker> m;
  const auto time = [&](long i) { return t.frames[static_cast<std::size_t>(std::clamp<long>(i, 0, static_cast<long>(t.frames.size()) - 1))].time; };
  for (const KidnapResult& k : t.kidnaps) {
    m.push_back({time(k.event.frame), "kidnap (black)", cv::Scalar(0, 0, 220)});
    if (k.fix >= 0) m.push_back({time(k.fix), "relocalised", cv::Scalar(160, 0, 160)});
  }
  return m;
}

// --- data files ---

/// The map's landmarks as spheres: centre, radius 3 sigma of the centre's
/// largest axis (the uncertainty sphere), the plane's normal.
OJson landmark_spheres(const slam::StereoEkf& ekf) {
  OJson a = OJson::array();
  for (const slam::MapLandmark& l : ekf.landmarks()) {
    const double r = sphere_radius(ekf, l.id);
    const Eigen::Vector3d n = l.normal();
    a.push_back({{"id", l.id},
                 {"label", l.label},
                 {"centre", {l.centre.x(), l.centre.y(), l.centre.z()}},
                 {"radius_3sigma_m", r},
                 {"normal", {n.x(), n.y(), n.z()}},
                 {"times_matched", l.times_matched}});
  }
  return a;
}

std::string timings_csv(const TourResult& t) {
  std::ostringstream o;
  o << "frame,time,render_ms,slam_points_ms,slam_landmarks_ms,landmark_stage_ms,landmark_stage_ran\n";
  o.precision(6);
  for (const auto& f : t.frames)
    o << f.index << ',' << f.time << ',' << f.render_ms << ',' << f.slam_ms[0] << ',' << f.slam_ms[1] << ','
      << f.landmark_ms << ',' << int(f.landmarks.ran) << '\n';
  return o.str();
}

std::string html_escape(const std::string& s) {
  std::string o;
  for (const char c : s) {
    if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '&') o += "&amp;";
    else o += c;
  }
  return o;
}

/// The 3D view's data (world frame, z up, metres).
OJson scene_data(const Report& rep) {
  const TourResult& t = *rep.tour;
  OJson d;
  auto path = [](const std::vector<slam::TimedPose>& p) {
    OJson a = OJson::array();
    for (const auto& x : p) {
      const Eigen::Vector3d v = slam::translation_of(x.world_T_head);
      a.push_back({std::round(v.x() * 1e4) / 1e4, std::round(v.y() * 1e4) / 1e4, std::round(v.z() * 1e4) / 1e4});
    }
    return a;
  };
  d["truth"] = path(t.truth);
  d["points_only"] = path(t.log[0].trajectory);
  d["with_landmarks"] = path(t.log[1].trajectory);
  OJson pts = OJson::array();
  const slam::StereoEkf& ekf = t.slam[1]->filter();
  for (const slam::Feature& f : ekf.features()) {
    const Eigen::Vector3d p = ekf.feature_position(f.id);
    if (p.allFinite() && p.norm() < 1e3)
      pts.push_back({std::round(p.x() * 1e4) / 1e4, std::round(p.y() * 1e4) / 1e4, std::round(p.z() * 1e4) / 1e4});
  }
  d["map_points"] = pts;
  d["landmarks"] = landmark_spheres(ekf);
  // The kidnap (the true head before and after the jump) and the fix (relocalise's pose).
  OJson events = OJson::array();
  const auto xyz = [](const cga::Motord& m) {
    const Eigen::Vector3d v = slam::translation_of(m);
    return OJson::array({v.x(), v.y(), v.z()});
  };
  for (const KidnapResult& k : t.kidnaps) {
    const auto frame = [&](long i) -> const TourFrame& { return t.frames[static_cast<std::size_t>(i)]; };
    events.push_back({{"what", "kidnap: from"}, {"at", xyz(frame(k.event.frame - 1).truth)}, {"colour", 0xff3030}});
    events.push_back({{"what", "kidnap: to"}, {"at", xyz(frame(k.event.frame).truth)}, {"colour", 0xff3030}});
    if (k.fix >= 0)
      events.push_back({{"what", "relocalised"}, {"at", xyz(frame(k.fix).landmarks.fix->world_T_head)}, {"colour", 0xc040ff}});
  }
  d["events"] = events;
  const GazeResult& g = *rep.gaze;
  d["horopter"] = {{"centre", {g.horopter_centre_world.x(), g.horopter_centre_world.y(), g.horopter_centre_world.z()}},
                   {"radius", g.horopter_radius},
                   {"fixation", {g.fixation_world.x(), g.fixation_world.y(), g.fixation_world.z()}}};
  OJson objs = OJson::array();
  for (const auto& o : rep.scene->objects) objs.push_back({{"name", o.name}, {"centre", {o.centre.x(), o.centre.y(), o.centre.z()}}});
  d["objects"] = objs;
  return d;
}

const char* kViewScript = R"js(
(function () {
  const D = DEMO_DATA;
  const box = document.getElementById('view3d');
  const renderer = new THREE.WebGLRenderer({antialias: true, preserveDrawingBuffer: true});
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setSize(box.clientWidth, box.clientHeight);
  renderer.setClearColor(0x10141c);
  box.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  const camera = new THREE.PerspectiveCamera(50, box.clientWidth / box.clientHeight, 0.05, 500);
  camera.up.set(0, 0, 1);
  function line(points, colour) {
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(points.flat(), 3));
    return new THREE.Line(g, new THREE.LineBasicMaterial({color: colour}));
  }
  scene.add(line(D.truth, 0xbbbbbb));
  scene.add(line(D.points_only, 0x4f8fff));
  scene.add(line(D.with_landmarks, 0xff9f2f));
  const pg = new THREE.BufferGeometry();
  pg.setAttribute('position', new THREE.Float32BufferAttribute(D.map_points.flat(), 3));
  scene.add(new THREE.Points(pg, new THREE.PointsMaterial({color: 0xffffff, size: 0.05})));
  function sphere(c, r, colour) {
    const m = new THREE.Mesh(new THREE.SphereGeometry(r, 24, 16),
                             new THREE.MeshBasicMaterial({color: colour, wireframe: true}));
    m.position.set(c[0], c[1], c[2]);
    return m;
  }
  // landmark spheres: 3 sigma of the centre, drawn at least 0.1 m wide to be seen
  for (const l of D.landmarks) scene.add(sphere(l.centre, Math.max(l.radius_3sigma_m, 0.1), 0x3fdf5f));
  if (D.horopter.radius > 0) scene.add(sphere(D.horopter.centre, D.horopter.radius, 0xff4fd8));
  for (const o of D.objects) scene.add(sphere(o.centre, 0.04, 0xffff40));
  // the kidnap (red: the true head before and after the jump, joined) and the fix (purple)
  for (const e of D.events) scene.add(sphere(e.at, 0.12, e.colour));
  const jumps = D.events.filter(function (e) { return e.what.indexOf('kidnap') === 0; });
  for (let i = 0; i + 1 < jumps.length; i += 2) scene.add(line([jumps[i].at, jumps[i + 1].at], 0xff3030));
  scene.add(new THREE.GridHelper(24, 24, 0x444444, 0x2a2a2a).rotateX(Math.PI / 2));
  // look at the whole tour from above and behind its start
  let lo = [1e9, 1e9, 1e9], hi = [-1e9, -1e9, -1e9];
  for (const p of D.truth.concat(D.map_points)) for (let i = 0; i < 3; ++i) { lo[i] = Math.min(lo[i], p[i]); hi[i] = Math.max(hi[i], p[i]); }
  const c = new THREE.Vector3((lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2);
  camera.position.set(c.x - 2, c.y - 7, c.z + 6);
  let controls = null;
  if (THREE.OrbitControls) { controls = new THREE.OrbitControls(camera, renderer.domElement); controls.target.copy(c); controls.update(); }
  else camera.lookAt(c);
  function draw() { if (controls) controls.update(); renderer.render(scene, camera); requestAnimationFrame(draw); }
  draw();
  window.horopterView = {renderer: renderer, scene: scene, camera: camera, clear: [0x10, 0x14, 0x1c]};
})();
)js";

// The page's self-check, read by tests/apps/check_report.py from the DOM that
// headless Chromium dumps: how many images loaded (and which did not), and
// the share of the 3D view's pixels that differ from its clear colour, as
// JSON in <pre id="selfcheck"> (hidden). Runs after every image loaded or failed.
const char* kSelfCheckScript = R"js(
window.addEventListener('load', function () {
  const imgs = Array.from(document.images);
  const missing = imgs.filter(function (i) { return !(i.complete && i.naturalWidth > 0); })
                      .map(function (i) { return i.getAttribute('src'); });
  const out = {images: imgs.length, images_loaded: imgs.length - missing.length, missing: missing,
               canvas_changed: 0, webgl: 'none'};
  try {
    const v = window.horopterView;
    v.renderer.render(v.scene, v.camera);
    const gl = v.renderer.getContext(), w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
    const px = new Uint8Array(w * h * 4);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
    let n = 0;
    for (let i = 0; i < px.length; i += 4)
      if (px[i] !== v.clear[0] || px[i + 1] !== v.clear[1] || px[i + 2] !== v.clear[2]) ++n;
    out.canvas_changed = n / (w * h);
    out.webgl = gl.getParameter(gl.VERSION);
  } catch (e) {
    out.webgl = 'error: ' + e;
  }
  document.getElementById('selfcheck').textContent = JSON.stringify(out);
});
)js";

std::string html_page(const Report& rep, const OJson& summary) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>Horopter demo report</title>\n<style>\n"
       "body{font-family:sans-serif;margin:1.5em;max-width:1200px;background:#fafafa;color:#222}"
       "table{border-collapse:collapse;margin:0.5em 0}td,th{border:1px solid #bbb;padding:3px 8px;text-align:right}"
       "td:first-child,th:first-child{text-align:left}.bad{background:#fbb}.ok{background:#cfc}"
       "img{max-width:100%;border:1px solid #ccc;margin:4px 0}figure{margin:1em 0}"
       "#view3d{width:100%;height:560px;border:1px solid #888}\n</style></head><body>\n";
  h << "<h1>Horopter: the perception system on the demo scene</h1>\n<p>" << html_escape(rep.scene->description) << "</p>\n";
  h << "<p>Status: <b>" << (summary.at("ok").get<bool>() ? "every figure inside its bound" : "FIGURES OUTSIDE THEIR BOUNDS")
    << "</b>; wall time " << std::fixed << std::setprecision(1) << rep.wall_s << " s.</p>\n";
  h << "<h2>Figures and bounds</h2>\n<table><tr><th>figure</th><th>value</th><th>bound</th><th></th><th>what</th></tr>\n";
  for (const Figure& f : rep.figures)
    h << "<tr class=\"" << (f.ok() ? "ok" : "bad") << "\"><td>" << f.name << "</td><td>" << std::setprecision(4)
      << std::defaultfloat << f.value << ' ' << f.unit << "</td><td>" << (f.upper ? "&le; " : "&ge; ") << f.bound << ' '
      << f.unit << "</td><td>" << (f.ok() ? "ok" : "OUT") << "</td><td style=\"text-align:left\">" << html_escape(f.what)
      << "</td></tr>\n";
  h << "</table>\n<h2>Per-stage timings</h2>\n<table><tr><th>stage</th><th>ms</th></tr>\n";
  for (const auto& [k, v] : rep.timings_ms) h << "<tr><td>" << k << "</td><td>" << std::setprecision(3) << v << "</td></tr>\n";
  h << "</table>\n";
  h << "<h2>3D view</h2><p>Drag to orbit, wheel to zoom, right-drag to pan. Grey: true path; blue: EKF without "
       "landmarks; orange: with landmarks; white: map points; green: landmark spheres (3&sigma; of the centre, at least "
       "0.1 m); red: the kidnap (the true head before and after the jump); purple: where the landmarks relocalised the head; magenta: the horopter sphere through the gaze's fixation at the table; yellow: the table's objects.</p>\n"
       "<div id=\"view3d\"></div>\n";
  const std::pair<const char*, const char*> images[] = {
      {"trajectory_landmarks.png", "Top view with 3-sigma position ellipses: EKF with the landmark stage (ground truth grey, map points)"},
      {"trajectory_no_landmarks.png", "The same without landmarks"},
      {"covariance_trace.png", "Position covariance trace over time; dashed green: landmark re-sightings; red: the kidnap (its black frames start), purple: the landmark run relocalised"},
      {"position_error.png", "Position error of both runs against the truth over time: after the kidnap the landmark run is relocalised from the posters, the points-only run dead-reckons on from where it was"},
      {"cyclopean.png", "Cyclopean view of the gaze's last frame with the horopter (Vieth-Mueller circle) of the fixation"},
      {"centring_error.png", "Centring error of the table object in the narrow views"},
      {"narrow_view.png", "The left narrow view at the end of the gaze loop"},
      {"confusion.png", "Recognition confusion matrix (jet-kernel SVM trained in this run)"},
      {"recognition_windows.png", "One test window per object (80x60)"}};
  for (const auto& [file, caption] : images)
    h << "<figure><img src=\"" << file << "\" alt=\"" << file << "\""
      << (std::string(file) == "recognition_windows.png" ? " style=\"width:640px;image-rendering:pixelated\"" : "")
      << "><figcaption>" << caption << "</figcaption></figure>\n";
  h << "<h2>Files</h2><ul>";
  for (const std::string& f : report_files()) h << "<li><a href=\"" << f << "\">" << f << "</a></li>";
  h << "</ul>\n<script src=\"three.min.js\"></script>\n<script src=\"OrbitControls.js\"></script>\n<script>\nconst DEMO_DATA = "
    << scene_data(rep).dump() << ";\n" << kViewScript << "</script>\n<script>" << kSelfCheckScript
    << "</script>\n<pre id=\"selfcheck\" style=\"display:none\">pending</pre>\n</body></html>\n";
  return h.str();
}

}  // namespace

std::vector<std::string> report_files() {
  return {"summary.json", "index.html", "trajectory.tum", "trajectory_no_landmarks.tum", "ground_truth.tum", "map.ply",
          "landmarks.json", "landmarks.csv", "timings.csv", "trajectory_landmarks.png", "trajectory_no_landmarks.png",
          "covariance_trace.png", "position_error.png", "cyclopean.png", "centring_error.png", "narrow_view.png", "confusion.png",
          "recognition_windows.png", "three.min.js", "OrbitControls.js"};
}

ThreeJs find_three_js() {
  const fs::path dir = HOROPTER_THREE_JS_DIR;
  ThreeJs t{dir / "three.min.js", dir / "examples/js/controls/OrbitControls.js"};
  for (const fs::path& p : {t.three, t.orbit_controls})
    if (!fs::is_regular_file(p))
      throw IoError("demo: the 3D view needs Debian's libjs-three (apt-get install libjs-three; scripts/deps.sh): missing",
                    p.string());
  return t;
}

std::vector<Figure> figures_of(const TourResult& tour, const GazeResult& gaze, const RecognitionResult& rec) {
  std::vector<Figure> f;
  const double ate0 = tour.errors[0].ate_rmse, ate1 = tour.errors[1].ate_rmse;
  // The bounds: what the system achieves on the embedded scene with a margin (docs/demo.md).
  // Over the whole tour, the kidnap's black frames (the head blind, dead-reckoning 2 m behind) and what follows
  // included: the 6 blind frames alone give about 0.2 m RMSE.
  f.push_back({"ate_with_landmarks_m", "m", "ATE RMSE, EKF with the landmark stage (no alignment; the whole tour)", ate1,
               0.3, true});
  f.push_back({"ate_without_landmarks_m", "m", "ATE RMSE, EKF without landmarks (no alignment; the whole tour)", ate0, 1.0,
               true});
  f.push_back({"ate_ratio_with_over_without", "", "ATE with landmarks / ATE without", ate1 / ate0, 0.6, true});
  double worst = 0;
  for (const auto& r : tour.resightings) worst = std::max(worst, r.ratio);
  // The drift bound: landmarks seen again after >= 2 s out of sight (on the last leg, before the kidnap) and the
  // position covariance lower 10 frames later. No re-sighting: the ratio is NaN and fails.
  f.push_back({"landmark_resightings", "", "landmarks seen again (accepted) after >= 2 s out of sight",
               static_cast<double>(tour.resightings.size()), 2, false});
  f.push_back({"resighting_trace_ratio_max", "",
               "largest position-covariance trace 10 frames after a re-sighting / the frame before",
               tour.resightings.empty() ? std::nan("") : worst, 0.97, true});
  for (const auto& r : tour.resightings)  // each re-sighting with the same bound
    f.push_back({"resighting_landmark" + std::to_string(r.landmark) + "_frame" + std::to_string(r.frame) +
                     "_trace_ratio",
                 "",
                 "position-covariance trace 10 frames after this re-sighting / the frame before (last seen at frame " +
                     std::to_string(r.previous) + ")",
                 r.ratio, 0.97, true});
  // The kidnap: the landmark run relocalised from landmarks alone, the points-only run not.
  for (const KidnapResult& k : tour.kidnaps) {
    char carried[32];
    std::snprintf(carried, sizeof carried, "%.2f", k.jump_m);
    const std::string at = " (kidnap at frame " + std::to_string(k.event.frame) + ": " +
                           std::to_string(k.event.black_frames) + " black frames, the head carried " + carried + " m)";
    f.push_back({"kidnap_lost_after_frames", "frames", "frames from the kidnap's first black frame to the landmark run declared lost" + at,
                 k.lost < 0 ? std::nan("") : static_cast<double>(k.lost - k.event.frame), 3, true});
    f.push_back({"kidnap_relocalised_after_frames", "frames",
                 "frames from the first frame after the black ones to the landmark run's relocalisation" + at,
                 k.fix < 0 ? std::nan("") : static_cast<double>(k.fix - k.first_visible), 10, true});
    f.push_back({"kidnap_fix_landmarks", "", "landmarks the fix was computed from" + at,
                 k.fix < 0 ? std::nan("") : static_cast<double>(k.fix_landmarks), 2, false});
    f.push_back({"kidnap_fix_position_error_m", "m", "position error of the fix (relocalise's pose)" + at,
                 k.fix_position_error, 0.10, true});
    f.push_back({"kidnap_fix_heading_error_deg", "deg", "rotation error of the fix" + at, k.fix_heading_error_deg, 3, true});
    f.push_back({"kidnap_position_error_30_frames_after_fix_m", "m",
                 "landmark run's position error 30 frames after the fix" + at, k.position_error_after, 0.05, true});
    f.push_back({"kidnap_rotation_error_30_frames_after_fix_deg", "deg",
                 "landmark run's rotation error 30 frames after the fix" + at, k.rotation_error_deg_after, 1, true});
    f.push_back({"kidnap_landmarks_max_error_after_fix_m", "m",
                 "landmark run's largest position error from the fix to the tour's end" + at,
                 k.landmarks_max_error_after_fix, 0.35, true});
    f.push_back({"kidnap_trace_ratio_10_frames_after_fix", "",
                 "landmark run's position-covariance trace 10 frames after the fix / the frame before it (lost)" + at,
                 k.trace_after_fix / k.trace_before_fix, 0.5, true});
    f.push_back({"kidnap_points_only_mean_error_after_m", "m",
                 "points-only run's mean position error after the kidnap (no relocalisation: it dead-reckons on)" + at,
                 k.points_mean_error_after, 0.5, false});
  }
  f.push_back({"ate_with_landmarks_before_kidnap_m", "m", "ATE RMSE with landmarks, frames before the first kidnap",
               tour.errors_before_kidnap[1].ate_rmse, 0.04, true});
  f.push_back({"ate_without_landmarks_before_kidnap_m", "m", "ATE RMSE without landmarks, frames before the first kidnap",
               tour.errors_before_kidnap[0].ate_rmse, 0.12, true});
  f.push_back({"ate_ratio_before_kidnap_with_over_without", "",
               "ATE with landmarks / ATE without, frames before the first kidnap (the drift bound)",
               tour.errors_before_kidnap[1].ate_rmse / tour.errors_before_kidnap[0].ate_rmse, 0.95, true});
  // The landmark map: every poster seen is in it once, nothing else.
  int seen = 0, missing = 0, duplicates = 0;
  for (const PosterResult& p : tour.posters) {
    if (p.sightings == 0) continue;
    ++seen;
    missing += p.map_ids.empty() ? 1 : 0;
    duplicates += std::max<int>(0, static_cast<int>(p.map_ids.size()) - 1);
  }
  const double in_map = static_cast<double>(tour.slam[1]->filter().landmark_count());
  f.push_back({"landmark_map_posters_seen", "", "posters with at least one landmark observation (through the true pose)",
               static_cast<double>(seen), 4, false});
  f.push_back({"landmark_map_minus_posters_seen", "", "landmarks in the map - posters seen", in_map - seen, 0, true});
  f.push_back({"landmark_map_missing_posters", "", "posters seen with no landmark of the map on them",
               static_cast<double>(missing), 0, true});
  f.push_back({"landmark_map_duplicates", "", "map landmarks beyond the first on one poster",
               static_cast<double>(duplicates), 0, true});
  f.push_back({"landmark_map_spurious", "", "map landmarks on no poster", static_cast<double>(tour.spurious_landmarks), 0,
               true});
  double motor = 0;
  for (const auto& r : tour.log[1].frames) motor = std::max(motor, r.motor_error);
  for (const auto& r : tour.log[0].frames) motor = std::max(motor, r.motor_error);
  f.push_back({"motor_error_max", "", "largest |M M~ - 1| of the head motor over both runs", motor, 1e-9, true});
  f.push_back({"gaze_settling_s", "s", "time from which the left narrow error stays within 10 px", gaze.settling_s, 1.5,
               true});
  if (gaze.settling_s < 0) f.back().value = std::nan("");
  f.push_back({"gaze_rms_last_second_px", "px", "RMS centring error, both narrow views, over the last second",
               gaze.rms_tail_px, 2.0, true});
  f.push_back({"recognition_accuracy", "", "share of the test windows recognised", rec.accuracy, 0.9, false});
  f.push_back({"cyclopean_points", "", "points drawn in the cyclopean view", static_cast<double>(gaze.cyclopean_points),
               15000, false});
  double s0 = 0, s1 = 0;
  for (const auto& x : tour.frames) {
    s0 += x.slam_ms[0];
    s1 += x.slam_ms[1];
  }
  const double n = std::max<double>(1, static_cast<double>(tour.frames.size()));
  f.push_back({"slam_without_landmarks_ms_per_frame", "ms", "EKF front end without landmarks, mean per frame", s0 / n,
               80, true});
  f.push_back({"slam_with_landmarks_ms_per_frame", "ms", "EKF front end with the landmark stage, mean per frame", s1 / n,
               250, true});
  return f;
}

void write_report(const fs::path& out, const Report& rep, const ThreeJs& three, const Progress& progress) {
  const TourResult& t = *rep.tour;
  const GazeResult& g = *rep.gaze;
  const RecognitionResult& r = *rep.recognition;
  const slam::StereoEkf& ekf = t.slam[1]->filter();
  progress("report: writing " + out.string());
  slam::write_tum((out / "trajectory.tum").string(), t.log[1].trajectory);
  slam::write_tum((out / "trajectory_no_landmarks.tum").string(), t.log[0].trajectory);
  slam::write_tum((out / "ground_truth.tum").string(), t.truth);
  slam::write_map_ply((out / "map.ply").string(), ekf);
  OJson lj;
  lj["frame"] = "world (the sim's, z up), metres";
  lj["spheres"] = landmark_spheres(ekf);
  write_text(out / "landmarks.json", lj.dump(1) + "\n");
  slam::write_landmarks_csv((out / "landmarks.csv").string(), ekf);
  write_text(out / "timings.csv", timings_csv(t));
  // plots
  std::vector<Eigen::Vector3d> truth;
  for (const auto& p : t.truth) truth.push_back(slam::translation_of(p.world_T_head));
  for (int k = 0; k < 2; ++k) {
    std::vector<Eigen::Vector3d> map;
    const slam::StereoEkf& e = t.slam[k]->filter();
    for (const slam::Feature& f : e.features()) map.push_back(e.feature_position(f.id));
    slam::plot_trajectory_png((out / (k == 1 ? "trajectory_landmarks.png" : "trajectory_no_landmarks.png")).string(),
                              t.log[k].frames, truth, map, Eigen::Vector3d::UnitZ());
  }
  std::vector<Series> cov(2);
  cov[0] = {"without landmarks", cv::Scalar(255, 143, 79), {}, {}};
  cov[1] = {"with landmarks", cv::Scalar(47, 159, 255), {}, {}};
  for (const auto& f : t.frames)
    for (int k = 0; k < 2; ++k) {
      if (f.index < 10) continue;  // the filter's start-up (its initial covariance is tiny)
      cov[static_cast<std::size_t>(k)].x.push_back(f.time);
      cov[static_cast<std::size_t>(k)].y.push_back(position_trace(f.cov[k]));
    }
  std::vector<double> marks;
  for (const auto& rs : t.resightings) marks.push_back(t.frames[static_cast<std::size_t>(rs.frame)].time);
  const std::vector<Marker> events = event_markers(t);
  write_png(out / "covariance_trace.png",
            line_plot("position covariance trace (m^2), from frame 10", "time (s)", "m^2", cov, true, marks, std::nullopt,
                      "", events));
  std::vector<Series> err(2);
  err[0] = {"without landmarks", cv::Scalar(255, 143, 79), {}, {}};
  err[1] = {"with landmarks", cv::Scalar(47, 159, 255), {}, {}};
  for (const auto& f : t.frames)
    for (int k = 0; k < 2; ++k) {
      err[static_cast<std::size_t>(k)].x.push_back(f.time);
      err[static_cast<std::size_t>(k)].y.push_back(
          (slam::translation_of(f.est[k]) - slam::translation_of(f.truth)).norm());
    }
  write_png(out / "position_error.png",
            line_plot("position error against the truth (m), no alignment", "time (s)", "m", err, true, {}, std::nullopt,
                      "", events));
  write_png(out / "cyclopean.png", g.cyclopean);
  std::vector<Series> ce(2);
  ce[0] = {"left narrow view", cv::Scalar(200, 80, 0), g.t, g.error_left_px};
  ce[1] = {"right narrow view", cv::Scalar(0, 120, 255), g.t, g.error_right_px};
  write_png(out / "centring_error.png",
            line_plot("distance of the object from the narrow principal points", "time (s)", "px", ce, false, {}, 10.0,
                      "10 px (settling band)"));
  cv::Mat narrow = g.narrow_left.clone();
  const cv::Point c(narrow.cols / 2, narrow.rows / 2);
  cv::line(narrow, c - cv::Point(20, 0), c + cv::Point(20, 0), cv::Scalar(0, 255, 0), 1);
  cv::line(narrow, c - cv::Point(0, 20), c + cv::Point(0, 20), cv::Scalar(0, 255, 0), 1);
  write_png(out / "narrow_view.png", narrow);
  write_png(out / "confusion.png", confusion_plot(r));
  write_png(out / "recognition_windows.png", r.examples);
  fs::copy_file(three.three, out / "three.min.js", fs::copy_options::overwrite_existing);
  fs::copy_file(three.orbit_controls, out / "OrbitControls.js", fs::copy_options::overwrite_existing);

  // summary.json
  OJson s;
  s["program"] = "horopter demo";
  s["scene"] = {{"tour_frames", t.frames.size()},
                {"filter_variant", slam::to_string(ekf.variant())},
                {"landmark_every", t.slam[1]->options().landmarks.every},
                {"tour_frames_from_cache", t.cached_frames},
                {"tour_path_m", t.errors[1].path_length},
                {"gaze_frames", g.t.size()},
                {"recognition_classes", r.classes},
                {"recognition_train_windows", r.train_views},
                {"recognition_test_windows", r.test_views}};
  bool ok = true;
  OJson figs = OJson::array();
  for (const Figure& f : rep.figures) {
    ok = ok && f.ok();
    OJson j = {{"name", f.name}, {"value", std::isfinite(f.value) ? OJson(f.value) : OJson(nullptr)},
               {"bound", f.bound}, {"kind", f.upper ? "max" : "min"}, {"unit", f.unit}, {"ok", f.ok()},
               {"what", f.what}};
    figs.push_back(j);
  }
  s["ok"] = ok;
  s["figures"] = figs;
  OJson rs = OJson::array();
  for (const auto& x : t.resightings)
    rs.push_back({{"landmark", x.landmark}, {"label", x.label}, {"frame", x.frame}, {"previous_sighting", x.previous},
                  {"trace_before_m2", x.trace_before}, {"trace_after_m2", x.trace_after}, {"ratio", x.ratio}});
  s["resightings"] = rs;
  OJson kj = OJson::array();
  const auto num = [](double v) { return std::isfinite(v) ? OJson(v) : OJson(nullptr); };
  for (const KidnapResult& k : t.kidnaps)
    kj.push_back({{"frame", k.event.frame}, {"black_frames", k.event.black_frames}, {"skip_s", k.event.skip},
                  {"head_carried_m", k.jump_m}, {"first_visible_frame", k.first_visible}, {"lost_frame", k.lost},
                  {"fix_frame", k.fix}, {"fix_landmarks", k.fix_landmarks}, {"fix_hypotheses", k.fix_hypotheses},
                  {"fix_position_error_m", num(k.fix_position_error)}, {"fix_heading_error_deg", num(k.fix_heading_error_deg)},
                  {"frames_after_fix", k.after}, {"position_error_after_m", num(k.position_error_after)},
                  {"rotation_error_after_deg", num(k.rotation_error_deg_after)},
                  {"landmarks_max_error_after_fix_m", num(k.landmarks_max_error_after_fix)},
                  {"points_only_mean_error_after_m", num(k.points_mean_error_after)}});
  s["kidnaps"] = kj;
  OJson pj = OJson::array();
  for (const PosterResult& p : t.posters)
    pj.push_back({{"poster", p.name}, {"centre", {p.centre.x(), p.centre.y(), p.centre.z()}}, {"sightings", p.sightings},
                  {"map_landmarks", p.map_ids}});
  s["posters"] = pj;
  s["trajectory_errors_before_kidnap"] = {
      {"with_landmarks", OJson::parse(slam::to_json(t.errors_before_kidnap[1]))},
      {"without_landmarks", OJson::parse(slam::to_json(t.errors_before_kidnap[0]))}};
  OJson errs;
  for (int k = 0; k < 2; ++k)
    errs[k == 1 ? "with_landmarks" : "without_landmarks"] = OJson::parse(slam::to_json(t.errors[k]));
  s["trajectory_errors"] = errs;
  s["gaze"] = {{"settling_s", g.settling_s}, {"rms_last_second_px", g.rms_tail_px}, {"final_px", g.final_px},
               {"vergence_deg", g.vergence_deg}, {"horopter_radius_m", g.horopter_radius}};
  s["recognition"] = {{"accuracy", r.accuracy}, {"classes", r.classes}, {"confusion", r.confusion}};
  s["timings_ms"] = rep.timings_ms;
  s["wall_time_s"] = rep.wall_s;
  OJson files = OJson::array();
  for (const auto& f : report_files()) files.push_back(f);
  s["files"] = files;
  write_text(out / "summary.json", s.dump(1) + "\n");
  write_text(out / "index.html", html_page(rep, s));
}

}  // namespace horopter::demo
