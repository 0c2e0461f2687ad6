#include "visualservo/features/image_point_features.hpp"

#include <sstream>

#include "visualservo/features/point_interaction.hpp"

namespace visualservo {

ImagePointFeatures::ImagePointFeatures(const Camera& camera, InteractionChoice choice)
    : ChoiceFeatureBase(choice), camera_(camera.pinhole()) {}

void ImagePointFeatures::fill_interaction(const Eigen::Ref<const Eigen::VectorXd>& s,
                                          const Eigen::Ref<const Eigen::VectorXd>& depths,
                                          InteractionMatrix& L) const {
  const Eigen::Index n = depths.size();
  if (L.rows() != 2 * n) L.resize(2 * n, 6);
  for (Eigen::Index i = 0; i < n; ++i) {
    L.middleRows<2>(2 * i) = pixel_point_interaction(camera_, s(2 * i), s(2 * i + 1), depths(i));
  }
}

void ImagePointFeatures::set_desired(const Eigen::Ref<const Points2>& pixels,
                                     const Eigen::Ref<const Eigen::VectorXd>& depths) {
  require_pixels_and_depths(pixels, depths);
  const Eigen::Index n = pixels.rows();
  s_star_.resize(2 * n);
  for (Eigen::Index i = 0; i < n; ++i) s_star_.segment<2>(2 * i) = pixels.row(i).transpose();
  fill_interaction(s_star_, depths, L_star_);
  finish_desired(L_star_.allFinite(), "pixels, depths");
  pixels_ws_.setZero(n, 2);
  depths_ws_.setZero(n);
}

void ImagePointFeatures::set_desired_from_points(const Eigen::Ref<const Points3>& points_d) {
  set_desired_from_projection(camera_, points_d, [this](const Points2& pixels, const auto& depths) {
    set_desired(pixels, depths);
  });
}

void ImagePointFeatures::update(const Eigen::Ref<const Points2>& pixels,
                                const Eigen::Ref<const Eigen::VectorXd>& depths) {
  require_desired("update");
  // require_pixels_and_depths(pixels, depths, n) written out: its call costs ~10 instructions a
  // 4-point update (callgrind), on the path that benchmarks/python/bench.py times.
  const Eigen::Index n = point_count();
  require_same_count(pixels.rows(), n, "pixels");
  require_same_count(depths.size(), n, "depths");
  require_finite(pixels, "pixels");
  require_positive_depths(depths, "depths");
  update_with_choice("pixels, depths", [&] {
    for (Eigen::Index i = 0; i < n; ++i) {
      s_(2 * i) = pixels(i, 0);
      s_(2 * i + 1) = pixels(i, 1);
    }
    if (current_interaction_needed()) fill_interaction(s_, depths, L_);
  });
}

void ImagePointFeatures::update_from_points(const Eigen::Ref<const Points3>& points_c) {
  update_from_projection(camera_, points_c, point_count(), pixels_ws_, depths_ws_,
                         /*clear_on_overflow=*/true, [this] { update(pixels_ws_, depths_ws_); });
}

std::string ImagePointFeatures::repr() const {
  std::ostringstream os;
  os << "ImagePointFeatures(points=" << point_count() << ", interaction='"
     << interaction_choice_name(choice_) << "', camera=" << camera_.repr() << ")";
  return os.str();
}

}  // namespace visualservo
