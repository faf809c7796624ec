#pragma once
/// @file
/// The jet similarity (paper Eq. 9) and the jet kernel K_G (Eq. 11), and
/// their form on node-normalised feature vectors (docs/recognition.md,
/// "Similarity and kernel").
///
/// With every node's magnitude vector a_x scaled to unit length,
/// Σ_x (1 − a_x·b_x) = ½ |A − B|² for the concatenated vectors A, B, so
/// K_G(A, B) = exp(−ρ/M Σ_x (1 − S_x)) = exp(−γ |A − B|²) with γ = ρ / (2M):
/// the RBF kernel of a standard SVM solver on the normalised vectors.

#include <opencv2/core.hpp>

namespace horopter::recognition {

/// S(a, b) = aᵀb / (|a| |b|) (Eq. 9) of two magnitude vectors of n
/// coefficients; 0 when either is zero. InvalidArgument for n < 1.
[[nodiscard]] double jet_similarity(const float* a, const float* b, int n);

/// K_G (Eq. 11) of two feature rows (1 × M·kernels, CV_32F, raw magnitudes)
/// of `kernels` coefficients a node: exp(−ρ/M Σ_x (1 − S(a_x, b_x))).
/// InvalidArgument for rows of another size or type, a size that is not a
/// multiple of `kernels`, or ρ not finite and ≥ 0.
[[nodiscard]] double jet_kernel(const cv::Mat& a, const cv::Mat& b, int kernels, double rho);

/// Scales every node (`kernels` consecutive coefficients) of every row of
/// `features` (CV_32F or CV_64F) to unit length, in place; a node that is zero
/// becomes the uniform unit vector (1/√kernels each), so that
/// S(zero, b) is then the mean of b over its norm (documented, never NaN).
void normalize_nodes(cv::Mat& features, int kernels);

/// γ = ρ / (2M) of the RBF form for M nodes.
[[nodiscard]] double rbf_gamma(double rho, int nodes);

/// exp(−γ |a − b|²) for two rows (both CV_32F or both CV_64F), accumulated in double.
[[nodiscard]] double rbf_kernel(const cv::Mat& a, const cv::Mat& b, double gamma);

}  // namespace horopter::recognition
