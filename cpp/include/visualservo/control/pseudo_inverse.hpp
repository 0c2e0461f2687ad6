#pragma once
/// A numerically robust, allocation-free pseudo-inverse of m x 6 interaction matrices.

#include <Eigen/Core>
#include <Eigen/SVD>

#include "visualservo/core/types.hpp"
#include "visualservo/features/feature_base.hpp"

namespace visualservo {

/// Moore-Penrose pseudo-inverse of an m x 6 matrix L by a Householder QR (m > 6) followed by a
/// Jacobi SVD of the 6x6 triangular factor (or of L padded with zero rows, m <= 6). Singular
/// values sigma_i <= relative_threshold * sigma_max are treated as zero (truncated SVD), so a
/// singular L gives the minimum-norm least-squares solution of its well-conditioned part
/// instead of huge or NaN values; rank() and condition_number() report it.
///
/// Per iteration: compute(L) then solve(b, x). The object owns its workspace; no heap
/// allocation once it has seen a matrix with the same number of rows.
class PseudoInverse {
 public:
  /// `relative_threshold` in [0, 1).
  explicit PseudoInverse(double relative_threshold = 1e-6);

  /// Factorises L (m x 6, m >= 1, finite). Throws std::invalid_argument otherwise.
  void compute(const Eigen::Ref<const InteractionMatrix>& L);
  /// x = L^+ b for b of size m (the rows of the last compute). Throws on a size mismatch.
  void solve(const Eigen::Ref<const Eigen::VectorXd>& b, Vector6d& x);
  /// The 6 x m matrix L^+ (allocates; not for the per-iteration path).
  Eigen::Matrix<double, 6, Eigen::Dynamic> matrix();

  /// The 6 singular values of L (zero-padded when m < 6), decreasing.
  const Vector6d& singular_values() const { return sigma_; }
  /// Number of singular values above the threshold.
  int rank() const { return rank_; }
  /// sigma_max / sigma_min over all 6 singular values (+inf if sigma_min = 0).
  double condition_number() const;
  double relative_threshold() const { return threshold_; }
  Eigen::Index rows() const { return rows_; }

 private:
  double threshold_;
  Eigen::Index rows_ = 0;
  int rank_ = 0;
  InteractionMatrix qr_;      // Householder vectors below the diagonal, R above
  Vector6d tau_;              // Householder coefficients
  Eigen::VectorXd b_ws_;      // Q^t b
  Vector6d sigma_, sigma_inverse_;
  Eigen::JacobiSVD<Matrix6d> svd_;
};

/// The pseudo-inverse (6 x m) of L (m x 6) with the relative singular-value threshold.
Eigen::Matrix<double, 6, Eigen::Dynamic> pseudo_inverse(const Eigen::Ref<const InteractionMatrix>& L,
                                                        double relative_threshold = 1e-6);

}  // namespace visualservo
