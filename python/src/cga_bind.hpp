#pragma once
/// @file
/// Shared pieces of the horopter.cga bindings: the coefficient form every
/// entity class has (constructor from a dict of blade names or an array,
/// coeffs, __repr__ that round-trips, __str__ with blade names, conversion to
/// and from the dense Multivector), and the declarations of the binding
/// functions of each source file.

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <sstream>
#include <string>

#include "arrays.hpp"
#include "horopter/cga.hpp"
#include "horopter/error.hpp"

namespace horopter::python {

using namespace horopter::cga;  // NOLINT(google-build-using-namespace): the bindings name every core type

template <class E>
inline constexpr BladeSet set_of = E::Base::set;

/// Null-basis name of storage slot i of entity type E ("e1", "einf", ...).
template <class E>
std::string slot_name(int i) {
  return std::string(detail::blade_name(Basis::null, detail::set_blade(set_of<E>, i)));
}

/// E from a dict {blade name: coefficient} (blades of E's set only, the others
/// zero) or from an array of E's size (storage order).
template <class E>
E entity_from(py::handle obj, const std::string& cls) {
  using B = typename E::Base;
  B b;
  if (py::isinstance<py::dict>(obj)) {
    for (auto [k, v] : py::reinterpret_borrow<py::dict>(obj)) {
      const std::string key = py::str(k);
      int slot = -1;
      for (int i = 0; i < B::size; ++i)
        if (slot_name<E>(i) == key) slot = i;
      if (slot < 0) {
        std::string names;
        for (int i = 0; i < B::size; ++i) names += (i ? ", " : "") + slot_name<E>(i);
        throw InvalidArgument(cls + ": '" + key + "' is not a blade of this type (its blades: " + names + ")");
      }
      b[slot] = py::cast<double>(v);
    }
    return E(b);
  }
  const Array a = exact(obj, cls.c_str(), "coeffs", B::size);
  for (int i = 0; i < B::size; ++i) b[i] = a.data()[i];
  return E(b);
}

/// "Sphere({'e1': 1.0, ..., 'einf': -0.5})": every stored coefficient, so that
/// eval(repr(x), vars(horopter.cga)) == x bit for bit.
template <class E>
std::string entity_repr(const E& e, const std::string& cls) {
  std::string s = cls + "({";
  for (int i = 0; i < E::Base::size; ++i)
    s += (i ? ", '" : "'") + slot_name<E>(i) + "': " + float_repr(e[i]);
  return s + "})";
}

/// The entity of a dense multivector; blades outside E's set must be zero
/// (within tol), or InvalidArgument.
template <class E>
E entity_from_dense(const Multivector<double>& m, double tol, const std::string& cls) {
  const auto all = m.template to_sparse<blades::all>();
  for (int b = 0; b < 32; ++b)
    if (!detail::set_has(set_of<E>, static_cast<unsigned>(b)) && !(std::fabs(all[b]) <= tol))
      throw InvalidArgument(cls + ".from_multivector: the multivector has a blade this type does not hold", {},
                            std::string(detail::blade_name(Basis::null, static_cast<unsigned>(b))) + " = " +
                                float_repr(all[b]));
  return E(m.template to_sparse<set_of<E>>());
}

/// Binds the coefficient form of entity E as class `cls` of m.
template <class E>
py::class_<E> bind_entity(py::module_& m, const char* cls, const char* doc) {
  const std::string name = cls;
  py::class_<E> c(m, cls, doc);
  c.def(py::init<>(), "The default element (see the class doc).")
      .def(py::init([name](py::handle coeffs) { return entity_from<E>(coeffs, name); }), py::arg("coeffs"),
           "From a dict {blade name: coefficient} (null basis: e1 e2 e3 e0 einf and their products; blades left "
           "out are 0) or from an array of the stored coefficients in the order of `blades`.")
      .def_property_readonly(
          "coeffs", [](const E& e) { return to_array(e.coeffs()); },
          "The stored coefficients (null basis, the order of `blades`), a new float64 array.")
      .def(
          "multivector", [](const E& e) { return to_dense(static_cast<const typename E::Base&>(e)); },
          "The dense Multivector (e± basis) of this element.")
      .def_static(
          "from_multivector",
          [name](const Multivector<double>& mv, double tol) { return entity_from_dense<E>(mv, tol, name); },
          py::arg("mv"), py::arg("tol") = 0.0,
          "The element of a dense Multivector; InvalidArgument when a blade this type does not store exceeds tol.")
      .def("__repr__", [name](const E& e) { return entity_repr(e, name); })
      .def("__str__",
           [](const E& e) {
             std::ostringstream os;
             os << static_cast<const typename E::Base&>(e);
             return os.str();
           })
      .def(
          "__eq__",
          [](const E& a, py::handle b) {
            if (!py::isinstance<E>(b)) return false;
            return a.coeffs() == py::cast<const E&>(b).coeffs();
          },
          py::is_operator())
      .def("__neg__", [](const E& e) { return E(-static_cast<const typename E::Base&>(e)); })
      .def("__copy__", [](const E& e) { return e; })
      .def("__deepcopy__", [](const E& e, py::handle) { return e; })
      .def(py::pickle([](const E& e) { return py::make_tuple(to_array(e.coeffs())); },
                      [name](py::tuple t) { return entity_from<E>(t[0], name); }));
  c.attr("__hash__") = py::none();
  py::list names;  // the names of the stored blades, in storage order (a class attribute)
  for (int i = 0; i < E::Base::size; ++i) names.append(slot_name<E>(i));
  c.attr("blades") = py::tuple(names);
  return c;
}

// Binding functions, one per source file (module.cpp calls them in order).
void bind_cga_entities(py::module_& m);
void bind_cga_versors(py::module_& m);
void bind_cga_meets(py::module_& m);
void bind_cga_multivector(py::module_& m);
void bind_cga_batch(py::module_& m);
void bind_stereo(py::module_ m);
void bind_binocular(py::module_ m);
void bind_sim(py::module_ m);
void bind_slam(py::module_ m);
void bind_recognition(py::module_& m);
void bind_camera(py::module_& m);
void bind_foveation(py::module_& m);

}  // namespace horopter::python
