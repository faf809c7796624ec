#include "horopter/sim/scene_file.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <map>
#include <numbers>
#include <sstream>

#include <opencv2/imgproc.hpp>

#include "horopter/detail/json.hpp"
#include "horopter/error.hpp"
#include "horopter/sim/random.hpp"

namespace horopter::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

const std::string kDocument = "scene file";
using Node = detail::JsonNode;

Eigen::VectorXd vec(const Node& n, std::size_t size) {
  if (!n.raw().is_array() || n.size() != size) n.fail("must be an array of " + std::to_string(size) + " numbers");
  Eigen::VectorXd v(static_cast<Eigen::Index>(size));
  for (std::size_t i = 0; i < size; ++i) v(static_cast<Eigen::Index>(i)) = n.item(i).number();
  return v;
}
Eigen::Vector3d vec3(const Node& n) { return vec(n, 3); }
Eigen::Vector3d vec3(const Node& n, const std::string& key, const Eigen::Vector3d& def) {
  return n.has(key) ? vec3(n.at(key)) : def;
}
Eigen::Vector3f color(const Node& n, const std::string& key, const Eigen::Vector3f& def) {
  if (!n.has(key)) return def;
  const Eigen::Vector3d c = vec3(n.at(key));
  if (c.minCoeff() < 0 || c.maxCoeff() > 1) n.at(key).fail("must hold 3 numbers in [0, 1] (RGB)");
  return c.cast<float>();
}

// Pose from "position"/"center" (metres) and "rpy_deg" (roll about x, pitch about y, yaw about z; R = Rz Ry Rx).
Eigen::Isometry3d pose(const Node& n, const char* pos_key) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = vec3(n, pos_key, Eigen::Vector3d::Zero());
  const Eigen::Vector3d rpy = vec3(n, "rpy_deg", Eigen::Vector3d::Zero()) * kDeg;
  T.linear() = rot_z(rpy.z()) * rot_y(rpy.y()) * rot_x(rpy.x());
  return T;
}

struct Reader {
  std::string file;
  std::string base_dir;
  std::string cache;
  SimulationSpec& spec;
  bool seed_fixed;
  std::map<std::string, int> textures;

  std::string resolve(const std::string& p) const {
    std::string s = p;
    const std::string var = "${HOROPTER_DATA_CACHE}";
    if (const auto k = s.find(var); k != std::string::npos) s.replace(k, var.size(), cache);
    std::filesystem::path fp(s);
    if (fp.is_relative()) fp = std::filesystem::path(base_dir) / fp;
    return fp.lexically_normal().string();
  }

  TextureSpec texture_spec(const Node& n, const std::string& name) {
    n.object({"type", "color_a", "color_b", "size", "cells", "scale", "octaves", "seed", "path", "max_size",
              "fallback", "name", "motion"});
    TextureSpec t;
    const std::string type = n.at("type").string();
    if (type == "solid") t.kind = TextureSpec::Kind::Solid;
    else if (type == "checker") t.kind = TextureSpec::Kind::Checker;
    else if (type == "noise") t.kind = TextureSpec::Kind::Noise;
    else if (type == "blocks") t.kind = TextureSpec::Kind::Blocks;
    else if (type == "bricks") t.kind = TextureSpec::Kind::Bricks;
    else if (type == "image") t.kind = TextureSpec::Kind::Image;
    else n.at("type").fail("must be one of solid, checker, noise, blocks, bricks, image (got '" + type + "')");
    t.color_a = color(n, "color_a", t.color_a);
    t.color_b = color(n, "color_b", t.color_b);
    t.size = n.integer("size", t.size, 2, 4096);
    t.cells = n.integer("cells", t.cells, 1, 1024);
    t.scale = n.positive("scale", t.scale);
    t.octaves = n.integer("octaves", t.octaves, 1, 8);
    const int local = n.integer("seed", 0, 0, 2147483647);
    t.seed = mix_seed(mix_seed(spec.seed, hash_name(name)), static_cast<std::uint64_t>(local));
    if (t.kind == TextureSpec::Kind::Image) t.path = resolve(n.at("path").string());
    return t;
  }

