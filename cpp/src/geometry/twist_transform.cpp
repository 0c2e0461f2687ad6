#include "visualservo/geometry/twist_transform.hpp"

#include "visualservo/geometry/skew.hpp"

namespace visualservo {

Matrix6d twist_transform(const Pose& aTb) {
  const Eigen::Matrix3d R = aTb.linear();
  Matrix6d V;
  V.topLeftCorner<3, 3>() = R;
  V.topRightCorner<3, 3>() = skew(aTb.translation()) * R;
  V.bottomLeftCorner<3, 3>().setZero();
  V.bottomRightCorner<3, 3>() = R;
  return V;
}

}  // namespace visualservo
