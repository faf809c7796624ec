#pragma once
/// @file
/// Versor action (DESIGN.md): an even versor V (rotor, translator, motor,
/// dilator) acts as X′ = V X V⁻¹; an odd versor (reflection in a plane or
/// sphere, e+) as X′ = V X̂ V⁻¹, so a vector goes to −V X V⁻¹. The result
/// has the operand's own type; points are renormalised to weight 1.
/// V⁻¹ = Ṽ/⟨VṼ⟩₀, so non-normalised versors act correctly too (the
/// galgebra#462 trap).

#include <type_traits>

#include "horopter/cga/meet.hpp"
#include "horopter/cga/motor.hpp"
#include "horopter/cga/mv.hpp"
#include "horopter/cga/point.hpp"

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
}  // namespace detail

/// V X V⁻¹ (even V) or V X̂ V⁻¹ (odd V), returned as X's type.
template <class V, class X>
constexpr X apply(const V& versor, const X& x) {
  using VB = typename detail::entity_base<V>::type;
  using XB = typename detail::entity_base<X>::type;
  const VB& v = versor;
  const XB& xb = x;
  constexpr bool even = (VB::set & ~blades::even) == 0;
  constexpr bool odd = (VB::set & ~blades::odd) == 0;
  static_assert(even || odd, "apply(): a versor is either even or odd");
  const VB vinv = versor_inverse(v);
  XB r;
  if constexpr (even) {
    r = ((v * xb) * vinv).template project<XB::set>();
  } else {
    r = ((v * involute(xb)) * vinv).template project<XB::set>();
  }
  if constexpr (std::is_same_v<X, Point<typename XB::Scalar>>) {
    return Point<typename XB::Scalar>(r).normalized();
  } else if constexpr (std::is_same_v<X, XB>) {
    return r;
  } else {
    return X(r);
  }
}

/// Reflection of X in a plane (the plane is the odd versor).
template <class T, class X>
constexpr X reflect(const Plane<T>& p, const X& x) { return apply(p, x); }

/// Inversion of X in a sphere (reflection in the sphere, an odd versor).
/// Reflection in e+ is inversion in the unit sphere at the origin: distance
/// r from the centre goes to ρ²/r.
template <class T, class X>
constexpr X invert(const Sphere<T>& s, const X& x) { return apply(s, x); }

/// The dilator about the origin by factor λ > 0: D = exp(½ ln λ e0∧e∞) =
/// cosh(½ ln λ) + sinh(½ ln λ) e0∧e∞ (D e∞ D̃ = λ e∞, so x ↦ λx).
template <class T>
Mv<T, blades::dilator> dilator(T factor) {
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