  void read_textures(const Node& n) {
    if (!n.raw().is_object()) n.fail("must be an object of named textures");
    for (auto it = n.raw().begin(); it != n.raw().end(); ++it) {
      const Node t(it.value(), n.sub(it.key()), kDocument, file);
      TextureSpec s = texture_spec(t, it.key());
      cv::Mat img;
      if (s.kind == TextureSpec::Kind::Image && !std::filesystem::exists(s.path)) {
        if (!t.has("fallback"))
          t.at("path").fail("names an image that does not exist (" + s.path +
                            "; run scripts/fetch-data.sh or give a \"fallback\" texture)");
        spec.warnings.push_back("texture '" + it.key() + "': " + s.path + " is missing, using its fallback");
        s = texture_spec(t.at("fallback"), it.key());
      }
      img = make_texture(s);
      const int max_size = t.integer("max_size", 1024, 16, 4096);
      if (std::max(img.cols, img.rows) > max_size) {
        const double f = static_cast<double>(max_size) / std::max(img.cols, img.rows);
        cv::Mat small;
        cv::resize(img, small, cv::Size(), f, f, cv::INTER_AREA);
        img = small;
      }
      textures[it.key()] = spec.scene.add_texture(img);
    }
  }
  Material material(const Node& parent) { return parent.has("material") ? material_node(parent.at("material")) : Material{}; }
  Material material_node(const Node& n) {
    Material m;
    n.object({"texture", "color", "tile"});
    if (n.has("texture")) {
      const std::string t = n.at("texture").string();
      const auto it = textures.find(t);
      if (it == textures.end()) n.at("texture").fail("names a texture that is not defined in \"textures\" ('" + t + "')");
      m.texture = it->second;
    }
    m.color = color(n, "color", m.color);
    m.tile = n.number("tile", 0);
    if (m.tile < 0) n.at("tile").fail("must be >= 0");
    return m;
  }

  Interpolation interpolation(const Node& n) {
    const std::string in = n.string("interpolation", "cubic");
    if (in == "linear") return Interpolation::Linear;
    if (in != "cubic") n.at("interpolation").fail("must be \"linear\" or \"cubic\"");
    return Interpolation::Cubic;
  }

  // "motion" of an object: fixed, keyframes or teacher (docs/sim.md, "Moving objects").
  ObjectMotion motion(const Node& n, const std::string& name) {
    const std::string type = n.at("type").string();
    if (type == "fixed") {
      n.object({"type"});
      return ObjectMotion{};
    }
    if (type == "keyframes") {
      n.object({"type", "interpolation", "keyframes"});
      const Interpolation in = interpolation(n);
      const Node ks = n.at("keyframes");
      ks.array();
      if (ks.size() == 0) ks.fail("must hold at least one keyframe");
      std::vector<PoseKey> keys;
      for (std::size_t i = 0; i < ks.size(); ++i) {
        const Node k = ks.item(i);
        k.object({"t", "position", "rpy_deg"});
        PoseKey p = keys.empty() ? PoseKey{} : keys.back();  // unspecified channels are held
        p.t = k.at("t").number();
        p.position = vec3(k, "position", p.position);
        p.rpy = vec3(k, "rpy_deg", p.rpy / kDeg) * kDeg;
        if (!keys.empty() && !(p.t > keys.back().t)) k.at("t").fail("must be larger than the previous keyframe's t");
        keys.push_back(p);
      }
      return ObjectMotion::keyframed(std::move(keys), in);
    }
    if (type == "teacher") {
      n.object({"type", "center", "half_extent", "rpy_deg", "angular_step_deg", "step", "knot_interval", "t_start",
                "duration", "seed", "name", "motion"});
      TeacherMotion t;
      t.center = vec3(n.at("center"));
      t.half_extent = vec3(n, "half_extent", t.half_extent);
      if (t.half_extent.minCoeff() < 0) n.at("half_extent").fail("must be >= 0");
      t.rpy = vec3(n, "rpy_deg", Eigen::Vector3d::Zero()) * kDeg;
      t.angular_step = n.number("angular_step_deg", t.angular_step / kDeg) * kDeg;
      if (t.angular_step < 0) n.at("angular_step_deg").fail("must be >= 0");
      t.step = n.number("step", t.step);
      if (t.step < 0) n.at("step").fail("must be >= 0");
      t.knot_interval = n.positive("knot_interval", t.knot_interval);
      t.t_start = n.number("t_start", 0);
      t.duration = n.positive("duration", t.duration);
      if (t.duration / t.knot_interval > 1e6) n.at("duration").fail("must be at most 1e6 knot intervals");
      const int local = n.integer("seed", 0, 0, 2147483647);
      t.seed = mix_seed(mix_seed(spec.seed, hash_name(name)), static_cast<std::uint64_t>(local));
      return ObjectMotion::teacher(t);
    }
    n.at("type").fail("must be one of fixed, keyframes, teacher (got '" + type + "')");
  }

  // "lighting": the short form (direction, diffuse) or a list of lights.
  void lighting(const Node& l) {
    l.object({"direction", "ambient", "diffuse", "lights"});
    Lighting& L = spec.scene.lighting;
    L.ambient = l.number("ambient", L.ambient);
    if (L.ambient < 0) l.at("ambient").fail("must be >= 0");
    if (l.has("lights")) {
      if (l.has("direction")) l.at("direction").fail("may not be given with \"lights\" (give each light its own)");
      if (l.has("diffuse")) l.at("diffuse").fail("may not be given with \"lights\" (give each light an intensity)");
      const Node ls = l.at("lights");
      ls.array();
      if (ls.size() == 0 || ls.size() > 8) ls.fail("must hold 1..8 lights");
      for (std::size_t i = 0; i < ls.size(); ++i) L.lights.push_back(light(ls.item(i)));
      return;
    }
    L.direction = vec3(l, "direction", L.direction);
    if (L.direction.norm() < 1e-12) l.at("direction").fail("must not be zero");
    L.diffuse = l.number("diffuse", L.diffuse);
    if (L.diffuse < 0) l.at("diffuse").fail("must be >= 0");
  }

