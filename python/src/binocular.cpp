// horopter.binocular: the stereo rig, binocular (σ, τ, κ) coordinates and the
// 3D log-polar image (Sec. 3.2), horopter spheres.
#include <Eigen/Core>

#include "cga_bind.hpp"
#include "horopter/binocular.hpp"

namespace horopter::python {

namespace {

using namespace horopter::binocular;  // NOLINT(google-build-using-namespace)

Binoculard binocular_of(py::handle obj, const char* func) {
  const Vec3d v = vec3(obj, func, "b");
  return {v.x, v.y, v.z};
}
Array to_array(const Binoculard& b) { return python::to_array(Vec3d{b.sigma, b.tau, b.kappa}); }
using python::to_array;

}  // namespace

void bind_binocular(py::module_ m) {
  py::class_<StereoRig> rig(m, "StereoRig",
                            "Two cameras in a base frame and the head frame H between them (docs/frames.md): "
                            "egocentre at the origin of H, x along the baseline LC -> RC, z forward. Poses are "
                            "horopter.cga.Motor (a_T_b maps b coordinates to a).");
  rig.def_static("from_angles", &StereoRig::from_angles, py::arg("baseline"), py::arg("vergence"),
                 py::arg("version") = 0.0, py::arg("tilt") = 0.0,
                 "From baseline B > 0 and eye angles (radians): left eye turned by version + vergence/2, right by "
                 "version − vergence/2 about the head's y axis, the head tilted by tilt about the baseline.")
      .def_static("from_poses", &StereoRig::from_poses, py::arg("base_T_left"), py::arg("base_T_right"),
                  "From the two camera poses (Motors) in a common base frame.")
      .def_static(
          "from_calibration",
          [](py::handle R, py::handle T) {
            const Array r = exact(R, "StereoRig.from_calibration", "R", 3, 3);
            const Vec3d t = vec3(T, "StereoRig.from_calibration", "T");
            Eigen::Matrix3d er;
            for (int i = 0; i < 9; ++i) er(i / 3, i % 3) = r.data()[i];
            return StereoRig::from_calibration(er, Eigen::Vector3d(t.x, t.y, t.z));
          },
          py::arg("R"), py::arg("T"), "From cv::stereoCalibrate's R (3, 3), T (3,) (X_r = R X_l + T); base = left camera.")
      .def_static("from_extrinsics_file", &rig_from_extrinsics_file, py::arg("path"),
                  "R and T from an OpenCV YAML/XML calibration file; IoError when missing or malformed.")
      .def("base_T_head", &StereoRig::base_T_head, "The head frame H in the base frame (Motor).")
      .def("head_T_base", &StereoRig::head_T_base, "The inverse of base_T_head.")
      .def("head_T_left", &StereoRig::head_T_left, "The left camera in the head frame.")
      .def("head_T_right", &StereoRig::head_T_right, "The right camera in the head frame.")
      .def("base_T_left", &StereoRig::base_T_left, "The left camera in the base frame, as given.")
      .def("base_T_right", &StereoRig::base_T_right, "The right camera in the base frame, as given.")
      .def(
          "head_from_base", [](const StereoRig& r, py::handle p) { return to_array(r.head_from_base(vec3(p, "StereoRig.head_from_base", "p"))); },
          py::arg("p"), "A base-frame point in head coordinates.")
      .def(
          "base_from_head", [](const StereoRig& r, py::handle p) { return to_array(r.base_from_head(vec3(p, "StereoRig.base_from_head", "p"))); },
          py::arg("p"), "A head-frame point in base coordinates.")
      .def("left_centre", [](const StereoRig& r) { return to_array(r.left_centre()); }, "LC (base frame).")
      .def("right_centre", [](const StereoRig& r) { return to_array(r.right_centre()); }, "RC (base frame).")
      .def("egocentre", [](const StereoRig& r) { return to_array(r.egocentre()); }, "The midpoint of LC and RC.")
      .def("forward", [](const StereoRig& r) { return to_array(r.forward()); }, "The head's z axis (base frame).")
      .def("left_axis", [](const StereoRig& r) { return to_array(r.left_axis()); }, "The left optical axis (unit, base frame).")
      .def("right_axis", [](const StereoRig& r) { return to_array(r.right_axis()); }, "The right optical axis (unit, base frame).")
      .def_property_readonly("baseline", &StereoRig::baseline, "B = |RC − LC|.")
      .def_property_readonly("half_baseline", &StereoRig::half_baseline, "a = ρ0 = B/2.")
      .def_property_readonly("vergence", &StereoRig::vergence, "ψ_l − ψ_r (radians).")
      .def_property_readonly("version", &StereoRig::version, "(ψ_l + ψ_r)/2 (radians).")
      .def(
          "fixation_point",
          [](const StereoRig& r) -> py::object {
            const auto f = r.fixation_point();
            if (!f) return py::none();
            return to_array(*f);
          },
          "The fixation point (base frame), None when the optical axes do not converge in front.");

  py::class_<BinocularFrame> bf(m, "BinocularFrame",
                                "Binocular (σ, τ, κ) coordinates of base-frame points of one rig (the 3D log-polar "
                                "model), with checks: σ = angle LC–P–RC, τ = ln(|P − RC|/|P − LC|), κ azimuth about "
                                "the baseline.");
  bf.def(py::init<const StereoRig&>(), py::arg("rig"))
      .def_property_readonly("half_baseline", &BinocularFrame::half_baseline, "a = B/2.")
      .def(
          "to_binocular",
          [](const BinocularFrame& f, py::handle p, bool jacobian) -> py::object {
            Mat3<double> J;
            const Binoculard b = f.to_binocular(vec3(p, "BinocularFrame.to_binocular", "p"), jacobian ? &J : nullptr);
            if (!jacobian) return to_array(b);
            return py::make_tuple(to_array(b), to_array(J));
          },
          py::arg("p"), py::arg("jacobian") = false,
          "(σ, τ, κ) of a base-frame point in front of the rig (InvalidArgument otherwise); with jacobian=True also "
          "∂(σ, τ, κ)/∂p (3, 3).")
      .def(
          "from_binocular",
          [](const BinocularFrame& f, py::handle b, bool jacobian) -> py::object {
            Mat3<double> J;
            const Vec3d p = f.from_binocular(binocular_of(b, "BinocularFrame.from_binocular"), jacobian ? &J : nullptr);
            if (!jacobian) return to_array(p);
            return py::make_tuple(to_array(p), to_array(J));
          },
          py::arg("b"), py::arg("jacobian") = false,
          "The base-frame point of (σ, τ, κ) (σ in (0, π)); with jacobian=True also ∂p/∂(σ, τ, κ).")
      .def(
          "to_binocular_points",
          [](const BinocularFrame& f, py::handle pts) {
            const Array a = rows(pts, "BinocularFrame.to_binocular_points", "points", 3);
            const auto n = static_cast<std::size_t>(a.shape(0));
            Array out = new_rows(a.shape(0), 3);
            py::array_t<std::uint8_t> status(a.shape(0));
            {
              py::gil_scoped_release nogil;
              const std::span<const Vec3d> in(reinterpret_cast<const Vec3d*>(a.data()), n);
              const std::span<Binoculard> o(reinterpret_cast<Binoculard*>(out.mutable_data()), n);
              const std::span<PointStatus> st(reinterpret_cast<PointStatus*>(status.mutable_data()), n);
              f.to_binocular(in, o, st);
            }
            return py::make_tuple(out, status);
          },
          py::arg("points"),
          "Batch form: (σ, τ, κ) rows (N, 3) of base-frame points (N, 3) and a status (N,) uint8 (0 ok, 1 not "
          "finite, 2 on the baseline axis, 3 behind the rig); rows that are not ok are NaN.");
  static_assert(sizeof(Vec3d) == 3 * sizeof(double) && sizeof(Binoculard) == 3 * sizeof(double));
  static_assert(sizeof(PointStatus) == 1);

  m.def(
      "binocular_from_head",
      [](py::handle p, double a) { return to_array(binocular_from_head(vec3(p, "binocular_from_head", "p"), a)); },
      py::arg("p"), py::arg("a"), "(σ, τ, κ) of a head-frame point, half baseline a (no checks).");
  m.def(
      "head_from_binocular",
      [](py::handle b, double a) { return to_array(head_from_binocular(binocular_of(b, "head_from_binocular"), a)); },
      py::arg("b"), py::arg("a"), "The head-frame point of (σ, τ, κ), half baseline a (no checks).");
  m.def(
      "log_polar_image_head",
      [](py::handle b, double a, double k) {
        return to_array(log_polar_image_head(binocular_of(b, "log_polar_image_head"), a, k));
      },
      py::arg("b"), py::arg("a"), py::arg("k"),
      "The head-frame image of (σ, τ, κ) under the inversion about LC of radius k: spherical log-polar coordinates "
      "(ln|P′ − RC′|, σ, κ) around RC′.");
  m.def("inversion_sphere", &inversion_sphere, py::arg("rig"), py::arg("k"),
        "The sphere about LC of radius k whose inversion (horopter.cga.invert) gives the 3D log-polar image.");
  m.def(
      "inverted_right_centre", [](const StereoRig& r, double k) { return to_array(inverted_right_centre(r, k)); },
      py::arg("rig"), py::arg("k"), "RC′, the image of RC under that inversion (base frame).");
  m.def("sigma_on_median_line", &sigma_on_median_line<double>, py::arg("depth"), py::arg("a"), "σ = 2 atan(a/z) on the median line.");
  m.def("depth_on_median_line", &depth_on_median_line<double>, py::arg("sigma"), py::arg("a"), "z = a cot(σ/2) on the median line.");

  py::class_<HoropterPencil>(m, "HoropterPencil",
                             "The pencil of horopter spheres s(d) = s0 + d e3 of a rig (spheres through LC and RC).")
      .def(py::init<const StereoRig&>(), py::arg("rig"))
      .def("unit_sphere", &HoropterPencil::unit_sphere, "s0: centre the egocentre, radius B/2.")
      .def("e3_plane", &HoropterPencil::e3_plane, "π0: the plane through the baseline orthogonal to the forward axis.")
      .def("sphere", &HoropterPencil::sphere, py::arg("d"), "s(d): centre egocentre + d·forward, radius √(ρ0² + d²).")
      .def("radius", &HoropterPencil::radius, py::arg("d"), "√(ρ0² + d²).")
      .def(
          "parameter_through",
          [](const HoropterPencil& h, py::handle p) { return h.parameter_through(vec3(p, "HoropterPencil.parameter_through", "p")); },
          py::arg("p"), "d of the pencil sphere through p (base frame), None on the plane π0.")
      .def("azimuth_plane", &HoropterPencil::azimuth_plane, py::arg("kappa"), "π_κ: the plane through the baseline at azimuth κ.")
      .def("horopter_circle", &HoropterPencil::horopter_circle, py::arg("kappa"), py::arg("d"), "The horopter circle π_κ ∧ s(d).")
      .def("vieth_mueller_circle", &HoropterPencil::vieth_mueller_circle,
           "The circle through LC, RC and the fixation point, None without one.");
}

}  // namespace horopter::python
