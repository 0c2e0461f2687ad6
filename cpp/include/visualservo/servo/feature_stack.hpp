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

class FeatureStack;

/// The law's own matrices of a stack of several members, computed from the members' states
/// after each update: a named scheme decomposed into members (make_scheme_stack) keeps the
/// arithmetic of its law (the closed-form inverse of the pose schemes, eq. 72).
class StackLaw {
 public:
  virtual ~StackLaw() = default;
  /// After every member's update: the law's matrices from the members (no heap allocation).
  /// Throws as the family the stack decomposes would (std::invalid_argument naming "cTo" for an
  /// inverse that overflows).
  virtual void update(const FeatureStack& stack) = 0;
  /// The closed-form inverse of the stacked L (6x6), else nullptr.
  virtual const Matrix6d* interaction_matrix_inverse() const = 0;
};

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
  /// Members interleaved per point instead of one after the other (the row order of a family
  /// that stacks per point, such as (u Z, v Z, Z) of points with depth): member k gives
  /// `rows_per_point[k]` rows per point, every member the same number of points (checked at
  /// set_desired), and the stack's rows of point i are member 0's rows of point i, then member
  /// 1's, ... std::invalid_argument naming "rows_per_point" for a size other than the number of
  /// members, a count < 1, or a member with a selection.
  void interleave(std::vector<Eigen::Index> rows_per_point);
  /// The law's own matrices of this stack (see StackLaw), replacing the members'.
  void set_law(std::unique_ptr<StackLaw> law);
  /// Number of members.
  std::size_t size() const { return members_.size(); }
  /// The member `k` (0-based).
  const TaskFeature& member(std::size_t k) const { return *members_.at(k).feature; }
  /// The rows of the stacked task that member `k` fills, [first, first + count) (without
  /// interleave(): with it, its rows of each point, see interleave).
  Eigen::Index first_row(std::size_t k) const { return members_.at(k).first; }
  Eigen::Index row_count(std::size_t k) const;

  std::string name() const override;
  /// Every member's s* (from `desired`, or its given value), then the stacked s*; throws
  /// std::invalid_argument naming the member for a selection index out of range or a given
  /// desired value of the wrong size.
  void set_desired(const Measurement& desired) override;
  /// Every member's update, then the stacked s, e and L; std::invalid_argument naming the
  /// member if its dimension changed.
  void update(const Measurement& measurement) override {
    if (forward_) {
      forward_->update(measurement);
      return;
    }
    update_stacked(measurement);
  }
  const FeatureBase* features() const override {
    return forward_ ? forward_->features() : stacked_features();
  }
  /// A single member without selection or given desired value is forwarded: its own features
  /// and law's matrices (the stack is then that member exactly, at no extra cost per update).
  /// Otherwise the StackLaw's matrices (set_law), else nullptr.
  const Matrix6d* interaction_matrix_inverse() const override {
    return forward_ ? forward_->interaction_matrix_inverse() : stacked_inverse();
  }
  const InteractionMatrix* control_matrix() const override {
    return forward_ ? forward_->control_matrix() : nullptr;
  }
  const Eigen::VectorXd* control_error() const override {
    return forward_ ? forward_->control_error() : nullptr;
  }
  bool partitioned_law() const override { return forward_ && forward_->partitioned_law(); }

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
  void update_stacked(const Measurement& measurement);
  const FeatureBase* stacked_features() const;
  const Matrix6d* stacked_inverse() const;
  void copy_rows(const Member& m, const FeatureBase& f);
  std::vector<Member> members_;
  std::unique_ptr<Stacked> stacked_;
  std::vector<Eigen::Index> rows_per_point_;  // interleave(): rows per point of each member
  Eigen::Index stride_ = 0;                   // interleave(): rows of each point in the stack
  std::unique_ptr<StackLaw> law_;
  TaskFeature* forward_ = nullptr;  // the single member, once the desired state is set
};

}  // namespace visualservo
