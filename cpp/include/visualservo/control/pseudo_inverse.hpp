#pragma once
/// A numerically robust, allocation-free pseudo-inverse of m x 6 interaction matrices.

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "visualservo/core/decompositions.hpp"
#include "visualservo/core/interaction_matrix.hpp"
#include "visualservo/core/types.hpp"

namespace visualservo {

/// Moore-Penrose pseudo-inverse of an m x 6 matrix L, in two stages:
/// - fast path: Cholesky factor U of L^t L (U^t U = L^t L) and the Frobenius-norm condition
///   number kappa_F = ||U||_F ||U^-1||_F, which bounds the 2-norm one from above
///   (kappa_2 <= kappa_F <= 6 kappa_2). If kappa_F <= fast_condition_limit (default 1e4) the
///   solution is x = U^-1 U^-t L^t b (relative error below kappa_2^2 eps ~ 1e-8 at the limit).
///   With m < 6 rows (2 lines, 1 ellipse) the same on the rows scaled to unit norm, D L, with
///   the m x m matrix (D L)(D L)^t = U^t U: x = (D L)^t U^-1 U^-t D b, the minimum-norm
///   solution (row scaling is exact for a full-row-rank L), when kappa_F (a bound on
///   sigma_1 / sigma_m of D L) is below the limit and the row norms vouch that L's own
///   sigma_m / sigma_1 clears the relative threshold; rank() is m and condition_number() +inf,
///   as after the SVD path;
/// - robust path, used whenever the fast one cannot vouch for L (kappa_F above the limit,
///   Cholesky failure) or when `exact` is requested: Householder QR of L (m > 6)
///   followed by a Jacobi SVD of the 6x6 triangular factor (or of L padded with zero rows,
///   m <= 6). Singular values sigma_i <= relative_threshold * sigma_max are treated as zero
///   (truncated SVD), so a singular L gives the minimum-norm least-squares solution of its
///   well-conditioned part instead of huge or NaN values.
/// rank(), condition_number() and used_svd() report what happened: condition_number() is the
/// exact 2-norm condition number after the SVD path and kappa_F (an upper bound, at most 6
/// times too large) after the fast path. The fast path exists because a 6x6 Jacobi SVD costs
/// ~10 us on a slow core, several times the rest of a servo iteration.
///
/// Matrices with entries beyond 2^400 or below 2^-400 (whose L^t L would overflow or underflow)
/// are factorised as 2^k L, exactly, and the scale undone in the results: the pseudo-inverse
/// of any finite L is then computed to working accuracy (solve returns inf only when the
/// solution itself exceeds the largest double).
///
/// Per iteration: compute(L) (or compute_partitioned(L)) then solve(b, x). The object owns its
/// workspace; no heap
/// allocation once it has seen a matrix with the same number of rows.
class PseudoInverse {
 public:
  /// `relative_threshold` in [0, 1).
  /// `relative_threshold` in [0, 1); `fast_condition_limit` >= 1 (1: always the SVD path).
  explicit PseudoInverse(double relative_threshold = 1e-6, double fast_condition_limit = 1e4);

  /// Factorises L (m x 6, m >= 1, finite); `exact` forces the SVD path. Throws
  /// std::invalid_argument otherwise.
  void compute(const Eigen::Ref<const InteractionMatrix>& L, bool exact = false);
  /// compute(L, exact) for the matrices of the partitioned law (PartitionedIbvsFeatures,
  /// Corke and Hutchinson 2001), faster; the same results as compute(L, exact), to rounding,
  /// for every L. Its form: L ((m + 2) x 6, m >= 4) whose last two rows each hold one non-zero
  /// entry, in two different columns p and q that are zero in every other row, so that L is
  /// block diagonal up to the order of its columns, [[J, 0], [0, D]] (J the m x 4 block of the
  /// other columns, D = diag(L(m, p), L(m + 1, q))). The Cholesky factor of L^t L is then that
  /// of J^t J (4 x 4) in J's columns and |D| in p and q: the fast path factorises J^t J alone,
  /// its kappa_F is sqrt(||U_J||_F^2 + ||D||_F^2) sqrt(||U_J^-1||_F^2 + ||D^-1||_F^2), the
  /// figure that compute(L) finds and compares with the fast limit, and L^+ b is J^+ b_top in
  /// J's columns and D^-1 b_bottom in p and q. Any other L, and any L of the form that the fast
  /// path cannot vouch for (kappa_F above the limit, a failed Cholesky, an entry of D or the
  /// norm of a column of J beyond 2^+-400, `exact`), goes to compute(L, exact) itself.
  void compute_partitioned(const Eigen::Ref<const InteractionMatrix>& L, bool exact = false);
  /// x = L^+ b for b of size m (the rows of the last compute). Throws on a size mismatch.
  void solve(const Eigen::Ref<const Eigen::VectorXd>& b, Vector6d& x);
  /// The 6 x m matrix L^+ (allocates; not for the per-iteration path). Throws
  /// std::invalid_argument naming "L" if an entry of L^+ exceeds the largest double.
  Eigen::Matrix<double, 6, Eigen::Dynamic> matrix();