  Light light(const Node& n) {
    n.object({"type", "direction", "position", "intensity", "attenuation", "interpolation", "keyframes"});
    Light L;
    const std::string type = n.at("type").string();
    if (type == "directional") L.kind = Light::Kind::Directional;
    else if (type == "point") L.kind = Light::Kind::Point;
    else n.at("type").fail("must be \"directional\" or \"point\" (got '" + type + "')");
    const bool point = L.kind == Light::Kind::Point;
    const char* vkey = point ? "position" : "direction";
    const char* other = point ? "direction" : "position";
    if (n.has(other)) n.at(other).fail(std::string("is not a key of a ") + type + " light (it has a \"" + vkey + "\")");
    if (n.has("attenuation") && !point) n.at("attenuation").fail("is a key of point lights only");
    L.interpolation = n.has("interpolation") ? interpolation(n) : Interpolation::Linear;
    if (n.has("attenuation")) {
      L.attenuation = vec3(n.at("attenuation"));
      if (L.attenuation.minCoeff() < 0 || !(L.attenuation.maxCoeff() > 0))
        n.at("attenuation").fail("must be 3 numbers >= 0, not all zero");
    }
    LightKey first;
    first.vector = point ? vec3(n, vkey, Eigen::Vector3d(0, 0, 2.5)) : vec3(n, vkey, first.vector);
    first.intensity = n.number("intensity", first.intensity);
    auto check = [&](const Node& k, const LightKey& key) {
      if (!point && key.vector.norm() < 1e-12) k.at(vkey).fail("must not be zero");
      if (key.intensity < 0) k.at("intensity").fail("must be >= 0");
    };
    L.keys.clear();
    if (n.has("keyframes")) {
      if (n.has(vkey)) n.at(vkey).fail("may not be given with \"keyframes\" (give it in each keyframe)");
      if (n.has("intensity")) n.at("intensity").fail("may not be given with \"keyframes\" (give it in each keyframe)");
      const Node ks = n.at("keyframes");
      ks.array();
      if (ks.size() == 0) ks.fail("must hold at least one keyframe");
      for (std::size_t i = 0; i < ks.size(); ++i) {
        const Node k = ks.item(i);
        k.object({"t", vkey, "intensity"});
        LightKey key = L.keys.empty() ? first : L.keys.back();
        key.t = k.at("t").number();
        key.vector = vec3(k, vkey, key.vector);
        key.intensity = k.number("intensity", key.intensity);
        if (!L.keys.empty() && !(key.t > L.keys.back().t)) k.at("t").fail("must be larger than the previous keyframe's t");
        check(k, key);
        L.keys.push_back(key);
      }
    } else {
      check(n, first);
      L.keys.push_back(first);
    }
    return L;
  }

  // The frame of a moving object: its placement keys (center / base /
  // position and rpy_deg; a poster's or quad's centre; a room's centre).
  Eigen::Isometry3d placement(const Node& n) {
    const std::string type = n.at("type").string();
    if (type == "box" || type == "sphere") return pose(n, "center");
    if (type == "cylinder") return pose(n, "base");
    if (type == "stairs" || type == "mesh") return pose(n, "position");
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    if (type == "poster" && n.has("center")) T.translation() = vec3(n.at("center"));
    if ((type == "quad" || type == "poster") && n.has("corners")) {
      const Node c = n.at("corners");
      if (c.raw().is_array() && c.size() == 4)
        T.translation() = (vec3(c.item(0)) + vec3(c.item(1)) + vec3(c.item(2)) + vec3(c.item(3))) / 4;
    }
    if (type == "room" && n.has("min") && n.has("max")) T.translation() = (vec3(n.at("min")) + vec3(n.at("max"))) / 2;
    return T;
  }

  void read_object(const Node& n) {
    if (n.has("motion")) {
      const std::string type = n.at("type").string();
      if (type == "mesh" && n.has("path") && !std::filesystem::exists(resolve(n.at("path").string())) &&
          n.has("optional") && n.at("optional").raw().is_boolean() && n.at("optional").raw().get<bool>()) {
        spec.warnings.push_back("mesh " + resolve(n.at("path").string()) + " is missing (optional): skipped");
        return;
      }
      std::string name = type + std::to_string(spec.scene.objects().size());
      if (n.has("name")) name = n.at("name").string();
      if (name.empty()) n.at("name").fail("must not be empty");
      for (const auto& o : spec.scene.objects())
        if (o.name == name) (n.has("name") ? n.at("name") : n).fail("repeats the object name '" + name + "'");
      if (static_cast<int>(spec.scene.objects().size()) >= kMaxObjects)
        n.at("motion").fail("is one too many: at most " + std::to_string(kMaxObjects) + " objects may move");
      const Eigen::Isometry3d P = placement(n);
      spec.scene.begin_object(name, motion(n.at("motion"), name).placed(P), P.inverse(Eigen::Isometry));
      try {
        read_geometry(n);
      } catch (...) {
        spec.scene.end_object();
        throw;
      }
      spec.scene.end_object();
      return;
    }
    if (n.has("name") && n.at("type").string() != "poster") n.at("name").fail("is only allowed with a \"motion\" (or on a poster)");
    read_geometry(n);
  }

