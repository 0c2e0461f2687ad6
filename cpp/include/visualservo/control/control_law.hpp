#pragma once
/// The task-function control law v = -lambda L^+ (s - s*), eqs. (36)/(44), with a robust
/// pseudo-inverse, an optional twist saturation and the camera-to-end-effector twist.

#include <string>

#include "visualservo/control/adaptive_gain.hpp"
#include "visualservo/control/conditioning.hpp"
#include "visualservo/control/pseudo_inverse.hpp"
#include "visualservo/control/robust_weights.hpp"
#include "visualservo/core/decompositions.hpp"
#include "visualservo/core/enum_names.hpp"
#include "visualservo/core/interaction_matrix.hpp"
#include "visualservo/core/types.hpp"

namespace visualservo {

/// Numerical state of the inversion of L in the last compute.
/// kOk: full rank, condition number below the limit. kIllConditioned: full rank but
/// condition number above the limit (the twist is computed, but take care). kSingular: some
/// singular values fell below the relative threshold and were dropped (truncated SVD): the
/// twist is the minimum-norm solution of the remaining part, finite but not the full law.
/// kOverflow: the twist lambda L^+ e (or its end-effector form) would exceed the largest double
/// (L nearly zero against e, or e or the gain near 1e300): no twist is commanded, `twist` and
/// `twist_e` are zero. A loop must stop on it (as on kSingular).
enum class ControlStatus { kOk, kIllConditioned, kSingular, kOverflow };

template <>
struct EnumNames<ControlStatus> {
  static constexpr const char* noun = "control status";
  static constexpr const char* argument = "status";
  static constexpr EnumName<ControlStatus> table[] = {
      {ControlStatus::kOk, "ok"},
      {ControlStatus::kIllConditioned, "ill_conditioned"},
      {ControlStatus::kSingular, "singular"},
      {ControlStatus::kOverflow, "overflow"},
  };
};

/// "ok", "ill_conditioned", "singular", "overflow".
const char* control_status_name(ControlStatus status);

/// The result of one control step.
struct ControlOutput {
  /// Camera twist (v, omega) in the camera frame (m/s, rad/s), after saturation.
  Twist twist = Twist::Zero();
  /// The same motion as the end-effector twist: twist_transform(eTc) * twist.
  Twist twist_e = Twist::Zero();
  ControlStatus status = ControlStatus::kOk;
  /// Condition number of L: the exact sigma_max / sigma_min (+inf if singular) when the SVD
  /// ran, else the Frobenius-norm one ||L||_F ||L^+||_F, an upper bound at most 6 times the
  /// 2-norm value, used only when below min(1e4, condition_limit) (see PseudoInverse).
  double condition_number = 0.0;
  /// True if the exact SVD was used (ill-conditioned or rank-deficient L).
  bool used_svd = false;
  /// Numerical rank of L (singular values above the threshold), at most 6.
  int rank = 0;
  /// The gain lambda used (1/s).
  double gain = 0.0;
  /// ||e|| (Euclidean norm of the error vector).
  double error_norm = 0.0;
  /// Factor in (0, 1] applied by the saturation (1: not saturated).
  double saturation_scale = 1.0;
};

/// Task-function law v = -lambda L^+ (s - s*), eqs. (36)/(44).
///
/// v = -lambda(||e||) L^+ e, eq. (44), for any stacked L (m x 6) and e (m); or
/// v = -lambda L^-1 e, eq. (72), with a closed-form inverse (pose features). The twist is then
/// scaled as a whole, if needed, so that ||v|| <= max_linear_speed and ||omega|| <=
/// max_angular_speed (direction kept), and moved to the end effector through eTc.
///
/// Pseudo-inverse by QR + SVD with a relative singular-value threshold: singular directions are
/// dropped and reported (status kSingular), never inverted into huge or NaN velocities.
///
/// Per iteration: law.compute(f.interaction_matrix(), f.error()),
/// law.compute_with_inverse(f.interaction_matrix_inverse(), f.error()) or, for partitioned
/// IBVS, law.compute_partitioned(f.control_matrix(), f.control_error()); no heap allocation
/// once the law has seen the size of L. Throws std::invalid_argument for mismatched sizes,
/// non-finite input or an error e whose norm overflows; never returns NaN or inf (status
/// kOverflow instead, with a zero twist).
class ControlLaw {
 public:
  /// `singular_threshold`: relative singular-value threshold of the pseudo-inverse, [0, 1).
  /// `condition_limit`: condition number above which the status is kIllConditioned (> 1, +inf
  /// for none). Throws std::invalid_argument naming the argument otherwise. The defaults are
  /// those of Servo and simulate (control/conditioning.hpp).
  explicit ControlLaw(const AdaptiveGain& gain = AdaptiveGain(0.5),
                      double singular_threshold = kDefaultSingularThreshold,
                      double condition_limit = kDefaultConditionLimit);

