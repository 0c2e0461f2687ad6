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

namespace {

// Places the k-th smallest of v[0, n) at v[k], the smaller ones before it and the larger after
// (what std::nth_element does): quickselect with a median-of-three pivot and a branchless
// partition. The residuals of a servo change every call, so the branches of std::nth_element's
// partition mispredict: 6-7 us per 400 values against 2.7 us here (varying inputs; on one input
// repeated the predictor learns it and std::nth_element wins). Ranges below 24 values, and any
// range still large after 40 rounds (many equal values), finish with std::nth_element.
void select_in_place(double* v, Eigen::Index n, Eigen::Index k) {
  Eigen::Index lo = 0, hi = n;  // the range [lo, hi) holds the k-th
  for (int round = 0; round < 40 && hi - lo > 24; ++round) {
    const Eigen::Index mid = lo + (hi - lo) / 2;
    double a = v[lo], b = v[mid], c = v[hi - 1];
    if (a > b) std::swap(a, b);
    if (b > c) std::swap(b, c);
    if (a > b) std::swap(a, b);
    v[lo] = a;
    v[mid] = c;
    v[hi - 1] = b;  // the pivot, the median of the three, last
    const double pivot = b;
    Eigen::Index store = lo;  // [lo, store) < pivot <= [store, i)
    for (Eigen::Index i = lo; i < hi - 1; ++i) {
      const double x = v[i];
      const bool less = x < pivot;
      v[i] = v[store];
      v[store] = x;
      store += less;
    }
    v[hi - 1] = v[store];
    v[store] = pivot;
    if (store == k) return;
    if (store < k) {
      lo = store + 1;
    } else {
      hi = store;
    }
  }
  std::nth_element(v + lo, v + k, v + hi);
}

// The weights of u = |r - med| / sigma without a branch on u (whether a residual is an
// outlier changes from call to call, and the branches mispredicted): Huber 1 for u <= c, c / u
// beyond, as c / max(u, c) (c / c is exactly 1); Tukey (1 - q^2)^2 for q = u / c < 1, 0 beyond,
// with q^2 capped at 1 (a NaN q, 0 / 0 with a zero scale floor, weighs 0 as before).
inline double huber_weight(double u, double c) { return c / std::max(u, c); }
inline double tukey_weight(double u, double c) {
  const double q = u / c;
  const double q2 = std::min(1.0, q * q);
  return (1.0 - q2) * (1.0 - q2);
}

}  // namespace

double median_in_place(Eigen::Ref<Eigen::VectorXd> values, Eigen::Index n) {
  double* begin = values.data();
  double* middle = begin + n / 2;
  select_in_place(begin, n, n / 2);
  if (n % 2 == 1) return *middle;
  // The largest of the lower half (vectorised: std::max_element's branch took a pass as long).
  const double lower = values.head(n / 2).maxCoeff();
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
  const double med = median_, c_sigma = tuning_ * scale_;
  if (c_sigma > 0.0 && std::isfinite(c_sigma) && std::isfinite(1.0 / c_sigma)) {
    // d_i = |r_i - med| (scratch is reordered). In products and one quotient that vectorise (the
    // two quotients a weight took were a tenth of a 200-point robust update, perf), equal to the
    // definitions below to rounding: Huber c / max(d / sigma, c) = c sigma / max(d, c sigma),
    // Tukey q = d / (c sigma). A scale whose product with c overflows or underflows, or 0
    // (min_scale 0), takes the definitions.
    const auto d = (residuals.array() - med).abs();
    if (kind_ == RobustKind::kHuber) {
      weights.array() = c_sigma / d.max(c_sigma);
    } else {
      const double inverse = 1.0 / c_sigma;
      weights.array() = (1.0 - (d * inverse).square().min(1.0)).square();
    }
    return;
  }
  if (kind_ == RobustKind::kHuber) {
    for (Eigen::Index i = 0; i < n; ++i) {
      weights(i) = huber_weight(std::abs(residuals(i) - median_) / scale_, tuning_);
    }
  } else {
    for (Eigen::Index i = 0; i < n; ++i) {
      weights(i) = tukey_weight(std::abs(residuals(i) - median_) / scale_, tuning_);
    }
  }
}

void RobustWeights::set_weights(const Eigen::Ref<const Eigen::VectorXd>& weights,
                                const Eigen::Ref<const Eigen::VectorXi>& rows, Eigen::Index m) {
  if (rows.size() != weights.size() || m < rows.size()) {
    fail_argument("rows", "must have one entry per weight, at most m");
  }
  if (weights_.size() != m) weights_.resize(m);
  weights_.setZero();
  for (Eigen::Index j = 0; j < rows.size(); ++j) {
    const int i = rows(j);
    if (i < 0 || i >= m) fail_argument("rows", "must be row indices in [0, m)");
    weights_(i) = weights(j);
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
    weights_(i) = kind_ == RobustKind::kHuber ? huber_weight(u, tuning_) : tukey_weight(u, tuning_);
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