  void read_geometry(const Node& n) {
    const std::string type = n.at("type").string();
    Scene& sc = spec.scene;
    if (type == "quad") {
      n.object({"type", "corners", "material", "name", "motion"});
      const Node c = n.at("corners");
      if (!c.raw().is_array() || c.size() != 4) c.fail("must be an array of 4 points");
      sc.add_quad({vec3(c.item(0)), vec3(c.item(1)), vec3(c.item(2)), vec3(c.item(3))}, material(n));
    } else if (type == "box") {
      n.object({"type", "center", "size", "rpy_deg", "material", "name", "motion"});
      const Eigen::Vector3d size = vec3(n.at("size"));
      if (size.minCoeff() <= 0) n.at("size").fail("must be positive");
      sc.add_box(pose(n, "center"), size, material(n));
    } else if (type == "cylinder") {
      n.object({"type", "base", "radius", "height", "segments", "rpy_deg", "material", "name", "motion"});
      sc.add_cylinder(pose(n, "base"), n.positive("radius", 0.1), n.positive("height", 1.0),
                      n.integer("segments", 32, 3, 1024), material(n));
    } else if (type == "sphere") {
      n.object({"type", "center", "radius", "segments", "rpy_deg", "material", "name", "motion"});
      sc.add_sphere(pose(n, "center"), n.positive("radius", 0.1), n.integer("segments", 32, 4, 1024), material(n));
    } else if (type == "stairs") {
      n.object({"type", "position", "rpy_deg", "steps", "run", "rise", "width", "material", "name", "motion"});
      sc.add_stairs(pose(n, "position"), n.integer("steps", 6, 1, 200), n.positive("run", 0.3), n.positive("rise", 0.17),
                    n.positive("width", 1.2), material(n));
    } else if (type == "mesh") {
      n.object({"type", "path", "position", "rpy_deg", "scale", "fit", "material", "optional", "name", "motion"});
      if (n.has("scale") && n.has("fit")) n.at("fit").fail("may not be given with \"scale\"");
      const std::string p = resolve(n.at("path").string());
      const bool optional = n.has("optional") && n.at("optional").raw().is_boolean() && n.at("optional").raw().get<bool>();
      if (!std::filesystem::exists(p)) {
        if (!optional) n.at("path").fail("names a mesh file that does not exist (" + p + ")");
        spec.warnings.push_back("mesh " + p + " is missing (optional): skipped");
        return;
      }
      TriangleMesh mesh = load_mesh(p);
      double scale = n.positive("scale", 1.0);
      if (n.has("fit")) {
        // "fit": the mesh's bounding box centred on its frame's origin, its largest side scaled to fit metres.
        const double fit = n.positive("fit", 1.0);
        Eigen::AlignedBox3f box;
        for (const auto& v : mesh.vertices) box.extend(v);
        const double side = box.isEmpty() ? 0.0 : static_cast<double>(box.sizes().maxCoeff());
        if (!(side > 0)) n.at("path").fail("names a mesh without extent, which \"fit\" cannot scale (" + p + ")");
        const Eigen::Vector3f c = box.center();
        for (auto& v : mesh.vertices) v -= c;
        scale = fit / side;
      }
      sc.add_mesh(mesh, pose(n, "position"), scale, material(n));
    } else if (type == "poster") {
      n.object({"type", "name", "center", "facing", "width", "height", "corners", "material", "motion"});
      Landmark l;
      l.name = n.at("name").string();
      if (n.has("corners")) {
        const Node c = n.at("corners");
        if (!c.raw().is_array() || c.size() != 4) c.fail("must be an array of 4 points");
        for (std::size_t i = 0; i < 4; ++i) l.corners[i] = vec3(c.item(i));
      } else {
        const Eigen::Vector3d c = vec3(n.at("center"));
        Eigen::Vector3d f = vec3(n.at("facing"));
        f.z() = 0;
        if (f.norm() < 1e-9) n.at("facing").fail("must have a horizontal component (posters hang vertically)");
        f.normalize();
        const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
        const Eigen::Vector3d right = (-f).cross(up);  // the viewer's right when facing the poster
        const double w = n.positive("width", 0.6) / 2, h = n.positive("height", 0.8) / 2;
        l.corners = {c - w * right + h * up, c + w * right + h * up, c + w * right - h * up, c - w * right - h * up};
      }
      for (const auto& o : sc.landmarks())
        if (o.name == l.name) n.at("name").fail("repeats the landmark name '" + l.name + "'");
      sc.add_landmark(l, material(n));
    } else if (type == "room") {
      n.object({"type", "min", "max", "floor", "ceiling", "walls", "name", "motion"});
      const Eigen::Vector3d a = vec3(n.at("min")), b = vec3(n.at("max"));
      if ((b - a).minCoeff() <= 0) n.at("max").fail("must be larger than min in x, y and z");
      auto mat = [&](const char* k) { return n.has(k) ? material_node(n.at(k)) : Material{}; };
      const Material fl = mat("floor"), ce = mat("ceiling"), wa = mat("walls");
      using V = Eigen::Vector3d;
      sc.add_quad({V(a.x(), b.y(), a.z()), V(b.x(), b.y(), a.z()), V(b.x(), a.y(), a.z()), V(a.x(), a.y(), a.z())}, fl);
      sc.add_quad({V(a.x(), a.y(), b.z()), V(b.x(), a.y(), b.z()), V(b.x(), b.y(), b.z()), V(a.x(), b.y(), b.z())}, ce);
      sc.add_quad({V(a.x(), b.y(), b.z()), V(b.x(), b.y(), b.z()), V(b.x(), b.y(), a.z()), V(a.x(), b.y(), a.z())}, wa);
      sc.add_quad({V(b.x(), a.y(), b.z()), V(a.x(), a.y(), b.z()), V(a.x(), a.y(), a.z()), V(b.x(), a.y(), a.z())}, wa);
      sc.add_quad({V(b.x(), b.y(), b.z()), V(b.x(), a.y(), b.z()), V(b.x(), a.y(), a.z()), V(b.x(), b.y(), a.z())}, wa);
      sc.add_quad({V(a.x(), a.y(), b.z()), V(a.x(), b.y(), b.z()), V(a.x(), b.y(), a.z()), V(a.x(), a.y(), a.z())}, wa);
    } else {
      n.at("type").fail("must be one of quad, box, cylinder, sphere, stairs, mesh, poster, room (got '" + type + "')");
    }
  }

