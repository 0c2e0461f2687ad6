#include "visualservo/features/photometric_features.hpp"

#include <cmath>
#include <sstream>

#include "visualservo/core/checks.hpp"
#include "visualservo/features/degenerate_feature.hpp"

namespace visualservo {

namespace {

// H = L^t L row by row (no temporary, whatever the number of rows).
void accumulate_normal_matrix(const InteractionMatrix& L, Matrix6d& H) {
  H.setZero();
  for (Eigen::Index k = 0; k < L.rows(); ++k) {
    const Eigen::Matrix<double, 1, 6> row = L.row(k);
    H.noalias() += row.transpose() * row;
  }
}

}  // namespace

PhotometricFeatures::PhotometricFeatures(const Camera& camera, int border, InteractionChoice choice)
    : ChoiceFeatureBase(choice), camera_(camera), border_(border) {
  if (border < 1) fail_argument("border", "must be >= 1 (the gradient needs a neighbour)");
  if (2 * border >= camera.width() || 2 * border >= camera.height()) {
    fail_argument("border", "leaves no pixel inside the image");
  }
}

void PhotometricFeatures::require_image(const Eigen::Ref<const GrayImage>& image,
                                        const char* name) const {
  if (image.rows() != camera_.height() || image.cols() != camera_.width()) {
    std::ostringstream os;
    os << "has shape (" << image.rows() << ", " << image.cols() << "); the camera's image is ("
       << camera_.height() << ", " << camera_.width() << ")";
    fail_argument(name, os.str());
  }
  require_finite(image, name);
}

void PhotometricFeatures::fill_interaction(const Eigen::Ref<const GrayImage>& image,
                                           const Eigen::Vector3d& plane, InteractionMatrix& L,
                                           Matrix6d& H) const {
  const int b = border_, W = camera_.width(), Hh = camera_.height();
  const double fx = camera_.fx(), fy = camera_.fy(), sk = camera_.skew();
  const double cx = camera_.cx(), cy = camera_.cy();
  Eigen::Index k = 0;
  // Accumulate the upper triangle of H; rows of L as fixed-size vectors.
  double h[21] = {};
  for (int r = b; r < Hh - b; ++r) {
    const double y = (r - cy) / fy;
    for (int c = b; c < W - b; ++c, ++k) {
      const double x = (c - cx - sk * y) / fx;
      const double Iu = 0.5 * (image(r, c + 1) - image(r, c - 1));
      const double Iv = 0.5 * (image(r + 1, c) - image(r - 1, c));
      const double Ix = fx * Iu, Iy = sk * Iu + fy * Iv;
      const double iz = plane(0) * x + plane(1) * y + plane(2);  // 1/Z
      // -(Ix L_x + Iy L_y), L_x, L_y of normalized_point_interaction.
      double row[6];
      row[0] = Ix * iz;
      row[1] = Iy * iz;
      row[2] = -(x * Ix + y * Iy) * iz;
      row[3] = -x * y * Ix - (1.0 + y * y) * Iy;
      row[4] = (1.0 + x * x) * Ix + x * y * Iy;
      row[5] = -y * Ix + x * Iy;
      int m = 0;
      for (int i = 0; i < 6; ++i) {
        L(k, i) = row[i];
        for (int j = i; j < 6; ++j) h[m++] += row[i] * row[j];
      }
    }
  }
  int m = 0;
  for (int i = 0; i < 6; ++i) {
    for (int j = i; j < 6; ++j, ++m) {
      H(i, j) = h[m];
      H(j, i) = h[m];
    }
  }
}

void PhotometricFeatures::set_desired(const Eigen::Ref<const GrayImage>& image,
                                      const Eigen::Vector3d& plane) {
  require_image(image, "image");
  require_finite(plane, "plane");
  const int b = border_;
  const Eigen::Index h = camera_.height() - 2 * b, w = camera_.width() - 2 * b;
  const Eigen::Index n = h * w;
  s_star_.resize(n);
  for (Eigen::Index r = 0; r < h; ++r) s_star_.segment(r * w, w) = image.row(r + b).segment(b, w);
  L_star_.resize(n, 6);
  fill_interaction(image, plane, L_star_, H_star_);
  if (!(H_star_.trace() > 0.0)) {
    fail_argument("image",
                  "has no gradient inside the border (a constant image): photometric features "
                  "need a textured desired image");
  }
  // Grey levels near 1e300 overflow H* = L*^t L* although L* is finite: refused.
  finish_desired(L_star_.allFinite() && H_star_.allFinite(), "image, plane");
  H_.setZero();  // s, e, L, H, g zeros until update (L = L* from the first update on)
  g_.setZero();
  cost_ = 0.0;
}

void PhotometricFeatures::update(const Eigen::Ref<const GrayImage>& image,
                                 const Eigen::Vector3d& plane) {
  require_desired("update");
  require_image(image, "image");
  require_finite(plane, "plane");
  const int b = border_;
  const Eigen::Index h = camera_.height() - 2 * b, w = camera_.width() - 2 * b;
  for (Eigen::Index r = 0; r < h; ++r) s_.segment(r * w, w) = image.row(r + b).segment(b, w);
  if (current_interaction_needed()) fill_interaction(image, plane, L_, H_);
  // The desired L: L = L* and H = H* from the first update on (same sizes: no allocation).
  if (choice_ == InteractionChoice::kDesired && !has_value_) H_ = H_star_;
  choose_interaction();
  if (choice_ == InteractionChoice::kMean) accumulate_normal_matrix(L_, H_);
  // A constant (or empty: all background) view has no gradient: the features say nothing of
  // the motion, the normal matrix of L is zero (current L) and the law undefined.
  if (!(s_.maxCoeff() - s_.minCoeff() > 1e-9 * (1.0 + s_.cwiseAbs().maxCoeff())) ||
      (choice_ != InteractionChoice::kDesired && !(H_.trace() > 0.0))) {
    clear_value();
    fail_degenerate("image",
                    "has no gradient inside the border (a constant or empty view): photometric "
                    "features are undefined");
  }
  finish_update("image, plane");
  g_.noalias() = L_.transpose() * e_;
  cost_ = e_.squaredNorm() / static_cast<double>(e_.size());
  if (!(H_.allFinite() && g_.allFinite() && std::isfinite(cost_))) {
    // Grey levels near 1e300: L and e are finite but their products overflow.
    clear_value();
    H_.setZero();
    g_.setZero();
    cost_ = 0.0;
    throw FeatureOverflow(
        "image, plane: the normal matrix L^t L, L^t e or the cost overflow (grey levels or "
        "inverse depths too large)");
  }
}

std::string PhotometricFeatures::repr() const {
  std::ostringstream os;
  os << "PhotometricFeatures(pixels=" << dimension() << ", border=" << border_ << ", interaction='"
     << interaction_choice_name(choice_) << "', camera=" << camera_.repr() << ")";
  return os.str();
}

}  // namespace visualservo
