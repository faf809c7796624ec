#pragma once
/// @file
/// Per-channel interpolation of keyframes, shared by the head trajectory,
/// object motions and light trajectories: linear, or cubic Hermite with
/// Catmull–Rom tangents for non-uniform times and zero tangents at the first
/// and last keyframe; the end keyframes are held outside the key range.

#include <array>
#include <cstddef>

namespace horopter::sim {

enum class Interpolation { Linear, Cubic };

/// time(i) is key i's time (strictly increasing), value(i) its channels
/// (std::array<double, N>); count >= 1.
template <std::size_t N, class Time, class Value>
[[nodiscard]] std::array<double, N> interpolate_keys(std::size_t count, const Time& time, const Value& value, double t,
                                                     Interpolation interp) {
  std::array<double, N> v{};
  if (count == 1 || t <= time(0)) return value(0);
  if (t >= time(count - 1)) return value(count - 1);
  std::size_t i = 1;
  while (time(i) < t) ++i;  // time(i-1) < t <= time(i)
  const std::size_t a = i - 1, b = i;
  const double h = time(b) - time(a);
  const double s = (t - time(a)) / h;
  const std::array<double, N> pa = value(a), pb = value(b);
  if (interp == Interpolation::Linear) {
    for (std::size_t c = 0; c < N; ++c) v[c] = pa[c] + s * (pb[c] - pa[c]);
    return v;
  }
  auto tangent = [&](std::size_t k) {
    std::array<double, N> m{};
    if (k == 0 || k + 1 == count) return m;
    const std::array<double, N> p0 = value(k - 1), p1 = value(k + 1);
    for (std::size_t c = 0; c < N; ++c) m[c] = (p1[c] - p0[c]) / (time(k + 1) - time(k - 1));
    return m;
  };
  const std::array<double, N> ma = tangent(a), mb = tangent(b);
  const double s2 = s * s, s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
  for (std::size_t c = 0; c < N; ++c) v[c] = h00 * pa[c] + h10 * h * ma[c] + h01 * pb[c] + h11 * h * mb[c];
  return v;
}

}  // namespace horopter::sim