  /// Twist from L (m x 6) and e (m,).
  const ControlOutput& compute(const Eigen::Ref<const InteractionMatrix>& L,
                               const Eigen::Ref<const Eigen::VectorXd>& e);
  /// compute(L, e) for the matrix and vector of the partitioned law, L = A and e = b
  /// (PartitionedIbvsFeatures::control_matrix and control_error, Corke and Hutchinson 2001),
  /// faster: the pseudo-inverse by PseudoInverse::compute_partitioned, whose fast path solves
  /// the least squares of the 4 columns of J_xy alone (4 x 4 normal equations instead of
  /// 6 x 6). The same twist, status, rank and condition number as compute(L, e), to rounding,
  /// for any L and e (a matrix not of the partitioned form takes compute's path), and the same
  /// errors.
  const ControlOutput& compute_partitioned(const Eigen::Ref<const InteractionMatrix>& L,
                                           const Eigen::Ref<const Eigen::VectorXd>& e);
  /// The robust law v = -lambda (W L)^+ W e: W = diag(w) with w the M-estimator weights
  /// (set_robust) over the rows i with active(i) != 0; the other rows weigh 0 (so that the twist
  /// is that of the active rows of L and e alone). The weights are those of iteratively
  /// reweighted least squares on e ~ L x: from the plain fit of the active rows, 5 times
  /// x = (W L)^+ W e, r = e - L x, w = RobustWeights(r): a row that the camera motion explains
  /// keeps its weight however large its error, a row it cannot explain (a wrong match) loses it.
  /// error_norm is ||W e||, the norm the gain and a convergence test see. With RobustKind::kNone,
  /// w is the active mask: the plain law on the active rows. Each fit (and the final law) solves
  /// the 6 x 6 normal equations of the active rows, (L^t W^2 L) x = L^t W^2 e, where their
  /// Cholesky factor U vouches for the solution as the pseudo-inverse's fast path does (kappa_F
  /// = ||U||_F ||U^-1||_F below its limit: rank 6, condition_number kappa_F), else takes the
  /// pseudo-inverse of W L (its SVD: the rank, the exact condition number, the truncated
  /// solution), so that the twist, status, rank and condition number are those of
  /// compute(W L, W e) to rounding. No heap allocation once sized.
  /// Throws std::invalid_argument as compute does, and naming "active" if its size is not that
  /// of e.
  const ControlOutput& compute_weighted(const Eigen::Ref<const InteractionMatrix>& L,
                                        const Eigen::Ref<const Eigen::VectorXd>& e,
                                        const Eigen::Ref<const Eigen::VectorXd>& active);
  /// Twist from a closed-form L^-1 (6 x 6) and e (6,). The condition number is that of L^-1
  /// (equal to that of L): Frobenius-norm bound, or exact SVD above the fast limit.
  const ControlOutput& compute_with_inverse(const Matrix6d& L_inverse,
                                            const Eigen::Ref<const Eigen::VectorXd>& e);

  /// Saturation limits (m/s, rad/s; > 0, +inf = none).
  void set_saturation(double max_linear_speed, double max_angular_speed);
  /// Pose of the camera in the end-effector frame (default identity).
  void set_eTc(const Pose& eTc);
  void set_gain(const AdaptiveGain& gain) { gain_ = gain; }
  /// The M-estimator of compute_weighted (default RobustKind::kNone).
  void set_robust(const RobustWeights& robust) { robust_ = robust; }
  const RobustWeights& robust() const { return robust_; }
  /// The row weights w (m,) of the last compute_weighted.
  const Eigen::VectorXd& weights() const { return robust_.weights(); }

  const AdaptiveGain& gain() const { return gain_; }
  double max_linear_speed() const { return max_linear_; }
  double max_angular_speed() const { return max_angular_; }
  double singular_threshold() const { return pinv_.relative_threshold(); }
  double condition_limit() const { return condition_limit_; }
  /// Pose (4, 4) of the camera in the end-effector frame (default identity).
  const Pose& eTc() const { return eTc_; }
  /// The output of the last compute.
  const ControlOutput& last() const { return out_; }
  /// The pseudo-inverse of the last compute (singular values, rank); after compute_weighted with
  /// an M-estimator, of its last fit that the normal equations could not vouch for.
  const PseudoInverse& pseudo_inverse() const { return pinv_; }
  std::string repr() const;

 private:
  const ControlOutput& compute_least_squares(const Eigen::Ref<const InteractionMatrix>& L,
                                             const Eigen::Ref<const Eigen::VectorXd>& e,
                                             bool partitioned);
  // compute_weighted's fit x of e ~ L x on the first k gathered rows, weighted by rows_w_ or
  // not: the 6 x 6 normal equations where their Cholesky factor vouches for them as the
  // pseudo-inverse's fast path does, else the pseudo-inverse of the weighted rows of L.
  void reweighted_fit(const Eigen::Ref<const InteractionMatrix>& L,
                      const Eigen::Ref<const Eigen::VectorXd>& e, Eigen::Index k, bool weighted,
                      Vector6d& x);
  bool normal_equations_fit(Eigen::Index k, bool weighted, Vector6d& x, double* condition) const;
  // rows_r_ = rows_e_ - rows_L_ x on the first k gathered rows.
  void gathered_residuals(Eigen::Index k, const Vector6d& x);
  void finish(const Vector6d& raw_twist, double lambda);
  void overflow();

  AdaptiveGain gain_;
  double condition_limit_;
  double max_linear_, max_angular_;
  Pose eTc_;
  Matrix6d V_ec_;
  PseudoInverse pinv_;
  Eigen::JacobiSVD<Matrix6d> svd_;
  Eigen::PartialPivLU<Matrix6d> lu_;
  ControlOutput out_;
  RobustWeights robust_;
  InteractionMatrix WL_;
  Eigen::VectorXd We_;
  // compute_weighted's active rows: of L (row by row), of e, their residuals, weights and
  // indices in L; sized for all rows, the first k used.
  Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor> rows_L_;
  Eigen::VectorXd rows_e_, rows_r_, rows_w_, rows_scratch_;
  Eigen::VectorXi rows_index_;
  bool rows_scaled_ = false;  // entries beyond 2^+-400: the pseudo-inverse's fits only
};

}  // namespace visualservo
