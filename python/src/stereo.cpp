// horopter.stereo: calibration read/write, Canny / Shi–Tomasi points, ZNCC
// matching of two NumPy images, triangulation with covariance.
#include <pybind11/stl/filesystem.h>

#include <opencv2/core.hpp>

#include "cga_bind.hpp"
#include "eigen_arrays.hpp"
#include "images.hpp"
#include "horopter/stereo.hpp"

namespace horopter::python {

namespace {

using namespace horopter::stereo;  // NOLINT(google-build-using-namespace)

/// (N, 2) pixel positions as cv::Point2f.
std::vector<cv::Point2f> points_of(py::handle obj, const char* func, const char* arg) {
  const Array a = rows(obj, func, arg, 2);
  std::vector<cv::Point2f> p(static_cast<std::size_t>(a.shape(0)));
  for (std::size_t i = 0; i < p.size(); ++i)
    p[i] = {static_cast<float>(a.data()[2 * i]), static_cast<float>(a.data()[2 * i + 1])};
  return p;
}
Array points_array(const std::vector<cv::Point2f>& p) {
  Array r = new_rows(static_cast<py::ssize_t>(p.size()), 2);
  for (std::size_t i = 0; i < p.size(); ++i) {
    r.mutable_data()[2 * i] = p[i].x;
    r.mutable_data()[2 * i + 1] = p[i].y;
  }
  return r;
}

py::object mat_to_numpy(const cv::Mat& m) {
  if (m.empty()) return py::none();
  cv::Mat d;
  m.convertTo(d, CV_64F);
  Array r({static_cast<py::ssize_t>(d.rows), static_cast<py::ssize_t>(d.cols)});
  for (int i = 0; i < d.rows; ++i)
    for (int j = 0; j < d.cols; ++j) r.mutable_data()[i * d.cols + j] = d.at<double>(i, j);
  return r;
}
cv::Mat numpy_to_mat(py::handle obj, const char* name) {
  if (obj.is_none()) return {};
  Array a = Array::ensure(obj);
  if (!a || a.ndim() > 2 || a.ndim() == 0)
    throw InvalidArgument(std::string("StereoCalibration.") + name + ": must be a real matrix (rows, cols) or None");
  const int r = static_cast<int>(a.shape(0)), c = a.ndim() == 2 ? static_cast<int>(a.shape(1)) : 1;
  cv::Mat m(r, c, CV_64F);
  for (int i = 0; i < r * c; ++i) m.at<double>(i / c, i % c) = a.data()[i];
  return m;
}

cv::Rect roi_of(const std::optional<std::array<int, 4>>& roi, const cv::Mat& image) {
  if (!roi) return {0, 0, image.cols, image.rows};
  return {(*roi)[0], (*roi)[1], (*roi)[2], (*roi)[3]};
}

py::dict stats_dict(const MatchStats& s) {
  py::dict d;
  d["border"] = s.border;
  d["no_texture"] = s.no_texture;
  d["low_score"] = s.low_score;
  d["at_bound"] = s.at_bound;
  d["not_unique"] = s.not_unique;
  d["lr_failed"] = s.lr_failed;
  d["depth_edge"] = s.depth_edge;
  d["bad_epipolar"] = s.bad_epipolar;
  d["matched"] = s.matched;
  return d;
}

/// Matches as a dict of arrays: index (M,) int64, left (M, 2), right (M, 2), disparity (M,), score (M,).
py::dict matches_dict(const std::vector<Match>& ms) {
  const auto n = static_cast<py::ssize_t>(ms.size());
  py::array_t<std::int64_t> index(n);
  Array left = new_rows(n, 2), right = new_rows(n, 2), disp(n), score(n);
  for (py::ssize_t i = 0; i < n; ++i) {
    const Match& m = ms[static_cast<std::size_t>(i)];
    index.mutable_data()[i] = static_cast<std::int64_t>(m.index);
    left.mutable_data()[2 * i] = m.left.x;
    left.mutable_data()[2 * i + 1] = m.left.y;
    right.mutable_data()[2 * i] = m.right.x;
    right.mutable_data()[2 * i + 1] = m.right.y;
    disp.mutable_data()[i] = m.disparity;
    score.mutable_data()[i] = m.score;
  }
  py::dict d;
  d["index"] = index;
  d["left"] = left;
  d["right"] = right;
  d["disparity"] = disp;
  d["score"] = score;
  return d;
}

Array vec_array(const Eigen::Vector3d& v) { return to_array(Vec3d{v.x(), v.y(), v.z()}); }

}  // namespace

void bind_stereo(py::module_ m) {
  py::class_<StereoCalibration> cal(
      m, "StereoCalibration",
      "The cv::stereoCalibrate quantities (X_right = R X_left + T): M1 D1 M2 D2 R T E F and the optional "
      "rectification R1 R2 P1 P2 Q, as float64 arrays (None when absent), and image_size (width, height) or None.");
  cal.def(py::init<>(), "An empty calibration (set the fields, then validate()).");
#define HOROPTER_CAL_FIELD(f)                                                                                    \
  cal.def_property(                                                                                              \
      #f, [](const StereoCalibration& c) { return mat_to_numpy(c.f); },                                          \
      [](StereoCalibration& c, py::handle v) { c.f = numpy_to_mat(v, #f); },                                   \
      "A float64 matrix of the calibration, or None (set with any real 2-D array; validate() checks shapes).")
  HOROPTER_CAL_FIELD(M1);
  HOROPTER_CAL_FIELD(D1);
  HOROPTER_CAL_FIELD(M2);
  HOROPTER_CAL_FIELD(D2);
  HOROPTER_CAL_FIELD(R);
  HOROPTER_CAL_FIELD(T);
  HOROPTER_CAL_FIELD(E);
  HOROPTER_CAL_FIELD(F);
  HOROPTER_CAL_FIELD(R1);
  HOROPTER_CAL_FIELD(R2);
  HOROPTER_CAL_FIELD(P1);
  HOROPTER_CAL_FIELD(P2);
  HOROPTER_CAL_FIELD(Q);
#undef HOROPTER_CAL_FIELD
  cal.def_property(
         "image_size",
         [](const StereoCalibration& c) -> py::object {
           if (!c.image_size) return py::none();
           return py::make_tuple(c.image_size->width, c.image_size->height);
         },
         [](StereoCalibration& c, std::optional<std::pair<int, int>> s) {
           if (s) c.image_size = cv::Size(s->first, s->second);
           else c.image_size.reset();
         },
         "(width, height) or None.")
      .def("has_rectification", &StereoCalibration::has_rectification, "True when R1 R2 P1 P2 Q are all set.")
      .def("validate", [](const StereoCalibration& c) { horopter::stereo::validate(c); },
           "InvalidArgument naming the first matrix of a wrong shape or with a non-finite entry.");

  m.def(
      "read_calibration",
      [](const std::filesystem::path& file) {
        std::vector<std::string> notes;
        const StereoCalibration c = without_gil([&] { return read_calibration(file, &notes); });
        return py::make_tuple(c, notes);
      },
      py::arg("file"),
      "Reads an OpenCV FileStorage calibration (.yml/.yaml/.xml): (StereoCalibration, notes), notes saying e.g. that "
      "the image size was missing. IoError for a missing or malformed file.");
  m.def("write_calibration", &write_calibration, py::arg("file"), py::arg("calib"),
        py::call_guard<py::gil_scoped_release>(),
        "Writes the calibration (.xml or .yml/.yaml) through a temporary file and a rename. InvalidArgument for an "
        "invalid calibration, IoError when the file cannot be written.");

  py::class_<ZnccParams> zp(m, "ZnccParams",
                            "Parameters of the ZNCC matcher (docs/stereo.md); the defaults are paper(). Keyword "
                            "arguments set fields: ZnccParams(d_min=84, d_max=197).");
  zp.def(py::init([](py::kwargs kw) {
           ZnccParams p;
           for (auto [k, v] : kw) {
             const std::string key = py::str(k);
             bool found = false;
             visit_fields(p, [&](const char* name, auto& field) {
               if (key == name) {
                 field = py::cast<std::remove_reference_t<decltype(field)>>(v);
                 found = true;
               }
             });
             if (!found) throw InvalidArgument("ZnccParams: not a field", {}, key);
           }
           return p;
         }),
         "Keyword arguments: the fields to change from the defaults.")
      .def_static("paper", &ZnccParams::paper, "The paper's matcher (the defaults).")
      .def_static("epipolar", &ZnccParams::epipolar, "paper() for match_epipolar (parabola only).")
      .def_static("middlebury", &ZnccParams::middlebury, py::arg("d_min") = 0, py::arg("d_max") = 63, "The settings of the Middlebury comparison (docs/stereo.md).")
      .def_static("preset", &ZnccParams::preset, py::arg("name"), "paper, epipolar or middlebury; InvalidArgument otherwise.")
      .def("validate", [](const ZnccParams& p) { validate(p); }, "InvalidArgument naming the first field out of range or set while unused.")
      .def("__repr__", [](const ZnccParams& p) {
        std::string s = "ZnccParams(";
        bool first = true;
        visit_fields(p, [&](const char* name, const auto& field) {
          s += (first ? "" : ", ") + std::string(name) + "=";
          using F = std::remove_cvref_t<decltype(field)>;
          if constexpr (std::is_same_v<F, bool>) s += field ? "True" : "False";
          else if constexpr (std::is_floating_point_v<F>) s += float_repr(field);
          else s += std::to_string(field);
          first = false;
        });
        return s + ")";
      });
  {
    ZnccParams probe;
    visit_fields(probe, [&zp](const char* field_name, auto&) {
      const std::string name = field_name;
      zp.def_property(
          field_name,
          [name](const ZnccParams& p) {
            py::object r;
            visit_fields(p, [&](const char* n, const auto& f) {
              if (name == n) r = py::cast(f);
            });
            return r;
          },
          [name](ZnccParams& p, py::handle v) {
            visit_fields(p, [&](const char* n, auto& f) {
              if (name == n) f = py::cast<std::remove_reference_t<decltype(f)>>(v);
            });
          },
          "A field of ZnccParams (its meaning and range: docs/stereo.md, include/horopter/stereo/zncc.hpp).");
    });
  }

  m.def(
      "match_rectified",
      [](py::handle left, py::handle right, py::handle points, const ZnccParams& params) {
        const auto [l, la] = image_of(left, "match_rectified", "left");
        const auto [r, ra] = image_of(right, "match_rectified", "right");
        const auto pts = points_of(points, "match_rectified", "points");
        MatchStats stats;
        const std::vector<Match> ms = without_gil([&] { return match_rectified(l, r, pts, params, &stats); });
        return py::make_tuple(matches_dict(ms), stats_dict(stats));
      },
      py::arg("left"), py::arg("right"), py::arg("points"), py::arg("params") = ZnccParams{},
      "ZNCC matching of a rectified pair of grey images (H, W) at the left points (N, 2) (x, y): (matches, stats), "
      "matches a dict of arrays index (M,) int64, left (M, 2), right (M, 2), disparity (M,) = x_left − x_right, "
      "score (M,); stats the counts of MatchStats. The GIL is released while matching.");
  m.def(
      "match_epipolar",
      [](py::handle left, py::handle right, py::handle points, py::handle F, const ZnccParams& params) {
        const auto [l, la] = image_of(left, "match_epipolar", "left");
        const auto [r, ra] = image_of(right, "match_epipolar", "right");
        const auto pts = points_of(points, "match_epipolar", "points");
        const auto f = eigen_of<3, 3>(F, "match_epipolar", "F");
        cv::Matx33d fm;
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) fm(i, j) = f(i, j);
        MatchStats stats;
        std::vector<Match> ms;
        {
          py::gil_scoped_release nogil;
          const ZnccMatcher matcher(l, r, params);
          ms = matcher.match_epipolar(pts, fm, &stats);
        }
        return py::make_tuple(matches_dict(ms), stats_dict(stats));
      },
      py::arg("left"), py::arg("right"), py::arg("points"), py::arg("F"), py::arg("params") = ZnccParams::epipolar(),
      "ZNCC matching of an unrectified pair along the epipolar lines F (x, y, 1) (F maps left points to right "
      "lines); the result as match_rectified.");
  m.def(
      "canny_points",
      [](py::handle image, std::optional<std::array<int, 4>> roi, double low, double high) {
        const auto [im, keep] = image_of(image, "canny_points", "image");
        CannyParams p;
        p.low = low;
        p.high = high;
        const std::vector<cv::Point2f> pts = without_gil([&] { return canny_points(im, roi_of(roi, im), p); });
        return points_array(pts);
      },
      py::arg("image"), py::arg("roi") = py::none(), py::arg("low") = 50.0, py::arg("high") = 150.0,
      "Pixels on Canny edges of an 8-bit grey image inside roi (x, y, w, h; default the whole image): (N, 2).");
  m.def(
      "shi_tomasi_corners",
      [](py::handle image, std::optional<std::array<int, 4>> roi, int max_corners) {
        const auto [im, keep] = image_of(image, "shi_tomasi_corners", "image");
        CornerParams p;
        p.max_corners = max_corners;
        const std::vector<cv::Point2f> pts = without_gil([&] { return shi_tomasi_corners(im, roi_of(roi, im), p); });
        return points_array(pts);
      },
      py::arg("image"), py::arg("roi") = py::none(), py::arg("max_corners") = 500,
      "Shi–Tomasi corners (integer positions) inside roi: (N, 2).");

  m.def(
      "triangulate_dlt",
      [](py::handle P1, py::handle P2, py::handle x1, py::handle x2, double sigma_px) -> py::object {
        const auto p1 = eigen_of<3, 4>(P1, "triangulate_dlt", "P1"), p2 = eigen_of<3, 4>(P2, "triangulate_dlt", "P2");
        const auto a = eigen_of<2, 1>(x1, "triangulate_dlt", "x1"), b = eigen_of<2, 1>(x2, "triangulate_dlt", "x2");
        Eigen::Matrix<double, 3, 4> J;
        const auto t = triangulate_dlt(p1, p2, a, b, sigma_px, &J);
        if (!t) return py::none();
        return py::make_tuple(vec_array(t->X), eigen_array(t->cov), eigen_array(J));
      },
      py::arg("P1"), py::arg("P2"), py::arg("x1"), py::arg("x2"), py::arg("sigma_px") = 1.0,
      "Linear triangulation of pixels x1, x2 (2,) with camera matrices P1, P2 (3, 4): (X (3,), cov (3, 3), J_X_x (3, "
      "4)) with cov from isotropic pixel noise sigma_px, or None for parallel rays.");
  m.def(
      "triangulate_disparity",
      [](py::handle Q, py::handle pts, double sigma_px) {
        const auto q = eigen_of<4, 4>(Q, "triangulate_disparity", "Q");
        const Array a = rows(pts, "triangulate_disparity", "points", 3);
        const py::ssize_t n = a.shape(0);
        Array X = new_rows(n, 3);
        py::array_t<double> cov({n, py::ssize_t(3), py::ssize_t(3)});
        const double* in = a.data();
        double *px = X.mutable_data(), *pc = cov.mutable_data();
        {
          py::gil_scoped_release nogil;
          const double nan = std::numeric_limits<double>::quiet_NaN();
          for (py::ssize_t i = 0; i < n; ++i) {
            const auto t = triangulate_disparity(q, in[3 * i], in[3 * i + 1], in[3 * i + 2], sigma_px);
            for (int k = 0; k < 3; ++k) px[3 * i + k] = t ? t->X(k) : nan;
            for (int k = 0; k < 9; ++k) pc[9 * i + k] = t ? t->cov(k / 3, k % 3) : nan;
          }
        }
        return py::make_tuple(X, cov);
      },
      py::arg("Q"), py::arg("points"), py::arg("sigma_px") = 1.0,
      "Triangulation of rectified (x_left, y_left, disparity) rows (N, 3) with the Q matrix (4, 4) of "
      "cv::stereoRectify: (X (N, 3), cov (N, 3, 3)), NaN rows where W = 0 (zero disparity).");
}

}  // namespace horopter::python
