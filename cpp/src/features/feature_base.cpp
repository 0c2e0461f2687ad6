#include "visualservo/features/feature_base.hpp"

#include <cmath>
#include <sstream>

#include "visualservo/core/checks.hpp"

namespace visualservo {

void FeatureBase::require_desired(const char* function) const {
  if (!has_desired_) fail_argument(function, "set the desired features (set_desired) first");
}

void FeatureBase::finish_desired(bool extra_finite, const char* inputs) {
  if (!(extra_finite && s_star_.allFinite())) {
    s_star_.resize(0);
    s_.resize(0);
    e_.resize(0);
    L_.resize(0, 6);
    has_desired_ = false;
    has_value_ = false;
    fail_argument(inputs,
                  "the desired features overflow (values too large, or depths or "
                  "disparities too small)");
  }
  const Eigen::Index m = s_star_.size();
  s_.setZero(m);
  e_.setZero(m);
  L_.setZero(m, 6);
  has_desired_ = true;
  has_value_ = false;
}

void FeatureBase::clear_value() {
  s_.setZero();
  e_.setZero();
  L_.setZero();
  has_value_ = false;
}

void FeatureBase::finish_update(const char* inputs) {
  e_ = s_ - s_star_;
  if (!(all_finite(s_) && all_finite(e_) && all_finite(L_))) {
    clear_value();
    throw FeatureOverflow(std::string(inputs) +
                          ": the features, their error or the interaction matrix overflow "
                          "(values too large, or depths or disparities too small)");
  }
  has_value_ = true;
}

const char* interaction_choice_name(InteractionChoice choice) { return enum_name(choice); }

InteractionChoice interaction_choice_from_name(const std::string& name) {
  return enum_from_name<InteractionChoice>(name);
}

}  // namespace visualservo
