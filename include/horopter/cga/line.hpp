#pragma once
/// @file
/// Line<T>: the OPNS line L = a∧b∧e∞ (Table 1: L* = e∞∧a∧b, the same
/// trivector). For normalised points
///
///     L = (a∧b)_E ∧ e∞ − u∧e0∧e∞,   u = b − a,
///
/// so the e_i∧e0∧e∞ coefficients hold −u and the Euclidean bivector a∧b the
/// moment m = a × b = p × u (Plücker coordinates (u, m)).

#include <cmath>

#include "horopter/cga/point.hpp"

namespace horopter::cga {

template <class T = double>
class Line : public Mv<T, blades::line> {
 public:
  using Base = Mv<T, blades::line>;
  constexpr Line() = default;
  constexpr explicit Line(const Base& m) : Base(m) {}

  /// Direction u (not normalised; |u| is the line's weight).
  [[nodiscard]] constexpr Vec3<T> direction_raw() const {
    return {-this->template get<blades::e1 | blades::e0inf>(), -this->template get<blades::e2 | blades::e0inf>(),
            -this->template get<blades::e3 | blades::e0inf>()};
  }
  /// The line with direction u (its orientation and weight) and moment
  /// m = p × u (Plücker coordinates).
  static constexpr Line from_plucker(const Vec3<T>& u, const Vec3<T>& m) {
    // slots [e12∞, e13∞, e23∞, e10∞, e20∞, e30∞]
    return Line(Base({m.z, -m.y, m.x, -u.x, -u.y, -u.z}));
  }
  /// Unit direction (orientation: line_through(a, b) runs from a to b).
  [[nodiscard]] Vec3<T> direction() const { return normalized(direction_raw()); }
  /// Moment m = p × û for any point p on the line (unit direction).
  [[nodiscard]] Vec3<T> moment() const {
    const Vec3<T> m{this->template get<blades::e23inf>(), -this->template get<blades::e13inf>(),
                    this->template get<blades::e12inf>()};
    return m / norm(direction_raw());
  }
  /// The point of the line closest to the origin: û × m.
  [[nodiscard]] Vec3<T> closest_point_to_origin() const { return cross(direction(), moment()); }
  /// The point of the line closest to x.
  [[nodiscard]] Vec3<T> closest_point(const Vec3<T>& x) const {
    const Vec3<T> u = direction(), p = closest_point_to_origin();
    return p + u * dot(x - p, u);
  }
  /// Distance from x to the line.
  [[nodiscard]] T distance(const Vec3<T>& x) const { return norm(x - closest_point(x)); }
};

/// L = a∧b∧e∞, directed from a to b.
template <class T>
constexpr Line<T> line_through(const Point<T>& a, const Point<T>& b) {
  using B = typename Point<T>::Base;
  return Line<T>(((static_cast<const B&>(a) ^ static_cast<const B&>(b)) ^ einf<T>()).template project<blades::line>());
}
/// The line through p with direction u.
template <class T>
constexpr Line<T> line(const Vec3<T>& p, const Vec3<T>& u) { return line_through(point(p), point(p + u)); }

using Lined = Line<double>;
using Linef = Line<float>;

}  // namespace horopter::cga
