#pragma once
/// @file
/// Binocular (bispherical) coordinates (σ, τ, κ) — the paper's 3D log-polar
/// model of visual space (Sec. 3.2, Fig. 4), made precise (docs/binocular.md, docs/frames.md).
///
/// Head frame H (rig.hpp), foci LC = (−a, 0, 0), RC = (a, 0, 0), a = ρ0 = B/2.
/// For a point P = (x, y, z), ρ = √(y² + z²) its distance to the baseline axis:
///
///     σ = angle LC–P–RC = atan2(2aρ, x² + ρ² − a²)            ∈ [0, π]
///     τ = ln(|P − RC| / |P − LC|) = ½ ln(((x−a)² + ρ²)/((x+a)² + ρ²))
///     κ = atan2(−y, z)                                         ∈ (−π, π]
///
/// and back, with D = cosh τ − cos σ:
///
///     x = −a sinh τ / D,  ρ = a sin σ / D,  y = −ρ sin κ,  z = ρ cos κ
///
/// (D evaluated as 2 sinh²(τ/2) + 2 sin²(σ/2), which does not cancel for
/// distant points).
///
/// σ is constant on the horopter circles of a pencil sphere's arc (inscribed
/// angle theorem: σ on one arc, π − σ on the other) and on the torus they
/// sweep about the baseline; τ is constant on the Apollonian spheres about
/// LC, RC; κ on the planes π_κ through the baseline.
///
/// Inversion about LC with radius k (reflection in the sphere (LC, k), i.e.
/// e+ conjugated by the translator to LC and a dilator by k) sends P to P′
/// with |P′ − RC′| = (k²/B) e^τ and with the angle at RC′ between P′ − RC′ and
/// the axis toward LC equal to σ, azimuth κ unchanged: (ln|P′ − RC′|, σ, κ)
/// are spherical log-polar coordinates around RC′ = LC + (k²/B) x̂.
///
/// Domain: the raw functions (binocular_from_head, head_from_binocular) do
/// no checks and are valid off the baseline axis (ρ > 0) and for σ ∈ (0, π).
/// The checked ones (BinocularFrame, classify) report: non-finite input,
/// points on the baseline axis (ρ ≤ 1e-12·B: κ undefined, σ ∈ {0, π}) and
/// points not in front of the rig (z_H ≤ 0).

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "horopter/binocular/rig.hpp"
#include "horopter/cga/point.hpp"
#include "horopter/cga/sphere.hpp"
#include "horopter/cga/vec3.hpp"
#include "horopter/cga/versor.hpp"
#include "horopter/error.hpp"

