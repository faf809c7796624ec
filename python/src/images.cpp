#include "images.hpp"

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "horopter/error.hpp"

namespace horopter::python {

std::pair<cv::Mat, py::array> image_of(py::handle obj, const char* func, const char* arg, bool colour) {
  const std::string where = std::string(func) + ": argument '" + arg + "' must be " +
                            (colour ? "an image, an array of shape (H, W) of dtype uint8, uint16, float32 or "
                                      "float64, or (H, W, 3) of dtype uint8 (BGR)"
                                    : "a grey image, an array of shape (H, W) and dtype uint8, uint16, float32 or float64");
  if (!py::isinstance<py::array>(obj)) throw InvalidArgument(where, {}, "got " + std::string(py::str(obj.get_type())));
  py::array a = py::reinterpret_borrow<py::array>(obj);
  const py::dtype dt = a.dtype();
  int depth = -1;
  if (dt.is(py::dtype::of<std::uint8_t>())) depth = CV_8U;
  else if (dt.is(py::dtype::of<std::uint16_t>())) depth = CV_16U;
  else if (dt.is(py::dtype::of<float>())) depth = CV_32F;
  else if (dt.is(py::dtype::of<double>())) depth = CV_64F;
  if (depth < 0) throw InvalidArgument(where, {}, "got dtype " + std::string(py::str(a.dtype())));
  const bool three = colour && a.ndim() == 3 && a.shape(2) == 3 && depth == CV_8U;
  if (a.ndim() != 2 && !three) {
    std::string shape;
    for (py::ssize_t i = 0; i < a.ndim(); ++i) shape += (i ? ", " : "") + std::to_string(a.shape(i));
    throw InvalidArgument(where, {}, "got shape (" + shape + ") of dtype " + std::string(py::str(a.dtype())));
  }
  if (a.shape(0) <= 0 || a.shape(1) <= 0) throw InvalidArgument(where, {}, "got an empty image");
  if (!(a.flags() & py::array::c_style)) a = py::array::ensure(a, py::array::c_style);
  cv::Mat m(static_cast<int>(a.shape(0)), static_cast<int>(a.shape(1)), CV_MAKETYPE(depth, three ? 3 : 1),
            const_cast<void*>(a.data()), static_cast<std::size_t>(a.strides(0)));
  return {m, a};
}

py::array to_numpy(const cv::Mat& m) {
  py::dtype dt;
  switch (m.depth()) {
    case CV_8U: dt = py::dtype::of<std::uint8_t>(); break;
    case CV_16U: dt = py::dtype::of<std::uint16_t>(); break;
    case CV_32F: dt = py::dtype::of<float>(); break;
    case CV_64F: dt = py::dtype::of<double>(); break;
    default: throw InvalidArgument("to_numpy: unsupported image depth", {}, std::to_string(m.depth()));
  }
  if (m.channels() != 1 && m.channels() != 3)
    throw InvalidArgument("to_numpy: images have 1 or 3 channels", {}, std::to_string(m.channels()));
  std::vector<py::ssize_t> shape = {m.rows, m.cols};
  if (m.channels() == 3) shape.push_back(3);
  py::array r(dt, shape);
  const std::size_t row = m.cols * m.elemSize();
  auto* out = static_cast<unsigned char*>(r.mutable_data());
  for (int i = 0; i < m.rows; ++i) std::memcpy(out + i * row, m.ptr(i), row);
  return r;
}

}  // namespace horopter::python
