#include "visualservo/features/feature_base.hpp"

#include <cmath>
#include <sstream>

#include "visualservo/core/all_finite.hpp"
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

void require_point_count(Eigen::Index count, Eigen::Index minimum, const char* name) {
  if (count < minimum) {
    std::ostringstream os;
    os << "has " << count << " points; this feature needs at least " << minimum;
    fail_argument(name, os.str());
  }
}

void require_same_count(Eigen::Index count, Eigen::Index expected, const char* name) {
  if (count != expected) {
    std::ostringstream os;
    os << "has " << count << " points but the desired features have " << expected;
    fail_argument(name, os.str());
  }
}

void require_positive_depths(const Eigen::Ref<const Eigen::VectorXd>& depths, const char* name) {
  for (Eigen::Index i = 0; i < depths.size(); ++i) {
    if (!std::isfinite(depths(i))) fail_not_finite(name);
    if (!(depths(i) > 0.0)) {
      std::ostringstream os;
      os << "depth " << i << " is " << depths(i)
         << " <= 0: the point is not in front of the camera";
      fail_argument(name, os.str());
    }
  }
}

void require_points_in_front(const Eigen::Ref<const Points3>& points, const char* name) {
  if (!points.allFinite()) fail_not_finite(name);
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    if (!(points(i, 2) > 0.0)) {
      std::ostringstream os;
      os << "point " << i << " has Z = " << points(i, 2) << " <= 0: it is at or behind the camera";
      fail_argument(name, os.str());
    }
  }
}

void fail_not_finite(const char* name) { fail_argument(name, "contains NaN or inf"); }

void fail_pixel_overflow(const char* name) {
  fail_argument(name, "a pixel overflows (a point too close to the plane Z = 0)");
}

const char* interaction_choice_name(InteractionChoice choice) { return enum_name(choice); }

InteractionChoice interaction_choice_from_name(const std::string& name) {
  return enum_from_name<InteractionChoice>(name);
}

}  // namespace visualservo
