// horopter.camera: the one camera model (pinhole, skew, OpenCV distortion)
// with its projection and Jacobians, batch projection of (N, 3) points.
#include <pybind11/operators.h>
#include <pybind11/stl.h>

#include <string>

#include "cga_bind.hpp"
#include "eigen_arrays.hpp"
#include "horopter/camera/pinhole.hpp"

namespace horopter::python {

namespace {

using Camera = camera::PinholeCamerad;

std::string camera_repr(const Camera& c) {
  const auto& k = c.intrinsics();
  const auto d = c.distortion().array();
  auto num = [](double v) { return py::repr(py::float_(v)).cast<std::string>(); };
  std::string s = "PinholeCamera(" + std::to_string(c.width()) + ", " + std::to_string(c.height()) + ", fx=" +
                  num(k.fx) + ", fy=" + num(k.fy) + ", cx=" + num(k.cx) + ", cy=" + num(k.cy);
  if (k.skew != 0) s += ", skew=" + num(k.skew);
  if (c.has_distortion()) {
    s += ", distortion=(";
    for (std::size_t i = 0; i < d.size(); ++i) s += (i ? ", " : "") + num(d[i]);
    s += ")";
  }
  return s + ")";
}

}  // namespace

void bind_camera(py::module_& m) {
  py::class_<Camera>(m, "PinholeCamera",
                     "Pinhole camera with skew and OpenCV's distortion (k1, k2, p1, p2, k3), OpenCV's pixel "
                     "convention (docs/camera.md). InvalidArgument for a size < 1, non-finite or non-positive "
                     "focal lengths, or a distortion that is not a lens.")
      .def(py::init([](int width, int height, double fx, double fy, double cx, double cy, double skew,
                       const std::array<double, 5>& d) {
             return Camera(width, height, camera::Intrinsics<double>{fx, fy, cx, cy, skew},
                           camera::Distortion<double>{d[0], d[1], d[2], d[3], d[4]});
           }),
           py::arg("width"), py::arg("height"), py::kw_only(), py::arg("fx"), py::arg("fy"), py::arg("cx"),
           py::arg("cy"), py::arg("skew") = 0.0, py::arg("distortion") = std::array<double, 5>{})
      .def_property_readonly("width", &Camera::width, "image width (pixels)")
      .def_property_readonly("height", &Camera::height, "image height (pixels)")
      .def_property_readonly("fx", &Camera::fx, "focal length along u (pixels; alpha)")
      .def_property_readonly("fy", &Camera::fy, "focal length along v (pixels; beta)")
      .def_property_readonly("cx", &Camera::cx, "principal point u (pixels; x0)")
      .def_property_readonly("cy", &Camera::cy, "principal point v (pixels; y0)")
      .def_property_readonly("skew", &Camera::skew, "skew gamma: u = fx x_d + skew y_d + cx")
      .def_property_readonly("distortion", [](const Camera& c) { return to_array(c.distortion().array()); },
                             "(5,) float64: k1, k2, p1, p2, k3 (OpenCV's order).")
      .def_property_readonly("K", [](const Camera& c) { return eigen_array(c.K()); }, "(3, 3) float64.")
      .def(
          "project",
          [](const Camera& c, py::handle X, bool jacobian) -> py::object {
            const Eigen::Vector3d p = eigen_of<3, 1>(X, "PinholeCamera.project", "X");
            if (!(p.z() > 0))
              throw InvalidArgument("PinholeCamera.project: X must be in front of the camera (z > 0)", {},
                                    std::to_string(p.z()));
            Eigen::Matrix<double, 2, 3> J;
            const Eigen::Vector2d uv = c.project(p, jacobian ? &J : nullptr);
            if (!jacobian) return vector_array(uv);
            return py::make_tuple(vector_array(uv), eigen_array(J));
          },
          py::arg("X"), py::arg("jacobian") = false,
          "Pixel (2,) of a camera-frame point (3,) with the distortion; with jacobian=True also d(u,v)/dX (2, 3). "
          "InvalidArgument for z <= 0.")
      .def(
          "project_points",
          [](const Camera& c, py::handle X) {
            const Array a = rows(X, "PinholeCamera.project_points", "X", 3);
            const py::ssize_t n = a.shape(0);
            Array out = new_rows(n, 2);
            {
              py::gil_scoped_release nogil;
              const double* p = a.data();
              double* q = out.mutable_data();
              for (py::ssize_t i = 0; i < n; ++i) {
                const Eigen::Vector3d x(p[3 * i], p[3 * i + 1], p[3 * i + 2]);
                if (x.z() > 0) {
                  const Eigen::Vector2d uv = c.project(x);
                  q[2 * i] = uv.x();
                  q[2 * i + 1] = uv.y();
                } else {
                  q[2 * i] = q[2 * i + 1] = std::numeric_limits<double>::quiet_NaN();
                }
              }
            }
            return out;
          },
          py::arg("X"), "Pixels (N, 2) of camera-frame points (N, 3); NaN rows for points with z <= 0.")
      .def(
          "backproject",
          [](const Camera& c, py::handle uv, double depth) -> py::object {
            const auto p = c.backproject(eigen_of<2, 1>(uv, "PinholeCamera.backproject", "uv"), depth);
            if (!p) return py::none();
            return vector_array(*p);
          },
          py::arg("uv"), py::arg("depth"),
          "The camera-frame point (3,) at the given depth (z) on the pixel's ray; None when the pixel cannot be "
          "undistorted.")
      .def(
          "undistort_pixel",
          [](const Camera& c, py::handle uv) -> py::object {
            const auto p = c.undistort_pixel(eigen_of<2, 1>(uv, "PinholeCamera.undistort_pixel", "uv"));
            if (!p) return py::none();
            return vector_array(*p);
          },
          py::arg("uv"), "The ideal (undistorted) pixel (2,); None when the iteration does not converge.")
      .def("in_image", [](const Camera& c, py::handle uv, double border) {
             return c.in_image(eigen_of<2, 1>(uv, "PinholeCamera.in_image", "uv"), border);
           }, py::arg("uv"), py::arg("border") = 0.0, "border <= u <= width - 1 - border, likewise v.")
      .def(py::self == py::self)
      .def("__repr__", &camera_repr);
}

}  // namespace horopter::python
