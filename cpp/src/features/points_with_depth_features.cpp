#include "visualservo/features/points_with_depth_features.hpp"

#include <sstream>

namespace visualservo {

PointsWithDepthFeatures::PointsWithDepthFeatures(const Camera& camera)
    : PixelDepthPointFeatures(camera.K(), camera) {}

void PointsWithDepthFeatures::fill(const Eigen::Ref<const Points2>& pixels,
                                   const Eigen::Ref<const Eigen::VectorXd>& depths,
                                   Eigen::VectorXd& s) const {
  for (Eigen::Index i = 0; i < pixels.rows(); ++i) {
    const double Z = depths(i);
    s.segment<3>(3 * i) << pixels(i, 0) * Z, pixels(i, 1) * Z, Z;
  }
}

std::string PointsWithDepthFeatures::repr() const {
  std::ostringstream os;
  os << "PointsWithDepthFeatures(points=" << point_count() << ", camera=" << camera_.repr() << ")";
  return os.str();
}

}  // namespace visualservo
