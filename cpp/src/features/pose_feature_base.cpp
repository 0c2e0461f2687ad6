#include "visualservo/features/pose_feature_base.hpp"

#include "visualservo/core/checks.hpp"
#include "visualservo/geometry/rotation.hpp"

namespace visualservo {

PoseFeatureBase::PoseFeatureBase(const Pose& dTo) : dTo_(dTo) {
  require_pose(dTo, "dTo");
  s_.setZero(6);
  s_star_.setZero(6);
  e_.setZero(6);
  L_.setZero(6, 6);
  L_inverse_.setZero();
  has_desired_ = true;
}

void PoseFeatureBase::finish_pose_update(bool extra_finite, const char* inputs) {
  if (!(extra_finite && L_inverse_.allFinite())) {
    clear_value();
    L_inverse_.setZero();
    fail_argument(inputs, "too large: the interaction matrix or its inverse overflows");
  }
  try {
    finish_update(inputs);
  } catch (const std::invalid_argument&) {
    L_inverse_.setZero();
    throw;
  }
}

void PoseFeatureBase::require_pose(const Pose& cTo, const char* name) {
  require_finite(cTo.matrix(), name);
  const Eigen::Matrix3d R = cTo.linear();
  if (!is_rotation(R, 1e-6)) fail_argument(name, "rotation block is not a rotation matrix");
}

}  // namespace visualservo
