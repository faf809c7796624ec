// horopter.slam: the stereo EKF SLAM stepping frame by frame on NumPy images
// (with the landmark stage when the recognition module is built), its state
// and covariance as arrays, its options as the JSON file's dict, map files,
// TUM trajectories, sequence folders, trajectory evaluation.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <memory>

#include "cga_bind.hpp"
#include "eigen_arrays.hpp"
#include "horopter/slam.hpp"
#include "images.hpp"
#if HOROPTER_PYTHON_RECOGNITION
#include "horopter/recognition/landmark_sensor.hpp"
#endif

namespace horopter::python {

namespace {

using namespace horopter::slam;  // NOLINT(google-build-using-namespace)

py::module_ json() { return py::module_::import("json"); }

/// A dict (the options file's layout, any subset of keys) as SlamOptions,
/// through the C++ reader: unknown keys and bad values are refused with the key named.
SlamOptions options_of(const py::object& o) {
  if (o.is_none()) return {};
  if (py::isinstance<py::str>(o)) return slam_options_from_json(o.cast<std::string>());
  if (!py::isinstance<py::dict>(o))
    throw InvalidArgument("StereoSlam: options must be a dict (the options file's layout), a JSON string or None", {},
                          std::string(py::str(o.get_type())));
  return slam_options_from_json(json().attr("dumps")(o).cast<std::string>());
}

py::object options_dict(const SlamOptions& o) { return json().attr("loads")(to_json(o)); }

py::dict report_dict(const FrontEndReport& r) {
  py::dict d;
  d["predicted_in_view"] = r.update.predicted_in_view;
  d["observed"] = r.update.observed;
  d["accepted"] = r.update.accepted;
  d["rejected"] = r.update.rejected;
  d["deleted"] = r.update.deleted;
  d["rows"] = r.update.rows;
  d["nis"] = r.update.nis;
  d["too_few_features"] = r.update.too_few_features;
  d["searched"] = r.searched;
  d["not_searched"] = r.not_searched;
  d["deferred"] = r.deferred;
  d["found"] = r.found;
  d["initialised"] = r.initialised;
  d["evicted"] = r.evicted;
  d["total_ms"] = r.total_us / 1000.0;
  const LandmarkStageReport& l = r.landmarks;
  py::dict ld;
  ld["ran"] = l.ran;
  ld["detections"] = l.detections;
  ld["pairs"] = l.pairs;
  ld["failed"] = l.failed;
  ld["observations"] = l.observations.size();
  ld["invalid"] = l.invalid;
  ld["updated"] = l.updated;
  ld["lost"] = l.lost;
  ld["tentative"] = l.tentative;
  ld["relocalised"] = l.relocalised;
  ld["regained"] = l.regained;
  ld["removed_features"] = l.removed_features;
  ld["ms"] = l.us / 1000.0;
  d["landmarks"] = ld;
  return d;
}

/// A StereoSlam from the options: with the landmark stage (a cascade sensor)
/// when front_end.landmarks.cascade is set and the recognition module is
/// built; without it, such options are refused by StereoSlam itself.
std::unique_ptr<StereoSlam> make_slam(const stereo::StereoCalibration& cal, const SlamOptions& o,
                                      const HeadState& initial) {
#if HOROPTER_PYTHON_RECOGNITION
  return recognition::make_stereo_slam(cal, o, initial);
#else
  if (!o.front_end.landmarks.cascade.empty())
    throw InvalidArgument("StereoSlam: front_end.landmarks.cascade needs the recognition module (not built)", {},
                          o.front_end.landmarks.cascade);
  return std::make_unique<StereoSlam>(cal, o, initial);
#endif
}

py::list poses_list(const std::vector<TimedPose>& p) {
  py::list l;
  for (const TimedPose& x : p) l.append(py::make_tuple(x.time, x.world_T_head));
  return l;
}

py::dict frame_dict(const StereoFrame& f) {
  py::dict d;
  d["index"] = f.index;
  d["time"] = f.time;
  d["left"] = to_numpy(f.left);
  d["right"] = to_numpy(f.right);
  d["head_T_left"] = f.head_T_left ? py::cast(*f.head_T_left) : py::none();
  d["head_T_right"] = f.head_T_right ? py::cast(*f.head_T_right) : py::none();
  d["left_ids"] = f.left_ids.empty() ? py::object(py::none()) : py::object(to_numpy(f.left_ids));
  d["right_ids"] = f.right_ids.empty() ? py::object(py::none()) : py::object(to_numpy(f.right_ids));
  return d;
}

std::vector<TimedPose> poses_of(const std::vector<std::pair<double, cga::Motord>>& p) {
  std::vector<TimedPose> r;
  r.reserve(p.size());
  for (const auto& [t, m] : p) r.push_back({t, m});
  return r;
}

}  // namespace

void bind_slam(py::module_ m) {
  m.def("default_options", [] { return options_dict(SlamOptions{}); },
        "The default options as a dict in the options file's layout (filter, front_end, initial).");

  py::class_<StereoSlam> s(m, "StereoSlam",
                           "The stereo EKF SLAM (docs/slam.md): one process() call per stereo frame.");
  s.def(py::init([](const stereo::StereoCalibration& cal, const py::object& options, const cga::Motord& world_T_head) {
          return make_slam(cal, options_of(options), head_state_at(world_T_head));
        }),
        py::arg("calibration"), py::arg("options") = py::none(), py::kw_only(),
        py::arg("world_T_head") = cga::Motord{},
        "calibration: a stereo.StereoCalibration with its image size; options: a dict in the options file's "
        "layout (any subset; slam.default_options() has every key), a JSON string, or None for the defaults; "
        "world_T_head: the start pose (at rest). With front_end.landmarks.cascade set (a cascade file or stock "
        "name), the front end has the Viola-Jones landmark stage (needs the recognition module).")
      .def("process",
           [](StereoSlam& self, const py::object& left, const py::object& right, double dt,
              std::optional<cga::Motord> head_T_left, std::optional<cga::Motord> head_T_right) {
             const auto [l, keep_l] = image_of(left, "StereoSlam.process", "left", true);
             const auto [r, keep_r] = image_of(right, "StereoSlam.process", "right", true);
             const FrontEndReport rep = without_gil([&] { return self.process(l, r, dt, head_T_left, head_T_right); });
             return report_dict(rep);
           },
           py::arg("left"), py::arg("right"), py::arg("dt"), py::kw_only(), py::arg("head_T_left") = py::none(),
           py::arg("head_T_right") = py::none(),
           "One stereo frame dt seconds after the previous one: 8-bit grey (H, W) or BGR (H, W, 3) images of the "
           "calibration's size; head_T_left/right: the frame's camera poses (verging eyes; both or neither). "
           "Returns the frame's counts as a dict. The GIL is released while it runs; bad input raises "
           "InvalidArgument and leaves the filter unchanged.")
      .def_property_readonly("world_T_head", [](const StereoSlam& self) { return self.filter().world_T_head(); },
                             "estimated head pose (cga.Motor)")
      .def_property_readonly("pose_covariance", [](const StereoSlam& self) { return eigen_array(self.filter().pose_covariance()); },
                             "6x6 covariance of (head-frame rotation error, world translation error)")
      .def_property_readonly("head_parameters", [](const StereoSlam& self) {
        const auto& h = self.filter().head_parameters();
        Array r(static_cast<py::ssize_t>(h.size()));
        for (Eigen::Index i = 0; i < h.size(); ++i) r.mutable_data()[i] = h[i];
        return r;
      }, "the head part of the state vector (13 numbers for the quaternion variants: t, q, v, w)")
      .def_property_readonly("covariance", [](const StereoSlam& self) { return eigen_array(self.filter().covariance()); },
                             "the full symmetric covariance (n x n copy)")
      .def_property_readonly("feature_ids", [](const StereoSlam& self) {
        std::vector<int> ids;
        for (const Feature& f : self.filter().features()) ids.push_back(f.id);
        return ids;
      }, "ids of the map's features")
      .def_property_readonly("feature_positions", [](const StereoSlam& self) {
        const auto& fs = self.filter().features();
        Array r = new_rows(static_cast<py::ssize_t>(fs.size()), 3);
        for (std::size_t i = 0; i < fs.size(); ++i) {
          const slam::Vec3 x = self.filter().feature_position(fs[i].id);
          for (int k = 0; k < 3; ++k) r.mutable_data()[3 * i + static_cast<std::size_t>(k)] = x[k];
        }
        return r;
      }, "(N, 3) world positions of the map's features, in feature_ids order")
      .def_property_readonly("frames_processed", &StereoSlam::frames_processed, "frames given to process() so far")
      .def_property_readonly("variant", [](const StereoSlam& self) { return std::string(to_string(self.filter().variant())); },
                             "the filter variant: error_state, quaternion or motor")
      .def_property_readonly("options", [](const StereoSlam& self) {
        SlamOptions o;
        o.filter = self.filter().options();
        o.front_end = self.options();
        return options_dict(o);
      }, "the filter and front-end options in use (the initial uncertainty is not kept: the defaults are shown)")
      .def_property_readonly("has_landmark_stage", &StereoSlam::has_landmark_stage, "True when the front end runs the Viola-Jones landmark stage")
      .def_property_readonly("lost", &StereoSlam::lost, "the head counts as lost (waiting for a landmark fix)")
      .def_property_readonly("landmarks", [](const StereoSlam& self) {
        py::list l;
        for (const MapLandmark& m : self.filter().landmarks()) {
          py::dict d;
          d["id"] = m.id;
          d["label"] = m.label;
          d["centre"] = vector_array(m.centre);
          d["normal"] = vector_array(m.normal());
          d["times_matched"] = m.times_matched;
          d["last_matched"] = m.last_matched;
          l.append(d);
        }
        return l;
      }, "the map's landmarks: dicts of id, label, centre (3,), normal (3,), times_matched, last_matched")
      .def("save_map", [](const StereoSlam& self, const std::string& path) { save_map(path, self.filter()); },
           py::arg("path"), py::call_guard<py::gil_scoped_release>(),
           "Writes the binary map file (head, features with their patches, landmarks, full covariance): "
           "slam.load_map reads it. IoError when it cannot be written.")
      .def("write_map_ply", [](const StereoSlam& self, const std::string& path) { write_map_ply(path, self.filter()); },
           py::arg("path"), py::call_guard<py::gil_scoped_release>(), "ASCII PLY of the map's feature positions.");

  m.def(
      "load_map",
      [](const std::string& path) {
        const FilterSnapshot snap = without_gil([&] { return load_map(path); });
        py::dict d;
        d["variant"] = std::string(to_string(snap.variant));
        Array h(static_cast<py::ssize_t>(snap.head.size()));
        for (Eigen::Index i = 0; i < snap.head.size(); ++i) h.mutable_data()[i] = snap.head[i];
        d["head_parameters"] = h;
        std::vector<int> ids;
        Array y = new_rows(static_cast<py::ssize_t>(snap.features.size()), 6);
        for (std::size_t i = 0; i < snap.features.size(); ++i) {
          ids.push_back(snap.features[i].id);
          for (int k = 0; k < 6; ++k) y.mutable_data()[6 * i + static_cast<std::size_t>(k)] = snap.features[i].y[k];
        }
        d["feature_ids"] = ids;
        d["feature_parameters"] = y;
        py::list labels;
        for (const MapLandmark& l : snap.landmarks) labels.append(l.label);
        d["landmark_labels"] = labels;
        d["covariance"] = eigen_array(snap.covariance);
        d["frame"] = snap.frame;
        return d;
      },
      py::arg("path"),
      "Reads a map file written by StereoSlam.save_map: a dict of variant, head_parameters, feature_ids, "
      "feature_parameters (N, 6), landmark_labels, covariance, frame. IoError for a missing or malformed file, "
      "InvalidArgument for an inconsistent one.");
  m.def(
      "write_tum",
      [](const std::string& path, const std::vector<std::pair<double, cga::Motord>>& poses) {
        write_tum(path, poses_of(poses));
      },
      py::arg("path"), py::arg("poses"), "Writes (time, cga.Motor) pairs as a TUM trajectory (t x y z qx qy qz qw).");
  m.def(
      "read_tum", [](const std::filesystem::path& path) { return poses_list(read_tum(path)); }, py::arg("path"),
      "Reads a TUM trajectory: a list of (time, cga.Motor). IoError for a missing or malformed file.");

  py::class_<SequenceFolder>(m, "SequenceFolder",
                             "A stereo sequence folder (the sim's writer's layout, docs/slam.md): left/ right/ "
                             "images, calibration, optional ground truth, rig, joints and records.")
      .def(py::init<const std::filesystem::path&>(), py::arg("dir"),
           "Opens and checks the folder. IoError for missing parts, InvalidArgument for files that disagree.")
      .def("__len__", &SequenceFolder::size)
      .def_property_readonly("dir", &SequenceFolder::dir, "the folder")
      .def_property_readonly("calibration", &SequenceFolder::calibration, "its stereo.StereoCalibration (image size resolved)")
      .def_property_readonly("notes", &SequenceFolder::notes, "the calibration reader's notes (e.g. a file without its image size)")
      .def_property_readonly("has_rig", &SequenceFolder::has_rig, "True when the folder has the per-frame rig (head_T_left.txt, head_T_right.txt)")
      .def_property_readonly("has_ids", &SequenceFolder::has_ids, "True when the folder has object id images (ids_left/, ids_right/)")
      .def("time", &SequenceFolder::time, py::arg("i"), "Time of frame i (s).")
      .def(
          "frame",
          [](const SequenceFolder& s, long i) {
            const StereoFrame f = without_gil([&] { return s.frame(i); });
            return frame_dict(f);
          },
          py::arg("i"),
          "Frame i: {index, time, left, right ((H, W) uint8), head_T_left, head_T_right (cga.Motor or None), "
          "left_ids, right_ids}. InvalidArgument for i outside [0, len).")
      .def("__getitem__",
           [](const SequenceFolder& s, long i) {
             if (i < 0) i += s.size();
             if (i < 0 || i >= s.size()) throw py::index_error("SequenceFolder index out of range");
             const StereoFrame f = without_gil([&] { return s.frame(i); });
             return frame_dict(f);
           })
      .def_property_readonly("ground_truth", [](const SequenceFolder& s) { return poses_list(s.ground_truth()); },
                             "world_T_head per frame: a list of (time, cga.Motor); empty without groundtruth.txt")
      .def_property_readonly("joints", [](const SequenceFolder& s) {
        Array a = new_rows(static_cast<py::ssize_t>(s.joints().size()), 6);
        for (std::size_t i = 0; i < s.joints().size(); ++i) {
          const JointSample& j = s.joints()[i];
          const double row[6] = {static_cast<double>(j.frame), j.time, j.pan, j.tilt, j.vergence_left, j.vergence_right};
          for (int k = 0; k < 6; ++k) a.mutable_data()[6 * i + static_cast<std::size_t>(k)] = row[k];
        }
        return a;
      }, "(N, 6) float64: frame, t, pan, tilt, vergence_left, vergence_right (empty without joints.csv)");

  m.def("evaluate_trajectory",
        [](const std::vector<std::pair<double, cga::Motord>>& estimate,
           const std::vector<std::pair<double, cga::Motord>>& truth) {
          return json().attr("loads")(to_json(evaluate_trajectory(poses_of(estimate), poses_of(truth))));
        },
        py::arg("estimate"), py::arg("truth"),
        "ATE (no alignment, SE(3), Sim(3)), rotation RMSE, final error and relative errors of a trajectory "
        "against the truth: lists of (time, cga.Motor) pairs matched by time. Returns the dict slam_eval writes.");
}

}  // namespace horopter::python