namespace horopter::binocular {

/// Binocular coordinates: σ vergence angle, τ = ln(|P−RC|/|P−LC|), κ azimuth.
template <class T = double>
struct Binocular {
  T sigma = 0, tau = 0, kappa = 0;
  constexpr T operator[](int i) const { return i == 0 ? sigma : (i == 1 ? tau : kappa); }
  constexpr T& operator[](int i) { return i == 0 ? sigma : (i == 1 ? tau : kappa); }
};
using Binoculard = Binocular<double>;

/// (σ, τ, κ) of a head-frame point, half baseline a. Optional Jacobian
/// J_b_p = ∂(σ, τ, κ)/∂(x, y, z). No checks (see the file comment).
template <class T>
Binocular<T> binocular_from_head(const cga::Vec3<T>& p, T a, cga::Mat3<T>* J_b_p = nullptr) {
  const T x = p.x, y = p.y, z = p.z;
  const T rho2 = y * y + z * z;
  const T rho = std::sqrt(rho2);
  const T M = x * x + rho2 - a * a, N = T(2) * a * rho;
  const T dm = (x - a) * (x - a) + rho2, dp = (x + a) * (x + a) + rho2;
  Binocular<T> b;
  b.sigma = std::atan2(N, M);
  b.tau = T(0.5) * std::log(dm / dp);
  b.kappa = std::atan2(-y, z);
  if (J_b_p) {
    auto& J = *J_b_p;
    // σ = atan2(N, M): dσ = (M dN − N dM)/(M² + N²), dN = 2a dρ, dM = 2x dx + 2ρ dρ
    const T q = T(1) / (M * M + N * N);
    const T ds_dx = -N * T(2) * x * q;
    const T ds_drho = (M * T(2) * a - N * T(2) * rho) * q;
    const T drho_dy = y / rho, drho_dz = z / rho;
    J(0, 0) = ds_dx;
    J(0, 1) = ds_drho * drho_dy;
    J(0, 2) = ds_drho * drho_dz;
    // τ: dτ = [(x−a)/dm − (x+a)/dp] dx + (1/dm − 1/dp)(y dy + z dz)
    const T c = T(1) / dm - T(1) / dp;
    J(1, 0) = (x - a) / dm - (x + a) / dp;
    J(1, 1) = c * y;
    J(1, 2) = c * z;
    // κ = atan2(−y, z): dκ = (−z dy + y dz)/ρ²
    J(2, 0) = T(0);
    J(2, 1) = -z / rho2;
    J(2, 2) = y / rho2;
  }
  return b;
}

/// The head-frame point of binocular coordinates b, half baseline a.
/// Optional Jacobian J_p_b = ∂(x, y, z)/∂(σ, τ, κ).
template <class T>
cga::Vec3<T> head_from_binocular(const Binocular<T>& b, T a, cga::Mat3<T>* J_p_b = nullptr) {
  const T ss = std::sin(b.sigma);
  const T sh = std::sinh(b.tau), ch = std::cosh(b.tau);
  const T sk = std::sin(b.kappa), ck = std::cos(b.kappa);
  // D = cosh τ − cos σ without cancellation for distant points (σ, τ → 0)
  const T sh2 = std::sinh(T(0.5) * b.tau), ss2 = std::sin(T(0.5) * b.sigma);
  const T D = T(2) * (sh2 * sh2 + ss2 * ss2);
  const T x = -a * sh / D, rho = a * ss / D;
  if (J_p_b) {
    auto& J = *J_p_b;
    const T D2 = D * D;
    // 1 − cosh τ cos σ = 2 cosh τ sin²(σ/2) − 2 sinh²(τ/2) (no cancellation for small σ, τ)
    const T e = T(2) * (ch * ss2 * ss2 - sh2 * sh2);
    const T dx_ds = a * sh * ss / D2, dx_dt = -a * e / D2;
    const T dr_ds = -a * e / D2, dr_dt = -a * ss * sh / D2;
    J(0, 0) = dx_ds;
    J(0, 1) = dx_dt;
    J(0, 2) = T(0);
    J(1, 0) = -dr_ds * sk;
    J(1, 1) = -dr_dt * sk;
    J(1, 2) = -rho * ck;
    J(2, 0) = dr_ds * ck;
    J(2, 1) = dr_dt * ck;
    J(2, 2) = -rho * sk;
  }
  return {x, -rho * sk, rho * ck};
}

/// First-order error propagation: J Σ Jᵀ (e.g. the covariance of (σ, τ, κ)
/// from that of a point with J = J_b_p, or back with J = J_p_b).
template <class T>
cga::Mat3<T> propagate_covariance(const cga::Mat3<T>& J, const cga::Mat3<T>& cov) {
  return J * cov * cga::transpose(J);
}

/// Per-point outcome of a checked conversion.
enum class PointStatus : std::uint8_t {
  ok = 0,
  not_finite,   ///< NaN or infinite coordinate
  on_baseline,  ///< on the baseline axis: κ undefined, σ ∈ {0, π}
  behind,       ///< z_H ≤ 0: not in front of the rig
};
inline const char* to_string(PointStatus s) {
  switch (s) {
    case PointStatus::ok: return "ok";
    case PointStatus::not_finite: return "not finite";
    case PointStatus::on_baseline: return "on the baseline axis";
    case PointStatus::behind: return "not in front of the rig (z <= 0)";
  }
  return "?";
}

/// Classification of a head-frame point, a = half baseline (see file comment).
template <class T>
PointStatus classify_head_point(const cga::Vec3<T>& p, T a) {
  if (!cga::is_finite(p)) return PointStatus::not_finite;
  if (!(std::sqrt(p.y * p.y + p.z * p.z) > T(2e-12) * a)) return PointStatus::on_baseline;
  if (!(p.z > T(0))) return PointStatus::behind;
  return PointStatus::ok;
}

// ---------------------------------------------------------------------------
// σ, depth and rectified disparity

/// σ of the point at depth z > 0 on the median line (x = y = 0): 2 atan(a/z). Exact.
template <class T>
T sigma_on_median_line(T depth, T a) { return T(2) * std::atan(a / depth); }
/// Depth on the median line of vergence σ ∈ (0, π): a / tan(σ/2) = a cot(σ/2). Exact.
template <class T>
T depth_on_median_line(T sigma, T a) { return a / std::tan(T(0.5) * sigma); }
/// σ from the disparity d (pixels) of a rectified pair with focal length f
/// (pixels): 2 atan(d / (2f)). APPROXIMATION: exact only on the median line;
/// rectified disparity d = fB/Z is constant on fronto-parallel planes, σ on
/// tori, and on the plane of depth Z the true σ is ≤ this value, with
/// equality only at x = y = 0 (docs/binocular.md gives the error figures).
template <class T>
T sigma_from_rectified_disparity(T disparity, T focal) { return T(2) * std::atan(disparity / (T(2) * focal)); }

// ---------------------------------------------------------------------------
// Inversion about LC (3D log-polar diagram)

/// The inversion sphere about LC with radius k (base frame): reflection in
/// it (cga::invert) is the inversion.
inline cga::Sphere<double> inversion_sphere(const StereoRig& rig, double k) {
  if (!(k > 0 && std::isfinite(k))) throw InvalidArgument("inversion_sphere: radius must be finite and > 0", {}, std::to_string(k));
  return cga::sphere(rig.left_centre(), k);
}
/// The same inversion as a versor built from e+: T_LC D_k e+ D̃_k T̃_LC (a
/// vector, up to scale equal to inversion_sphere()).
inline auto inversion_versor_from_eplus(const StereoRig& rig, double k) {
  const cga::Translator<double> t(rig.left_centre());
  const auto d = cga::dilator(k);
  using TB = typename cga::Translator<double>::Base;
  const TB& tb = t;
  return ((((tb * d) * cga::eplus<double>()) * ~d) * ~tb);
}
/// RC′, the image of RC under the inversion about LC with radius k (base frame).
inline Vec3d inverted_right_centre(const StereoRig& rig, double k) {
  return rig.left_centre() + rig.head_x() * (k * k / rig.baseline());
}
/// The head-frame image P′ of the point with binocular coordinates b under
/// the inversion about LC with radius k, written as log-polar coordinates
/// around RC′: P′ = RC′ + (k²/B) e^τ (−cos σ, −sin σ sin κ, sin σ cos κ).
template <class T>
cga::Vec3<T> log_polar_image_head(const Binocular<T>& b, T a, T k) {
  const T B = T(2) * a;
  const T r = (k * k / B) * std::exp(b.tau);
  const T ss = std::sin(b.sigma);
  return {-a + k * k / B - r * std::cos(b.sigma), -r * ss * std::sin(b.kappa), r * ss * std::cos(b.kappa)};
}

// ---------------------------------------------------------------------------
// Checked conversions in the rig's base frame

/// Binocular coordinates of base-frame points of one rig, with checks.
class BinocularFrame {
 public:
  explicit BinocularFrame(const StereoRig& rig) : rig_(rig), a_(rig.half_baseline()) {}
  [[nodiscard]] const StereoRig& rig() const { return rig_; }
  [[nodiscard]] double half_baseline() const { return a_; }