  EyeCamera camera(const Node& n) {
    n.object({"name", "eye", "width", "height", "fx", "fy", "cx", "cy", "skew", "dist", "eye_T_cam"});
    EyeCamera c;
    c.name = n.at("name").string();
    if (c.name.empty() || c.name.find_first_of("/\\. ") != std::string::npos)
      n.at("name").fail("must be a plain folder name (no / \\ . or space)");
    const std::string eye = n.at("eye").string();
    if (eye == "left") c.eye = Eye::Left;
    else if (eye == "right") c.eye = Eye::Right;
    else n.at("eye").fail("must be \"left\" or \"right\"");
    const int width = n.integer("width", 640, 1, 16384), height = n.integer("height", 480, 1, 16384);
    camera::Intrinsics<double> k;
    k.fx = n.positive("fx", 500);
    k.fy = n.positive("fy", k.fx);
    k.cx = n.number("cx", (width - 1) / 2.0);
    k.cy = n.number("cy", (height - 1) / 2.0);
    // A pinhole camera that renders something: a focal length of 1 px to
    // 1e6 px (a field of view from about 180 degrees to a telescope's), the
    // principal point within one image size of the image (1e300 rendered
    // blank images without a word).
    if (!(k.fx >= 1 && k.fx <= 1e6)) n.at("fx").fail("must be in [1, 1e6] pixels");
    if (!(k.fy >= 1 && k.fy <= 1e6)) n.at("fy").fail("must be in [1, 1e6] pixels");
    if (!(k.cx >= -width && k.cx <= 2.0 * width)) n.at("cx").fail("must be in [-width, 2 width]");
    if (!(k.cy >= -height && k.cy <= 2.0 * height)) n.at("cy").fail("must be in [-height, 2 height]");
    k.skew = n.number("skew", 0);
    camera::Distortion<double> d;
    if (n.has("dist")) {
      const Eigen::VectorXd v = vec(n.at("dist"), 5);
      d = {v(0), v(1), v(2), v(3), v(4)};
    }
    try {
      c.camera = PinholeCamera(width, height, k, d);
    } catch (const InvalidArgument& e) {
      n.fail(std::string("is not a valid camera: ") + e.what());
    }
    if (n.has("eye_T_cam")) {
      const Node t = n.at("eye_T_cam");
      t.object({"position", "rpy_deg"});
      c.eye_T_cam = pose(t, "position");
    }
    return c;
  }

