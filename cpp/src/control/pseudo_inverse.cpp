#include "visualservo/control/pseudo_inverse.hpp"

#include <Eigen/Householder>
#include <cmath>
#include <limits>
#include <sstream>

#include "visualservo/core/checks.hpp"

namespace visualservo {

PseudoInverse::PseudoInverse(double relative_threshold) : threshold_(relative_threshold) {
  if (!(relative_threshold >= 0.0 && relative_threshold < 1.0)) {
    fail_argument("relative_threshold", "must be in [0, 1)");
  }
  tau_.setZero();
  sigma_.setZero();
  sigma_inverse_.setZero();
}

void PseudoInverse::compute(const Eigen::Ref<const InteractionMatrix>& L) {
  const Eigen::Index m = L.rows();
  if (m < 1) fail_argument("L", "has no rows");
  if (!L.allFinite()) fail_argument("L", "contains NaN or inf");
  rows_ = m;
  Matrix6d R;
  if (m > 6) {
    if (qr_.rows() != m) qr_.resize(m, 6);
    qr_ = L;
    double workspace[6];
    for (int k = 0; k < 6; ++k) {
      double beta;
      qr_.col(k).tail(m - k).makeHouseholderInPlace(tau_(k), beta);
      qr_(k, k) = beta;
      if (k < 5) {
        qr_.bottomRightCorner(m - k, 5 - k)
            .applyHouseholderOnTheLeft(qr_.col(k).tail(m - k - 1), tau_(k), workspace);
      }
    }
    R = qr_.topRows<6>().triangularView<Eigen::Upper>();
  } else {
    R.setZero();
    R.topRows(m) = L;
  }
  svd_.compute(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
  sigma_ = svd_.singularValues();
  if (m < 6) sigma_.tail(6 - m).setZero();  // exactly zero: L has only m rows
  const double cutoff = threshold_ * sigma_(0);
  rank_ = 0;
  for (int i = 0; i < 6; ++i) {
    if (sigma_(i) > cutoff && sigma_(i) > 0.0) {
      sigma_inverse_(i) = 1.0 / sigma_(i);
      ++rank_;
    } else {
      sigma_inverse_(i) = 0.0;
    }
  }
}

void PseudoInverse::solve(const Eigen::Ref<const Eigen::VectorXd>& b, Vector6d& x) {
  if (rows_ == 0) fail_argument("solve", "call compute(L) first");
  if (b.size() != rows_) {
    std::ostringstream os;
    os << "has size " << b.size() << " but L has " << rows_ << " rows";
    fail_argument("e", os.str());
  }
  Vector6d c = Vector6d::Zero();
  if (rows_ > 6) {
    if (b_ws_.size() != rows_) b_ws_.resize(rows_);
    b_ws_ = b;
    double workspace[1];
    for (int k = 0; k < 6; ++k) {
      b_ws_.tail(rows_ - k).applyHouseholderOnTheLeft(qr_.col(k).tail(rows_ - k - 1), tau_(k),
                                                       workspace);
    }
    c = b_ws_.head<6>();
  } else {
    c.head(rows_) = b;
  }
  const Vector6d y = sigma_inverse_.cwiseProduct(svd_.matrixU().transpose() * c);
  x.noalias() = svd_.matrixV() * y;
}

Eigen::Matrix<double, 6, Eigen::Dynamic> PseudoInverse::matrix() {
  if (rows_ == 0) fail_argument("matrix", "call compute(L) first");
  Eigen::Matrix<double, 6, Eigen::Dynamic> P(6, rows_);
  Eigen::VectorXd unit = Eigen::VectorXd::Zero(rows_);
  Vector6d x;
  for (Eigen::Index j = 0; j < rows_; ++j) {
    unit(j) = 1.0;
    solve(unit, x);
    P.col(j) = x;
    unit(j) = 0.0;
  }
  return P;
}

double PseudoInverse::condition_number() const {
  if (rows_ == 0) return std::numeric_limits<double>::quiet_NaN();
  if (!(sigma_(5) > 0.0)) return std::numeric_limits<double>::infinity();
  return sigma_(0) / sigma_(5);
}

Eigen::Matrix<double, 6, Eigen::Dynamic> pseudo_inverse(const Eigen::Ref<const InteractionMatrix>& L,
                                                        double relative_threshold) {
  PseudoInverse p(relative_threshold);
  p.compute(L);
  return p.matrix();
}

}  // namespace visualservo
