#pragma once
/// A servo task built from several features: their errors and interaction matrices stacked,
/// e = (e_1, ..., e_k) and L = (L_1; ...; L_k), each member with its own desired value and an
/// optional selection of its components (ViSP users: vpServo::addFeature with a select mask).

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "visualservo/servo/task_feature.hpp"

namespace visualservo {

/// The stacked features of a task; itself a TaskFeature, so that Servo runs it like a named
/// scheme. No heap allocation per update once set_desired has sized the workspaces (the
/// members' own updates are those of their families).
class FeatureStack final : public TaskFeature {
 public:
  FeatureStack();
  ~FeatureStack() override;
  FeatureStack(FeatureStack&&) noexcept;
  FeatureStack& operator=(FeatureStack&&) noexcept;

  /// Appends a member. `select`: the indices of its components that enter the task (each
  /// in [0, its dimension), checked at set_desired; empty: all). `desired`: its desired
  /// value s* (its whole dimension), replacing the one set_desired measures (empty: measured).
  /// std::invalid_argument naming the member for a null feature or a negative index. The
  /// stack then has no desired value until the next set_desired.
  void add(std::unique_ptr<TaskFeature> feature, std::vector<Eigen::Index> select = {},
           Eigen::VectorXd desired = Eigen::VectorXd());
  /// Number of members.
  std::size_t size() const { return members_.size(); }
  /// The member `k` (0-based).
  const TaskFeature& member(std::size_t k) const { return *members_.at(k).feature; }
  /// The rows of the stacked task that member `k` fills, [first, first + count).
  Eigen::Index first_row(std::size_t k) const { return members_.at(k).first; }
  Eigen::Index row_count(std::size_t k) const;

  std::string name() const override;
  /// Every member's s* (from `desired`, or its given value), then the stacked s*; throws
  /// std::invalid_argument naming the member for a selection index out of range or a given
  /// desired value of the wrong size.
  void set_desired(const Measurement& desired) override;
  /// Every member's update, then the stacked s, e and L; std::invalid_argument naming the
  /// member if its dimension changed.
  void update(const Measurement& measurement) override;
  const FeatureBase* features() const override;
  /// A single member without selection or given desired value: its own law's matrices (the
  /// stack is then that member exactly), else nullptr.
  const Matrix6d* interaction_matrix_inverse() const override;
  const InteractionMatrix* control_matrix() const override;
  const Eigen::VectorXd* control_error() const override;
  bool partitioned_law() const override;

 private:
  struct Member {
    std::unique_ptr<TaskFeature> feature;
    std::vector<Eigen::Index> select;
    Eigen::VectorXd desired;
    Eigen::Index dimension = 0;  // the member's own dimension
    Eigen::Index first = 0;      // its first row in the stack
  };
  class Stacked;
  const TaskFeature* single() const;
  std::vector<Member> members_;
  std::unique_ptr<Stacked> stacked_;
};

}  // namespace visualservo