  Keyframe keyframe(const Node& n, const Keyframe& prev) {
    n.object({"t", "position", "yaw_deg", "pitch_deg", "roll_deg", "pan_deg", "tilt_deg", "vergence_deg",
              "vergence_left_deg", "vergence_right_deg", "fixation_distance"});
    Keyframe k = prev;  // unspecified channels are held from the previous keyframe
    k.t = n.at("t").number();
    k.position = vec3(n, "position", prev.position);
    k.yaw = n.number("yaw_deg", prev.yaw / kDeg) * kDeg;
    k.pitch = n.number("pitch_deg", prev.pitch / kDeg) * kDeg;
    k.roll = n.number("roll_deg", prev.roll / kDeg) * kDeg;
    k.joints.pan = n.number("pan_deg", prev.joints.pan / kDeg) * kDeg;
    k.joints.tilt = n.number("tilt_deg", prev.joints.tilt / kDeg) * kDeg;
    const int nv = static_cast<int>(n.has("vergence_deg")) + static_cast<int>(n.has("fixation_distance")) +
                   static_cast<int>(n.has("vergence_left_deg") || n.has("vergence_right_deg"));
    if (nv > 1) n.fail("may give only one of vergence_deg, fixation_distance, vergence_left/right_deg");
    if (n.has("vergence_deg")) k.joints.vergence_left = k.joints.vergence_right = n.at("vergence_deg").number() * kDeg;
    if (n.has("fixation_distance"))
      k.joints.vergence_left = k.joints.vergence_right = vergence_for_distance(spec.head, n.positive("fixation_distance", 1));
    k.joints.vergence_left = n.number("vergence_left_deg", k.joints.vergence_left / kDeg) * kDeg;
    k.joints.vergence_right = n.number("vergence_right_deg", k.joints.vergence_right / kDeg) * kDeg;
    return k;
  }

  void trajectory(const Node& n) {
    n.object({"fps", "frames", "interpolation", "keyframes", "shake", "kidnaps"});
    spec.fps = n.positive("fps", 20);
    const Interpolation interp = interpolation(n);
    const Node ks = n.at("keyframes");
    ks.array();
    if (ks.size() == 0) ks.fail("must hold at least one keyframe");
    std::vector<Keyframe> keys;
    Keyframe prev;
    for (std::size_t i = 0; i < ks.size(); ++i) {
      prev = keyframe(ks.item(i), prev);
      if (i > 0 && !(prev.t > keys.back().t)) ks.item(i).at("t").fail("must be larger than the previous keyframe's t");
      keys.push_back(prev);
    }
    Shake sh;
    if (n.has("shake")) {
      const Node s = n.at("shake");
      s.object({"t_start", "t_end", "ramp", "amplitude_position", "amplitude_angle_deg", "frequency"});
      sh.enabled = true;
      sh.t_start = s.at("t_start").number();
      sh.t_end = s.at("t_end").number();
      if (!(sh.t_end > sh.t_start)) s.at("t_end").fail("must be larger than t_start");
      sh.ramp = s.number("ramp", sh.ramp);
      sh.amplitude_position = s.number("amplitude_position", sh.amplitude_position);
      sh.amplitude_angle = s.number("amplitude_angle_deg", sh.amplitude_angle / kDeg) * kDeg;
      sh.frequency = s.positive("frequency", sh.frequency);
    }
    if (n.has("kidnaps")) kidnaps(n.at("kidnaps"));
    double skipped = 0;
    for (const auto& k : spec.kidnaps) skipped += k.skip;
    const double dur = keys.back().t - keys.front().t - skipped;
    if (!(dur >= 0)) n.at("kidnaps").fail("skip more time than the trajectory lasts");
    // duration x fps + 1 frames, checked against the frame limit before it
    // is converted to int (fps 1e12 or a keyframe at t = 1e300 overflowed it).
    constexpr int kMaxFrames = 10000000;
    const double all_frames = std::floor(dur * spec.fps + 1e-9) + 1;
    if (!n.has("frames") && !(all_frames <= kMaxFrames))
      n.fail("lasts more than " + std::to_string(kMaxFrames) + " frames at its fps (duration x fps + 1 = " +
             std::to_string(all_frames) + "); give \"frames\" or a lower fps");
    const int def_frames = all_frames <= kMaxFrames ? static_cast<int>(all_frames) : kMaxFrames;
    spec.frames = n.integer("frames", def_frames, 1, kMaxFrames);
    for (std::size_t i = 0; i < spec.kidnaps.size(); ++i)
      if (spec.kidnaps[i].frame >= spec.frames)
        n.at("kidnaps").item(i).at("frame").fail("must be a frame of the sequence (< " + std::to_string(spec.frames) + ")");
    spec.trajectory = Trajectory(std::move(keys), interp, sh, spec.seed);
  }

  // "kidnaps": events that lose tracking (docs/sim.md, "Kidnap events").
  void kidnaps(const Node& ks) {
    ks.array();
    for (std::size_t i = 0; i < ks.size(); ++i) {
      const Node k = ks.item(i);
      k.object({"frame", "black_frames", "skip_s"});
      Kidnap e;
      e.frame = static_cast<long>(k.at("frame").integer(0, 10000000));
      e.black_frames = k.integer("black_frames", 0, 0, 10000000);
      e.skip = k.number("skip_s", 0);
      if (!(e.skip >= 0) || !std::isfinite(e.skip)) k.at("skip_s").fail("must be a finite number >= 0");
      if (e.black_frames == 0 && e.skip == 0) k.fail("needs black_frames > 0 or skip_s > 0 (it does nothing)");
      if (e.skip > 0 && e.frame == 0) k.at("frame").fail("must be >= 1 for a jump (skip_s > 0): frame 0 has no previous frame");
      if (!spec.kidnaps.empty()) {
        const Kidnap& p = spec.kidnaps.back();
        if (e.frame < p.frame + std::max(1L, p.black_frames))
          k.at("frame").fail("must come after the previous kidnap's black frames (>= " +
                             std::to_string(p.frame + std::max(1L, p.black_frames)) + ")");
      }
      spec.kidnaps.push_back(e);
    }
  }

