#include "visualservo/control/robust_weights.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "visualservo/core/checks.hpp"

namespace visualservo {

const char* robust_kind_name(RobustKind kind) { return enum_name(kind); }

RobustWeights::RobustWeights(RobustKind kind, double tuning, double min_scale)
    : kind_(kind), tuning_(tuning), min_scale_(min_scale) {
  if (kind != RobustKind::kNone && kind != RobustKind::kHuber && kind != RobustKind::kTukey) {
    fail_argument("robust", "unknown robust estimator");
  }
  if (!(tuning >= 0.0) || !std::isfinite(tuning)) {
    fail_argument("tuning", "must be finite and > 0 (0: the estimator's default)");
  }
  if (!(min_scale >= 0.0) || !std::isfinite(min_scale)) {
    fail_argument("min_scale", "must be finite and >= 0");
  }
  if (tuning_ == 0.0) tuning_ = kind == RobustKind::kTukey ? 4.6851 : 1.345;
}

double median_in_place(Eigen::Ref<Eigen::VectorXd> values, Eigen::Index n) {
  double* begin = values.data();
  double* middle = begin + n / 2;
  std::nth_element(begin, middle, begin + n);
  if (n % 2 == 1) return *middle;
  const double lower = *std::max_element(begin, middle);  // the largest of the lower half
  return 0.5 * (lower + *middle);
}

const Eigen::VectorXd& RobustWeights::compute(const Eigen::Ref<const Eigen::VectorXd>& residuals) {
  const Eigen::Index m = residuals.size();
  if (weights_.size() != m) weights_.resize(m);
  if (work_.size() != m) work_.resize(m);
  compute_into(residuals, weights_, work_);
  return weights_;
}

void RobustWeights::compute_into(const Eigen::Ref<const Eigen::VectorXd>& residuals,
                                 Eigen::Ref<Eigen::VectorXd> weights,
                                 Eigen::Ref<Eigen::VectorXd> scratch) {
  const Eigen::Index n = residuals.size();
  if (weights.size() != n) fail_argument("weights", "must have one entry per residual");
  if (scratch.size() < n) fail_argument("scratch", "must hold at least one value per residual");
  require_finite(residuals, "residuals");
  median_ = 0.0;
  scale_ = min_scale_;
  if (n == 0 || kind_ == RobustKind::kNone) {
    weights.setOnes();
    return;
  }
  scratch.head(n) = residuals;
  median_ = median_in_place(scratch, n);
  scratch.head(n) = (residuals.array() - median_).abs();
  scale_ = std::max(1.4826 * median_in_place(scratch, n), min_scale_);
  if (kind_ == RobustKind::kHuber) {
    for (Eigen::Index i = 0; i < n; ++i) {
      const double u = std::abs(residuals(i) - median_) / scale_;
      weights(i) = u <= tuning_ ? 1.0 : tuning_ / u;
    }
  } else {
    for (Eigen::Index i = 0; i < n; ++i) {
      const double q = std::abs(residuals(i) - median_) / scale_ / tuning_;
      weights(i) = q < 1.0 ? (1.0 - q * q) * (1.0 - q * q) : 0.0;
    }
  }
}

const Eigen::VectorXd& RobustWeights::compute(const Eigen::Ref<const Eigen::VectorXd>& residuals,
                                              const Eigen::Ref<const Eigen::VectorXd>& active) {
  const Eigen::Index m = residuals.size();
  if (active.size() != m) fail_argument("active", "must have one entry per residual");
  require_finite(residuals, "residuals");
  if (weights_.size() != m) weights_.resize(m);
  if (work_.size() != m) work_.resize(m);
  // The active mask goes into weights_ first: work_ may be `active` itself.
  for (Eigen::Index i = 0; i < m; ++i) weights_(i) = active(i) != 0.0 ? 1.0 : 0.0;
  Eigen::Index n = 0;
  for (Eigen::Index i = 0; i < m; ++i) {
    if (weights_(i) != 0.0) work_(n++) = residuals(i);
  }
  median_ = 0.0;
  scale_ = min_scale_;
  if (n == 0 || kind_ == RobustKind::kNone) return weights_;
  median_ = median_in_place(work_, n);
  n = 0;
  for (Eigen::Index i = 0; i < m; ++i) {
    if (weights_(i) != 0.0) work_(n++) = std::abs(residuals(i) - median_);
  }
  scale_ = std::max(1.4826 * median_in_place(work_, n), min_scale_);
  for (Eigen::Index i = 0; i < m; ++i) {
    if (weights_(i) == 0.0) continue;
    const double u = std::abs(residuals(i) - median_) / scale_;
    if (kind_ == RobustKind::kHuber) {
      weights_(i) = u <= tuning_ ? 1.0 : tuning_ / u;
    } else {
      const double q = u / tuning_;
      weights_(i) = q < 1.0 ? (1.0 - q * q) * (1.0 - q * q) : 0.0;
    }
  }
  return weights_;
}

std::string RobustWeights::repr() const {
  std::ostringstream os;
  os << "RobustWeights(kind='" << robust_kind_name(kind_) << "', tuning=" << tuning_
     << ", min_scale=" << min_scale_ << ")";
  return os.str();
}

}  // namespace visualservo
