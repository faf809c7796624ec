// horopter.slam: the stereo EKF SLAM stepping frame by frame on NumPy images,
// its state and covariance as arrays, its options as the JSON file's dict,
// trajectory evaluation.
#include <pybind11/stl.h>

#include <memory>

#include "cga_bind.hpp"
#include "eigen_arrays.hpp"
#include "horopter/slam.hpp"
#include "images.hpp"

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
          return std::make_unique<StereoSlam>(cal, options_of(options), head_state_at(world_T_head));
        }),
        py::arg("calibration"), py::arg("options") = py::none(), py::kw_only(),
        py::arg("world_T_head") = cga::Motord{},
        "calibration: a stereo.StereoCalibration with its image size; options: a dict in the options file's "
        "layout (any subset; slam.default_options() has every key), a JSON string, or None for the defaults; "
        "world_T_head: the start pose (at rest).")
      .def("process",
           [](StereoSlam& self, const py::object& left, const py::object& right, double dt,
              std::optional<cga::Motord> head_T_left, std::optional<cga::Motord> head_T_right) {
             const auto [l, keep_l] = image_of(left, "StereoSlam.process", "left", true);
             const auto [r, keep_r] = image_of(right, "StereoSlam.process", "right", true);
             FrontEndReport rep;
             {
               py::gil_scoped_release nogil;
               rep = self.process(l, r, dt, head_T_left, head_T_right);
             }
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
      }, "the filter and front-end options in use (the initial uncertainty is not kept: the defaults are shown)");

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