  // "actuators": per joint (pan, tilt, vergence = both eyes, or vergence_left / vergence_right).
  void actuators(const Node& n) {
    n.object({"pan", "tilt", "vergence", "vergence_left", "vergence_right"});
    if (n.has("vergence") && (n.has("vergence_left") || n.has("vergence_right")))
      n.at("vergence").fail("may not be given with vergence_left / vergence_right");
    auto joint = [&](const Node& j, JointActuator& a) {
      j.object({"max_velocity_deg", "max_acceleration_deg", "delay_frames", "gain_error", "encoder_noise_deg",
                "encoder_resolution_deg", "min_deg", "max_deg"});
      a.max_velocity = j.positive("max_velocity_deg", a.max_velocity / kDeg) * kDeg;
      a.max_acceleration = j.positive("max_acceleration_deg", a.max_acceleration / kDeg) * kDeg;
      a.delay_frames = j.integer("delay_frames", 0, 0, 1000);
      a.gain_error = j.number("gain_error", 0);
      if (std::abs(a.gain_error) >= 1) j.at("gain_error").fail("must be in (-1, 1)");
      a.encoder_noise = j.number("encoder_noise_deg", 0) * kDeg;
      if (a.encoder_noise < 0) j.at("encoder_noise_deg").fail("must be >= 0");
      a.encoder_resolution = j.number("encoder_resolution_deg", 0) * kDeg;
      if (a.encoder_resolution < 0) j.at("encoder_resolution_deg").fail("must be >= 0");
      a.min = j.number("min_deg", a.min / kDeg) * kDeg;
      a.max = j.number("max_deg", a.max / kDeg) * kDeg;
      if (!(a.max > a.min)) (j.has("max_deg") ? j.at("max_deg") : j).fail("must be larger than min_deg");
    };
    auto& js = spec.actuators.joints;
    if (n.has("pan")) joint(n.at("pan"), js[0]);
    if (n.has("tilt")) joint(n.at("tilt"), js[1]);
    if (n.has("vergence")) {
      joint(n.at("vergence"), js[2]);
      js[3] = js[2];
    }
    if (n.has("vergence_left")) joint(n.at("vergence_left"), js[2]);
    if (n.has("vergence_right")) joint(n.at("vergence_right"), js[3]);
  }

