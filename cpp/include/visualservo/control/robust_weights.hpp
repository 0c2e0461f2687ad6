#pragma once
/// M-estimator weights of a residual vector (Huber, Tukey) with a robust scale, the median
/// absolute deviation: the weights W of the robust law v = -lambda (W L)^+ W e.

#include <Eigen/Core>
#include <string>

#include "visualservo/core/enum_names.hpp"

namespace visualservo {

/// The M-estimator. kNone: every weight 1 (the plain law). kHuber: w = 1 for |u| <= c, c / |u|
/// beyond (c = 1.345 by default: 95 % efficiency on Gaussian residuals). kTukey (biweight):
/// w = (1 - (u / c)^2)^2 for |u| <= c, 0 beyond (c = 4.6851, the same efficiency): gross
/// outliers get no weight at all. u is the residual's deviation from the median in units of the
/// scale (RobustWeights).
enum class RobustKind { kNone, kHuber, kTukey };

template <>
struct EnumNames<RobustKind> {
  static constexpr const char* noun = "robust estimator";
  static constexpr const char* argument = "robust";
  static constexpr EnumName<RobustKind> table[] = {
      {RobustKind::kNone, "none"},
      {RobustKind::kHuber, "huber"},
      {RobustKind::kTukey, "tukey"},
  };
};

/// "none", "huber", "tukey".
const char* robust_kind_name(RobustKind kind);

/// Iteratively reweighted least squares weights of one residual vector r (m,):
///   med = median(r_i), MAD = median |r_i - med|, sigma = max(1.4826 MAD, min_scale),
///   u_i = (r_i - med) / sigma, w_i = rho'(u_i) / u_i of the M-estimator (RobustKind),
/// over the active rows only (a mask; the others get w = 0). 1.4826 MAD is the standard
/// deviation of Gaussian residuals, estimated with a 50 % breakdown point; min_scale keeps the
/// weights defined when the residuals vanish (at convergence), in the residuals' units. (This is
/// the scheme of ViSP's vpRobust, written from its documentation.)
///
/// No heap allocation once the workspaces have seen the number of rows.
class RobustWeights {
 public:
  /// `tuning` c > 0 (0: the kind's default, 1.345 Huber, 4.6851 Tukey); `min_scale` >= 0.
  /// Throws std::invalid_argument naming the argument otherwise.
  explicit RobustWeights(RobustKind kind = RobustKind::kNone, double tuning = 0.0,
                         double min_scale = 1e-6);

  /// Weights (m,) of the residuals r (m,), all rows active. Throws std::invalid_argument naming
  /// "residuals" for NaN or inf.
  const Eigen::VectorXd& compute(const Eigen::Ref<const Eigen::VectorXd>& residuals);
  /// The same over the rows i with active(i) != 0 (the others weigh 0). Throws
  /// std::invalid_argument naming "active" if its size is not m.
  const Eigen::VectorXd& compute(const Eigen::Ref<const Eigen::VectorXd>& residuals,
                                 const Eigen::Ref<const Eigen::VectorXd>& active);
  /// The weights (n,) of n residuals, all active, written to `weights` (n,) with `scratch` (at
  /// least n values) as work space: compute(residuals) for a caller that holds the vectors (a
  /// workspace sized once for the largest n), weights() untouched; scale() and median() are
  /// those of these residuals. Throws std::invalid_argument naming "residuals" for NaN or inf
  /// and "weights" or "scratch" for sizes that do not fit.
  void compute_into(const Eigen::Ref<const Eigen::VectorXd>& residuals,
                    Eigen::Ref<Eigen::VectorXd> weights, Eigen::Ref<Eigen::VectorXd> scratch);
  /// weights() becomes (m,): weights(j) at row rows(j), 0 elsewhere (compute_into's weights of
  /// the active rows, placed). Throws std::invalid_argument naming "rows" for sizes or rows that
  /// do not fit.
  void set_weights(const Eigen::Ref<const Eigen::VectorXd>& weights,
                   const Eigen::Ref<const Eigen::VectorXi>& rows, Eigen::Index m);

  RobustKind kind() const { return kind_; }
  double tuning() const { return tuning_; }
  double min_scale() const { return min_scale_; }
  /// The weights of the last compute (m,).
  const Eigen::VectorXd& weights() const { return weights_; }
  /// sigma and med of the last compute.
  double scale() const { return scale_; }
  double median() const { return median_; }
  std::string repr() const;

 private:
  RobustKind kind_;
  double tuning_, min_scale_;
  double scale_ = 0.0, median_ = 0.0;
  Eigen::VectorXd weights_, work_;
};

/// The median of the first n entries of `values`, reordered in place (n > 0).
double median_in_place(Eigen::Ref<Eigen::VectorXd> values, Eigen::Index n);

}  // namespace visualservo
