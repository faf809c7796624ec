#pragma once
/// @file
/// Versor action: an even versor V (rotor, translator, motor, dilator) acts
/// as X′ = V X V⁻¹; an odd versor (reflection in a plane or sphere, e+) as
/// X′ = V X̂ V⁻¹, so a vector goes to −V X V⁻¹. V⁻¹ = Ṽ/⟨VṼ⟩₀, so
/// non-normalised versors act correctly too (the galgebra#462 trap).
///
/// The result type can hold the result: it is computed at compile time from
/// the blades that V X V⁻¹ can have (the product tables, restricted to X's
/// grades). When they are all among X's own blades the result has X's type
/// (motors keep planes planes and lines lines); otherwise the entity type of
/// that grade that holds them: an inversion maps a Plane to a Sphere (a
/// sphere through the centre, or a plane: the round-or-flat type), a Line to
/// a Circle, a FlatPoint to a PointPair; other sets come back as Mv<T, S>.
/// No blade is dropped. Points are renormalised to weight 1 (the image must
/// be finite, asserted in debug builds; invert() of a point returns
/// std::nullopt for the centre, which goes to infinity).

#include <cassert>
#include <cmath>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>

#include "horopter/cga/meet.hpp"
#include "horopter/cga/motor.hpp"
#include "horopter/cga/mv.hpp"
#include "horopter/cga/point.hpp"
#include "horopter/error.hpp"

namespace horopter::cga {

namespace detail {
template <class X, class = void>
struct entity_base {
  using type = X;
};
template <class X>
struct entity_base<X, std::void_t<typename X::Base>> {
  using type = typename X::Base;
};

/// The grades present in a blade set, as a blade set of all blades of them.
constexpr BladeSet grades_of(BladeSet s) {
  BladeSet g = 0;
  for (int k = 0; k <= 5; ++k)
    if ((s & grade_set(k)) != 0) g |= grade_set(k);
  return g;
}

/// The type of V X V⁻¹ for versor base VB and operand type X.
template <class VB, class X>
struct versor_image {
  using XB = typename entity_base<X>::type;
  using T = typename XB::Scalar;
  static constexpr BladeSet product_set =
      decltype((std::declval<const VB&>() * std::declval<const XB&>()) * std::declval<const VB&>())::set;
  static constexpr BladeSet set = product_set & grades_of(XB::set);
  using type = std::conditional_t<
      (set & ~XB::set) == 0, X,
      std::conditional_t<
          (set & ~blades::vector) == 0, Sphere<T>,
          std::conditional_t<(set & ~blades::bivector) == 0, PointPair<T>,
                             std::conditional_t<(set & ~blades::trivector) == 0, Circle<T>, Mv<T, set>>>>>;
};
}  // namespace detail

/// The type apply(V, X) returns.
template <class V, class X>
using versor_image_t = typename detail::versor_image<typename detail::entity_base<V>::type, X>::type;

/// V X V⁻¹ (even V) or V X̂ V⁻¹ (odd V), as the type that holds it.
template <class V, class X>
constexpr versor_image_t<V, X> apply(const V& versor, const X& x) {
  using VB = typename detail::entity_base<V>::type;
  using XB = typename detail::entity_base<X>::type;
  using R = versor_image_t<V, X>;
  using RB = typename detail::entity_base<R>::type;
  using T = typename XB::Scalar;
  const VB& v = versor;
  const XB& xb = x;
  constexpr bool even = (VB::set & ~blades::even) == 0;
  constexpr bool odd = (VB::set & ~blades::odd) == 0;
  static_assert(even || odd, "apply(): a versor is either even or odd");
  const VB vinv = versor_inverse(v);
  RB r;
  if constexpr (even) {
    r = ((v * xb) * vinv).template project<RB::set>();
  } else {
    r = ((v * involute(xb)) * vinv).template project<RB::set>();
  }
  if constexpr (std::is_same_v<R, Point<T>>) {
    assert(r[3] != T(0) && "apply: the image of the point is at infinity (use invert(), which reports it)");
    return Point<T>(r).normalized();
  } else if constexpr (std::is_same_v<R, RB>) {
    return r;
  } else {
    return R(r);
  }
}

/// Reflection of X in a plane (the plane is the odd versor); keeps X's type.
template <class T, class X>
constexpr versor_image_t<Plane<T>, X> reflect(const Plane<T>& p, const X& x) { return apply(p, x); }

/// Inversion of X in a sphere (reflection in the sphere, an odd versor):
/// distance r from the centre goes to ρ²/r. Planes become spheres (through
/// the centre) or stay planes (through the centre): a Sphere; lines become
/// circles through the centre: a Circle; circles and spheres through the
/// centre become lines and planes (Circle::is_line, Sphere::is_plane).
template <class T, class X>
constexpr versor_image_t<Sphere<T>, X> invert(const Sphere<T>& s, const X& x) { return apply(s, x); }

/// Inversion of a point; std::nullopt for the sphere's centre (it goes to
/// the point at infinity): |x − c| <= 64 ε |c| or exactly the centre.
template <class T>
constexpr std::optional<Point<T>> invert(const Sphere<T>& s, const Point<T>& x) {
  const Vec3<T> c = s.centre(), y = x.euclidean();
  const Vec3<T> d = y - c;
  constexpr T k64 = T(64) * std::numeric_limits<T>::epsilon();
  if (!(dot(d, d) > k64 * k64 * dot(c, c))) return std::nullopt;
  return apply(s, x);
}

/// The dilator about the origin by factor λ > 0: D = exp(½ ln λ e0∧e∞) =
/// cosh(½ ln λ) + sinh(½ ln λ) e0∧e∞ (D e∞ D̃ = λ e∞, so x ↦ λx).
/// @throws horopter::InvalidArgument unless 0 < λ < ∞.
template <class T>
Mv<T, blades::dilator> dilator(T factor) {
  if (!(factor > T(0)) || !std::isfinite(factor))
    throw InvalidArgument("dilator: the factor must be finite and > 0", {}, std::to_string(factor));
  const T h = T(0.5) * std::log(factor);
  return Mv<T, blades::dilator>({std::cosh(h), std::sinh(h)});
}
/// Dilation about centre c: T_c D T_c⁻¹.
template <class T>
auto dilator(const Vec3<T>& centre, T factor) {
  const Translator<T> tc(centre);
  using TB = typename Translator<T>::Base;
  return (static_cast<const TB&>(tc) * dilator(factor)) * ~static_cast<const TB&>(tc);
}

/// The transversor exp(f∧e0) = 1 + f∧e0 ((f∧e0)² = 0): inversion ∘
/// translation by f ∘ inversion.
template <class T>
constexpr Mv<T, blades::transversor> transversor(const Vec3<T>& f) {
  return Mv<T, blades::transversor>({T(1), f.x, f.y, f.z});
}

/// Orthogonal projection of a point onto a plane: x − (n·x − d) n.
template <class T>
Point<T> project(const Point<T>& x, const Plane<T>& p) {
  const Vec3<T> e = x.euclidean();
  return point(e - p.normal() * p.signed_distance(e));
}
/// Projection of a point onto a sphere: c + ρ (x − c)/|x − c| (the nearer of
/// the two points where the line through x and the centre meets the sphere).
template <class T>
Point<T> project(const Point<T>& x, const Sphere<T>& s) {
  const Vec3<T> c = s.centre();
  return point(c + normalized(x.euclidean() - c) * s.radius());
}

}  // namespace horopter::cga
