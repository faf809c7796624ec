#include "arrays.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

#include "horopter/error.hpp"

namespace horopter::python {

namespace {

std::string shape_text(const py::array& a) {
  std::ostringstream os;
  os << "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) os << (i ? ", " : "") << a.shape(i);
  if (a.ndim() == 1) os << ",";
  os << ")";
  return os.str();
}

/// obj as a NumPy array of a real dtype, converted to float64 C-contiguous.
Array as_float64(py::handle obj, const char* func, const char* arg, const std::string& expected) {
  const std::string where = std::string(func) + ": argument '" + arg + "' must be a real array of shape " + expected;
  py::array a;
  if (py::isinstance<py::array>(obj)) {
    a = py::reinterpret_borrow<py::array>(obj);
  } else {
    try {
      a = py::module_::import("numpy").attr("asarray")(obj);
    } catch (py::error_already_set& e) {
      throw InvalidArgument(where, {}, std::string("not an array: ") + e.what());
    }
  }
  const char kind = a.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u')
    throw InvalidArgument(where, {}, "got dtype " + py::str(a.dtype()).cast<std::string>());
  return Array::ensure(a);  // float64, C-contiguous: a copy unless it already is
}

}  // namespace

Array rows(py::handle obj, const char* func, const char* arg, py::ssize_t cols) {
  const std::string expected = "(N, " + std::to_string(cols) + ")";
  Array a = as_float64(obj, func, arg, expected);
  if (a.ndim() != 2 || a.shape(1) != cols)
    throw InvalidArgument(std::string(func) + ": argument '" + arg + "' must be a real array of shape " + expected, {},
                          "got shape " + shape_text(a));
  return a;
}

Array exact(py::handle obj, const char* func, const char* arg, py::ssize_t d0, py::ssize_t d1) {
  const std::string expected =
      d1 < 0 ? "(" + std::to_string(d0) + ",)" : "(" + std::to_string(d0) + ", " + std::to_string(d1) + ")";
  Array a = as_float64(obj, func, arg, expected);
  const bool ok = d1 < 0 ? (a.ndim() == 1 && a.shape(0) == d0) : (a.ndim() == 2 && a.shape(0) == d0 && a.shape(1) == d1);
  if (!ok)
    throw InvalidArgument(std::string(func) + ": argument '" + arg + "' must be a real array of shape " + expected, {},
                          "got shape " + shape_text(a));
  return a;
}

cga::Vec3d vec3(py::handle obj, const char* func, const char* arg) {
  // the common case without NumPy: a tuple or list of three Python floats
  if ((py::isinstance<py::tuple>(obj) || py::isinstance<py::list>(obj)) && py::len(obj) == 3) {
    const auto seq = py::reinterpret_borrow<py::sequence>(obj);
    if (PyFloat_CheckExact(seq[0].ptr()) && PyFloat_CheckExact(seq[1].ptr()) && PyFloat_CheckExact(seq[2].ptr()))
      return {PyFloat_AS_DOUBLE(seq[0].ptr()), PyFloat_AS_DOUBLE(seq[1].ptr()), PyFloat_AS_DOUBLE(seq[2].ptr())};
  }
  const Array a = exact(obj, func, arg, 3);
  const double* p = a.data();
  return {p[0], p[1], p[2]};
}

Array new_rows(py::ssize_t n, py::ssize_t cols) { return Array({n, cols}); }

Array to_array(const cga::Vec3d& v) {
  Array r(3);
  double* p = r.mutable_data();
  p[0] = v.x;
  p[1] = v.y;
  p[2] = v.z;
  return r;
}

std::string float_repr(double x) {
  if (std::isnan(x)) return "float('nan')";
  if (std::isinf(x)) return x > 0 ? "float('inf')" : "float('-inf')";
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof(buf), x);
  std::string s(buf, res.ptr);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

namespace {
PyObject* g_error = nullptr;
PyObject* g_invalid = nullptr;
PyObject* g_io = nullptr;

void raise(PyObject* type, const Error& e) {
  PyObject* inst = PyObject_CallFunction(type, "s", e.what());
  if (inst == nullptr) return;  // the call set its own exception
  PyObject_SetAttrString(inst, "message", py::str(e.message()).ptr());
  PyObject_SetAttrString(inst, "value", py::str(e.value()).ptr());
  PyObject_SetAttrString(inst, "file", py::str(e.file()).ptr());
  PyErr_SetObject(type, inst);
  Py_DECREF(inst);
}
}  // namespace

void register_errors(py::module_& m) {
  g_error = PyErr_NewExceptionWithDoc(
      "horopter.Error",
      "Base of every error Horopter raises: the C++ horopter::Error. str() is the C++ message; the attributes "
      "message, value and file hold its three parts (value and file may be empty).",
      PyExc_Exception, nullptr);
  py::tuple invalid_bases = py::make_tuple(py::handle(g_error), py::handle(PyExc_ValueError));
  g_invalid = PyErr_NewExceptionWithDoc(
      "horopter.InvalidArgument",
      "Input that breaks a documented precondition (NaN, wrong shape or dtype, degenerate geometry, a value out of "
      "range); also a ValueError.",
      g_error == nullptr ? nullptr : invalid_bases.ptr(), nullptr);
  py::tuple io_bases = py::make_tuple(py::handle(g_error), py::handle(PyExc_OSError));
  g_io = PyErr_NewExceptionWithDoc("horopter.IoError",
                                   "A file that is missing, unreadable or malformed; also an OSError.",
                                   io_bases.ptr(), nullptr);
  if (g_error == nullptr || g_invalid == nullptr || g_io == nullptr) throw py::error_already_set();
  m.attr("Error") = py::handle(g_error);
  m.attr("InvalidArgument") = py::handle(g_invalid);
  m.attr("IoError") = py::handle(g_io);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InvalidArgument& e) {
      raise(g_invalid, e);
    } catch (const IoError& e) {
      raise(g_io, e);
    } catch (const Error& e) {
      raise(g_error, e);
    }
  });
}

}  // namespace horopter::python
