// horopter.cga batch functions: (N, k) float64 arrays in, new arrays out, one
// C++ loop per call (no per-element Python call), the GIL released in the loop.
#include <functional>
#include <limits>
#include <map>

#include "cga_bind.hpp"

namespace horopter::python {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The rows of all inputs must agree.
void same_rows(const char* func, std::initializer_list<std::pair<const char*, const Array*>> arrays) {
  const auto& [name0, a0] = *arrays.begin();
  for (const auto& [name, a] : arrays)
    if (a->shape(0) != a0->shape(0))
      throw InvalidArgument(std::string(func) + ": arguments '" + name0 + "' and '" + name +
                                "' must have the same number of rows",
                            {}, std::to_string(a0->shape(0)) + " and " + std::to_string(a->shape(0)));
}

Vec3d row3(const double* p, py::ssize_t i) { return {p[3 * i], p[3 * i + 1], p[3 * i + 2]}; }
void put3(double* p, py::ssize_t i, const Vec3d& v) {
  p[3 * i] = v.x;
  p[3 * i + 1] = v.y;
  p[3 * i + 2] = v.z;
}
template <class E>
E row_entity(const double* p, py::ssize_t i) {
  typename E::Base b;
  for (int k = 0; k < E::Base::size; ++k) b[k] = p[i * E::Base::size + k];
  return E(b);
}
template <class E>
void put_entity(double* p, py::ssize_t i, const E& e) {
  for (int k = 0; k < E::Base::size; ++k) p[i * E::Base::size + k] = e[k];
}
template <class E>
void put_nan(double* p, py::ssize_t i) {
  for (int k = 0; k < E::Base::size; ++k) p[i * E::Base::size + k] = kNaN;
}

/// out row i = f(in row i) for an (N, In) array, into a new (N, Out) array,
/// the GIL released during the loop.
template <py::ssize_t In, py::ssize_t Out, class F>
Array map_rows(py::handle obj, const char* func, const char* arg, F&& f) {
  const Array a = rows(obj, func, arg, In);
  const py::ssize_t n = a.shape(0);
  Array r = new_rows(n, Out);
  const double* in = a.data();
  double* out = r.mutable_data();
  {
    py::gil_scoped_release nogil;
    for (py::ssize_t i = 0; i < n; ++i) f(in + In * i, out + Out * i);
  }
  return r;
}

/// y_i = M x_i M̃ for an (N, 3) array: the motor as a 3×4 matrix once
/// (MotorMatrix), then nine multiply-adds and three additions per point.
Array transform_points_array(const Motor<double>& mo, py::handle points) {
  const MotorMatrix<double> mm(mo);
  return map_rows<3, 3>(points, "transform_points", "points",
                        [&mm](const double* in, double* out) { put3(out, 0, mm(row3(in, 0))); });
}

/// Conversions between (N, k) entity coefficients and (N, 32) dense rows,
/// keyed by the entity class's name.
struct DenseConv {
  int size;
  std::function<void(const double*, double*, py::ssize_t)> to_dense_rows;
  std::function<void(const double*, double*, py::ssize_t, double)> from_dense_rows;
};

template <class E>
DenseConv dense_conv(const char* cls) {
  const std::string name = cls;
  return {E::Base::size,
          [](const double* in, double* out, py::ssize_t n) {
            for (py::ssize_t i = 0; i < n; ++i) {
              const auto d = to_dense(static_cast<const typename E::Base&>(row_entity<E>(in, i)));
              for (int k = 0; k < 32; ++k) out[i * 32 + k] = d[k];
            }
          },
          [name](const double* in, double* out, py::ssize_t n, double tol) {
            for (py::ssize_t i = 0; i < n; ++i) {
              std::array<double, 32> c{};
              for (int k = 0; k < 32; ++k) c[static_cast<std::size_t>(k)] = in[i * 32 + k];
              put_entity(out, i, entity_from_dense<E>(Multivector<double>(c), tol, name));
            }
          }};
}

const std::map<std::string, DenseConv>& dense_convs() {
  static const std::map<std::string, DenseConv> t = {
      {"Point", dense_conv<Point<double>>("Point")},
      {"Sphere", dense_conv<Sphere<double>>("Sphere")},
      {"Plane", dense_conv<Plane<double>>("Plane")},
      {"Line", dense_conv<Line<double>>("Line")},
      {"Circle", dense_conv<Circle<double>>("Circle")},
      {"PointPair", dense_conv<PointPair<double>>("PointPair")},
      {"FlatPoint", dense_conv<FlatPoint<double>>("FlatPoint")},
      {"Rotor", dense_conv<Rotor<double>>("Rotor")},
      {"Translator", dense_conv<Translator<double>>("Translator")},
      {"Motor", dense_conv<Motor<double>>("Motor")}};
  return t;
}

const DenseConv& conv_of(py::handle kind, const char* func) {
  const std::string name = py::str(py::hasattr(kind, "__name__") ? kind.attr("__name__") : kind);
  const auto& t = dense_convs();
  const auto it = t.find(name);
  if (it == t.end())
    throw InvalidArgument(std::string(func) + ": kind must be an entity or versor class of horopter.cga (Point, "
                          "Sphere, Plane, Line, Circle, PointPair, FlatPoint, Rotor, Translator, Motor)",
                          {}, name);
  return it->second;
}

}  // namespace