  /// The 6 singular values of L (zero-padded when m < 6), decreasing; valid after the SVD
  /// path only (see used_svd), else zero.
  const Vector6d& singular_values() const { return sigma_; }
  /// True if the last compute used the SVD path.
  bool used_svd() const { return used_svd_; }
  double fast_condition_limit() const { return fast_limit_; }
  void set_fast_condition_limit(double limit);
  /// Number of singular values above the threshold.
  int rank() const { return rank_; }
  /// sigma_max / sigma_min over all 6 singular values (+inf if sigma_min = 0).
  double condition_number() const;
  double relative_threshold() const { return threshold_; }
  Eigen::Index rows() const { return rows_; }

 private:
  static constexpr double kScaleAbove = 0x1p400;
  static constexpr double kScaleBelow = 0x1p-400;
  void factorise(const Eigen::Ref<const InteractionMatrix>& L, bool exact);
  // The fast path for m < 6 rows; false when it cannot vouch for L (the SVD path then).
  bool factorise_few_rows(const Eigen::Ref<const InteractionMatrix>& L);
  // The fast path of compute_partitioned; false when L is not of the form or the path cannot
  // vouch for it (compute then).
  bool factorise_partitioned(const Eigen::Ref<const InteractionMatrix>& L);
  void compute_svd(const Eigen::Ref<const InteractionMatrix>& L);
  void unscale(Vector6d& x) const;

  double threshold_, fast_limit_;
  Eigen::Index rows_ = 0;
  int rank_ = 0;
  bool used_svd_ = false;
  double condition_ = 0.0;
  int scale_exponent_ = 0;    // k of 2^k L (0: not scaled)
  InteractionMatrix scaled_;  // 2^k L when scaled
  InteractionMatrix L_;       // fast path: L (m >= 6; its columns contiguous), D L (m < 6)
  // compute_partitioned's fast path: J (m x 4) row by row, its columns of L (increasing), the
  // columns p and q of the last two rows, D and 1 / |D| (U^-1 in p and q).
  bool partitioned_ = false;
  Eigen::Matrix<double, Eigen::Dynamic, 4, Eigen::RowMajor> J_rows_;
  int block_columns_[4] = {0, 1, 3, 4};
  int block_p_ = 5, block_q_ = 2;
  double block_p_value_ = 0.0, block_q_value_ = 0.0;
  double block_inverse_p_ = 0.0, block_inverse_q_ = 0.0;
  Matrix6d U_inverse_;    // inverse Cholesky factor (fast path)
  Matrix6d scaled_rows_;  // D L, rows of unit norm (fast path, m < 6)
  Vector6d row_scale_;    // D (fast path, m < 6)
  InteractionMatrix qr_;  // Householder vectors below the diagonal, R above
  Vector6d tau_;          // Householder coefficients
  Eigen::VectorXd b_ws_;  // Q^t b
  Vector6d sigma_, sigma_inverse_;
  Eigen::JacobiSVD<Matrix6d> svd_;
};

/// The pseudo-inverse (6 x m) of L (m x 6) with the relative singular-value threshold.
Eigen::Matrix<double, 6, Eigen::Dynamic> pseudo_inverse(
    const Eigen::Ref<const InteractionMatrix>& L, double relative_threshold = 1e-6);

}  // namespace visualservo
