// horopter.recognition: Gabor jets of a NumPy window, the jet similarity and
// kernel, the jet recognizer (SVM / nearest neighbour) with its model files,
// and the Viola–Jones cascade detector on one NumPy image.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <opencv2/core.hpp>

#include <cstring>
#include <string>
#include <vector>

#include "cga_bind.hpp"
#include "images.hpp"
#include "horopter/recognition/detector.hpp"
#include "horopter/recognition/gabor_jets.hpp"
#include "horopter/recognition/jet_classifier.hpp"
#include "horopter/recognition/jet_similarity.hpp"

namespace horopter::python {

namespace {

using namespace horopter::recognition;  // NOLINT(google-build-using-namespace)

/// The number of dimensions of obj as numpy.asarray sees it (0 when it is not array-like).
py::ssize_t ndim_of(py::handle obj) {
  if (py::isinstance<py::array>(obj)) return py::reinterpret_borrow<py::array>(obj).ndim();
  try {
    return py::module_::import("numpy").attr("asarray")(obj).cast<py::array>().ndim();
  } catch (py::error_already_set&) {
    return 0;
  }
}

/// A real (N, cols) array, or one (cols,) row, as an N x cols CV_32F matrix
/// (a copy: the recognizer keeps its training rows); the package's array
/// policy (arrays.hpp) for dtypes and shapes.
cv::Mat float_rows(py::handle obj, const char* func, const char* arg, int cols) {
  const Array a = ndim_of(obj) == 1 ? exact(obj, func, arg, cols) : rows(obj, func, arg, cols);
  const int n = a.ndim() == 1 ? 1 : static_cast<int>(a.shape(0));
  cv::Mat m(n, cols, CV_32F);
  for (int i = 0; i < n * cols; ++i) m.ptr<float>()[i] = static_cast<float>(a.data()[i]);
  return m;
}

/// The length of a 1-D real array-like; InvalidArgument naming the argument otherwise.
int length_of(py::handle obj, const char* func, const char* arg) {
  if (ndim_of(obj) != 1)
    throw InvalidArgument(std::string(func) + ": argument '" + arg + "' must be a real array of shape (n,)", {},
                          "got " + std::to_string(ndim_of(obj)) + " dimensions");
  return static_cast<int>(py::len(obj));
}

/// A 1 x D CV_32F row as a float32 NumPy array of shape (D,).
py::array_t<float> float_array(const cv::Mat& m) {
  CV_Assert(m.type() == CV_32F && m.isContinuous() && m.rows == 1);
  py::array_t<float> r(m.cols);
  std::memcpy(r.mutable_data(), m.ptr<float>(), sizeof(float) * static_cast<std::size_t>(m.total()));
  return r;
}

JetClassifierKind kind_of(const std::string& s) {
  if (s == "svm") return JetClassifierKind::svm;
  if (s == "nnc") return JetClassifierKind::nnc;
  throw InvalidArgument("JetRecognizer: kind must be 'svm' or 'nnc'", {}, s);
}

}  // namespace

void bind_recognition(py::module_& m) {
  py::class_<JetOptions>(m, "JetOptions",
                         "The jet layout's options (docs/recognition.md): window size, grid, kernel set. "
                         "JetOptions(80, 60) is the default layout at 80x60.")
      .def(py::init([](int width, int height) { return JetOptions::for_window(width, height); }),
           py::arg("width") = 160, py::arg("height") = 120)
      .def_readwrite("width", &JetOptions::width, "window width (pixels)")
      .def_readwrite("height", &JetOptions::height, "window height (pixels)")
      .def_readwrite("reference_width", &JetOptions::reference_width, "the width at which k_nu holds unscaled")
      .def_readwrite("grid_step", &JetOptions::grid_step, "grid spacing (pixels)")
      .def_readwrite("grid_offset_x", &JetOptions::grid_offset_x, "first grid column")
      .def_readwrite("grid_offset_y", &JetOptions::grid_offset_y, "first grid row")
      .def_readwrite("frequencies", &JetOptions::frequencies, "nu = 0 .. frequencies - 1")
      .def_readwrite("orientations", &JetOptions::orientations, "mu = 0 .. orientations - 1, phi_mu = mu pi / orientations")
      .def_readwrite("sigma", &JetOptions::sigma, "sigma of the kernels (2 pi)")
      .def_property(
          "frequency_set",
          [](const JetOptions& o) { return std::string(o.frequency_set == GaborFrequencies::wiskott ? "wiskott" : "paper_literal"); },
          [](JetOptions& o, const std::string& v) {
            if (v != "wiskott" && v != "paper_literal")
              throw InvalidArgument("JetOptions.frequency_set must be 'wiskott' or 'paper_literal'", {}, v);
            o.frequency_set = v == "wiskott" ? GaborFrequencies::wiskott : GaborFrequencies::paper_literal;
          },
          "'wiskott': k_nu = 2^(-(nu+2)/2) pi (the default); 'paper_literal': without the pi, as the paper prints it")
      .def_property(
          "high_frequency",
          [](const JetOptions& o) { return std::string(o.high_frequency == HighFrequencyPolicy::drop ? "drop" : "clamp"); },
          [](JetOptions& o, const std::string& v) {
            if (v != "drop" && v != "clamp") throw InvalidArgument("JetOptions.high_frequency must be 'drop' or 'clamp'", {}, v);
            o.high_frequency = v == "drop" ? HighFrequencyPolicy::drop : HighFrequencyPolicy::clamp;
          },
          "a kernel whose wave number reaches pi: 'drop' (left out, the default) or 'clamp' (k = pi/sqrt(2))")
      .def("__repr__", [](const JetOptions& o) {
        return "JetOptions(" + std::to_string(o.width) + ", " + std::to_string(o.height) + ")";
      });

  py::class_<JetLayout>(m, "JetLayout", "The kernels and grid points a feature vector follows (point-major).")
      .def_property_readonly("options", [](const JetLayout& l) { return l.options; }, "the JetOptions it was made from")
      .def_property_readonly("dimension", &JetLayout::dimension, "feature dimension: points x kernels")
      .def("description", &JetLayout::description, "One line naming everything the features depend on.")
      .def_property_readonly(
          "kernels",
          [](const JetLayout& l) {
            Array a = new_rows(static_cast<py::ssize_t>(l.kernels.size()), 4);
            for (std::size_t i = 0; i < l.kernels.size(); ++i) {
              a.mutable_data()[4 * i] = l.kernels[i].nu;
              a.mutable_data()[4 * i + 1] = l.kernels[i].mu;
              a.mutable_data()[4 * i + 2] = l.kernels[i].k;
              a.mutable_data()[4 * i + 3] = l.kernels[i].phi;
            }
            return a;
          },
          "(K, 4) float64: nu, mu, k (rad/px after scaling), phi of each kernel, in feature order.")
      .def_property_readonly(
          "points",
          [](const JetLayout& l) {
            Array a = new_rows(static_cast<py::ssize_t>(l.points.size()), 2);
            for (std::size_t i = 0; i < l.points.size(); ++i) {
              a.mutable_data()[2 * i] = l.points[i].x;
              a.mutable_data()[2 * i + 1] = l.points[i].y;
            }
            return a;
          },
          "(P, 2) float64: the grid points (x, y) inside the window's ellipse, in feature order.");
  m.def("jet_layout", &jet_layout, py::arg("options"),
        "The layout of the options; InvalidArgument naming a field out of range.");

  py::class_<GaborJetExtractor>(m, "GaborJetExtractor",
                                "Gabor jets by one forward DFT per window (docs/recognition.md, 'Fast jets').")
      .def(py::init<const JetOptions&>(), py::arg("options") = JetOptions{})
      .def_property_readonly("layout", &GaborJetExtractor::layout, "its JetLayout")
      .def(
          "jets",
          [](const GaborJetExtractor& ex, py::handle window) {
            auto [img, keep] = image_of(window, "GaborJetExtractor.jets", "window", true);
            const cv::Mat j = without_gil([&] { return ex.jets(img); });
            return float_array(j);
          },
          py::arg("window"),
          "The magnitudes |J_j(x)| as a float32 array (dimension,), computed in single precision. The window: "
          "(H, W) grey or (H, W, 3) uint8 BGR of the layout's size.")
      .def(
          "complex_jets",
          [](const GaborJetExtractor& ex, py::handle window) {
            auto [img, keep] = image_of(window, "GaborJetExtractor.complex_jets", "window", true);
            const cv::Mat c = without_gil([&] { return ex.complex_jets(img); });
            py::array_t<std::complex<double>> r({c.rows, c.cols / 1});
            for (int p = 0; p < c.rows; ++p)
              for (int k = 0; k < c.cols; ++k) {
                const cv::Vec2d v = c.at<cv::Vec2d>(p, k);
                r.mutable_data()[p * c.cols + k] = {v[0], v[1]};
              }
            return r;
          },
          py::arg("window"), "The complex coefficients, (points, kernels) complex128, computed in double.");

  m.def(
      "jet_similarity",
      [](py::handle a, py::handle b) {
        const int n = length_of(a, "jet_similarity", "a");
        const cv::Mat x = float_rows(a, "jet_similarity", "a", n), y = float_rows(b, "jet_similarity", "b", n);
        return jet_similarity(x.ptr<float>(), y.ptr<float>(), n);
      },
      py::arg("a"), py::arg("b"), "S(a, b) = a.b / (|a| |b|) of two magnitude vectors (Eq. 9); 0 when one is zero.");
  m.def(
      "jet_kernel",
      [](py::handle a, py::handle b, int kernels, double rho) {
        const int d = length_of(a, "jet_kernel", "a");
        return jet_kernel(float_rows(a, "jet_kernel", "a", d), float_rows(b, "jet_kernel", "b", d), kernels, rho);
      },
      py::arg("a"), py::arg("b"), py::arg("kernels"), py::arg("rho"),
      "K_G (Eq. 11) of two raw feature vectors with `kernels` coefficients a node.");

  py::class_<JetRecognizer>(m, "JetRecognizer",
                            "View-based recognition from Gabor jets: the jet-kernel SVM ('svm', cv::ml one-vs-one) "
                            "or the nearest neighbour by summed similarity ('nnc').")
      .def(py::init([](const JetOptions& options, const std::string& kind, double rho, double c) {
             return JetRecognizer(options, kind_of(kind), JetSvmParameters{rho, c});
           }),
           py::arg("options") = JetOptions{}, py::arg("kind") = "svm", py::arg("rho") = JetSvmParameters{}.rho,
           py::arg("c") = JetSvmParameters{}.c)
      .def_property_readonly("layout", &JetRecognizer::layout, "the feature layout (JetLayout)")
      .def_property_readonly(
          "kind", [](const JetRecognizer& r) { return std::string(r.kind() == JetClassifierKind::svm ? "svm" : "nnc"); },
          "'svm' or 'nnc'")
      .def_property_readonly("rho", [](const JetRecognizer& r) { return r.svm_parameters().rho; }, "rho of the jet kernel (Eq. 11)")
      .def_property_readonly("c", [](const JetRecognizer& r) { return r.svm_parameters().c; }, "the SVM's soft-margin constant C")
      .def_property_readonly("class_names", &JetRecognizer::class_names, "one name per class index")
      .def_property_readonly("trained", &JetRecognizer::trained, "True once train() ran or a model was loaded")
      .def(
          "features",
          [](const JetRecognizer& r, py::handle window) {
            auto [img, keep] = image_of(window, "JetRecognizer.features", "window", true);
            const cv::Mat f = without_gil([&] { return r.features(img); });
            return float_array(f);
          },
          py::arg("window"), "The node-normalised jets of a window, float32 (dimension,).")
      .def(
          "train",
          [](JetRecognizer& r, py::handle features, const std::vector<int>& labels,
             const std::vector<std::string>& class_names) {
            const cv::Mat f = float_rows(features, "JetRecognizer.train", "features", r.layout().dimension());
            py::gil_scoped_release nogil;
            r.train(f, labels, class_names);
          },
          py::arg("features"), py::arg("labels"), py::arg("class_names"),
          "Trains on node-normalised feature rows (N, dimension), labels in 0..classes-1, one name per class.")
      .def(
          "predict_features",
          [](const JetRecognizer& r, py::handle row) {
            return r.predict_features(float_rows(row, "JetRecognizer.predict_features", "row", r.layout().dimension()));
          },
          py::arg("row"), "The class index of one feature row.")
      .def(
          "predict",
          [](const JetRecognizer& r, py::handle window) {
            auto [img, keep] = image_of(window, "JetRecognizer.predict", "window", true);
            py::gil_scoped_release nogil;
            return r.predict(img);
          },
          py::arg("window"), "The class index of one window.")
      .def("save", &JetRecognizer::save, py::arg("path"), py::call_guard<py::gil_scoped_release>(),
           "Writes the model file (YAML; '.gz' compresses). IoError when it cannot be written.")
      .def_static(
          "load", [](const std::string& path) { return JetRecognizer::load(path); }, py::arg("path"),
          py::call_guard<py::gil_scoped_release>(),
          "Reads a model file. IoError for a missing or malformed file or another format version.");

  py::class_<DetectorOptions>(m, "DetectorOptions",
                              "cv::CascadeClassifier::detectMultiScale's settings (docs/recognition.md).")
      .def(py::init<>())
      .def_readwrite("scale_factor", &DetectorOptions::scale_factor, "image pyramid step, > 1")
      .def_readwrite("min_neighbors", &DetectorOptions::min_neighbors, "grouping threshold, >= 0")
      .def_readwrite("equalize", &DetectorOptions::equalize, "cv::equalizeHist before the search")
      .def_readwrite("level_weights", &DetectorOptions::level_weights, "attach each box's level weight (detectMultiScale3)");

  py::class_<CascadeDetector>(m, "CascadeDetector",
                              "A Viola-Jones cascade (OpenCV XML, HAAR or LBP; a path or a stock name such as "
                              "'haarcascade_frontalface_default').")
      .def(py::init<const std::string&, const DetectorOptions&>(), py::arg("name_or_path"),
           py::arg("options") = DetectorOptions{})
      .def_property_readonly("file", &CascadeDetector::file, "the cascade file loaded")
      .def_property_readonly(
          "window", [](const CascadeDetector& d) { return py::make_tuple(d.window().width, d.window().height); },
          "the cascade's training window (width, height)")
      .def(
          "detect",
          [](CascadeDetector& d, py::handle image) {
            auto [img, keep] = image_of(image, "CascadeDetector.detect", "image", true);
            const std::vector<Detection> dets = without_gil([&] { return d.detect(img); });
            Array boxes = new_rows(static_cast<py::ssize_t>(dets.size()), 4);
            py::list neighbors, weights;
            for (std::size_t i = 0; i < dets.size(); ++i) {
              const cv::Rect& b = dets[i].box;
              double* row = boxes.mutable_data() + 4 * i;
              row[0] = b.x;
              row[1] = b.y;
              row[2] = b.width;
              row[3] = b.height;
              neighbors.append(dets[i].neighbors);
              weights.append(dets[i].has_weight ? py::object(py::float_(dets[i].weight)) : py::object(py::none()));
            }
            py::dict r;
            r["boxes"] = boxes;
            r["neighbors"] = neighbors;
            r["weights"] = weights;
            return r;
          },
          py::arg("image"),
          "Detections in an 8-bit grey or BGR image: {'boxes': (N, 4) float64 x, y, w, h; 'neighbors': [int]; "
          "'weights': [float or None]}.");
}

}  // namespace horopter::python