  /// (σ, τ, κ) of a base-frame point in front of the rig. Throws
  /// InvalidArgument (value = the PointStatus text) otherwise. J_b_p is
  /// ∂(σ, τ, κ)/∂p_base.
  [[nodiscard]] Binoculard to_binocular(const Vec3d& p_base, cga::Mat3<double>* J_b_p = nullptr) const {
    const Vec3d h = rig_.head_from_base(p_base);
    const PointStatus st = classify_head_point(h, a_);
    if (st != PointStatus::ok)
      throw InvalidArgument("BinocularFrame::to_binocular: point has no binocular coordinates", {},
                            std::string(to_string(st)) + " " + cga::detail::vec_text(p_base));
    cga::Mat3<double> Jh;
    const Binoculard b = binocular_from_head(h, a_, J_b_p ? &Jh : nullptr);
    if (J_b_p) *J_b_p = Jh * head_R_base();
    return b;
  }
  /// The base-frame point of (σ, τ, κ); σ ∈ (0, π), τ and κ finite, else
  /// InvalidArgument. J_p_b = ∂p_base/∂(σ, τ, κ).
  [[nodiscard]] Vec3d from_binocular(const Binoculard& b, cga::Mat3<double>* J_p_b = nullptr) const {
    if (!(std::isfinite(b.sigma) && std::isfinite(b.tau) && std::isfinite(b.kappa)) ||
        !(b.sigma > 0 && b.sigma < std::numbers::pi))
      throw InvalidArgument("BinocularFrame::from_binocular: need finite tau, kappa and sigma in (0, pi)");
    cga::Mat3<double> Jh;
    const Vec3d h = head_from_binocular(b, a_, J_p_b ? &Jh : nullptr);
    if (J_p_b) *J_p_b = base_R_head() * Jh;
    return rig_.base_from_head(h);
  }

  /// Batch form: every point gets a status; out[i] is set only when
  /// status[i] == ok (others are left as NaN). Returns the number of ok points.
  std::size_t to_binocular(std::span<const Vec3d> p_base, std::span<Binoculard> out,
                           std::span<PointStatus> status) const {
    if (out.size() != p_base.size() || status.size() != p_base.size())
      throw InvalidArgument("BinocularFrame::to_binocular: output spans must match the input size");
    std::size_t n = 0;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t i = 0; i < p_base.size(); ++i) {
      const Vec3d h = rig_.head_from_base(p_base[i]);
      status[i] = classify_head_point(h, a_);
      if (status[i] == PointStatus::ok) {
        out[i] = binocular_from_head(h, a_);
        ++n;
      } else {
        out[i] = {nan, nan, nan};
      }
    }
    return n;
  }

  [[nodiscard]] cga::Mat3<double> base_R_head() const { return rig_.base_T_head().rotation_matrix(); }
  [[nodiscard]] cga::Mat3<double> head_R_base() const { return cga::transpose(base_R_head()); }

 private:
  StereoRig rig_;
  double a_;
};

}  // namespace horopter::binocular