  void read(const Node& root) {
    root.object({"seed", "description", "render", "background", "lighting", "sensor", "head", "cameras", "stereo_pair",
                 "textures", "objects", "trajectory", "actuators"});
    if (root.has("seed") && !seed_fixed) {
      const Node s = root.at("seed");
      if (!s.raw().is_number_unsigned() && !(s.raw().is_number_integer() && s.raw().get<long long>() >= 0))
        s.fail("must be a non-negative integer");
      spec.seed = s.raw().get<std::uint64_t>();
    }
    if (root.has("render")) {
      const Node r = root.at("render");
      r.object({"supersampling", "near", "far", "anisotropy", "trilinear"});
      if (r.has("trilinear")) {
        if (!r.at("trilinear").raw().is_boolean()) r.at("trilinear").fail("must be true or false");
        spec.render.trilinear = r.at("trilinear").raw().get<bool>();
      }
      spec.render.supersampling = r.integer("supersampling", 1, 1, 4);
      spec.render.near = r.positive("near", spec.render.near);
      spec.render.far = r.positive("far", spec.render.far);
      if (!(spec.render.far > spec.render.near)) r.at("far").fail("must be larger than near");
      // The depth buffer's range: 1 micrometre to 1000 km, far / near at most
      // 1e9 (beyond, the 24-bit depth test cannot order surfaces: blank or
      // garbled images).
      if (!(spec.render.near >= 1e-6)) r.at("near").fail("must be at least 1e-6 m");
      if (!(spec.render.far <= 1e6)) r.at("far").fail("must be at most 1e6 m");
      if (!(spec.render.far / spec.render.near <= 1e9)) r.at("far").fail("must be at most 1e9 times near");
      spec.render.anisotropy = r.integer("anisotropy", spec.render.anisotropy, 1, 16);
    }
    spec.scene.background = color(root, "background", spec.scene.background);
    if (root.has("lighting")) lighting(root.at("lighting"));
    if (root.has("sensor")) {
      const Node s = root.at("sensor");
      s.object({"blur_sigma", "noise_sigma", "exposure_amplitude", "exposure_period", "exposure_jitter"});
      spec.sensor.blur_sigma = s.number("blur_sigma", 0);
      if (spec.sensor.blur_sigma < 0 || spec.sensor.blur_sigma > 10) s.at("blur_sigma").fail("must be in 0..10");
      spec.sensor.noise_sigma = s.number("noise_sigma", 0);
      spec.sensor.exposure_amplitude = s.number("exposure_amplitude", 0);
      spec.sensor.exposure_period = s.positive("exposure_period", spec.sensor.exposure_period);
      spec.sensor.exposure_jitter = s.number("exposure_jitter", 0);
      if (spec.sensor.noise_sigma < 0) s.at("noise_sigma").fail("must be >= 0");
      if (spec.sensor.exposure_jitter < 0) s.at("exposure_jitter").fail("must be >= 0");
    }
    if (root.has("head")) {
      const Node h = root.at("head");
      h.object({"baseline", "neck_offset"});
      spec.head.baseline = h.positive("baseline", spec.head.baseline);
      spec.head.neck_offset = vec3(h, "neck_offset", spec.head.neck_offset);
    }
    const Node cams = root.at("cameras");
    cams.array();
    for (std::size_t i = 0; i < cams.size(); ++i) {
      spec.cameras.push_back(camera(cams.item(i)));
      for (std::size_t j = 0; j + 1 < spec.cameras.size(); ++j)
        if (spec.cameras[j].name == spec.cameras.back().name) cams.item(i).at("name").fail("repeats a camera name");
    }
    if (spec.cameras.size() < 2) cams.fail("must hold at least two cameras (a left and a right one)");
    // The pixel budget: a camera renders width x height x supersampling^2
    // samples (colour, depth and ids each), at most kMaxRenderedPixels.
    for (std::size_t i = 0; i < spec.cameras.size(); ++i) {
      const auto& cam = spec.cameras[i].camera;
      const long long ss = spec.render.supersampling;
      const long long samples = static_cast<long long>(cam.width()) * cam.height() * ss * ss;
      if (samples > static_cast<long long>(kMaxRenderedPixels))
        cams.item(i).at("width").fail("width x height x supersampling^2 = " + std::to_string(samples) +
                                      " is more than the budget of 2^26 rendered pixels a camera");
    }
    std::array<std::string, 2> pair{spec.cameras[0].name, spec.cameras[1].name};
    if (root.has("stereo_pair")) {
      const Node p = root.at("stereo_pair");
      if (!p.raw().is_array() || p.size() != 2) p.fail("must be an array of two camera names");
      pair = {p.item(0).string(), p.item(1).string()};
    }
    for (int k = 0; k < 2; ++k) {
      int idx = -1;
      for (std::size_t i = 0; i < spec.cameras.size(); ++i)
        if (spec.cameras[i].name == pair[static_cast<std::size_t>(k)]) idx = static_cast<int>(i);
      if (idx < 0) root.fail("names a camera that is not in \"cameras\"", "stereo_pair");
      spec.stereo_pair[static_cast<std::size_t>(k)] = idx;
    }
    if (spec.cameras[static_cast<std::size_t>(spec.stereo_pair[0])].eye != Eye::Left ||
        spec.cameras[static_cast<std::size_t>(spec.stereo_pair[1])].eye != Eye::Right)
      root.fail("must name a left-eye camera first and a right-eye camera second", "stereo_pair");
    if (root.has("textures")) read_textures(root.at("textures"));
    const Node objs = root.at("objects");
    objs.array();
    for (std::size_t i = 0; i < objs.size(); ++i) read_object(objs.item(i));
    trajectory(root.at("trajectory"));
    if (root.has("actuators")) {
      actuators(root.at("actuators"));
      const JointAngles q0 = spec.trajectory.at(spec.trajectory.keys().front().t).joints;
      const std::array<double, kJoints> q = joint_array(q0);
      static const char* names[kJoints] = {"pan", "tilt", "vergence_left", "vergence_right"};
      for (std::size_t j = 0; j < kJoints; ++j) {
        const JointActuator& a = spec.actuators.joints[j];
        if (q[j] < a.min || q[j] > a.max)
          root.fail(std::string("puts the first keyframe's ") + names[j] + " outside its joint limits", "actuators");
      }
    }
  }
};

}  // namespace

SimulationSpec parse_scene(const std::string& text, const std::string& name, const std::string& base_dir,
                           const SceneFileOptions& options) {
  const detail::Json j = detail::parse_json(text, kDocument, name);
  SimulationSpec spec;
  spec.source = name;
  if (options.seed) spec.seed = *options.seed;
  std::string cache = options.data_cache;
  if (cache.empty()) {
    const char* env = std::getenv("HOROPTER_DATA_CACHE");
    cache = env && *env ? env : ".cache/data";
  }
  Reader r{name, base_dir, cache, spec, options.seed.has_value(), {}};
  r.read(Node(j, "", kDocument, name));
  if (options.seed) spec.seed = *options.seed;
  return spec;
}

SimulationSpec load_scene_file(const std::string& path, const SceneFileOptions& options) {
  const std::string text = detail::read_text_file(path, kDocument);
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return parse_scene(text, path, dir.empty() ? "." : dir, options);
}

}  // namespace horopter::sim
