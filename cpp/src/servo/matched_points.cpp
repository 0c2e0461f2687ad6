#include "visualservo/servo/matched_points.hpp"

#include <algorithm>
#include <string>

#include "visualservo/core/checks.hpp"

namespace visualservo {

bool scheme_takes_matched_points(Scheme scheme, bool uses_rig) {
  static_cast<void>(uses_rig);  // points3d takes them with a camera and with a rig
  return scheme == Scheme::kIbvs || scheme == Scheme::kIbvsDepth || scheme == Scheme::kPolar ||
         scheme == Scheme::kPoints3d || scheme == Scheme::kStereoIbvs ||
         scheme == Scheme::kStereoDisparity;
}

MatchedLayout matched_layout(Scheme scheme, bool uses_rig, Eigen::Index n, Eigen::Index m) {
  MatchedLayout layout;
  // Every point scheme stacks the rows of point i together, in the points' order: ibvs and
  // polar (x, y) and (rho, theta), 2 rows; ibvs_depth (x Z, y Z, Z) and points3d (X, Y, Z), 3
  // rows; stereo_ibvs (u_l, v_l, u_r, v_r), 4 rows; stereo_disparity ((u_l + u_r) / d,
  // (v_l + v_r) / d, 1 / d), 3 rows. A scheme with another order changes only this map.
  const Eigen::Index per_point = n > 0 ? m / n : 0;
  layout.row_start.resize(static_cast<std::size_t>(n + 1));
  layout.rows.resize(static_cast<std::size_t>(n * per_point));
  for (Eigen::Index i = 0; i <= n; ++i) {
    layout.row_start[static_cast<std::size_t>(i)] = i * per_point;
  }
  for (Eigen::Index r = 0; r < n * per_point; ++r) layout.rows[static_cast<std::size_t>(r)] = r;
  const bool stereo = scheme == Scheme::kStereoIbvs || scheme == Scheme::kStereoDisparity;
  const bool rig_points = scheme == Scheme::kPoints3d && uses_rig;
  layout.pixels = !rig_points;
  layout.right = stereo;
  layout.points = rig_points;
  // The stereo features and the rig's points take at least 3 points (a rigid pose: two leave the
  // rotation about their line free).
  layout.min_points = stereo || rig_points ? 3 : 0;
  return layout;
}

void Servo::MatchedPoints::set_desired(const Measurement& desired, MatchedLayout layout) {
  layout_ = std::move(layout);
  n_ = static_cast<Eigen::Index>(layout_.row_start.size()) - 1;
  desired_ = Measurement();
  if (layout_.pixels) desired_.pixels = desired.pixels;
  if (layout_.right) desired_.right = desired.right;
  if (layout_.points) desired_.points = desired.points;
  desired_.depths = desired.depths;
  full_ = desired_;
  const Eigen::Index m = layout_.row_start.empty() ? 0 : layout_.row_start.back();
  active_ = Eigen::VectorXd::Zero(m);
  all_ = Eigen::VectorXd::Ones(m);
  seen_.assign(static_cast<std::size_t>(n_), 0);
  // A layout of consecutive rows per point, in the points' order, takes the direct path.
  per_point_ = n_ > 0 ? m / n_ : 0;
  for (Eigen::Index i = 0; i <= n_ && per_point_ > 0; ++i) {
    if (layout_.row_start[static_cast<std::size_t>(i)] != i * per_point_) per_point_ = 0;
  }
  for (Eigen::Index r = 0; r < m && per_point_ > 0; ++r) {
    if (layout_.rows[static_cast<std::size_t>(r)] != r) per_point_ = 0;
  }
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
  const Eigen::Index rows = n_ > 0 ? layout_.row_start.back() / n_ : 0;
  const Eigen::Index for_rank = rows > 0 ? (6 + rows - 1) / rows : 0;
  return std::max(for_rank, layout_.min_points);
}

namespace {
void require_rows(const Eigen::Index rows, const Eigen::Index k, const char* name) {
  if (rows != k) {
    fail_argument(name, std::string("must have one row per id (") + std::to_string(k) + "), got " +
                            std::to_string(rows));
  }
}
}  // namespace

void Servo::MatchedPoints::check(const Measurement& m, bool pixels, bool right, bool points) {
  const Eigen::Index n = n_, k = m.ids.size();
  if (k > n) {
    fail_argument("ids", std::to_string(k) + " ids for " + std::to_string(n) + " desired points");
  }
  if (pixels) require_rows(m.pixels.rows(), k, "pixels");
  if (right) require_rows(m.right.rows(), k, "right");
  if (points) require_rows(m.points.rows(), k, "points");
  if (m.depths.size() != 0 && m.depths.size() != k) {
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
}

const Measurement& Servo::MatchedPoints::expand(const Measurement& m) {
  check(m, layout_.pixels, layout_.right, layout_.points);
  const Eigen::Index k = m.ids.size();
  const bool depths = m.depths.size() != 0 && desired_.depths.size() == n_;
  // Unmatched points sit at their desired state: their rows are masked out of the law.
  if (layout_.pixels) full_.pixels = desired_.pixels;
  if (layout_.right) full_.right = desired_.right;
  if (layout_.points) full_.points = desired_.points;
  full_.depths = desired_.depths;
  active_.setZero();
  for (Eigen::Index j = 0; j < k; ++j) {
    const Eigen::Index id = m.ids(j);
    if (layout_.pixels) full_.pixels.row(id) = m.pixels.row(j);
    if (layout_.right) full_.right.row(id) = m.right.row(j);
    if (layout_.points) full_.points.row(id) = m.points.row(j);
    if (depths) full_.depths(id) = m.depths(j);
    if (per_point_ > 0) {  // the rows of point i are i r, ..., i r + r - 1
      active_.segment(id * per_point_, per_point_).setOnes();
      continue;
    }
    const auto i = static_cast<std::size_t>(id);
    for (Eigen::Index r = layout_.row_start[i]; r < layout_.row_start[i + 1]; ++r) {
      active_(layout_.rows[static_cast<std::size_t>(r)]) = 1.0;
    }
  }
  return full_;
}

}  // namespace visualservo
