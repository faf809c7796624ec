#pragma once
/// @file
/// 2D retinotopic maps of the primate visual cortex (paper Sec. 3.1):
///
/// - LogMap:      w = k log(z + a)                          (Eq. 4)
/// - DipoleMap:   w = k log((z + a)/(z + b))                (Eq. 5)
/// - WedgeMap:    η_k(r e^{iθ}) = r e^{iΘ_k(θ)}, areas V1, V2, V3  (Eqs. 6–7)
/// - WedgeDipoleMap: the dipole map applied after the wedge map (the
///   "wedge–dipole model", Balasubramanian et al., as the paper describes it)
/// - SemiLogPolarMap: Eq. 4 applied to the modulus, u = k ln(|z| + a),
///   v = arg(z)·m — the form cv::warpPolar(WARP_POLAR_LOG) samples (OpenCV
///   4.6: r = exp(u/k) − 1, i.e. a = 1, k = dsize.width / ln(maxRadius),
///   angle along the rows, m = dsize.height / 2π, arg ∈ [0, 2π)).
///
/// All maps are z ↦ w on complex numbers (std::complex<T>); z is the
/// retinal position relative to the fovea (image pixels, x right, y down), w
/// the cortical position. forward() and inverse() return NaN outside their
/// domain (stated per map); inside it inverse(forward(z)) = z and
/// forward(inverse(w)) = w up to rounding.
///
/// The wedge map is defined on the right hemifield θ ∈ [−π/2, π/2] (Eq. 7;
/// θ = 0 belongs to the upper half, "0+"). Hemifields mirrors it for a full
/// visual field: the left hemifield (Re z < 0) is mapped as −conj(F(−conj z)),
/// so the two hemispheres lie side by side (Re w ≤ 0 and Re w > 0 when F maps
/// the right hemifield into Re w ≤ 0, as the dipole maps do for 0 < a < b).

#include <cmath>
#include <complex>
#include <limits>
#include <numbers>

#include "horopter/error.hpp"

namespace horopter::binocular {

template <class T>
using Complex = std::complex<T>;

namespace detail {
template <class T>
constexpr Complex<T> cnan() {
  return {std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::quiet_NaN()};
}
template <class T>
bool cfinite(const Complex<T>& z) { return std::isfinite(z.real()) && std::isfinite(z.imag()); }
}  // namespace detail

/// Eq. 4: w = k log(z + a), principal log. Domain: z ≠ −a; inverse: |Im w| < kπ.
template <class T = double>
struct LogMap {
  T k = 1, a = 1;
  [[nodiscard]] Complex<T> forward(const Complex<T>& z) const {
    const Complex<T> q = z + a;
    if (q == Complex<T>(0)) return detail::cnan<T>();
    return k * std::log(q);
  }
  [[nodiscard]] Complex<T> inverse(const Complex<T>& w) const { return std::exp(w / k) - a; }
};

/// Eq. 4 applied to |z| (semi-log polar): w = k ln(|z| + a) + i m arg(z),
/// arg ∈ [0, 2π). OpenCV's WARP_POLAR_LOG with a = 1. Domain: all z
/// (a > 0); inverse: Re w ≥ k ln a, Im w ∈ [0, 2πm).
template <class T = double>
struct SemiLogPolarMap {
  T k = 1, a = 1, m = 1;
  [[nodiscard]] Complex<T> forward(const Complex<T>& z) const {
    T th = std::atan2(z.imag(), z.real());
    if (th < 0) th += T(2) * std::numbers::pi_v<T>;
    return {k * std::log(std::abs(z) + a), m * th};
  }
  [[nodiscard]] Complex<T> inverse(const Complex<T>& w) const {
    const T r = std::exp(w.real() / k) - a;
    if (!(r >= 0)) return detail::cnan<T>();
    return std::polar(r, w.imag() / m);
  }
  /// The map cv::warpPolar(WARP_POLAR_LOG) uses for dsize and maxRadius.
  static SemiLogPolarMap opencv(int width, int height, T max_radius) {
    return {T(width) / std::log(max_radius), T(1), T(height) / (T(2) * std::numbers::pi_v<T>)};
  }
};

/// Eq. 5: w = k log((z + a)/(z + b)), a ≠ b. Inverse z = (a − b q)/(q − 1),
/// q = e^{w/k}. Domain: z ∉ {−a, −b}; inverse: |Im w| < kπ, w ≠ 0.
template <class T = double>
struct DipoleMap {
  T k = 1, a = 1, b = 100;
  [[nodiscard]] Complex<T> forward(const Complex<T>& z) const {
    const Complex<T> num = z + a, den = z + b;
    if (num == Complex<T>(0) || den == Complex<T>(0)) return detail::cnan<T>();
    return k * std::log(num / den);
  }
  [[nodiscard]] Complex<T> inverse(const Complex<T>& w) const {
    const Complex<T> q = std::exp(w / k);
    if (q == Complex<T>(1)) return detail::cnan<T>();
    return (a - b * q) / (q - T(1));
  }
};

/// Eqs. 6–7: the wedge map of area V1, V2 or V3 with shears α1, α2, α3 > 0.
/// Domain: the right hemifield θ = arg z ∈ [−π/2, π/2] (θ = 0 counts as 0+).
/// Images (with A_k = α_k π/2): V1 |Θ| ≤ A1; V2 upper (0 ≤ θ) Θ ∈ [A1, A1 + A2],
/// lower Θ ∈ [−A1 − A2, −A1]; V3 upper [A1 + A2, A1 + A2 + A3], lower its
/// mirror. inverse() decides the half by the sign of Θ (V2, V3).
template <class T = double>
struct WedgeMap {
  T alpha1 = T(1) / 3, alpha2 = T(1) / 3, alpha3 = T(1) / 3;
  int area = 1;
  static constexpr T half_pi = std::numbers::pi_v<T> / 2;

