#pragma once
// JSON encoding of the core's types for the C++ reference programs of the
// Python tests (cxx_reference.cpp, cxx_reference_modules.cpp).
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>

#include "horopter/cga.hpp"

namespace horopter::pytest_reference {

using namespace horopter::cga;  // NOLINT(google-build-using-namespace)
using nlohmann::json;

template <class E>
json ent(const char* type, const E& e) {
  json c = json::array();
  for (int i = 0; i < E::Base::size; ++i) c.push_back(e[i]);
  return json{{"type", type}, {"coeffs", c}};
}
inline json J(const Point<double>& x) { return ent("Point", x); }
inline json J(const Sphere<double>& x) { return ent("Sphere", x); }
inline json J(const Plane<double>& x) { return ent("Plane", x); }
inline json J(const Line<double>& x) { return ent("Line", x); }
inline json J(const Circle<double>& x) { return ent("Circle", x); }
inline json J(const PointPair<double>& x) { return ent("PointPair", x); }
inline json J(const FlatPoint<double>& x) { return ent("FlatPoint", x); }
inline json J(const Rotor<double>& x) { return ent("Rotor", x); }
inline json J(const Translator<double>& x) { return ent("Translator", x); }
inline json J(const Motor<double>& x) { return ent("Motor", x); }
inline json J(double x) { return x; }
inline json J(const Vec3d& v) { return json::array({v.x, v.y, v.z}); }
inline json J(const Twist<double>& t) {
  json a = json::array();
  for (int i = 0; i < 6; ++i) a.push_back(t[i]);
  return a;
}
template <std::size_t N>
json J(const std::array<double, N>& a) {
  return json(a);
}
template <int R, int C>
json J(const Mat<double, R, C>& m) {
  json rows = json::array();
  for (int i = 0; i < R; ++i) {
    json r = json::array();
    for (int j = 0; j < C; ++j) r.push_back(m(i, j));
    rows.push_back(r);
  }
  return rows;
}
template <class A, class B>
json J(const std::pair<A, B>& p) {
  return json::array({J(p.first), J(p.second)});
}
template <class X>
json J(const std::optional<X>& o) {
  return o ? J(*o) : json(nullptr);
}

/// Appends {"op", "args", "result"}.
inline void add(json& cases, const std::string& op, json args, json result) {
  cases.push_back(json{{"op", op}, {"args", std::move(args)}, {"result", std::move(result)}});
}

/// The cases of horopter.binocular and horopter.stereo (cxx_reference_modules.cpp;
/// a no-op when those modules are not built).
void add_module_cases(json& cases);

}  // namespace horopter::pytest_reference
