#include "visualservo/features/points_with_depth_features.hpp"

#include <sstream>

namespace visualservo {

PointsWithDepthFeatures::PointsWithDepthFeatures(const Camera& camera)
    : LinearPointFeatures(camera.K()), camera_(camera) {}

void PointsWithDepthFeatures::fill(const Eigen::Ref<const Points2>& pixels,
                                   const Eigen::Ref<const Eigen::VectorXd>& depths,
                                   Eigen::VectorXd& s) const {
  for (Eigen::Index i = 0; i < pixels.rows(); ++i) {
    const double Z = depths(i);
    s.segment<3>(3 * i) << pixels(i, 0) * Z, pixels(i, 1) * Z, Z;
  }
}

void PointsWithDepthFeatures::set_desired(const Eigen::Ref<const Points2>& pixels,
                                          const Eigen::Ref<const Eigen::VectorXd>& depths) {
  require_point_count(pixels.rows(), 3, "pixels");
  require_same_count(depths.size(), pixels.rows(), "depths");
  require_all_finite(pixels, "pixels");
  require_positive_depths(depths, "depths");
  s_star_.resize(3 * pixels.rows());
  fill(pixels, depths, s_star_);
  resize_for(pixels.rows());
}

void PointsWithDepthFeatures::update(const Eigen::Ref<const Points2>& pixels,
                                     const Eigen::Ref<const Eigen::VectorXd>& depths) {
  require_desired("update");
  require_same_count(pixels.rows(), point_count(), "pixels");
  require_same_count(depths.size(), point_count(), "depths");
  require_all_finite(pixels, "pixels");
  require_positive_depths(depths, "depths");
  fill(pixels, depths, s_);
  finish_linear_update();
}

std::string PointsWithDepthFeatures::repr() const {
  std::ostringstream os;
  os << "PointsWithDepthFeatures(points=" << point_count() << ", camera=" << camera_.repr() << ")";
  return os.str();
}

}  // namespace visualservo
