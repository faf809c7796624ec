#include "horopter/sim/renderer.hpp"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "horopter/error.hpp"

namespace horopter::sim {
namespace {

// Largest relative spread of inverse depth allowed inside one output pixel
// (supersampling block or bilinear footprint) before it is marked invalid.
constexpr float kMaxInvDepthSpread = 0.01f;

struct CameraKey {
  int w, h;
  std::array<double, PinholeCamera::kParameters> p;
  bool operator<(const CameraKey& o) const { return std::tie(w, h, p) < std::tie(o.w, o.h, o.p); }
};

CameraKey key_of(const PinholeCamera& c) {
  CameraKey key{c.width(), c.height(), {}};
  const PinholeCamera::Parameters p = c.parameters();
  for (int i = 0; i < PinholeCamera::kParameters; ++i) key.p[static_cast<std::size_t>(i)] = p[i];
  return key;
}

// How a distorted camera is rendered: an undistorted camera (same focal
// lengths and skew, a size and principal point that cover the distorted field
// of view) and, per output pixel, where it lies in that undistorted image.
struct Undistortion {
  PinholeCamera render;  // undistorted camera that is rendered
  cv::Mat map_x, map_y;  // CV_32F, output pixel -> render pixel (-1e6 where undefined)
  // Output tiles of kTile x kTile pixels and the box of the render pixels
  // they map to (x0, y0, x1, y1; empty when no pixel of the tile is defined):
  // which output pixels can see a render-pixel box, without a full-frame pass.
  static constexpr int kTile = 16;
  int tiles_x = 0, tiles_y = 0;
  std::vector<std::array<float, 4>> tile_bounds;
};

// The render-pixel boxes of the output tiles (Undistortion::tile_bounds).
void make_tile_bounds(Undistortion& u) {
  const int T = Undistortion::kTile, w = u.map_x.cols, h = u.map_x.rows;
  u.tiles_x = (w + T - 1) / T;
  u.tiles_y = (h + T - 1) / T;
  u.tile_bounds.assign(static_cast<std::size_t>(u.tiles_x) * static_cast<std::size_t>(u.tiles_y),
                       {1e30f, 1e30f, -1e30f, -1e30f});
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float fx = u.map_x.at<float>(y, x), fy = u.map_y.at<float>(y, x);
      if (fx < 0 || fy < 0) continue;
      auto& b = u.tile_bounds[static_cast<std::size_t>(y / T) * static_cast<std::size_t>(u.tiles_x) +
                              static_cast<std::size_t>(x / T)];
      b = {std::min(b[0], fx), std::min(b[1], fy), std::max(b[2], fx), std::max(b[3], fy)};
    }
}

// The output pixels (a rectangle, possibly empty) whose map may point into
// the render-pixel box [x0, x1) x [y0, y1): the union of the tiles whose
// render box comes within one pixel of it (nearest-neighbour rounding).
cv::Rect output_rect_seeing(const Undistortion& u, int x0, int y0, int x1, int y1) {
  const int T = Undistortion::kTile;
  int ox0 = 1 << 30, oy0 = 1 << 30, ox1 = -1, oy1 = -1;
  for (int ty = 0; ty < u.tiles_y; ++ty)
    for (int tx = 0; tx < u.tiles_x; ++tx) {
      const auto& b = u.tile_bounds[static_cast<std::size_t>(ty) * static_cast<std::size_t>(u.tiles_x) +
                                    static_cast<std::size_t>(tx)];
      if (b[2] < static_cast<float>(x0) - 1 || b[0] > static_cast<float>(x1) || b[3] < static_cast<float>(y0) - 1 ||
          b[1] > static_cast<float>(y1))
        continue;
      ox0 = std::min(ox0, tx * T);
      oy0 = std::min(oy0, ty * T);
      ox1 = std::max(ox1, std::min((tx + 1) * T, u.map_x.cols));
      oy1 = std::max(oy1, std::min((ty + 1) * T, u.map_x.rows));
    }
  if (ox1 < 0) return {};
  return {ox0, oy0, ox1 - ox0, oy1 - oy0};
}

Undistortion make_undistortion(const PinholeCamera& c) {
  std::vector<Eigen::Vector2d> und(static_cast<std::size_t>(c.width()) * static_cast<std::size_t>(c.height()));
  std::vector<char> ok(und.size(), 0);
  double umin = 1e300, umax = -1e300, vmin = 1e300, vmax = -1e300;
  for (int v = 0; v < c.height(); ++v)
    for (int x = 0; x < c.width(); ++x) {
      // the ideal pixel of the same A: the camera model's undistortion (Newton, analytic Jacobian)
      const auto r = c.undistort_pixel(Eigen::Vector2d(x, v));
      const std::size_t i = static_cast<std::size_t>(v) * static_cast<std::size_t>(c.width()) + static_cast<std::size_t>(x);
      if (!r) continue;
      ok[i] = 1;
      und[i] = *r;
      umin = std::min(umin, und[i].x());
      umax = std::max(umax, und[i].x());
      vmin = std::min(vmin, und[i].y());
      vmax = std::max(vmax, und[i].y());
    }
  // Cover [umin, umax] x [vmin, vmax] with a 2-pixel margin, at most 3x the size.
  umin = std::max(umin, -1.0 * c.width());
  vmin = std::max(vmin, -1.0 * c.height());
  umax = std::min(umax, 2.0 * c.width());
  vmax = std::min(vmax, 2.0 * c.height());
  const double ox = std::floor(umin) - 2, oy = std::floor(vmin) - 2;
  const int rw = static_cast<int>(std::ceil(umax) - ox) + 3, rh = static_cast<int>(std::ceil(vmax) - oy) + 3;
  Undistortion u{PinholeCamera(rw, rh, {c.fx(), c.fy(), c.cx() - ox, c.cy() - oy, c.skew()}), {}, {}, 0, 0, {}};
  u.map_x.create(c.height(), c.width(), CV_32F);
  u.map_y.create(c.height(), c.width(), CV_32F);
  for (int v = 0; v < c.height(); ++v)
    for (int x = 0; x < c.width(); ++x) {
      const std::size_t i = static_cast<std::size_t>(v) * static_cast<std::size_t>(c.width()) + static_cast<std::size_t>(x);
      const bool in = ok[i] && und[i].x() - ox >= 0 && und[i].x() - ox <= rw - 1 && und[i].y() - oy >= 0 &&
                      und[i].y() - oy <= rh - 1;
      u.map_x.at<float>(v, x) = in ? static_cast<float>(und[i].x() - ox) : -1e6f;
      u.map_y.at<float>(v, x) = in ? static_cast<float>(und[i].y() - oy) : -1e6f;
    }
  make_tile_bounds(u);
  return u;
}

// Box filter of an inverse-depth image by an integer factor; blocks whose
// spread exceeds kMaxInvDepthSpread (or that contain background) become 0.
cv::Mat downsample_inv_depth(const cv::Mat& inv, int s) {
  cv::Mat out(inv.rows / s, inv.cols / s, CV_32F);
  for (int y = 0; y < out.rows; ++y)
    for (int x = 0; x < out.cols; ++x) {
      float lo = 1e30f, hi = 0, sum = 0;
      for (int j = 0; j < s; ++j) {
        const float* p = inv.ptr<float>(y * s + j) + x * s;
        for (int i = 0; i < s; ++i) {
          lo = std::min(lo, p[i]);
          hi = std::max(hi, p[i]);
          sum += p[i];
        }
      }
      out.at<float>(y, x) = (lo > 0 && hi - lo <= kMaxInvDepthSpread * lo) ? sum / static_cast<float>(s * s) : 0.f;
    }
  return out;
}

// Id image of an s x s supersampled render: the most frequent id of each
// block (ties: the smallest id).
cv::Mat downsample_ids(const cv::Mat& ids, int s) {
  cv::Mat out(ids.rows / s, ids.cols / s, CV_8U);
  std::array<unsigned char, 16> v{};
  for (int y = 0; y < out.rows; ++y)
    for (int x = 0; x < out.cols; ++x) {
      std::size_t n = 0;
      for (int j = 0; j < s; ++j) {
        const unsigned char* p = ids.ptr<unsigned char>(y * s + j) + x * s;
        for (int i = 0; i < s; ++i) v[n++] = p[i];
      }
      unsigned char best = v[0];
      int best_count = 0;
      for (std::size_t a = 0; a < n; ++a) {
        int c = 0;
        for (std::size_t b = 0; b < n; ++b) c += v[b] == v[a] ? 1 : 0;
        if (c > best_count || (c == best_count && v[a] < best)) {
          best = v[a];
          best_count = c;
        }
      }
      out.at<unsigned char>(y, x) = best;
    }
  return out;
}

// Bilinear remap of inverse depth (exact for planes: 1/z is affine in the
// undistorted pixel coordinates); footprints that straddle a discontinuity
// or background become 0.
cv::Mat remap_inv_depth(const cv::Mat& inv, const cv::Mat& mx, const cv::Mat& my) {
  cv::Mat out(mx.rows, mx.cols, CV_32F);
  for (int y = 0; y < mx.rows; ++y)
    for (int x = 0; x < mx.cols; ++x) {
      const float fx = mx.at<float>(y, x), fy = my.at<float>(y, x);
      float r = 0;
      if (fx >= 0 && fy >= 0) {
        const int x0 = std::min(static_cast<int>(fx), inv.cols - 2), y0 = std::min(static_cast<int>(fy), inv.rows - 2);
        const float tx = fx - static_cast<float>(x0), ty = fy - static_cast<float>(y0);
        const float a = inv.at<float>(y0, x0), b = inv.at<float>(y0, x0 + 1), c = inv.at<float>(y0 + 1, x0),
                    d = inv.at<float>(y0 + 1, x0 + 1);
        const float lo = std::min({a, b, c, d}), hi = std::max({a, b, c, d});
        if (lo > 0 && hi - lo <= kMaxInvDepthSpread * lo)
          r = (a * (1 - tx) + b * tx) * (1 - ty) + (c * (1 - tx) + d * tx) * ty;
      }
      out.at<float>(y, x) = r;
    }
  return out;
}

}  // namespace