  /// Θ_k(θ) of Eq. 7.
  [[nodiscard]] T theta_k(T th) const {
    const T t1p = alpha1 * half_pi, t1m = -alpha1 * half_pi;  // Θ1(±π/2)
    const bool upper = th >= 0;
    switch (area) {
      case 1: return alpha1 * th;
      case 2: return upper ? -alpha2 * (th - half_pi) + t1p : -alpha2 * (th + half_pi) + t1m;
      default: {
        const T t2p = alpha2 * half_pi + t1p, t2m = -alpha2 * half_pi + t1m;  // Θ2(0±)
        return upper ? alpha3 * th + t2p : alpha3 * th + t2m;
      }
    }
  }
  [[nodiscard]] T theta_inverse(T big) const {
    const T t1p = alpha1 * half_pi, t1m = -alpha1 * half_pi;
    const bool upper = big >= 0;
    switch (area) {
      case 1: return big / alpha1;
      case 2: return upper ? half_pi - (big - t1p) / alpha2 : -half_pi - (big - t1m) / alpha2;
      default: {
        const T t2p = alpha2 * half_pi + t1p, t2m = -alpha2 * half_pi + t1m;
        return upper ? (big - t2p) / alpha3 : (big - t2m) / alpha3;
      }
    }
  }
  [[nodiscard]] Complex<T> forward(const Complex<T>& z) const {
    const T th = std::atan2(z.imag(), z.real());
    if (!(std::fabs(th) <= half_pi)) return detail::cnan<T>();
    return std::polar(std::abs(z), theta_k(th));
  }
  [[nodiscard]] Complex<T> inverse(const Complex<T>& w) const {
    const T big = std::atan2(w.imag(), w.real());
    const T th = theta_inverse(big);
    if (!(std::fabs(th) <= half_pi * (T(1) + T(8) * std::numeric_limits<T>::epsilon()))) return detail::cnan<T>();
    return std::polar(std::abs(w), th);
  }
};

/// The wedge–dipole model: w = D(η_k(z)), D the dipole map of Eq. 5.
template <class T = double>
struct WedgeDipoleMap {
  WedgeMap<T> wedge;
  DipoleMap<T> dipole;
  [[nodiscard]] Complex<T> forward(const Complex<T>& z) const {
    const Complex<T> e = wedge.forward(z);
    return detail::cfinite(e) ? dipole.forward(e) : e;
  }
  [[nodiscard]] Complex<T> inverse(const Complex<T>& w) const {
    const Complex<T> e = dipole.inverse(w);
    return detail::cfinite(e) ? wedge.inverse(e) : e;
  }
};

/// A hemifield map F (right hemifield -> Re w ≤ 0) extended to the full
/// field by mirroring: z with Re z < 0 goes to −conj(F(−conj z)).
template <class Map>
struct Hemifields {
  Map map;
  template <class T>
  [[nodiscard]] Complex<T> forward(const Complex<T>& z) const {
    if (z.real() >= 0) return map.forward(z);
    return -std::conj(map.forward(-std::conj(z)));
  }
  template <class T>
  [[nodiscard]] Complex<T> inverse(const Complex<T>& w) const {
    if (w.real() <= 0) return map.inverse(w);
    return -std::conj(map.inverse(-std::conj(w)));
  }
};

}  // namespace horopter::binocular
