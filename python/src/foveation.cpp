// horopter.foveation: the wide/narrow geometry (Ude & Asfour Eqs. 1-8: where
// the narrow camera's axis point appears in the wide view), the object
// ellipse and its normalised window, the colour tracker, the angular error.
#include <pybind11/stl.h>

#include <opencv2/imgproc.hpp>

#include <string>

#include "cga_bind.hpp"
#include "eigen_arrays.hpp"
#include "images.hpp"
#include "horopter/foveation/ellipse.hpp"
#include "horopter/foveation/gaze.hpp"
#include "horopter/foveation/tracker.hpp"
#include "horopter/foveation/wide_narrow.hpp"
#include "horopter/foveation/window.hpp"

namespace horopter::python {

namespace {

using namespace horopter::foveation;  // NOLINT(google-build-using-namespace)
using Xf = WideFromNarrow<double>;

WindowOptions window_options(int width, int height, bool mask_outside) {
  WindowOptions o;
  o.width = width;
  o.height = height;
  o.mask_outside = mask_outside;
  return o;
}

py::dict track_dict(const TrackResult& r) {
  py::dict d;
  d["found"] = r.found;
  d["reacquired"] = r.reacquired;
  d["ellipse"] = r.found ? py::cast(r.ellipse) : py::none();
  d["mass_px"] = r.mass_px;
  return d;
}

}  // namespace

void bind_foveation(py::module_& m) {
  py::class_<Xf>(m, "WideFromNarrow",
                 "Eq. 2 between one eye's narrow and wide cameras: M_w = R (M_n - t), R the narrow -> wide rotation, "
                 "t the wide optical centre in narrow coordinates.")
      .def(py::init([](py::handle R, py::handle t) {
             return Xf::from_rt(eigen_of<3, 3>(R, "WideFromNarrow", "R"), eigen_of<3, 1>(t, "WideFromNarrow", "t"));
           }),
           py::arg("R"), py::arg("t"), "From R (3, 3), checked to be a rotation, and t (3,).")
      .def_static("from_motor", &Xf::from_motor, py::arg("wide_T_narrow"),
                  "From the motor wide_T_narrow (narrow coordinates -> wide coordinates).")
      .def_property_readonly("R", [](const Xf& x) { return eigen_array(x.R); }, "(3, 3) narrow -> wide rotation")
      .def_property_readonly("t", [](const Xf& x) { return vector_array(x.t); }, "(3,) the wide optical centre in narrow coordinates")
      .def("wide_T_narrow", &Xf::wide_T_narrow, "The same map as a cga.Motor (narrow coordinates -> wide coordinates).")
      .def(
          "wide_from_narrow",
          [](const Xf& x, py::handle M) {
            return eigen_array(x.wide_from_narrow(eigen_of<3, 1>(M, "WideFromNarrow.wide_from_narrow", "M_n")))
                .attr("reshape")(3);
          },
          py::arg("M_n"), "Eq. 2: M_w = R (M_n - t) of a narrow-camera point (3,).")
      .def(
          "narrow_from_wide",
          [](const Xf& x, py::handle M) {
            return eigen_array(x.narrow_from_wide(eigen_of<3, 1>(M, "WideFromNarrow.narrow_from_wide", "M_w")))
                .attr("reshape")(3);
          },
          py::arg("M_w"), "The inverse: M_n = R^T M_w + t.")
      .def(
          "narrow_depth",
          [](const Xf& x, py::handle M) { return x.narrow_depth(eigen_of<3, 1>(M, "WideFromNarrow.narrow_depth", "M_w")); },
          py::arg("M_w"), "The narrow-camera depth of a point given in wide coordinates.");

  m.def(
      "ideal_wide_position",
      [](const camera::PinholeCamerad& wide, const Xf& xf, double Z) {
        return vector_array(ideal_wide_position(wide.intrinsics(), xf, Z));
      },
      py::arg("wide"), py::arg("xf"), py::arg("Z"),
      "Eqs. 7-8 (with the principal point and skew): the undistorted wide-view pixel (2,) of the point at narrow "
      "depth Z on the narrow optical axis. InvalidArgument for Z not finite and > 0 or a point the wide camera "
      "cannot see.");
  m.def(
      "wide_position",
      [](const camera::PinholeCamerad& wide, const Xf& xf, double Z) { return vector_array(wide_position(wide, xf, Z)); },
      py::arg("wide"), py::arg("xf"), py::arg("Z"),
      "The same pixel with the wide camera's distortion: where to put the object in the wide view so that the "
      "narrow view centres it.");
  m.def(
      "angular_error",
      [](const camera::PinholeCamerad& wide, py::handle object_px, py::handle target_px) {
        const AngularError e = angular_error(wide, eigen_of<2, 1>(object_px, "angular_error", "object_px"),
                                             eigen_of<2, 1>(target_px, "angular_error", "target_px"));
        return py::make_tuple(e.yaw, e.pitch);
      },
      py::arg("wide"), py::arg("object_px"), py::arg("target_px"),
      "(yaw, pitch) in radians between the rays of the object's and the target's wide-view pixels.");

  py::class_<Ellipse>(m, "Ellipse", "An object ellipse in pixels: centre, semi-axes a (along angle) and b, angle.")
      .def(py::init([](py::handle centre, double a, double b, double angle) {
             Ellipse e;
             e.centre = eigen_of<2, 1>(centre, "Ellipse", "centre");
             e.a = a;
             e.b = b;
             e.angle = angle;
             e.validate("Ellipse");
             return e;
           }),
           py::arg("centre"), py::arg("a"), py::arg("b"), py::arg("angle") = 0.0,
           "InvalidArgument for a degenerate ellipse (a semi-axis below half a pixel, a non-finite number).")
      .def_property_readonly("centre", [](const Ellipse& e) { return vector_array(e.centre); }, "(2,) pixels")
      .def_readonly("a", &Ellipse::a, "semi-axis along angle (pixels; the major one from the tracker)")
      .def_readonly("b", &Ellipse::b, "semi-axis across it (pixels)")
      .def_readonly("angle", &Ellipse::angle, "direction of axis a (radians, from image u towards v)")
      .def("point", [](const Ellipse& e, double s) { return vector_array(e.point(s)); }, py::arg("s"),
           "The boundary point at parameter s.")
      .def_static(
          "from_mask",
          [](py::handle mask) {
            auto [img, keep] = image_of(mask, "Ellipse.from_mask", "mask");
            return Ellipse::from_moments(cv::moments(img, true));
          },
          py::arg("mask"),
          "The ellipse of a region's moments (non-zero pixels): exact for a filled ellipse; InvalidArgument for an "
          "empty mask.")
      .def("__repr__", [](const Ellipse& e) {
        auto num = [](double v) { return py::repr(py::float_(v)).cast<std::string>(); };
        return "Ellipse((" + num(e.centre.x()) + ", " + num(e.centre.y()) + "), " + num(e.a) + ", " + num(e.b) +
               ", " + num(e.angle) + ")";
      });

  m.def(
      "warp_window",
      [](py::handle image, const Ellipse& e, int width, int height, bool mask_outside) {
        auto [img, keep] = image_of(image, "warp_window", "image", true);
        const ObjectWindow w = without_gil([&] { return warp_window(img, e, window_options(width, height, mask_outside)); });
        py::dict d;
        d["image"] = to_numpy(w.image);
        d["mask"] = to_numpy(w.mask);
        Array a = new_rows(2, 3);
        for (int i = 0; i < 6; ++i) a.mutable_data()[i] = w.window_from_image(i / 3, i % 3);
        d["window_from_image"] = a;
        return d;
      },
      py::arg("image"), py::arg("ellipse"), py::arg("width") = 160, py::arg("height") = 120,
      py::arg("mask_outside") = true,
      "The object's normalised window (Sec. 3): the ellipse warped to width x height, its major axis horizontal; "
      "{'image', 'mask' (255 inside the inscribed ellipse), 'window_from_image' (2, 3)}.");

  py::class_<ColourTracker>(m, "ColourTracker",
                            "Hue-saturation histogram back-projection with CamShift-like ellipse iterations; "
                            "a whole-image search when the object is lost (docs/foveation.md).")
      .def(py::init([](py::handle bgr, const Ellipse& initial) {
             auto [img, keep] = image_of(bgr, "ColourTracker", "bgr", true);
             return ColourTracker(img, initial);
           }),
           py::arg("bgr"), py::arg("initial"), "The colour model from the ellipse of a (H, W, 3) uint8 BGR image.")
      .def(
          "track",
          [](ColourTracker& t, py::handle bgr) {
            auto [img, keep] = image_of(bgr, "ColourTracker.track", "bgr", true);
            const TrackResult r = without_gil([&] { return t.track(img); });
            return track_dict(r);
          },
          py::arg("bgr"), "{'found', 'reacquired', 'ellipse' (or None), 'mass_px'} for the next frame.")
      .def_property_readonly("lost", &ColourTracker::lost, "True while the object is lost")
      .def_property_readonly("frames_lost", &ColourTracker::frames_lost, "consecutive frames without the object")
      .def_property_readonly("last", &ColourTracker::last, "the last ellipse found");
}

}  // namespace horopter::python