struct Renderer::Impl {
  RenderOptions opt;
  Eigen::Vector3f background;
  OSMesaContext ctx = nullptr;
  std::vector<unsigned char> buffer;
  int bw = 0, bh = 0;
  const unsigned char* current_data = nullptr;
  std::vector<GLuint> textures;
  struct List {
    int texture;  // index into textures, -1 = untextured
    int object;   // index into the scene's objects, -1 = static world
    GLuint list;
  };
  std::vector<List> lists;
  std::vector<Eigen::AlignedBox3d> bounds;  // per object, object frame
  WorldState default_state;
  double ambient = 0;
  std::vector<unsigned char> alpha;
  std::map<CameraKey, Undistortion> undist;
  std::vector<float> depth;
  cv::Mat rgba_hi, inv_hi;  // scratch of draw(), reused between calls
  cv::Mat sil_scratch;      // render-size id image of silhouette_pixels(), zero between calls

  // The drawable only grows: cameras of different sizes render into its
  // lower-left corner (viewport + scissor), so Mesa never reallocates its
  // depth buffer between views (that costs a memset and page faults).
  void make_current(int w, int h) {
    const int nw = std::max(w, bw), nh = std::max(h, bh);
    const std::size_t need = static_cast<std::size_t>(nw) * static_cast<std::size_t>(nh) * 4;
    if (buffer.size() < need) buffer.resize(need);
    if (nw == bw && nh == bh && OSMesaGetCurrentContext() == ctx && current_data == buffer.data()) return;
    current_data = buffer.data();
    if (!OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, nw, nh))
      throw Error("renderer: OSMesaMakeCurrent failed", {}, std::to_string(nw) + "x" + std::to_string(nh));
    bw = nw;
    bh = nh;
  }

  void call_lists(int object, bool textured) {
    for (const auto& l : lists) {
      if (l.object != object) continue;
      if (textured && l.texture >= 0) {
        glEnable(GL_TEXTURE_2D);
        glBindTexture(GL_TEXTURE_2D, textures[static_cast<std::size_t>(l.texture)]);
      } else {
        glDisable(GL_TEXTURE_2D);
      }
      glCallList(l.list);
    }
  }

  static void load_pose(const Eigen::Isometry3d& T) {
    const Eigen::Matrix4d M = T.matrix();
    glMultMatrixd(M.data());
  }

  // One-sided Lambert with an ambient term in OpenGL's fixed-function
  // lighting: colour = a (ambient + sum_i I_i att_i max(0, n . l_i)), clamped
  // to 1, alpha = the vertex alpha (the object id). Light positions are given
  // in world coordinates (the modelview is the view matrix when called).
  void set_lights(const WorldState& state, double ambient) {
    glEnable(GL_LIGHTING);
    const GLfloat amb[4] = {static_cast<GLfloat>(ambient), static_cast<GLfloat>(ambient), static_cast<GLfloat>(ambient), 1.f};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    const GLfloat zero[4] = {0.f, 0.f, 0.f, 1.f};
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, zero);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, zero);
    for (int i = 0; i < 8; ++i) {
      const GLenum L = static_cast<GLenum>(GL_LIGHT0 + i);
      if (i >= static_cast<int>(state.lights.size())) {
        glDisable(L);
        continue;
      }
      const LightState& s = state.lights[static_cast<std::size_t>(i)];
      glEnable(L);
      const auto I = static_cast<GLfloat>(s.intensity);
      const GLfloat diff[4] = {I, I, I, 1.f};
      glLightfv(L, GL_AMBIENT, zero);
      glLightfv(L, GL_DIFFUSE, diff);
      glLightfv(L, GL_SPECULAR, zero);
      const bool point = s.kind == Light::Kind::Point;
      const GLfloat pos[4] = {static_cast<GLfloat>(s.vector.x()), static_cast<GLfloat>(s.vector.y()),
                              static_cast<GLfloat>(s.vector.z()), point ? 1.f : 0.f};
      glLightfv(L, GL_POSITION, pos);
      glLightf(L, GL_SPOT_CUTOFF, 180.f);
      glLightf(L, GL_CONSTANT_ATTENUATION, point ? static_cast<GLfloat>(s.attenuation.x()) : 1.f);
      glLightf(L, GL_LINEAR_ATTENUATION, point ? static_cast<GLfloat>(s.attenuation.y()) : 0.f);
      glLightf(L, GL_QUADRATIC_ATTENUATION, point ? static_cast<GLfloat>(s.attenuation.z()) : 0.f);
    }
  }

  // Renders an undistorted camera at its own size; returns RGBA (alpha = object id) and inverse depth.
  void draw(const PinholeCamera& cam, const Eigen::Isometry3d& world_T_cam, const WorldState& state, double ambient,
            cv::Mat& rgba, cv::Mat& inv) {
    const int cw = cam.width(), ch = cam.height();
    make_current(cw, ch);
    glViewport(0, 0, cw, ch);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, cw, ch);
    glClearColor(background.x(), background.y(), background.z(), 0.f);  // alpha 0 = background id
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE);
    glDisable(GL_LIGHTING);
    glDisable(GL_DITHER);
    glShadeModel(GL_SMOOTH);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    const Eigen::Matrix4d P = gl_projection(cam, opt.near, opt.far);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixd(P.data());  // Eigen is column-major, as OpenGL expects
    const Eigen::Matrix4d V = world_T_cam.inverse(Eigen::Isometry).matrix();
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixd(V.data());
    set_lights(state, ambient);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    call_lists(-1, true);
    for (std::size_t o = 0; o < bounds.size(); ++o) {
      glPushMatrix();
      load_pose(state.world_T_object.at(o));
      call_lists(static_cast<int>(o), true);
      glPopMatrix();
    }
    glFinish();
    // Row v of the drawable is image row v (see gl_projection); rows are bw pixels apart.
    rgba = cv::Mat(ch, cw, CV_8UC4, buffer.data(), static_cast<std::size_t>(bw) * 4);
    depth.resize(static_cast<std::size_t>(cw) * static_cast<std::size_t>(ch));
    glReadPixels(0, 0, cw, ch, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
    inv.create(ch, cw, CV_32F);
    // 1/z is affine in the window depth d (inverse of linearise_depth):
    // 1/z = ((f + n) - (2d - 1)(f - n)) / (2 f n) = a + b d.
    const double n = opt.near, f = opt.far;
    const double a = 1.0 / n, b = -(f - n) / (f * n);  // in double: a + b d cancels for far points
    for (int y = 0; y < ch; ++y) {
      const float* d = depth.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(cw);
      float* o = inv.ptr<float>(y);
      for (int x = 0; x < cw; ++x) o[x] = d[x] >= 1.f ? 0.f : static_cast<float>(a + b * d[x]);
    }
  }

  // The scissor box of object o in camera `cam` (widened to multiples of
  // `align`, the supersampling factor, inside the image): the projected
  // corners of its bounding box with a 2-3 pixel margin, or the whole image
  // when a corner is not in front of the near plane (`in_front` false).
  // Empty when the object is not in the view.
  cv::Rect object_box(const PinholeCamera& cam, const Eigen::Isometry3d& cam_T_obj, std::size_t o, int align,
                      bool& in_front) const {
    const int cw = cam.width(), ch = cam.height();
    int x0 = 0, y0 = 0, x1 = cw, y1 = ch;
    const Eigen::AlignedBox3d& bb = bounds[o];
    in_front = false;
    if (bb.isEmpty()) return {};
    bool all_front = true;
    double umin = 1e300, umax = -1e300, vmin = 1e300, vmax = -1e300;
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d X = cam_T_obj * bb.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k));
      if (!(X.z() > opt.near)) {
        all_front = false;
        break;
      }
      const Eigen::Vector2d p = cam.project(X);
      umin = std::min(umin, p.x());
      umax = std::max(umax, p.x());
      vmin = std::min(vmin, p.y());
      vmax = std::max(vmax, p.y());
    }
    if (all_front) {
      if (umax < -1 || vmax < -1 || umin > cw || vmin > ch) return {};
      x0 = std::clamp(static_cast<int>(std::floor(umin)) - 2, 0, cw);
      y0 = std::clamp(static_cast<int>(std::floor(vmin)) - 2, 0, ch);
      x1 = std::clamp(static_cast<int>(std::ceil(umax)) + 3, 0, cw);
      y1 = std::clamp(static_cast<int>(std::ceil(vmax)) + 3, 0, ch);
      if (x1 <= x0 || y1 <= y0) return {};
    }
    in_front = all_front;
    x0 -= x0 % align;  // whole supersampling blocks (cw, ch are multiples of align)
    y0 -= y0 % align;
    x1 = std::min(cw, x1 + (align - x1 % align) % align);
    y1 = std::min(ch, y1 + (align - y1 % align) % align);
    return {x0, y0, x1 - x0, y1 - y0};
  }

  // Whether nothing in the full render occludes object o inside box r: every
  // pixel there that shows something else (neither o nor the background)
  // shows it no nearer than where the pixel's ray leaves o's bounding box (or
  // the ray misses the box). Then o drawn alone covers exactly its visible
  // pixels in r, and the silhouette pass can be skipped. ids_hi / inv_hi: the
  // full render's id image and inverse depth (0 = background).
  bool unoccluded(const PinholeCamera& cam, const Eigen::Isometry3d& cam_T_obj, std::size_t o, const cv::Rect& r,
                  const cv::Mat& ids_hi, const cv::Mat& inv_hi) const {
    const Eigen::AlignedBox3d& bb = bounds[o];
    const auto id = static_cast<unsigned char>(object_id(static_cast<int>(o)));
    const Eigen::Isometry3d obj_T_cam = cam_T_obj.inverse(Eigen::Isometry);
    const Eigen::Vector3d org = obj_T_cam.translation();
    const Eigen::Matrix3d R = obj_T_cam.linear();
    for (int y = r.y; y < r.y + r.height; ++y) {
      const unsigned char* pid = ids_hi.ptr<unsigned char>(y);
      const float* pinv = inv_hi.ptr<float>(y);
      // Ray of pixel (x, y) with direction z = 1 (parameter = camera z): A^-1 (x, y, 1).
      const double yn = (y - cam.cy()) / cam.fy();
      for (int x = r.x; x < r.x + r.width; ++x) {
        if (pid[x] == 0 || pid[x] == id) continue;
        const double xn = (x - cam.cx() - cam.skew() * yn) / cam.fx();
        const Eigen::Vector3d d = R * Eigen::Vector3d(xn, yn, 1.0);
        double t_in = -1e300, t_out = 1e300;
        for (int a = 0; a < 3; ++a) {
          if (std::abs(d[a]) < 1e-15) {
            if (org[a] < bb.min()[a] || org[a] > bb.max()[a]) t_out = -1e300;  // parallel, outside the slab
            continue;
          }
          double t1 = (bb.min()[a] - org[a]) / d[a], t2 = (bb.max()[a] - org[a]) / d[a];
          if (t1 > t2) std::swap(t1, t2);
          t_in = std::max(t_in, t1);
          t_out = std::min(t_out, t2);
        }
        if (t_in > t_out || t_out <= 0) continue;  // the ray misses the box
        // the pixel's surface must lie at or beyond the exit (z = 1 / inv)
        if (static_cast<double>(pinv[x]) * t_out > 1.0 + 1e-6) return false;
      }
    }
    return true;
  }

  // Object o drawn alone (nothing occludes it) inside box r, in the same
  // undistorted camera as draw(): only r is cleared, drawn and read. Returns
  // r's id image (CV_8U; it points into a scratch buffer valid until the next call).
  cv::Mat draw_alone(const PinholeCamera& cam, const Eigen::Isometry3d& world_T_cam, const WorldState& state,
                     std::size_t o, const cv::Rect& r) {
    const int cw = cam.width(), ch = cam.height();
    make_current(cw, ch);
    glViewport(0, 0, cw, ch);
    glEnable(GL_SCISSOR_TEST);
    glScissor(r.x, r.y, r.width, r.height);
    glClearColor(0.f, 0.f, 0.f, 0.f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_LIGHTING);
    glDisable(GL_TEXTURE_2D);
    const Eigen::Matrix4d P = gl_projection(cam, opt.near, opt.far);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixd(P.data());
    const Eigen::Matrix4d V = world_T_cam.inverse(Eigen::Isometry).matrix();
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixd(V.data());
    load_pose(state.world_T_object[o]);
    call_lists(static_cast<int>(o), false);
    glFinish();
    alpha.resize(static_cast<std::size_t>(r.width) * static_cast<std::size_t>(r.height));
    glReadPixels(r.x, r.y, r.width, r.height, GL_ALPHA, GL_UNSIGNED_BYTE, alpha.data());
    return cv::Mat(r.height, r.width, CV_8U, alpha.data());
  }

  // Pixels of object o's unoccluded silhouette in the output image: the
  // object drawn alone, through the same pipeline as View::ids (block
  // majority, nearest neighbour through the distortion), restricted to its
  // box: the same count as the full-frame pipeline, since every pixel
  // outside the box is background.
  int silhouette_pixels(const PinholeCamera& hi, const Eigen::Isometry3d& world_T_cam, const WorldState& state,
                        std::size_t o, int s, const Undistortion* und, const cv::Mat& ids_hi, const cv::Mat& inv_hi) {
    const Eigen::Isometry3d cam_T_obj = world_T_cam.inverse(Eigen::Isometry) * state.world_T_object.at(o);
    bool in_front = false;
    const cv::Rect r = object_box(hi, cam_T_obj, o, s, in_front);
    if (r.empty()) return 0;
    const auto id = static_cast<unsigned char>(object_id(static_cast<int>(o)));
    cv::Mat box_hi;
    if (opt.silhouette_shortcut && in_front && unoccluded(hi, cam_T_obj, o, r, ids_hi, inv_hi)) {
      // o alone = its visible pixels of the full render (its id where the full render shows it, else 0)
      alpha.resize(static_cast<std::size_t>(r.width) * static_cast<std::size_t>(r.height));
      box_hi = cv::Mat(r.height, r.width, CV_8U, alpha.data());
      cv::Mat mask = ids_hi(r) == id;
      box_hi.setTo(0);
      box_hi.setTo(id, mask);
    } else {
      box_hi = draw_alone(hi, world_T_cam, state, o, r);
    }
    const cv::Mat box = s > 1 ? downsample_ids(box_hi, s) : box_hi;
    const cv::Rect lo(r.x / s, r.y / s, box.cols, box.rows);  // in render pixels
    if (!und) return cv::countNonZero(box == id);
    const cv::Rect out = output_rect_seeing(*und, lo.x, lo.y, lo.x + lo.width, lo.y + lo.height);
    if (out.empty()) return 0;
    // The render-size id image is background but for the box (a scratch
    // kept zero between calls), remapped over the output pixels that see it.
    const int rw = und->render.width(), rh = und->render.height();
    if (sil_scratch.rows != rh || sil_scratch.cols != rw) sil_scratch = cv::Mat(rh, rw, CV_8U, cv::Scalar(0));
    box.copyTo(sil_scratch(lo));
    cv::Mat ids;
    cv::remap(sil_scratch, ids, und->map_x(out), und->map_y(out), cv::INTER_NEAREST, cv::BORDER_CONSTANT,
              cv::Scalar(0));
    sil_scratch(lo).setTo(0);
    return cv::countNonZero(ids == id);
  }
};

