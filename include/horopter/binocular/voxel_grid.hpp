#pragma once
/// @file
/// LogPolarGrid: a 3D occupancy grid over binocular coordinates (σ, τ, κ).
/// Uniform in (σ, τ, κ) means, after the inversion about LC, uniform in
/// (polar angle, log radius, azimuth) around RC′: a 3D log-polar voxel grid
/// (paper Fig. 4; coordinates.hpp). Cells are half-open [lo, hi) except the
/// last one of each axis, which includes its upper bound.

#include <cmath>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "horopter/binocular/coordinates.hpp"
#include "horopter/error.hpp"

namespace horopter::binocular {

/// One axis of the grid: n cells over [min, max].
struct GridAxis {
  double min = 0, max = 1;
  int n = 1;
  [[nodiscard]] double width() const { return (max - min) / n; }
  /// Cell of v, or −1 outside [min, max] (or NaN).
  [[nodiscard]] int index(double v) const {
    if (!(v >= min && v <= max)) return -1;
    const int i = static_cast<int>(std::floor((v - min) / width()));
    return i >= n ? n - 1 : i;
  }
  [[nodiscard]] double centre(int i) const { return min + (i + 0.5) * width(); }
};

struct LogPolarGridSpec {
  GridAxis sigma{0.0, 0.5, 50};
  GridAxis tau{-1.0, 1.0, 50};
  GridAxis kappa{-1.0, 1.0, 50};
};

/// One occupied cell.
struct Voxel {
  int i_sigma = 0, i_tau = 0, i_kappa = 0;
  std::uint32_t count = 0;
  Binoculard centre;
};

class LogPolarGrid {
 public:
  /// The cell budget: 2^27 cells (512 per axis; 512 MiB of counts).
  static constexpr std::size_t kMaxCells = std::size_t{1} << 27;

  /// Throws InvalidArgument for non-finite bounds, max <= min, n < 1,
  /// σ bounds outside [0, π], or more than kMaxCells cells.
  explicit LogPolarGrid(const LogPolarGridSpec& spec) : spec_(spec) {
    for (const GridAxis* ax : {&spec.sigma, &spec.tau, &spec.kappa}) {
      if (!(std::isfinite(ax->min) && std::isfinite(ax->max) && ax->max > ax->min && ax->n >= 1))
        throw InvalidArgument("LogPolarGrid: each axis needs finite min < max and n >= 1");
    }
    if (!(spec.sigma.min >= 0 && spec.sigma.max <= std::numbers::pi))
      throw InvalidArgument("LogPolarGrid: sigma bounds must lie in [0, pi]");
    const double cells = double(spec.sigma.n) * spec.tau.n * spec.kappa.n;
    if (cells > double(kMaxCells))
      throw InvalidArgument("LogPolarGrid: more cells than the budget of 2^27", {},
                            std::to_string(spec.sigma.n) + "x" + std::to_string(spec.tau.n) + "x" +
                                std::to_string(spec.kappa.n));
    counts_.assign(static_cast<std::size_t>(spec.sigma.n) * spec.tau.n * spec.kappa.n, 0u);
  }
  [[nodiscard]] const LogPolarGridSpec& spec() const { return spec_; }

  /// Linear cell index of b, or nullopt outside the grid (or NaN).
  [[nodiscard]] std::optional<std::size_t> cell(const Binoculard& b) const {
    const int i = spec_.sigma.index(b.sigma), j = spec_.tau.index(b.tau), k = spec_.kappa.index(b.kappa);
    if (i < 0 || j < 0 || k < 0) return std::nullopt;
    return linear(i, j, k);
  }
  [[nodiscard]] std::size_t linear(int i, int j, int k) const {
    return (static_cast<std::size_t>(i) * spec_.tau.n + j) * spec_.kappa.n + k;
  }
  /// Adds one point; false (and counted in outside()) when it is not in the grid.
  bool add(const Binoculard& b) {
    const auto c = cell(b);
    if (!c) {
      ++outside_;
      return false;
    }
    ++counts_[*c];
    ++inside_;
    return true;
  }
  /// Adds the points whose status is ok; returns how many fell inside.
  std::size_t add(std::span<const Binoculard> b, std::span<const PointStatus> status) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < b.size(); ++i) {
      if (i < status.size() && status[i] != PointStatus::ok) {
        ++rejected_;
        continue;
      }
      n += add(b[i]) ? 1 : 0;
    }
    return n;
  }
  [[nodiscard]] std::uint32_t count(int i, int j, int k) const { return counts_[linear(i, j, k)]; }
  [[nodiscard]] std::size_t inside() const { return inside_; }
  [[nodiscard]] std::size_t outside() const { return outside_; }
  /// Points refused by add(span) because of their status.
  [[nodiscard]] std::size_t rejected() const { return rejected_; }
  [[nodiscard]] std::size_t occupied() const {
    std::size_t n = 0;
    for (auto c : counts_) n += c > 0 ? 1 : 0;
    return n;
  }
  [[nodiscard]] std::size_t cells() const { return counts_.size(); }
  [[nodiscard]] const std::vector<std::uint32_t>& counts() const { return counts_; }

  /// The occupied cells with their centres (σ, τ, κ).
  [[nodiscard]] std::vector<Voxel> occupied_voxels() const {
    std::vector<Voxel> v;
    for (int i = 0; i < spec_.sigma.n; ++i)
      for (int j = 0; j < spec_.tau.n; ++j)
        for (int k = 0; k < spec_.kappa.n; ++k) {
          const auto c = counts_[linear(i, j, k)];
          if (c == 0) continue;
          v.push_back({i, j, k, c, {spec_.sigma.centre(i), spec_.tau.centre(j), spec_.kappa.centre(k)}});
        }
    return v;
  }
  /// Back to 3D: the centres of the occupied cells as base-frame points.
  /// Cells whose σ centre is not in (0, π) are skipped.
  [[nodiscard]] std::vector<Vec3d> occupied_centres(const BinocularFrame& frame) const {
    std::vector<Vec3d> pts;
    for (const auto& v : occupied_voxels()) {
      if (!(v.centre.sigma > 0 && v.centre.sigma < std::numbers::pi)) continue;
      pts.push_back(frame.from_binocular(v.centre));
    }
    return pts;
  }

 private:
  LogPolarGridSpec spec_;
  std::vector<std::uint32_t> counts_;
  std::size_t inside_ = 0, outside_ = 0, rejected_ = 0;
};

}  // namespace horopter::binocular
