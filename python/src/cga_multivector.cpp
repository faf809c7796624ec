// horopter.cga.Multivector: the dense 32-coefficient multivector (e± basis)
// with its products.
#include "cga_bind.hpp"

namespace horopter::python {

namespace {

using MV = Multivector<double>;

std::string pm_name(unsigned b) { return std::string(detail::blade_name(Basis::pm, b)); }

int blade_index(const std::string& name, const char* func) {
  for (unsigned b = 0; b < 32; ++b)
    if (pm_name(b) == name) return static_cast<int>(b);
  throw InvalidArgument(std::string(func) + ": not a blade name of the e± basis (1, e1, e2, e12, ..., e+, e-, e123+-)",
                        {}, name);
}

MV from_object(py::handle obj) {
  std::array<double, 32> c{};
  if (py::isinstance<py::dict>(obj)) {
    for (auto [k, v] : py::reinterpret_borrow<py::dict>(obj)) {
      const int b = py::isinstance<py::int_>(k) ? py::cast<int>(k) : blade_index(py::str(k), "Multivector");
      if (b < 0 || b > 31) throw InvalidArgument("Multivector: blade index must be in [0, 31]", {}, std::to_string(b));
      c[static_cast<std::size_t>(b)] = py::cast<double>(v);
    }
    return MV(c);
  }
  const Array a = exact(obj, "Multivector", "coeffs", 32);
  for (int i = 0; i < 32; ++i) c[static_cast<std::size_t>(i)] = a.data()[i];
  return MV(c);
}

std::string repr(const MV& m) {
  std::string s = "Multivector({";
  bool first = true;
  for (unsigned b = 0; b < 32; ++b) {
    const double v = m[static_cast<int>(b)];
    if (v == 0.0 && !std::signbit(v)) continue;
    s += (first ? "'" : ", '") + pm_name(b) + "': " + float_repr(v);
    first = false;
  }
  return s + "})";
}

}  // namespace

void bind_cga_multivector(py::module_& m) {
  py::class_<MV> c(m, "Multivector",
                   "The dense multivector of G(4,1): 32 coefficients in the e± basis, bitmask order (index 0 = scalar, "
                   "bit 0 = e1, bit 1 = e2, bit 2 = e3, bit 3 = e+, bit 4 = e−; docs/conventions.md). Products: * "
                   "geometric, ^ outer, | left contraction, lc, rc, scalar_product; ~ reverse.");
  c.def(py::init<>(), "Zero.")
      .def(py::init(&from_object), py::arg("coeffs"),
           "From an array of 32 coefficients (bitmask order) or a dict {blade name or index: coefficient} with the "
           "names of `blades` (e.g. {'1': 2.0, 'e1+': 0.5}).")
      .def_static(
          "basis_blade", [](unsigned mask, double v) { return MV::basis_blade(mask, v); }, py::arg("mask"),
          py::arg("c") = 1.0, "c times the basis blade of that mask.")
      .def_property_readonly(
          "coeffs", [](const MV& x) { return to_array(x.coeffs()); }, "The 32 coefficients, a new float64 array.")
      .def(
          "__getitem__",
          [](const MV& x, py::handle k) {
            const int b = py::isinstance<py::int_>(k) ? py::cast<int>(k) : blade_index(py::str(k), "Multivector[]");
            if (b < 0 || b > 31) throw py::index_error("Multivector index out of range (0..31)");
            return x[b];
          },
          "Coefficient by index (0..31) or blade name ('e1+').")
      .def("__repr__", &repr)
      .def("__str__", [](const MV& x) { return to_string(x, Basis::pm); })
      .def(
          "to_string", [](const MV& x, bool null) { return to_string(x, null ? Basis::null : Basis::pm); },
          py::arg("null_basis") = false, "Text with blade names, in the e± basis or the null basis (e0, einf).")
      .def(
          "__eq__",
          [](const MV& a, py::handle b) { return py::isinstance<MV>(b) && a == py::cast<const MV&>(b); },
          py::is_operator())
      .def("__add__", [](const MV& a, const MV& b) { return a + b; }, py::is_operator())
      .def("__sub__", [](const MV& a, const MV& b) { return a - b; }, py::is_operator())
      .def("__neg__", [](const MV& a) { return -a; })
      .def("__mul__", [](const MV& a, const MV& b) { return a * b; }, py::is_operator(), "Geometric product.")
      .def("__mul__", [](const MV& a, double s) { return a * s; }, py::is_operator())
      .def("__rmul__", [](const MV& a, double s) { return s * a; }, py::is_operator())
      .def("__truediv__", [](const MV& a, double s) { return a * (1.0 / s); }, py::is_operator())
      .def("__xor__", [](const MV& a, const MV& b) { return a ^ b; }, py::is_operator(), "Outer product a∧b.")
      .def("__or__", [](const MV& a, const MV& b) { return a | b; }, py::is_operator(), "Left contraction a⌋b.")
      .def("__invert__", [](const MV& a) { return ~a; }, "Reverse.")
      .def("lc", [](const MV& a, const MV& b) { return lc(a, b); }, py::arg("b"), "Left contraction a⌋b.")
      .def("rc", [](const MV& a, const MV& b) { return rc(a, b); }, py::arg("b"), "Right contraction a⌊b.")
      .def(
          "scalar_product", [](const MV& a, const MV& b) { return scalar_product(a, b); }, py::arg("b"), "⟨ab⟩₀.")
      .def("geometric_unrolled", &MV::geometric_unrolled, py::arg("b"),
           "The blade-by-blade geometric product (the reference for *).")
      .def("reverse", [](const MV& a) { return reverse(a); }, "Reverse (grades 2, 3 flip).")
      .def("involute", [](const MV& a) { return involute(a); }, "Grade involution (odd grades flip).")
      .def("conjugate", [](const MV& a) { return conjugate(a); }, "Clifford conjugate (grades 1, 2, 5 flip).")
      .def("grade", &MV::grade, py::arg("k"), "⟨A⟩_k.")
      .def("dual", [](const MV& a) { return dual(a); }, "A I⁻¹.")
      .def("undual", [](const MV& a) { return undual(a); }, "A I.")
      .def("norm2", [](const MV& a) { return norm2(a); }, "⟨A Ã⟩₀ (signed).")
      .def("norm", [](const MV& a) { return norm(a); }, "√|⟨A Ã⟩₀|.")
      .def("versor_inverse", [](const MV& a) { return versor_inverse(a); }, "Ã/⟨AÃ⟩₀ (versors and blades).")
      .def("inverse", &MV::inverse, "The general inverse, or None when there is none (einf, 1 + e1).")
      .def("exp", &MV::exp, "exp(A) by scaling and squaring.")
      .def("max_abs", &MV::max_abs, "Largest |coefficient| (NaN if any is NaN).")
      .def(py::pickle([](const MV& x) { return py::make_tuple(to_array(x.coeffs())); },
                      [](py::tuple t) { return from_object(t[0]); }));
  c.attr("__hash__") = py::none();
  py::list names;  // the names of the 32 blades in storage order (a class attribute)
  for (unsigned b = 0; b < 32; ++b) names.append(pm_name(b));
  c.attr("blades") = py::tuple(names);
}

}  // namespace horopter::python
