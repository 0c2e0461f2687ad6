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
  Eigen::VectorXd s_star(rows);
  for (const Member& m : members_) {
    const Eigen::VectorXd& d = m.desired.size() > 0 ? m.desired : m.feature->features()->desired();
    if (m.select.empty()) {
      s_star.segment(m.first, m.dimension) = d;
    } else {
      for (std::size_t r = 0; r < m.select.size(); ++r) s_star(m.first + r) = d(m.select[r]);
    }
  }
  stacked_->set_desired(s_star);
}

void FeatureStack::update(const Measurement& measurement) {
  if (!stacked_->has_desired()) fail_argument("update", "set the desired features first");
  Eigen::VectorXd& s = stacked_->s();
  InteractionMatrix& L = stacked_->L();
  try {
    for (Member& m : members_) {
      m.feature->update(measurement);
      const FeatureBase& f = *m.feature->features();
      if (f.dimension() != m.dimension || f.value().size() != m.dimension) {
        fail_argument("feature '" + m.feature->name() + "'",
                      "its dimension changed from " + std::to_string(m.dimension) + " to " +
                          std::to_string(f.value().size()));
      }
      const Eigen::VectorXd& v = f.value();
      const InteractionMatrix& Lm = f.interaction_matrix();
      if (m.select.empty()) {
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
  } catch (...) {
    stacked_->clear();
    throw;
  }
  stacked_->finish("measurement");
}

const FeatureBase* FeatureStack::features() const {
  return stacked_->has_desired() ? stacked_.get() : nullptr;
}

const TaskFeature* FeatureStack::single() const {
  if (members_.size() != 1) return nullptr;
  const Member& m = members_[0];
  return m.select.empty() && m.desired.size() == 0 ? m.feature.get() : nullptr;
}

const Matrix6d* FeatureStack::interaction_matrix_inverse() const {
  const TaskFeature* f = single();
  return f ? f->interaction_matrix_inverse() : nullptr;
}

const InteractionMatrix* FeatureStack::control_matrix() const {
  const TaskFeature* f = single();
  return f ? f->control_matrix() : nullptr;
}

const Eigen::VectorXd* FeatureStack::control_error() const {
  const TaskFeature* f = single();
  return f ? f->control_error() : nullptr;
}

bool FeatureStack::partitioned_law() const {
  const TaskFeature* f = single();
  return f != nullptr && f->partitioned_law();
}

}  // namespace visualservo