Renderer::Renderer(const Scene& scene, RenderOptions options) : impl_(std::make_unique<Impl>()) {
  if (options.supersampling < 1 || options.supersampling > 4)
    throw InvalidArgument("renderer: supersampling must be 1..4", {}, std::to_string(options.supersampling));
  if (!(options.near > 0) || !(options.far > options.near))
    throw InvalidArgument("renderer: need 0 < near < far");
  impl_->opt = options;
  impl_->background = scene.background;
  impl_->ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!impl_->ctx) throw Error("renderer: OSMesaCreateContextExt failed (is libOSMesa / llvmpipe usable?)");
  impl_->make_current(16, 16);
  // Textures with mipmaps (trilinear + anisotropic filtering), rows top-first:
  // texture coordinate v = 0 is the image's top row.
  const auto& tex = scene.textures();
  impl_->textures.resize(tex.size());
  if (!tex.empty()) glGenTextures(static_cast<GLsizei>(tex.size()), impl_->textures.data());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (std::size_t i = 0; i < tex.size(); ++i) {
    cv::Mat t = tex[i].isContinuous() ? tex[i] : tex[i].clone();
    glBindTexture(GL_TEXTURE_2D, impl_->textures[i]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, t.cols, t.rows, 0, GL_RGB, GL_UNSIGNED_BYTE, t.data);
    glGenerateMipmap(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER,
                    options.trilinear ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR_MIPMAP_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    if (options.anisotropy > 1)
      glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, static_cast<float>(options.anisotropy));
  }
  // Vertex alpha = the object id / 255 (lighting takes the alpha of the
  // material's diffuse colour, GL_MODULATE with an RGB texture keeps it), so
  // the alpha channel of the colour buffer is the id image.
  auto upload = [&](const std::vector<Batch>& batches, int object, int id) {
    const float a = static_cast<float>(id) / 255.f;
    for (const auto& b : batches) {
      if (b.vertices.empty()) continue;
      const GLuint list = glGenLists(1);
      glNewList(list, GL_COMPILE);
      glBegin(GL_TRIANGLES);
      for (const auto& v : b.vertices) {
        glColor4f(v.r, v.g, v.b, a);
        glNormal3f(v.nx, v.ny, v.nz);
        glTexCoord2f(v.u, v.v);
        glVertex3f(v.x, v.y, v.z);
      }
      glEnd();
      glEndList();
      impl_->lists.push_back(Impl::List{b.texture, object, list});
    }
  };
  upload(scene.batches(), -1, kStaticId);
  for (std::size_t o = 0; o < scene.objects().size(); ++o) {
    upload(scene.objects()[o].batches, static_cast<int>(o), object_id(static_cast<int>(o)));
    impl_->bounds.push_back(scene.objects()[o].bounds);
  }
  impl_->default_state = scene.state(0);
  impl_->ambient = scene.lighting.ambient;
  if (glGetError() != GL_NO_ERROR) throw Error("renderer: OpenGL error while uploading the scene");
}

