#pragma once
/// @file
/// Meets (intersections). The IPNS entities (spheres, planes) and the duals
/// of the OPNS ones wedge to their intersection (DESIGN.md: s1∧s2 is their
/// circle, s1∧s2∧s3 a point pair, π∧s a circle); undual() turns the result
/// into the OPNS entity:
///
///     meet(A, B) = undual(dual(A) ∧ dual(B))      (general, through duals)
///
/// The scale (and orientation) of a meet is whatever the wedge gives; the
/// extractors of the entities divide it out. Typed overloads: sphere∩sphere,
/// plane∩sphere → Circle; circle∩sphere, circle∩plane, line∩sphere, three
/// spheres → PointPair; plane∩plane → Line; line∩plane → FlatPoint. An empty intersection comes
/// back imaginary (radius_squared() < 0, points() == nullopt); tangent
/// spheres give a zero-radius circle or a degenerate (tangent) point pair.

#include "horopter/cga/circle.hpp"
#include "horopter/cga/flat_point.hpp"
#include "horopter/cga/line.hpp"
#include "horopter/cga/plane.hpp"
#include "horopter/cga/point_pair.hpp"
#include "horopter/cga/sphere.hpp"

namespace horopter::cga {

/// The general meet through duals of two OPNS multivectors.
template <class T, BladeSet A, BladeSet B>
constexpr auto meet(const Mv<T, A>& a, const Mv<T, B>& b) {
  return undual(dual(a) ^ dual(b));
}

namespace detail {
template <class X>
constexpr const typename X::Base& base(const X& x) { return x; }
}  // namespace detail

/// Circle where two spheres meet: undual(s1∧s2).
template <class T>
constexpr Circle<T> meet(const Sphere<T>& s1, const Sphere<T>& s2) {
  return Circle<T>(undual(detail::base(s1) ^ detail::base(s2)).template project<blades::trivector>());
}
/// Circle where a plane meets a sphere: undual(π∧s).
template <class T>
constexpr Circle<T> meet(const Plane<T>& p, const Sphere<T>& s) {
  return Circle<T>(undual(detail::base(p) ^ detail::base(s)).template project<blades::trivector>());
}
template <class T>
constexpr Circle<T> meet(const Sphere<T>& s, const Plane<T>& p) { return meet(p, s); }
/// Point pair where a circle meets a sphere: undual(dual(C)∧s).
template <class T>
constexpr PointPair<T> meet(const Circle<T>& c, const Sphere<T>& s) {
  return PointPair<T>(undual(dual(detail::base(c)) ^ detail::base(s)).template project<blades::bivector>());
}
/// Point pair where a circle meets a plane: undual(dual(C)∧π).
template <class T>
constexpr PointPair<T> meet(const Circle<T>& c, const Plane<T>& p) {
  return PointPair<T>(undual(dual(detail::base(c)) ^ detail::base(p)).template project<blades::bivector>());
}
/// Point pair where a line meets a sphere: undual(dual(L)∧s).
template <class T>
constexpr PointPair<T> meet(const Line<T>& l, const Sphere<T>& s) {
  return PointPair<T>(undual(dual(detail::base(l)) ^ detail::base(s)).template project<blades::bivector>());
}
/// Point pair where three spheres meet: undual(s1∧s2∧s3).
template <class T>
constexpr PointPair<T> meet(const Sphere<T>& s1, const Sphere<T>& s2, const Sphere<T>& s3) {
  return PointPair<T>(
      undual((detail::base(s1) ^ detail::base(s2)) ^ detail::base(s3)).template project<blades::bivector>());
}
/// Line where two planes meet: undual(π1∧π2).
template <class T>
constexpr Line<T> meet(const Plane<T>& p1, const Plane<T>& p2) {
  return Line<T>(undual(detail::base(p1) ^ detail::base(p2)).template project<blades::line>());
}
/// Flat point where a line meets a plane: undual(dual(L)∧π). Its weight is
/// zero when the line is parallel to the plane.
template <class T>
constexpr FlatPoint<T> meet(const Line<T>& l, const Plane<T>& p) {
  return FlatPoint<T>(undual(dual(detail::base(l)) ^ detail::base(p)).template project<blades::flat_point>());
}

}  // namespace horopter::cga
