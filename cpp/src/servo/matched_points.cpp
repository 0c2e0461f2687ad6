#include "visualservo/servo/matched_points.hpp"

#include <algorithm>
#include <string>

#include "visualservo/core/checks.hpp"

namespace visualservo {

bool scheme_takes_matched_points(Scheme scheme, bool uses_rig) {
  return scheme == Scheme::kIbvs || scheme == Scheme::kIbvsDepth || scheme == Scheme::kPolar ||
         (scheme == Scheme::kPoints3d && !uses_rig);
}

void Servo::MatchedPoints::set_desired(const Measurement& desired, Eigen::Index feature_dimension) {
  desired_.pixels = desired.pixels;
  desired_.depths = desired.depths;
  full_ = desired_;
  const Eigen::Index n = desired_.pixels.rows();
  rows_per_point_ = n > 0 ? feature_dimension / n : 0;
  active_ = Eigen::VectorXd::Zero(feature_dimension);
  all_ = Eigen::VectorXd::Ones(feature_dimension);
  seen_.assign(static_cast<std::size_t>(n), 0);
}

const ControlOutput& Servo::MatchedPoints::law(ControlLaw& law, const FeatureBase& f, bool matched,
                                               RobustKind robust) const {
  if (!matched && robust == RobustKind::kNone) {
    return law.compute(f.interaction_matrix(), f.error());
  }
  return law.compute_weighted(f.interaction_matrix(), f.error(), matched ? active_ : all_);
}

const InteractionMatrix& Servo::MatchedPoints::masked_matrix(const FeatureBase& f) {
  const InteractionMatrix& L = f.interaction_matrix();
  if (masked_L_.rows() != L.rows()) masked_L_.resize(L.rows(), 6);
  masked_L_.noalias() = active_.asDiagonal() * L;
  return masked_L_;
}

const Eigen::VectorXd& Servo::MatchedPoints::masked_error(const FeatureBase& f) {
  const Eigen::VectorXd& e = f.error();
  if (masked_e_.size() != e.size()) masked_e_.resize(e.size());
  masked_e_.noalias() = active_.asDiagonal() * e;
  return masked_e_;
}

Eigen::Index Servo::MatchedPoints::min_points(int option) const {
  if (option > 0) return option;
  return rows_per_point_ > 0 ? (6 + rows_per_point_ - 1) / rows_per_point_ : 0;
}

const Measurement& Servo::MatchedPoints::expand(const Measurement& m) {
  const Eigen::Index n = desired_.pixels.rows(), k = m.ids.size();
  if (k > n) {
    fail_argument("ids", std::to_string(k) + " ids for " + std::to_string(n) + " desired points");
  }
  if (m.pixels.rows() != k) {
    fail_argument("pixels", "must have one row per id (" + std::to_string(k) + "), got " +
                                std::to_string(m.pixels.rows()));
  }
  const bool depths = m.depths.size() != 0;
  if (depths && m.depths.size() != k) {
    fail_argument("depths", "must have one value per id (" + std::to_string(k) +
                                ") or none (the desired depths), got " +
                                std::to_string(m.depths.size()));
  }
  std::fill(seen_.begin(), seen_.end(), 0);
  for (Eigen::Index j = 0; j < k; ++j) {
    const int id = m.ids(j);
    if (id < 0 || id >= n) {
      fail_argument("ids", "id " + std::to_string(id) + " is not a desired point's index (0 to " +
                               std::to_string(n - 1) + ")");
    }
    if (seen_[static_cast<std::size_t>(id)]) {
      fail_argument("ids", "id " + std::to_string(id) + " is given twice");
    }
    seen_[static_cast<std::size_t>(id)] = 1;
  }
  // Unmatched points sit at their desired state: their rows are masked out of the law.
  full_.pixels = desired_.pixels;
  full_.depths = desired_.depths;
  active_.setZero();
  for (Eigen::Index j = 0; j < k; ++j) {
    const Eigen::Index id = m.ids(j);
    full_.pixels.row(id) = m.pixels.row(j);
    if (depths) full_.depths(id) = m.depths(j);
    active_.segment(id * rows_per_point_, rows_per_point_).setOnes();
  }
  return full_;
}

}  // namespace visualservo
