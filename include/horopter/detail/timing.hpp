#pragma once
/// @file
/// Wall-clock stage timing: the one clock and the one "microseconds since"
/// of the modules that report per-stage times (slam's StageTimings and
/// FrontEndReport, the benchmarks' support code). Header-only, standard
/// library only; internal: included by compiled sources, not by installed
/// headers, and not installed.

#include <chrono>

namespace horopter::detail {

using Clock = std::chrono::steady_clock;

/// Microseconds of wall-clock time since t0.
inline double us_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
}

}  // namespace horopter::detail
