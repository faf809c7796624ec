#pragma once
/// @file
/// The TUM RGB-D trajectory format, written and read in one place: one line
/// "timestamp tx ty tz qx qy qz qw" per pose, '#' lines are comments. Used by
/// the sim's sequence writer (groundtruth.txt, head_T_<camera>.txt) and by the
/// slam module (trajectory.tum, the sequence reader).
/// Internal (Eigen): included by compiled sources, not by installed headers,
/// and not installed.

#include "horopter/error.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace horopter::detail {

/// One TUM line: time with 6 decimals, translation and quaternion with 9.
/// The quaternion of R is put on the hemisphere of `prev` (q and -q are the
/// same rotation), so that the components of a stream stay continuous;
/// `prev` is updated (start it at the identity).
inline std::string tum_line(double time, const Eigen::Vector3d& t, const Eigen::Matrix3d& R, Eigen::Quaterniond& prev) {
  Eigen::Quaterniond q(R);
  q.normalize();
  if (q.coeffs().dot(prev.coeffs()) < 0) q.coeffs() = -q.coeffs();
  prev = q;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%.6f %.9f %.9f %.9f %.9f %.9f %.9f %.9f\n", time, t.x(), t.y(), t.z(), q.x(), q.y(),
                q.z(), q.w());
  return buf;
}

/// One pose of a TUM file.
struct TumRow {
  double time = 0;
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();  ///< normalised
};

/// Every pose of a TUM file. `function` names the caller in the messages.
/// @throws IoError a missing file, a malformed line (its number and text), a
///         non-finite value or a quaternion far from unit length (|q| off by > 1e-3).
inline std::vector<TumRow> read_tum(const std::filesystem::path& path, const std::string& function) {
  std::ifstream in(path);
  if (!in) throw IoError(function + ": cannot open the TUM file", path.string());
  std::vector<TumRow> rows;
  std::string line;
  for (long n = 1; std::getline(in, line); ++n) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    double v[8];
    for (double& x : v)
      if (!(ss >> x)) throw IoError(function + ": malformed TUM line " + std::to_string(n), path.string(), line);
    std::string rest;
    if (ss >> rest) throw IoError(function + ": malformed TUM line " + std::to_string(n) + " (extra values)", path.string(), line);
    for (double x : v)
      if (!std::isfinite(x)) throw IoError(function + ": non-finite value on TUM line " + std::to_string(n), path.string(), line);
    TumRow r;
    r.time = v[0];
    r.t = Eigen::Vector3d(v[1], v[2], v[3]);
    r.q = Eigen::Quaterniond(v[7], v[4], v[5], v[6]);
    if (std::abs(r.q.norm() - 1.0) > 1e-3)
      throw IoError(function + ": the quaternion on TUM line " + std::to_string(n) + " is not of unit length", path.string(),
                    line);
    r.q.normalize();
    rows.push_back(r);
  }
  return rows;
}

}  // namespace horopter::detail
