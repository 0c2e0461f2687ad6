#include "visualservo/control/control_law.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "visualservo/core/all_finite.hpp"
#include "visualservo/core/checks.hpp"
#include "visualservo/core/stable_norm.hpp"
#include "visualservo/geometry/twist_transform.hpp"

namespace visualservo {
namespace {

// Reweighting steps of the robust law (each a weighted least-squares fit and new weights).
constexpr int kRobustIterations = 5;

double checked_threshold(double singular_threshold) {
  if (!(singular_threshold >= 0.0 && singular_threshold < 1.0)) {
    std::ostringstream os;
    os << "must be in [0, 1), got " << singular_threshold;
    fail_argument("singular_threshold", os.str());
  }
  return singular_threshold;
}

/// ||e||, or throws naming "e" if even the scaled norm overflows.
double checked_error_norm(const Eigen::Ref<const Eigen::VectorXd>& e) {
  const double n = stable_norm(e);
  if (!std::isfinite(n)) fail_argument("e", "is too large: its norm overflows");
  return n;
}

}  // namespace

const char* control_status_name(ControlStatus status) { return enum_name(status); }

ControlLaw::ControlLaw(const AdaptiveGain& gain, double singular_threshold, double condition_limit)
    : gain_(gain),
      condition_limit_(condition_limit),
      max_linear_(std::numeric_limits<double>::infinity()),
      max_angular_(std::numeric_limits<double>::infinity()),
      eTc_(Pose::Identity()),
      V_ec_(Matrix6d::Identity()),
      pinv_(checked_threshold(singular_threshold)) {
  if (!(condition_limit > 1.0)) fail_argument("condition_limit", "must be > 1 (inf: no limit)");
  // The fast path only vouches for matrices below both limits; the rest get the exact SVD.
  pinv_.set_fast_condition_limit(std::min(1e4, condition_limit));
}

void ControlLaw::set_saturation(double max_linear_speed, double max_angular_speed) {
  if (!(max_linear_speed > 0.0)) fail_argument("max_linear_speed", "must be > 0 (inf: none)");
  if (!(max_angular_speed > 0.0)) fail_argument("max_angular_speed", "must be > 0 (inf: none)");
  max_linear_ = max_linear_speed;
  max_angular_ = max_angular_speed;
}

void ControlLaw::set_eTc(const Pose& eTc) {
  if (!eTc.matrix().allFinite()) fail_argument("eTc", "contains NaN or inf");
  eTc_ = eTc;
  V_ec_ = twist_transform(eTc);
}

const ControlOutput& ControlLaw::compute(const Eigen::Ref<const InteractionMatrix>& L,
                                         const Eigen::Ref<const Eigen::VectorXd>& e) {
  return compute_least_squares(L, e, false);
}

const ControlOutput& ControlLaw::compute_partitioned(const Eigen::Ref<const InteractionMatrix>& L,
                                                     const Eigen::Ref<const Eigen::VectorXd>& e) {
  return compute_least_squares(L, e, true);
}

const ControlOutput& ControlLaw::compute_least_squares(const Eigen::Ref<const InteractionMatrix>& L,
                                                       const Eigen::Ref<const Eigen::VectorXd>& e,
                                                       bool partitioned) {
  if (e.size() != L.rows()) {
    std::ostringstream os;
    os << "has size " << e.size() << " but L has " << L.rows() << " rows";
    fail_argument("e", os.str());
  }
  if (!all_finite(e)) fail_argument("e", "contains NaN or inf");
  const double error_norm = checked_error_norm(e);
  if (partitioned) {
    pinv_.compute_partitioned(L);
  } else {
    pinv_.compute(L);
  }
  Vector6d x;
  pinv_.solve(e, x);
  out_.error_norm = error_norm;
  out_.rank = pinv_.rank();
  out_.condition_number = pinv_.condition_number();
  out_.used_svd = pinv_.used_svd();
  if (out_.rank < 6) {
    out_.status = ControlStatus::kSingular;
  } else if (out_.condition_number > condition_limit_) {
    out_.status = ControlStatus::kIllConditioned;
  } else {
    out_.status = ControlStatus::kOk;
  }
  finish(x, gain_.value(out_.error_norm));
  return out_;
}

const ControlOutput& ControlLaw::compute_weighted(const Eigen::Ref<const InteractionMatrix>& L,
                                                  const Eigen::Ref<const Eigen::VectorXd>& e,
                                                  const Eigen::Ref<const Eigen::VectorXd>& active) {
  if (e.size() != L.rows()) {
    std::ostringstream os;
    os << "has size " << e.size() << " but L has " << L.rows() << " rows";
    fail_argument("e", os.str());
  }
  if (!all_finite(e)) fail_argument("e", "contains NaN or inf");
  if (active.size() != e.size()) fail_argument("active", "must have one entry per row of e");
  if (WL_.rows() != L.rows()) WL_.resize(L.rows(), 6);
  if (We_.size() != e.size()) We_.resize(e.size());
  // The weights start as the mask (RobustKind::kNone weighs every active row 1).
  const Eigen::VectorXd* w = &robust_.compute(e, active);
  if (robust_.kind() != RobustKind::kNone) {
    // IRLS: the residuals are those of the weighted fit e ~ L x, r = e - L x, so that the rows
    // a camera motion explains (the inliers, however large their error) keep their weight and
    // the rows it cannot explain lose it. From the plain fit of the active rows.
    for (Eigen::Index i = 0; i < e.size(); ++i) We_(i) = active(i) != 0.0 ? 1.0 : 0.0;
    w = &We_;
    Vector6d x;
    for (int iteration = 0; iteration < kRobustIterations; ++iteration) {
      WL_.noalias() = w->asDiagonal() * L;
      We_ = w->cwiseProduct(e);
      pinv_.compute(WL_);
      pinv_.solve(We_, x);
      We_ = e;
      We_.noalias() -= L * x;  // r = e - L x
      w = &robust_.compute(We_, active);
    }
  }
  WL_.noalias() = w->asDiagonal() * L;
  We_.noalias() = w->asDiagonal() * e;
  return compute_least_squares(WL_, We_, false);
}

const ControlOutput& ControlLaw::compute_with_inverse(const Matrix6d& L_inverse,
                                                      const Eigen::Ref<const Eigen::VectorXd>& e) {
  if (e.size() != 6) {
    std::ostringstream os;
    os << "has size " << e.size() << " but L^-1 is 6 x 6";
    fail_argument("e", os.str());
  }
  if (!e.allFinite()) fail_argument("e", "contains NaN or inf");
  if (!L_inverse.allFinite()) fail_argument("L_inverse", "contains NaN or inf");
  out_.error_norm = checked_error_norm(e);
  // Fast: kappa_F = ||L^-1||_F ||L||_F >= kappa_2; exact SVD only when it exceeds the limit.
  lu_.compute(L_inverse);
  const Matrix6d L = lu_.inverse();
  const double kappa =
      L.allFinite() ? L.norm() * L_inverse.norm() : std::numeric_limits<double>::infinity();
  if (std::isfinite(kappa) && kappa <= pinv_.fast_condition_limit()) {
    out_.used_svd = false;
    out_.condition_number = kappa;
    out_.rank = 6;
  } else {
    out_.used_svd = true;
    svd_.compute(L_inverse);
    const Vector6d& sigma = svd_.singularValues();
    out_.rank = 0;
    if (svd_.info() != Eigen::Success) {
      // The SVD refused its input: its singular values are undefined, L^-1 is treated as
      // singular.
      out_.condition_number = std::numeric_limits<double>::infinity();
    } else {
      out_.condition_number =
          sigma(5) > 0.0 ? sigma(0) / sigma(5) : std::numeric_limits<double>::infinity();
      for (int i = 0; i < 6; ++i) {
        if (sigma(i) > singular_threshold() * sigma(0) && sigma(i) > 0.0) ++out_.rank;
      }
    }
  }
  if (out_.rank < 6) {
    out_.status = ControlStatus::kSingular;
  } else if (out_.condition_number > condition_limit_) {
    out_.status = ControlStatus::kIllConditioned;
  } else {
    out_.status = ControlStatus::kOk;
  }
  const Vector6d x = L_inverse * e;
  finish(x, gain_.value(out_.error_norm));
  return out_;
}

void ControlLaw::finish(const Vector6d& raw, double lambda) {
  out_.gain = lambda;
  out_.twist = -lambda * raw;
  if (!out_.twist.allFinite()) {
    // L^+ e (or lambda L^+ e) beyond the largest double: no twist can be commanded.
    overflow();
    return;
  }
  double scale = 1.0;
  const double v = out_.twist.head<3>().norm();
  const double w = out_.twist.tail<3>().norm();
  if (v > max_linear_) scale = std::min(scale, max_linear_ / v);
  if (w > max_angular_) scale = std::min(scale, max_angular_ / w);
  out_.saturation_scale = scale;
  if (scale < 1.0) out_.twist *= scale;
  out_.twist_e.noalias() = V_ec_ * out_.twist;
  if (!out_.twist_e.allFinite()) overflow();
}

void ControlLaw::overflow() {
  out_.status = ControlStatus::kOverflow;
  out_.twist.setZero();
  out_.twist_e.setZero();
  out_.saturation_scale = 1.0;
}

std::string ControlLaw::repr() const {
  std::ostringstream os;
  os << "ControlLaw(gain=" << gain_.repr() << ", singular_threshold=" << singular_threshold()
     << ", condition_limit=" << condition_limit_ << ", max_linear_speed=" << max_linear_
     << ", max_angular_speed=" << max_angular_ << ")";
  return os.str();
}

}  // namespace visualservo
