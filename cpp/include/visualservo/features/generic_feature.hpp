#pragma once
/// A feature whose s, s* and L are computed elsewhere (ViSP users: vpGenericFeature): a user's
/// own feature, written in Python or C++, that takes part in a servo task like a built-in one.

#include <string>

#include "visualservo/features/feature_base.hpp"

namespace visualservo {

/// s, s* and L given from outside. Every value is checked: finite, and L of shape (m, 6) for
/// the m = s*.size() coordinates; a failing check throws std::invalid_argument naming the
/// feature (`name`) and the argument.
class GenericFeature : public FeatureBase {
 public:
  explicit GenericFeature(std::string name = "feature");
  const std::string& name() const { return name_; }
  /// The desired value s* (m >= 1, finite).
  void set_desired(const Eigen::Ref<const Eigen::VectorXd>& s_star);
  /// The current value s (m,) and its interaction matrix L (m, 6); no heap allocation once
  /// sized.
  void update(const Eigen::Ref<const Eigen::VectorXd>& s,
              const Eigen::Ref<const Eigen::MatrixXd>& L);

 private:
  std::string name_;
};

}  // namespace visualservo
