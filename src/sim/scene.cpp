#include "horopter/sim/scene.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "horopter/error.hpp"

namespace horopter::sim {
namespace {
constexpr double kPi = std::numbers::pi;
}

int Scene::add_texture(const TextureSpec& spec) {
  textures_.push_back(make_texture(spec));
  return static_cast<int>(textures_.size()) - 1;
}

int Scene::add_texture(const cv::Mat& rgb) {
  if (rgb.empty() || rgb.type() != CV_8UC3) throw InvalidArgument("scene: a texture must be a non-empty CV_8UC3 image");
  textures_.push_back(rgb.clone());
  return static_cast<int>(textures_.size()) - 1;
}

Batch& Scene::batch(int texture) {
  std::vector<Batch>& bs = open_ >= 0 ? objects_[static_cast<std::size_t>(open_)].batches : batches_;
  for (auto& b : bs)
    if (b.texture == texture) return b;
  bs.push_back(Batch{texture, {}});
  return bs.back();
}

int Scene::begin_object(const std::string& name, ObjectMotion motion, const Eigen::Isometry3d& object_T_input) {
  if (open_ >= 0)
    throw InvalidArgument("Scene::begin_object: object '" + objects_[static_cast<std::size_t>(open_)].name +
                              "' is still open (call end_object first)",
                          {}, name);
  for (const auto& o : objects_)
    if (o.name == name) throw InvalidArgument("Scene::begin_object: the object name repeats", {}, name);
  if (static_cast<int>(objects_.size()) >= kMaxObjects)
    throw InvalidArgument("Scene::begin_object: too many objects (the id image holds " + std::to_string(kMaxObjects) +
                              ")",
                          {}, name);
  objects_.push_back(SceneObject{name, std::move(motion), {}, {}});
  open_ = static_cast<int>(objects_.size()) - 1;
  input_ = object_T_input;
  return open_;
}

void Scene::end_object() {
  open_ = -1;
  input_ = Eigen::Isometry3d::Identity();
}

WorldState Scene::state(double t) const {
  WorldState w;
  w.t = t;
  for (const auto& o : objects_) w.world_T_object.push_back(o.motion.world_T_object(t));
  w.lights = lighting.at(t);
  return w;
}

std::size_t Scene::triangle_count() const noexcept {
  std::size_t n = 0;
  for (const auto& b : batches_) n += b.vertices.size() / 3;
  for (const auto& o : objects_)
    for (const auto& b : o.batches) n += b.vertices.size() / 3;
  return n;
}

void Scene::triangle(const Material& m, const Eigen::Vector3d& a_in, const Eigen::Vector3d& b_in,
                     const Eigen::Vector3d& c_in, const Eigen::Vector2d& ta, const Eigen::Vector2d& tb,
                     const Eigen::Vector2d& tc, const Eigen::Vector3d& outward_in) {
  const Eigen::Vector3d a = input_ * a_in, b = input_ * b_in, c = input_ * c_in;
  const Eigen::Vector3d outward = input_.linear() * outward_in;
  if (m.texture >= static_cast<int>(textures_.size()))
    throw InvalidArgument("scene: material refers to a texture that does not exist", {}, std::to_string(m.texture));
  Eigen::Vector3d n = (b - a).cross(c - a);
  const double len = n.norm();
  if (!(len > 0)) return;  // degenerate triangle: nothing to draw
  n /= len;
  if (n.dot(outward) < 0) n = -n;
  Batch& bt = batch(m.texture);
  if (open_ >= 0) {
    Eigen::AlignedBox3d& box = objects_[static_cast<std::size_t>(open_)].bounds;
    box.extend(a);
    box.extend(b);
    box.extend(c);
  }
  auto push = [&](const Eigen::Vector3d& p, const Eigen::Vector2d& t) {
    bt.vertices.push_back(Vertex{static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()),
                                 static_cast<float>(t.x()), static_cast<float>(t.y()), static_cast<float>(n.x()),
                                 static_cast<float>(n.y()), static_cast<float>(n.z()), m.color.x(), m.color.y(),
                                 m.color.z()});
  };
  push(a, ta);
  push(b, tb);
  push(c, tc);
}

void Scene::add_quad(const std::array<Eigen::Vector3d, 4>& c, const Material& m) {
  add_quad(c, m, (c[3] - c[0]).cross(c[1] - c[0]));
}

void Scene::add_quad(const std::array<Eigen::Vector3d, 4>& c, const Material& m, const Eigen::Vector3d& outward) {
  double su = 1, sv = 1;
  if (m.tile > 0) {
    su = (c[1] - c[0]).norm() / m.tile;
    sv = (c[3] - c[0]).norm() / m.tile;
  }
  // Texture row 0 (image top) is at c0-c1: v grows from c0 toward c3.
  const Eigen::Vector2d t0(0, 0), t1(su, 0), t2(su, sv), t3(0, sv);
  triangle(m, c[0], c[1], c[2], t0, t1, t2, outward);
  triangle(m, c[0], c[2], c[3], t0, t2, t3, outward);
}

void Scene::add_box(const Eigen::Isometry3d& T, const Eigen::Vector3d& size, const Material& m) {
  const Eigen::Vector3d h = size / 2;
  auto P = [&](double x, double y, double z) -> Eigen::Vector3d { return T * Eigen::Vector3d(x * h.x(), y * h.y(), z * h.z()); };
  // Six faces, each seen from outside with its top edge first (z up for the sides).
  auto face = [&](const std::array<Eigen::Vector3d, 4>& q) { add_quad(q, m, (q[0] + q[2]) / 2 - T.translation()); };
  face({P(-1, -1, 1), P(1, -1, 1), P(1, -1, -1), P(-1, -1, -1)});  // -y
  face({P(1, 1, 1), P(-1, 1, 1), P(-1, 1, -1), P(1, 1, -1)});      // +y
  face({P(1, -1, 1), P(1, 1, 1), P(1, 1, -1), P(1, -1, -1)});      // +x
  face({P(-1, 1, 1), P(-1, -1, 1), P(-1, -1, -1), P(-1, 1, -1)});  // -x
  face({P(-1, 1, 1), P(1, 1, 1), P(1, -1, 1), P(-1, -1, 1)});      // +z
  face({P(-1, -1, -1), P(1, -1, -1), P(1, 1, -1), P(-1, 1, -1)});  // -z
}