void bind_cga_batch(py::module_& m) {
  const char* tp_doc =
      "y_i = M x_i M̃ for the rows of points (N, 3): a new (N, 3) float64 array (one C++ loop, the GIL released).";
  m.def("transform_points", &transform_points_array, py::arg("m"), py::arg("points"), tp_doc);
  py::object motor_cls = m.attr("Motor");
  motor_cls.attr("apply_points") =
      py::cpp_function(&transform_points_array, py::name("apply_points"), py::is_method(motor_cls),
                       py::arg("points"), tp_doc);

  m.def(
      "conformal_points",
      [](py::handle x) {
        return map_rows<3, 5>(x, "conformal_points", "x",
                              [](const double* in, double* out) { put_entity(out, 0, point(row3(in, 0))); });
      },
      py::arg("x"), "The conformal points of the rows of x (N, 3): (N, 5) coefficients [e1, e2, e3, e0, einf].");
  m.def(
      "euclidean_points",
      [](py::handle x) {
        return map_rows<5, 3>(x, "euclidean_points", "points", [](const double* in, double* out) {
          const Point<double> p = row_entity<Point<double>>(in, 0);
          put3(out, 0, p.weight() == 0.0 ? Vec3d{kNaN, kNaN, kNaN} : p.euclidean());
        });
      },
      py::arg("points"), "The Euclidean positions (N, 3) of conformal points (N, 5); NaN rows for weight 0.");
  m.def(
      "spheres_through",
      [](py::handle a, py::handle b, py::handle c, py::handle d) {
        const Array A = rows(a, "spheres_through", "a", 3), B = rows(b, "spheres_through", "b", 3),
                    C = rows(c, "spheres_through", "c", 3), D = rows(d, "spheres_through", "d", 3);
        same_rows("spheres_through", {{"a", &A}, {"b", &B}, {"c", &C}, {"d", &D}});
        const py::ssize_t n = A.shape(0);
        Array r = new_rows(n, 5);
        const double *pa = A.data(), *pb = B.data(), *pc = C.data(), *pd = D.data();
        double* out = r.mutable_data();
        py::gil_scoped_release nogil;
        for (py::ssize_t i = 0; i < n; ++i) {
          const auto s = sphere_through(point(row3(pa, i)), point(row3(pb, i)), point(row3(pc, i)), point(row3(pd, i)));
          if (s) put_entity(out, i, *s);
          else put_nan<Sphere<double>>(out, i);
        }
        return r;
      },
      py::arg("a"), py::arg("b"), py::arg("c"), py::arg("d"),
      "The spheres through the rows of a, b, c, d (each (N, 3)): (N, 5) Sphere coefficients, NaN rows where the "
      "points are coplanar (sphere_through gives None).");
  m.def(
      "sphere_centres_radii",
      [](py::handle s) {
        const Array S = rows(s, "sphere_centres_radii", "spheres", 5);
        const py::ssize_t n = S.shape(0);
        Array c = new_rows(n, 3);
        Array r(n);
        const double* in = S.data();
        double *pc = c.mutable_data(), *pr = r.mutable_data();
        {
          py::gil_scoped_release nogil;
          for (py::ssize_t i = 0; i < n; ++i) {
            const Sphere<double> sp = row_entity<Sphere<double>>(in, i);
            if (sp.is_plane()) {
              put3(pc, i, {kNaN, kNaN, kNaN});
              pr[i] = kNaN;
            } else {
              put3(pc, i, sp.centre());
              pr[i] = sp.radius();
            }
          }
        }
        return py::make_tuple(c, r);
      },
      py::arg("spheres"),
      "(centres (N, 3), signed radii (N,)) of sphere coefficients (N, 5); NaN for flat spheres (planes).");
  m.def(
      "meet_spheres",
      [](py::handle a, py::handle b) {
        const Array A = rows(a, "meet_spheres", "a", 5), B = rows(b, "meet_spheres", "b", 5);
        same_rows("meet_spheres", {{"a", &A}, {"b", &B}});
        const py::ssize_t n = A.shape(0);
        Array r = new_rows(n, 10);
        const double *pa = A.data(), *pb = B.data();
        double* out = r.mutable_data();
        py::gil_scoped_release nogil;
        for (py::ssize_t i = 0; i < n; ++i) {
          const Sphere<double> s1 = row_entity<Sphere<double>>(pa, i), s2 = row_entity<Sphere<double>>(pb, i);
          const auto c = (s1.is_plane() || s2.is_plane()) ? std::nullopt : meet(s1, s2);
          if (c) put_entity(out, i, *c);
          else put_nan<Circle<double>>(out, i);
        }
        return r;
      },
      py::arg("a"), py::arg("b"),
      "meet(Sphere, Sphere) row by row of sphere coefficients (N, 5): (N, 10) Circle coefficients, NaN rows for "
      "concentric (or flat) spheres.");
  m.def(
      "circle_centres_normals_radii",
      [](py::handle c) {
        const Array C = rows(c, "circle_centres_normals_radii", "circles", 10);
        const py::ssize_t n = C.shape(0);
        Array ce = new_rows(n, 3), no = new_rows(n, 3);
        Array r(n);
        const double* in = C.data();
        double *pc = ce.mutable_data(), *pn = no.mutable_data(), *pr = r.mutable_data();
        {
          py::gil_scoped_release nogil;
          for (py::ssize_t i = 0; i < n; ++i) {
            const Circle<double> ci = row_entity<Circle<double>>(in, i);
            if (ci.is_line() || !is_finite(ci)) {
              put3(pc, i, {kNaN, kNaN, kNaN});
              put3(pn, i, {kNaN, kNaN, kNaN});
              pr[i] = kNaN;
            } else {
              put3(pc, i, ci.centre());
              put3(pn, i, ci.normal());
              pr[i] = ci.radius();
            }
          }
        }
        return py::make_tuple(ce, no, r);
      },
      py::arg("circles"),
      "(centres (N, 3), unit normals (N, 3), signed radii (N,)) of circle coefficients (N, 10); NaN for lines.");
  m.def(
      "dense_product",
      [](py::handle a, py::handle b, const std::string& op) {
        using MV = Multivector<double>;
        std::function<MV(const MV&, const MV&)> f;
        if (op == "geometric") f = [](const MV& x, const MV& y) { return x * y; };
        else if (op == "outer") f = [](const MV& x, const MV& y) { return x ^ y; };
        else if (op == "left_contraction") f = [](const MV& x, const MV& y) { return x | y; };
        else if (op == "right_contraction") f = [](const MV& x, const MV& y) { return rc(x, y); };
        else
          throw InvalidArgument("dense_product: op must be geometric, outer, left_contraction or right_contraction",
                                {}, op);
        const Array A = rows(a, "dense_product", "a", 32), B = rows(b, "dense_product", "b", 32);
        same_rows("dense_product", {{"a", &A}, {"b", &B}});
        const py::ssize_t n = A.shape(0);
        Array r = new_rows(n, 32);
        const double *pa = A.data(), *pb = B.data();
        double* out = r.mutable_data();
        py::gil_scoped_release nogil;
        for (py::ssize_t i = 0; i < n; ++i) {
          std::array<double, 32> x{}, y{};
          for (int k = 0; k < 32; ++k) {
            x[static_cast<std::size_t>(k)] = pa[i * 32 + k];
            y[static_cast<std::size_t>(k)] = pb[i * 32 + k];
          }
          const MV z = f(MV(x), MV(y));
          for (int k = 0; k < 32; ++k) out[i * 32 + k] = z[k];
        }
        return r;
      },
      py::arg("a"), py::arg("b"), py::arg("op") = "geometric",
      "Row-by-row product of dense multivectors a, b (N, 32): op = geometric, outer, left_contraction or "
      "right_contraction; a new (N, 32) array.");
  m.def(
      "to_dense",
      [](py::handle coeffs, py::handle kind) {
        const DenseConv& cv = conv_of(kind, "to_dense");
        const Array A = rows(coeffs, "to_dense", "coeffs", cv.size);
        Array r = new_rows(A.shape(0), 32);
        const double* in = A.data();
        double* out = r.mutable_data();
        py::gil_scoped_release nogil;
        cv.to_dense_rows(in, out, A.shape(0));
        return r;
      },
      py::arg("coeffs"), py::arg("kind"),
      "Dense rows (N, 32) of entity coefficients (N, k) of the class `kind` (e.g. horopter.cga.Sphere).");
  m.def(
      "from_dense",
      [](py::handle dense, py::handle kind, double tol) {
        const DenseConv& cv = conv_of(kind, "from_dense");
        const Array A = rows(dense, "from_dense", "dense", 32);
        Array r = new_rows(A.shape(0), cv.size);
        cv.from_dense_rows(A.data(), r.mutable_data(), A.shape(0), tol);
        return r;
      },
      py::arg("dense"), py::arg("kind"), py::arg("tol") = 0.0,
      "Entity coefficients (N, k) of dense rows (N, 32); InvalidArgument when a row has a blade the class does not "
      "store above tol.");
}

}  // namespace horopter::python
