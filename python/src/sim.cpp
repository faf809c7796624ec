// horopter.sim: scene files, rendering into NumPy arrays, the frame's ground
// truth, the driven head.
#include <pybind11/stl.h>

#include <memory>
#include <mutex>

#include "cga_bind.hpp"
#include "horopter/camera/convert.hpp"
#include "horopter/sim.hpp"
#include "images.hpp"

namespace horopter::python {

namespace {

using namespace horopter::sim;  // NOLINT(google-build-using-namespace)

py::dict joints_dict(const JointAngles& q) {
  py::dict d;
  d["pan"] = q.pan;
  d["tilt"] = q.tilt;
  d["vergence_left"] = q.vergence_left;
  d["vergence_right"] = q.vergence_right;
  return d;
}

JointAngles joints_of(const py::dict& d, const char* func) {
  JointAngles q;
  for (const auto& [k, v] : d) {
    const std::string key = py::str(k);
    // A string, None or array is a wrong argument (InvalidArgument, a ValueError), not a cast failure.
    if (!py::isinstance<py::float_>(v) && !py::isinstance<py::int_>(v) && !py::hasattr(v, "__float__"))
      throw InvalidArgument(std::string(func) + ": joint '" + key + "' must be a number (rad, or rad/s)", {},
                            std::string(py::str(v.get_type())));
    const double x = v.cast<double>();
    if (key == "pan") q.pan = x;
    else if (key == "tilt") q.tilt = x;
    else if (key == "vergence_left") q.vergence_left = x;
    else if (key == "vergence_right") q.vergence_right = x;
    else throw InvalidArgument(std::string(func) + ": unknown joint (pan, tilt, vergence_left, vergence_right)", {}, key);
  }
  return q;
}

cga::Motord motor_of(const Eigen::Isometry3d& T) { return camera::motor_from_isometry(T); }

/// A rendered frame with its ground truth, images as NumPy arrays.
struct PyFrame {
  Frame frame;
  std::vector<std::string> names;
};

/// The Simulator and a lock: rendering releases the GIL, and one OSMesa
/// context must not render from two threads at once.
struct PySimulator {
  explicit PySimulator(SimulationSpec spec) : sim(std::move(spec)) {}
  Simulator sim;
  std::mutex lock;
  [[nodiscard]] std::vector<std::string> names() const {
    std::vector<std::string> n;
    for (const EyeCamera& c : sim.spec().cameras) n.push_back(c.name);
    return n;
  }
};

/// A landmark box or an object view as a dict: camera, name, box (x_min, y_min, x_max, y_max), visible_fraction.
template <class Box>
py::dict box_dict(const Box& b) {
  py::dict d;
  d["camera"] = b.camera;
  d["name"] = b.name;
  d["box"] = py::make_tuple(b.x_min, b.y_min, b.x_max, b.y_max);
  d["visible_fraction"] = b.visible_fraction;
  return d;
}

/// One image per camera (View::image, depth or ids) as NumPy copies.
py::list views_list(const PyFrame& f, cv::Mat View::*image) {
  py::list l;
  for (const View& v : f.frame.views) l.append(to_numpy(v.*image));
  return l;
}

}  // namespace

void bind_sim(py::module_ m) {
  py::class_<PyFrame> fr(m, "Frame",
                         "One rendered frame: per camera the BGR image (H, W, 3) uint8, the z-depth (H, W) float32 "
                         "(metres, 0 where unknown) and the id image (H, W) uint8, and the exact ground truth.");
  fr.def_property_readonly("index", [](const PyFrame& f) { return f.frame.truth.index; }, "frame number")
      .def_property_readonly("time", [](const PyFrame& f) { return f.frame.truth.t; }, "seconds")
      .def_property_readonly("black", [](const PyFrame& f) { return f.frame.truth.black; },
                             "a kidnap's black frame (every image 0)")
      .def_property_readonly("jumped", [](const PyFrame& f) { return f.frame.truth.jumped; },
                             "the first frame of a kidnap's jump")
      .def_property_readonly("cameras", [](const PyFrame& f) { return f.names; }, "camera names, in image order")
      .def_property_readonly("images", [](const PyFrame& f) { return views_list(f, &View::image); }, "per camera, the BGR image (H, W, 3) uint8 with the sensor model applied")
      .def_property_readonly("depths", [](const PyFrame& f) { return views_list(f, &View::depth); }, "per camera, the z-depth (H, W) float32 in metres (0: nothing seen or a depth edge)")
      .def_property_readonly("ids", [](const PyFrame& f) { return views_list(f, &View::ids); }, "per camera, the id image (H, W) uint8: background, static scene or object id per pixel")
      .def("image", [](const PyFrame& f, const std::string& name) {
        for (std::size_t i = 0; i < f.names.size(); ++i)
          if (f.names[i] == name) return to_numpy(f.frame.views[i].image);
        throw InvalidArgument("Frame.image: no camera of that name", {}, name);
      }, py::arg("camera"), "the BGR image of the camera named `camera` (e.g. 'left')")
      .def_property_readonly("world_T_head", [](const PyFrame& f) { return motor_of(f.frame.truth.world_T_head); },
                             "true head pose (cga.Motor mapping head to world coordinates)")
      .def_property_readonly("world_T_base", [](const PyFrame& f) { return motor_of(f.frame.truth.world_T_base); },
                             "true base pose (cga.Motor mapping base to world coordinates)")
      .def_property_readonly("head_T_cameras", [](const PyFrame& f) {
        std::vector<cga::Motord> r;
        for (const Eigen::Isometry3d& T : f.frame.truth.head_T_cam) r.push_back(motor_of(T));
        return r;
      }, "per camera, the motor mapping camera to head coordinates (verging eyes: changes per frame)")
      .def_property_readonly("joints", [](const PyFrame& f) { return joints_dict(f.frame.truth.joints); },
                             "true joint angles (rad)")
      .def_property_readonly("encoders", [](const PyFrame& f) -> py::object {
        if (!f.frame.drive) return py::none();
        return joints_dict(f.frame.drive->encoders);
      }, "for frames of Simulator.step: the encoder readings (rad); else None")
      .def_property_readonly("landmarks", [](const PyFrame& f) {
        py::list l;
        for (const LandmarkBox& b : f.frame.landmarks) l.append(box_dict(b));
        return l;
      },
                             "landmark posters seen: camera, name, box (x_min, y_min, x_max, y_max), visible_fraction")
      .def_property_readonly("objects", [](const PyFrame& f) {
        py::list l;
        for (const ObjectTruth& o : f.frame.objects) {
          py::dict d;
          d["object"] = o.object;
          d["name"] = o.name;
          d["world_T_object"] = o.world_T_object;
          l.append(d);
        }
        return l;
      }, "scene objects: index, name, world_T_object (cga.Motor)")
      .def_property_readonly("object_views", [](const PyFrame& f) {
        py::list l;
        for (const ObjectView& o : f.frame.object_views) {
          py::dict d = box_dict(o);
          d["object"] = o.object;
          l.append(d);
        }
        return l;
      }, "per camera and object: box in pixel-edge coordinates and visible fraction");

  py::class_<PySimulator, std::shared_ptr<PySimulator>> s(
      m, "Simulator", "A scene file's simulation: renders frames into NumPy arrays (OSMesa, no display needed).");
  s.def(py::init([](const std::string& path, const std::string& data_cache, std::optional<std::uint64_t> seed) {
          SceneFileOptions o;
          o.data_cache = data_cache;
          o.seed = seed;
          return std::make_shared<PySimulator>(load_scene_file(path, o));
        }),
        py::arg("scene"), py::kw_only(), py::arg("data_cache") = std::string(), py::arg("seed") = py::none(),
        "Reads a scene file (JSON, docs/sim.md). data_cache: where ${HOROPTER_DATA_CACHE} points (default: the "
        "environment variable, else .cache/data); seed: overrides the file's sensor seed.")
      .def_property_readonly("frames", [](const PySimulator& p) { return p.sim.spec().frames; }, "number of frames of the trajectory")
      .def_property_readonly("fps", [](const PySimulator& p) { return p.sim.spec().fps; }, "frames per second")
      .def_property_readonly("cameras", &PySimulator::names, "camera names, in the order of Frame.images")
      .def_property_readonly("stereo_pair", [](const PySimulator& p) {
        return py::make_tuple(p.sim.spec().stereo_pair[0], p.sim.spec().stereo_pair[1]);
      }, "indices of the primary stereo pair's cameras")
      .def_property_readonly("warnings", [](const PySimulator& p) { return p.sim.spec().warnings; },
                             "e.g. a photo texture that was missing and replaced by its fallback")
      .def("render", [](PySimulator& p, long frame) {
        PyFrame f{{}, p.names()};
        {
          py::gil_scoped_release nogil;
          const std::lock_guard<std::mutex> g(p.lock);
          f.frame = p.sim.render(frame);
        }
        return f;
      }, py::arg("frame"), "Renders frame `frame` (0 .. frames-1) of the open-loop trajectory (the GIL is released).")
      .def("step", [](PySimulator& p, const py::dict& command, bool velocity) {
        const JointAngles q = joints_of(command, "Simulator.step");
        const JointCommand c = velocity ? JointCommand::velocity(q) : JointCommand::position(q);
        PyFrame f{{}, p.names()};
        {
          py::gil_scoped_release nogil;
          const std::lock_guard<std::mutex> g(p.lock);
          f.frame = p.sim.step(c);
        }
        return f;
      }, py::arg("command"), py::kw_only(), py::arg("velocity") = false,
         "The driven head: applies the joint command (a dict of pan, tilt, vergence_left, vergence_right in rad, or "
         "rad/s with velocity=True; joints not given are commanded to 0) through the scene's actuator model, "
         "advances one frame and renders it. Frame.encoders has the encoder readings.")
      .def("stereo_calibration", [](const PySimulator& p, std::optional<py::dict> joints) {
        const JointAngles q = joints ? joints_of(*joints, "Simulator.stereo_calibration") : JointAngles{};
        return stereo_calibration(p.sim.spec(), p.sim.spec().stereo_pair[0], p.sim.spec().stereo_pair[1], q);
      }, py::arg("joints") = py::none(),
         "The primary pair's stereo.StereoCalibration at the given joint angles (default: all 0).");
}

}  // namespace horopter::python