Renderer::~Renderer() {
  if (impl_ && impl_->ctx) {
    impl_->make_current(16, 16);
    for (const auto& l : impl_->lists) glDeleteLists(l.list, 1);
    if (!impl_->textures.empty()) glDeleteTextures(static_cast<GLsizei>(impl_->textures.size()), impl_->textures.data());
    OSMesaDestroyContext(impl_->ctx);
  }
}

const RenderOptions& Renderer::options() const noexcept { return impl_->opt; }

View Renderer::render(const PinholeCamera& camera, const Eigen::Isometry3d& world_T_cam) {
  return render(camera, world_T_cam, impl_->default_state, false);
}

View Renderer::render(const PinholeCamera& camera, const Eigen::Isometry3d& world_T_cam, const WorldState& state,
                      bool silhouettes) {
  if (state.world_T_object.size() != impl_->bounds.size())
    throw InvalidArgument("Renderer::render: the world state has " + std::to_string(state.world_T_object.size()) +
                              " object poses, the scene " + std::to_string(impl_->bounds.size()) + " objects");
  const Undistortion* und = nullptr;
  PinholeCamera target = camera;
  if (camera.has_distortion()) {
    const CameraKey key = key_of(camera);
    auto it = impl_->undist.find(key);
    if (it == impl_->undist.end()) it = impl_->undist.emplace(key, make_undistortion(camera)).first;
    und = &it->second;
    target = und->render;
  }
  // Supersampled camera: high-resolution pixel i has its centre at low-res
  // coordinate (i + 1/2)/s - 1/2, so A_s = [s fx, s γ, s (cx + 1/2) - 1/2; 0, s fy, s (cy + 1/2) - 1/2; 0 0 1].
  const int s = impl_->opt.supersampling;
  const PinholeCamera hi(target.width() * s, target.height() * s,
                         {s * target.fx(), s * target.fy(), s * (target.cx() + 0.5) - 0.5,
                          s * (target.cy() + 0.5) - 0.5, s * target.skew()});
  cv::Mat& rgba = impl_->rgba_hi;
  cv::Mat inv;
  impl_->draw(hi, world_T_cam, state, impl_->ambient, rgba, impl_->inv_hi);
  inv = impl_->inv_hi;
  cv::Mat bgr, ids_hi;
  cv::cvtColor(rgba, bgr, cv::COLOR_RGBA2BGR);
  cv::extractChannel(rgba, ids_hi, 3);
  // Id images: majority of each s x s block (supersampling), nearest
  // neighbour through the distortion map (0 = background outside).
  auto final_ids = [&](const cv::Mat& hi_ids) {
    cv::Mat id = s > 1 ? downsample_ids(hi_ids, s) : hi_ids;
    if (!und) return id.clone();
    cv::Mat out;
    cv::remap(id, out, und->map_x, und->map_y, cv::INTER_NEAREST, cv::BORDER_CONSTANT, cv::Scalar(0));
    return out;
  };
  View view;
  view.ids = final_ids(ids_hi);
  if (s > 1) {
    cv::Mat small;
    cv::resize(bgr, small, cv::Size(target.width(), target.height()), 0, 0, cv::INTER_AREA);
    bgr = small;
    inv = downsample_inv_depth(inv, s);
  }
  if (und) {
    const Eigen::Vector3f& bg = impl_->background;
    const cv::Scalar border(bg.z() * 255.0, bg.y() * 255.0, bg.x() * 255.0);
    cv::remap(bgr, view.image, und->map_x, und->map_y, cv::INTER_LINEAR, cv::BORDER_CONSTANT, border);
    inv = remap_inv_depth(inv, und->map_x, und->map_y);
  } else {
    view.image = bgr;
  }
  view.depth.create(inv.rows, inv.cols, CV_32F);
  for (int y = 0; y < inv.rows; ++y) {
    const float* p = inv.ptr<float>(y);
    float* o = view.depth.ptr<float>(y);
    for (int x = 0; x < inv.cols; ++x) o[x] = p[x] > 0 ? 1.f / p[x] : 0.f;
  }
  if (silhouettes) {
    for (std::size_t o = 0; o < impl_->bounds.size(); ++o)
      view.silhouette_pixels.push_back(impl_->silhouette_pixels(hi, world_T_cam, state, o, s, und, ids_hi, impl_->inv_hi));
  }
  return view;
}

}  // namespace horopter::sim