void Scene::add_cylinder(const Eigen::Isometry3d& T, double r, double hgt, int segments, const Material& m) {
  segments = std::max(segments, 3);
  const double circ = 2 * kPi * r;
  const double su = m.tile > 0 ? circ / m.tile : 1, sv = m.tile > 0 ? hgt / m.tile : 1;
  for (int i = 0; i < segments; ++i) {
    const double a0 = 2 * kPi * i / segments, a1 = 2 * kPi * (i + 1) / segments;
    const Eigen::Vector3d b0 = T * Eigen::Vector3d(r * std::cos(a0), r * std::sin(a0), 0);
    const Eigen::Vector3d b1 = T * Eigen::Vector3d(r * std::cos(a1), r * std::sin(a1), 0);
    const Eigen::Vector3d t0 = T * Eigen::Vector3d(r * std::cos(a0), r * std::sin(a0), hgt);
    const Eigen::Vector3d t1 = T * Eigen::Vector3d(r * std::cos(a1), r * std::sin(a1), hgt);
    const double u0 = su * i / segments, u1 = su * (i + 1) / segments;
    const Eigen::Vector3d cb = T * Eigen::Vector3d(0, 0, 0), ct = T * Eigen::Vector3d(0, 0, hgt);
    const Eigen::Vector3d side = (b0 + b1) / 2 - cb, up = ct - cb;  // outward: radial, +z, -z
    triangle(m, t0, t1, b1, {u0, 0}, {u1, 0}, {u1, sv}, side);
    triangle(m, t0, b1, b0, {u0, 0}, {u1, sv}, {u0, sv}, side);
    auto cap_uv = [&](double a) -> Eigen::Vector2d { return {0.5 + 0.5 * std::cos(a), 0.5 + 0.5 * std::sin(a)}; };
    triangle(m, ct, t0, t1, {0.5, 0.5}, cap_uv(a0), cap_uv(a1), up);
    triangle(m, cb, b1, b0, {0.5, 0.5}, cap_uv(a1), cap_uv(a0), -up);
  }
}

void Scene::add_sphere(const Eigen::Isometry3d& T, double r, int segments, const Material& m) {
  segments = std::max(segments, 4);
  const int rings = std::max(segments / 2, 2);
  const double su = m.tile > 0 ? 2 * kPi * r / m.tile : 1, sv = m.tile > 0 ? kPi * r / m.tile : 1;
  auto P = [&](int i, int j) -> Eigen::Vector3d {
    const double th = kPi * j / rings, ph = 2 * kPi * i / segments;
    return T * Eigen::Vector3d(r * std::sin(th) * std::cos(ph), r * std::sin(th) * std::sin(ph), r * std::cos(th));
  };
  auto UV = [&](int i, int j) -> Eigen::Vector2d { return {su * i / segments, sv * j / rings}; };
  for (int j = 0; j < rings; ++j)
    for (int i = 0; i < segments; ++i) {
      const Eigen::Vector3d out = (P(i, j) + P(i + 1, j + 1)) / 2 - T.translation();
      triangle(m, P(i, j), P(i + 1, j), P(i + 1, j + 1), UV(i, j), UV(i + 1, j), UV(i + 1, j + 1), out);
      triangle(m, P(i, j), P(i + 1, j + 1), P(i, j + 1), UV(i, j), UV(i + 1, j + 1), UV(i, j + 1), out);
    }
}

void Scene::add_mesh(const TriangleMesh& mesh, const Eigen::Isometry3d& T, double scale, const Material& m) {
  const double tile = m.tile > 0 ? m.tile : 1.0;
  for (const auto& f : mesh.faces) {
    Eigen::Vector3d l[3], w[3];
    Eigen::Vector2d t[3];
    for (int k = 0; k < 3; ++k) {
      l[k] = mesh.vertices[static_cast<std::size_t>(f[k])].cast<double>() * scale;
      w[k] = T * l[k];
      t[k] = Eigen::Vector2d(l[k].x(), l[k].z()) / tile;
    }
    triangle(m, w[0], w[1], w[2], t[0], t[1], t[2], (w[1] - w[0]).cross(w[2] - w[0]));
  }
}

void Scene::add_stairs(const Eigen::Isometry3d& T, int steps, double run, double rise, double width,
                       const Material& m) {
  for (int i = 0; i < steps; ++i) {
    // Step i: a box from x = i*run to (i+1)*run, from the floor up to (i+1)*rise.
    const double hgt = (i + 1) * rise;
    Eigen::Isometry3d B = Eigen::Isometry3d::Identity();
    B.translation() = Eigen::Vector3d((i + 0.5) * run, 0, hgt / 2);
    add_box(T * B, Eigen::Vector3d(run, width, hgt), m);
  }
}

void Scene::add_landmark(const Landmark& l, const Material& m) {
  Material mm = m;
  mm.tile = 0;
  add_quad(l.corners, mm);
  landmarks_.push_back(l);
  landmarks_.back().object = open_;
  for (auto& c : landmarks_.back().corners) c = input_ * c;
}

}  // namespace horopter::sim
