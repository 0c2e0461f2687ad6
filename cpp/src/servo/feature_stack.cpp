#include "visualservo/servo/feature_stack.hpp"

#include <utility>

#include "visualservo/core/checks.hpp"

namespace visualservo {

/// The stacked s, s*, e and L (a FeatureBase whose state FeatureStack writes).
class FeatureStack::Stacked : public FeatureBase {
 public:
  void set_desired(const Eigen::VectorXd& s_star) {
    s_star_ = s_star;
    finish_desired(true, "desired");
  }
  Eigen::VectorXd& s() { return s_; }
  InteractionMatrix& L() { return L_; }
  void finish(const char* inputs) { finish_update(inputs); }
  void clear() { clear_value(); }
};

FeatureStack::FeatureStack() : stacked_(std::make_unique<Stacked>()) {}
FeatureStack::~FeatureStack() = default;
FeatureStack::FeatureStack(FeatureStack&&) noexcept = default;
FeatureStack& FeatureStack::operator=(FeatureStack&&) noexcept = default;

void FeatureStack::add(std::unique_ptr<TaskFeature> feature, std::vector<Eigen::Index> select,
                       Eigen::VectorXd desired) {
  if (!feature) fail_argument("feature", "must not be empty");
  for (const Eigen::Index i : select) {
    if (i < 0) {
      fail_argument("select", "of feature '" + feature->name() +
                                  "': component indices must be >= 0, got " + std::to_string(i));
    }
  }
  if (desired.size() > 0 && !desired.allFinite()) {
    fail_argument("desired", "of feature '" + feature->name() + "': must be finite");
  }
  Member m;
  m.feature = std::move(feature);
  m.select = std::move(select);
  m.desired = std::move(desired);
  members_.push_back(std::move(m));
  stacked_ = std::make_unique<Stacked>();  // a new task: its desired state is to be set
  forward_ = nullptr;
}

void FeatureStack::interleave(std::vector<Eigen::Index> rows_per_point) {
  if (rows_per_point.size() != members_.size()) {
    fail_argument("rows_per_point", "needs one count per member (" +
                                        std::to_string(members_.size()) + "), got " +
                                        std::to_string(rows_per_point.size()));
  }
  for (std::size_t k = 0; k < members_.size(); ++k) {
    if (rows_per_point[k] < 1) fail_argument("rows_per_point", "counts must be >= 1");
    if (!members_[k].select.empty()) {
      fail_argument("rows_per_point", "member '" + members_[k].feature->name() +
                                          "' has a selection: interleaved members take all rows");
    }
  }
  rows_per_point_ = std::move(rows_per_point);
  stacked_ = std::make_unique<Stacked>();
  forward_ = nullptr;
}

void FeatureStack::set_law(std::unique_ptr<StackLaw> law) {
  law_ = std::move(law);
  stacked_ = std::make_unique<Stacked>();
  forward_ = nullptr;
}

Eigen::Index FeatureStack::row_count(std::size_t k) const {
  const Member& m = members_.at(k);
  return m.select.empty() ? m.dimension : static_cast<Eigen::Index>(m.select.size());
}

std::string FeatureStack::name() const {
  std::string out;
  for (const Member& m : members_) out += (out.empty() ? "" : " + ") + m.feature->name();
  return out.empty() ? "empty stack" : out;
}

void FeatureStack::set_desired(const Measurement& desired) {
  if (members_.empty()) fail_argument("features", "a task needs at least one feature");
  if (single() != nullptr && !law_) {
    TaskFeature* only = members_[0].feature.get();
    // Forwarded: the member is the task (a failed set_desired leaves it as the member does).
    only->set_desired(desired);
    members_[0].dimension = only->features() ? only->features()->dimension() : 0;
    forward_ = only;
    return;
  }
  forward_ = nullptr;
  Eigen::Index rows = 0;
  for (Member& m : members_) {
    m.feature->set_desired(desired);
    const FeatureBase* f = m.feature->features();
    m.dimension = f ? f->dimension() : 0;
    if (m.desired.size() > 0 && m.desired.size() != m.dimension) {
      fail_argument("desired", "of feature '" + m.feature->name() + "': must have " +
                                   std::to_string(m.dimension) + " components, got " +
                                   std::to_string(m.desired.size()));
    }
    for (const Eigen::Index i : m.select) {
      if (i >= m.dimension) {
        fail_argument("select", "of feature '" + m.feature->name() + "': component " +
                                    std::to_string(i) + " is out of range (it has " +
                                    std::to_string(m.dimension) + ")");
      }
    }
    m.first = rows;
    rows += m.select.empty() ? m.dimension : static_cast<Eigen::Index>(m.select.size());
  }
  if (!rows_per_point_.empty()) {
    // Interleaved: member k's rows of point i start at i * stride_ + first(k).
    stride_ = 0;
    for (std::size_t k = 0; k < members_.size(); ++k) {
      members_[k].first = stride_;
      stride_ += rows_per_point_[k];
    }
    const Eigen::Index points = members_[0].dimension / rows_per_point_[0];
    for (std::size_t k = 0; k < members_.size(); ++k) {
      if (members_[k].dimension != points * rows_per_point_[k]) {
        fail_argument("rows_per_point", "member '" + members_[k].feature->name() + "' has " +
                                            std::to_string(members_[k].dimension) + " rows, not " +
                                            std::to_string(rows_per_point_[k]) +
                                            " for each of the " + std::to_string(points) +
                                            " points");
      }
    }
  }
  Eigen::VectorXd s_star(rows);
  for (std::size_t k = 0; k < members_.size(); ++k) {
    const Member& m = members_[k];
    const Eigen::VectorXd& d = m.desired.size() > 0 ? m.desired : m.feature->features()->desired();
    if (!rows_per_point_.empty()) {
      const Eigen::Index b = rows_per_point_[k];
      for (Eigen::Index i = 0; i < m.dimension / b; ++i) {
        for (Eigen::Index c = 0; c < b; ++c) s_star(i * stride_ + m.first + c) = d(i * b + c);
      }
    } else if (m.select.empty()) {
      s_star.segment(m.first, m.dimension) = d;
    } else {
      for (std::size_t r = 0; r < m.select.size(); ++r) s_star(m.first + r) = d(m.select[r]);
    }
  }
  stacked_->set_desired(s_star);
}

void FeatureStack::copy_rows(const Member& m, const FeatureBase& f) {
  Eigen::VectorXd& s = stacked_->s();
  InteractionMatrix& L = stacked_->L();
  const Eigen::VectorXd& v = f.value();
  const InteractionMatrix& Lm = f.interaction_matrix();
  if (!rows_per_point_.empty()) {
    const Eigen::Index b = rows_per_point_[static_cast<std::size_t>(&m - members_.data())];
    for (Eigen::Index i = 0; i < m.dimension / b; ++i) {
      for (Eigen::Index c = 0; c < b; ++c) {
        s(i * stride_ + m.first + c) = v(i * b + c);
        L.row(i * stride_ + m.first + c) = Lm.row(i * b + c);
      }
    }
  } else if (m.select.empty()) {
    for (Eigen::Index r = 0; r < m.dimension; ++r) {
      s(m.first + r) = v(r);
      L.row(m.first + r) = Lm.row(r);
    }
  } else {
    for (std::size_t r = 0; r < m.select.size(); ++r) {
      const Eigen::Index row = m.first + static_cast<Eigen::Index>(r);
      s(row) = v(m.select[r]);
      L.row(row) = Lm.row(m.select[r]);
    }
  }
}

void FeatureStack::update_stacked(const Measurement& measurement) {
  if (!stacked_->has_desired()) fail_argument("update", "set the desired features first");
  try {
    for (Member& m : members_) {
      m.feature->update(measurement);
      const FeatureBase& f = *m.feature->features();
      if (f.dimension() != m.dimension || f.value().size() != m.dimension) {
        fail_argument("feature '" + m.feature->name() + "'",
                      "its dimension changed from " + std::to_string(m.dimension) + " to " +
                          std::to_string(f.value().size()));
      }
      copy_rows(m, f);
    }
    if (law_) law_->update(*this);
  } catch (...) {
    stacked_->clear();
    throw;
  }
  stacked_->finish("measurement");
}

const FeatureBase* FeatureStack::stacked_features() const {
  return stacked_->has_desired() ? stacked_.get() : nullptr;
}

const TaskFeature* FeatureStack::single() const {
  if (members_.size() != 1) return nullptr;
  const Member& m = members_[0];
  return m.select.empty() && m.desired.size() == 0 ? m.feature.get() : nullptr;
}

const Matrix6d* FeatureStack::stacked_inverse() const {
  return law_ ? law_->interaction_matrix_inverse() : nullptr;
}

}  // namespace visualservo
