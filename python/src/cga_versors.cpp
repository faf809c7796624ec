// horopter.cga: Rotor, Translator, Motor (composition, inverse, apply),
// twists and exp/log, the Jacobians of the Lie group operations.
#include "cga_bind.hpp"

namespace horopter::python {

namespace {

/// A twist (ρ, ω) from an array-like of shape (6,).
Twist<double> twist_of(py::handle obj, const char* func) {
  const Array a = exact(obj, func, "xi", 6);
  Twist<double> t;
  for (int i = 0; i < 6; ++i) t[i] = a.data()[i];
  return t;
}
Array to_array(const Twist<double>& t) {
  Array r(6);
  for (int i = 0; i < 6; ++i) r.mutable_data()[i] = t[i];
  return r;
}
using python::to_array;

/// V.apply(X) and apply(V, X) for every entity type X.
template <class V, class X>
void bind_apply(py::class_<V>& c, py::module_& m) {
  static constexpr const char* doc =
      "V X V⁻¹ (right for scaled versors too), as the type that holds it: a versor keeps every entity's type; "
      "points come back with weight 1.";
  c.def(
      "apply", [](const V& v, const X& x) { return apply(v, x); }, py::arg("x"), doc);
  m.def(
      "apply", [](const V& v, const X& x) { return apply(v, x); }, py::arg("versor"), py::arg("x"), doc);
}
template <class V>
void bind_apply_all(py::class_<V>& c, py::module_& m) {
  bind_apply<V, Point<double>>(c, m);
  bind_apply<V, Sphere<double>>(c, m);
  bind_apply<V, Plane<double>>(c, m);
  bind_apply<V, Line<double>>(c, m);
  bind_apply<V, Circle<double>>(c, m);
  bind_apply<V, PointPair<double>>(c, m);
  bind_apply<V, FlatPoint<double>>(c, m);
}

/// The result alone, or a tuple of it and the requested Jacobians.
template <class R, class... J>
py::object with_jacobians(bool want, const R& r, const J&... j) {
  if (!want) return py::cast(r);
  return py::make_tuple(r, to_array(j)...);
}

}  // namespace

void bind_cga_versors(py::module_& m) {
  auto rotor_cls = bind_entity<Rotor<double>>(
      m, "Rotor",
      "R = cos(θ/2) − sin(θ/2) B (stored [1, e12, e13, e23]); Rotor() is the identity. Made by rotor, rotor_between, "
      "exp_rotor, Rotor.from_quaternion.");
  rotor_cls
      .def_static("from_quaternion", &Rotor<double>::from_quaternion, py::arg("w"), py::arg("x"), py::arg("y"),
                  py::arg("z"), "The rotor of the unit quaternion (w, x, y, z).")
      .def("quaternion", [](const Rotor<double>& r) { return to_array(r.quaternion()); },
           "The quaternion (w, x, y, z) of the same rotation.")
      .def("unit_error", &Rotor<double>::unit_error, "|R R̃ − 1| (NaN if a coefficient is NaN).")
      .def("matrix", [](const Rotor<double>& r) { return to_array(r.matrix()); }, "The 3×3 rotation matrix.")
      .def(
          "rotate", [](const Rotor<double>& r, py::handle x) { return to_array(r.rotate(vec3(x, "Rotor.rotate", "x"))); },
          py::arg("x"), "R x R̃ for a Euclidean vector, shape (3,).")
      .def("normalized", &Rotor<double>::normalized, "The same rotor with R R̃ = 1.")
      .def("inverse", &Rotor<double>::inverse, "R̃ (the inverse of a unit rotor).")
      .def(
          "__mul__", [](const Rotor<double>& a, const Rotor<double>& b) { return a * b; }, py::is_operator(),
          "Composition: (a * b) applies b first.");
  bind_apply_all(rotor_cls, m);
  m.def(
      "rotor", [](py::handle axis, double angle) { return rotor(vec3(axis, "rotor", "axis"), angle); },
      py::arg("axis"), py::arg("angle"),
      "Rotation by angle (radians, right hand) about axis; InvalidArgument for a zero axis or non-finite input.");
  m.def(
      "rotor_between",
      [](py::handle u, py::handle v) { return rotor_between(vec3(u, "rotor_between", "u"), vec3(v, "rotor_between", "v")); },
      py::arg("u"), py::arg("v"), "The smallest rotation turning direction u into direction v.");

  auto translator_cls = bind_entity<Translator<double>>(
      m, "Translator", "T = 1 − ½ t einf (stored [1, e1inf, e2inf, e3inf]) moves points by +t. Made by translator.");
  translator_cls
      .def("translation", [](const Translator<double>& t) { return to_array(t.translation()); }, "t, shape (3,).")
      .def("inverse", &Translator<double>::inverse, "The inverse translation.");
  bind_apply_all(translator_cls, m);
  m.def(
      "translator", [](py::handle t) { return translator(vec3(t, "translator", "t")); }, py::arg("t"),
      "The translator by t.");

  auto motor_cls = bind_entity<Motor<double>>(
      m, "Motor",
      "A rigid motion M = T R (stored [1, e12, e13, e23, e1inf, e2inf, e3inf, e123inf]); Motor() is the identity. "
      "Made by motor(rotor, t), Motor.from_matrix, exp; composed with *, applied with apply / apply_points.");
  motor_cls
      .def_static(
          "from_matrix",
          [](py::handle r, py::handle t) {
            const Array a = exact(r, "Motor.from_matrix", "rotation", 3, 3);
            Mat3<double> mr;
            for (int i = 0; i < 9; ++i) mr.a[static_cast<std::size_t>(i)] = a.data()[i];
            return Motor<double>::from_matrix(mr, vec3(t, "Motor.from_matrix", "t"));
          },
          py::arg("rotation"), py::arg("t"), "x ↦ R x + t from an orthonormal 3×3 R and t.")
      .def_static(
          "from_split",
          [](const Rotor<double>& r, py::handle rp) {
            const Array a = exact(rp, "Motor.from_split", "dual_rotor", 4);
            return Motor<double>::from_split(r, {a.data()[0], a.data()[1], a.data()[2], a.data()[3]});
          },
          py::arg("rotor"), py::arg("dual_rotor"), "M = R + einf R′ from R and R′ = (r1, r2, r3, r123).")
      .def("rotor", &Motor<double>::rotor, "The rotor part R.")
      .def("dual_rotor", [](const Motor<double>& mo) { return to_array(mo.dual_rotor()); },
           "R′ = (r1, r2, r3, r123) of M = R + einf R′.")
      .def("translation", [](const Motor<double>& mo) { return to_array(mo.translation()); },
           "t = 2⟨R′R̃⟩₁ / (R R̃), shape (3,).")
      .def("trivector_defect", &Motor<double>::trivector_defect, "⟨R′R̃⟩₃ (zero for a motor, Eq. 12).")
      .def("rotation_matrix", [](const Motor<double>& mo) { return to_array(mo.rotation_matrix()); },
           "The 3×3 rotation matrix.")
      .def(
          "matrix",
          [](const Motor<double>& mo) {
            const MotorMatrix<double> mm(mo);
            Array r({4, 4});
            double* p = r.mutable_data();
            for (int i = 0; i < 4; ++i)
              for (int j = 0; j < 4; ++j) p[i * 4 + j] = i < 3 ? (j < 3 ? mm.r(i, j) : mm.t[i]) : (j == 3 ? 1.0 : 0.0);
            return r;
          },
          "The 4×4 homogeneous matrix [[R, t], [0, 1]].")
      .def(
          "transform",
          [](const Motor<double>& mo, py::handle x) { return to_array(mo.transform(vec3(x, "Motor.transform", "x"))); },
          py::arg("x"), "M x M̃ for one Euclidean point (unit motor), shape (3,); apply_points for many.")
      .def("canonical", &Motor<double>::canonical, "The representative with a non-negative scalar part.")
      .def("unit_error", &Motor<double>::unit_error, "max |M M̃ − 1| (NaN if a coefficient is NaN).")
      .def("inverse", &Motor<double>::inverse, "M̃ (the inverse of a unit motor).")
      .def(
          "__mul__", [](const Motor<double>& a, const Motor<double>& b) { return a * b; }, py::is_operator(),
          "Composition: (a * b) applies b first.");
  bind_apply_all(motor_cls, m);
  m.def(
      "motor", [](const Rotor<double>& r, py::handle t) { return Motor<double>(r, vec3(t, "motor", "t")); },
      py::arg("rotor") = Rotor<double>(), py::arg("t") = py::make_tuple(0.0, 0.0, 0.0),
      "M = T_t R: rotate by the rotor, then translate by t.");

  m.def(
      "orthogonalize",
      [](const Motor<double>& mo, bool jacobian) {
        Mat<double, 8, 8> J;
        const Motor<double> r = orthogonalize(mo, jacobian ? &J : nullptr);
        return with_jacobians(jacobian, r, J);
      },
      py::arg("m"), py::arg("jacobian") = false,
      "The nearest motor (Eqs. 10–12); with jacobian=True also the 8×8 Jacobian over the stored coefficients.");
  m.def(
      "exp",
      [](py::handle xi, bool jacobian) {
        Mat6<double> J;
        const Motor<double> r = exp(twist_of(xi, "exp"), jacobian ? &J : nullptr);
        return with_jacobians(jacobian, r, J);
      },
      py::arg("xi"), py::arg("jacobian") = false,
      "exp of a twist ξ = (ρ, ω) (shape (6,)): the Motor; with jacobian=True also J_M_xi = Jr(ξ) (6×6).");
  m.def(
      "exp_rotor", [](py::handle w) { return exp_rotor(vec3(w, "exp_rotor", "omega")); }, py::arg("omega"),
      "The rotor of a rotation vector ω.");
  m.def(
      "log", [](const Rotor<double>& r) { return to_array(log(r)); }, py::arg("r"),
      "log of a Rotor: the shortest rotation vector ω (|ω| <= π), shape (3,); of a Motor: the shortest twist ξ = "
      "(ρ, ω), shape (6,), with jacobian=True also J_xi_M = Jr(ξ)⁻¹.");
  m.def(
      "log",
      [](const Motor<double>& mo, bool jacobian) {
        Mat6<double> J;
        const Twist<double> xi = log(mo, jacobian ? &J : nullptr);
        if (!jacobian) return py::object(to_array(xi));
        return py::object(py::make_tuple(to_array(xi), to_array(J)));
      },
      py::arg("m"), py::arg("jacobian") = false);
  m.def(
      "left_jacobian", [](py::handle xi) { return to_array(left_jacobian(twist_of(xi, "left_jacobian"))); },
      py::arg("xi"), "SE(3) left Jacobian Jl(ξ) (6×6, (ρ, ω) order).");
  m.def(
      "right_jacobian", [](py::handle xi) { return to_array(right_jacobian(twist_of(xi, "right_jacobian"))); },
      py::arg("xi"), "SE(3) right Jacobian Jr(ξ) = Jl(−ξ).");
  m.def(
      "left_jacobian_inverse",
      [](py::handle xi) { return to_array(left_jacobian_inverse(twist_of(xi, "left_jacobian_inverse"))); },
      py::arg("xi"), "Jl(ξ)⁻¹.");
  m.def(
      "right_jacobian_inverse",
      [](py::handle xi) { return to_array(right_jacobian_inverse(twist_of(xi, "right_jacobian_inverse"))); },
      py::arg("xi"), "Jr(ξ)⁻¹.");
  m.def(
      "adjoint", [](const Motor<double>& mo) { return to_array(adjoint(mo)); }, py::arg("m"),
      "Ad(M) (6×6, (ρ, ω) order): Ad(M) ξ = log(M exp(ξ) M⁻¹).");
  m.def(
      "compose",
      [](const Motor<double>& a, const Motor<double>& b, bool jacobians) {
        Mat6<double> Ja, Jb;
        const Motor<double> c = compose(a, b, jacobians ? &Ja : nullptr, jacobians ? &Jb : nullptr);
        return with_jacobians(jacobians, c, Ja, Jb);
      },
      py::arg("a"), py::arg("b"), py::arg("jacobians") = false,
      "C = a b; with jacobians=True (C, J_C_A, J_C_B) (right perturbations, 6×6).");
  m.def(
      "inverse",
      [](const Motor<double>& mo, bool jacobian) {
        Mat6<double> J;
        const Motor<double> r = inverse(mo, jacobian ? &J : nullptr);
        return with_jacobians(jacobian, r, J);
      },
      py::arg("m"), py::arg("jacobian") = false, "M⁻¹; with jacobian=True also J = −Ad(M).");
  m.def(
      "rplus", [](const Motor<double>& mo, py::handle d) { return rplus(mo, twist_of(d, "rplus")); }, py::arg("m"),
      py::arg("delta"), "M ⊕ δ = M exp(δ).");
  m.def(
      "rminus", [](const Motor<double>& a, const Motor<double>& b) { return to_array(rminus(a, b)); }, py::arg("m1"),
      py::arg("m2"), "M1 ⊖ M2 = log(M2⁻¹ M1), shape (6,).");
  m.def(
      "transform",
      [](const Motor<double>& mo, py::handle x, bool jacobians) {
        Mat3<double> Jx;
        Mat<double, 3, 6> Jm;
        const Vec3d y = transform(mo, vec3(x, "transform", "x"), jacobians ? &Jx : nullptr, jacobians ? &Jm : nullptr);
        if (!jacobians) return py::object(to_array(y));
        return py::object(py::make_tuple(to_array(y), to_array(Jx), to_array(Jm)));
      },
      py::arg("m"), py::arg("x"), py::arg("jacobians") = false,
      "y = M x M̃; with jacobians=True (y, J_y_x (3×3), J_y_M (3×6)).");
  m.def("interpolate", &interpolate<double>, py::arg("m0"), py::arg("m1"), py::arg("alpha"),
        "M0 exp(α log(M0⁻¹ M1)) along the shortest screw.");
  m.def(
      "bivector", [](py::handle xi) { return to_dense(bivector(twist_of(xi, "bivector"))); }, py::arg("xi"),
      "The bivector Λ = −½(ω I₃ + ρ∧einf) of a twist, as a dense Multivector (exp(Λ) = exp(ξ)).");
}

}  // namespace horopter::python
