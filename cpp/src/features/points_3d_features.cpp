#include "visualservo/features/points_3d_features.hpp"

#include <sstream>

namespace visualservo {

Points3DFeatures::Points3DFeatures(const Camera& camera)
    : PixelDepthPointFeatures(Eigen::Matrix3d::Identity(), camera),
      K_inverse_(camera.K_inverse()) {}

void Points3DFeatures::fill(const Eigen::Ref<const Points2>& pixels,
                            const Eigen::Ref<const Eigen::VectorXd>& depths,
                            Eigen::VectorXd& s) const {
  for (Eigen::Index i = 0; i < pixels.rows(); ++i) {
    s.segment<3>(3 * i) =
        depths(i) * (K_inverse_ * Eigen::Vector3d(pixels(i, 0), pixels(i, 1), 1.0));
  }
}

std::string Points3DFeatures::repr() const {
  std::ostringstream os;
  os << "Points3DFeatures(points=" << point_count() << ")";
  return os.str();
}

}  // namespace visualservo
