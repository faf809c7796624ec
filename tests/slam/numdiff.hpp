#pragma once
// Central numerical differences and the Jacobian tolerance of the tests.
#include <Eigen/Core>
#include <gtest/gtest.h>

#include <functional>

namespace slamtest {

inline Eigen::MatrixXd numdiff(const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& f, int n,
                               double h = 1e-6) {
  Eigen::VectorXd d = Eigen::VectorXd::Zero(n);
  const Eigen::VectorXd f0 = f(d);
  Eigen::MatrixXd J(f0.size(), n);
  for (int i = 0; i < n; ++i) {
    d.setZero();
    d[i] = h;
    const Eigen::VectorXd fp = f(d);
    d[i] = -h;
    const Eigen::VectorXd fm = f(d);
    J.col(i) = (fp - fm) / (2 * h);
  }
  return J;
}

// max-abs difference <= 1e-6 * max(1, max-abs entry)
inline ::testing::AssertionResult jacobian_matches(const Eigen::MatrixXd& analytic, const Eigen::MatrixXd& numeric) {
  if (analytic.rows() != numeric.rows() || analytic.cols() != numeric.cols())
    return ::testing::AssertionFailure() << "size " << analytic.rows() << "x" << analytic.cols() << " vs "
                                         << numeric.rows() << "x" << numeric.cols();
  const double scale = std::max(1.0, analytic.cwiseAbs().maxCoeff());
  const double diff = (analytic - numeric).cwiseAbs().maxCoeff();
  if (diff <= 1e-6 * scale) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "max-abs difference " << diff << " > " << 1e-6 * scale << "\nanalytic\n"
                                       << analytic << "\nnumeric\n" << numeric;
}

}  // namespace slamtest
