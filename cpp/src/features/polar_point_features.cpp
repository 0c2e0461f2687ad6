#include "visualservo/features/polar_point_features.hpp"

#include <cmath>
#include <sstream>

#include "visualservo/core/checks.hpp"
#include "visualservo/features/angle_error.hpp"
#include "visualservo/features/degenerate_feature.hpp"

namespace visualservo {
namespace {

[[noreturn]] void fail_at_principal_point(const char* name, Eigen::Index i, double rho) {
  std::ostringstream os;
  os << "point " << i << " is at the principal point (rho = " << rho
     << " in normalized units): its polar angle theta is undefined";
  fail_degenerate(name, os.str());
}

}  // namespace

namespace {
// Strictly below pi / 2: |d_i| < kQuarterTurn for all i puts their circular mean within pi / 2.
constexpr double kQuarterTurn = 1.5707963267948966;  // pi / 2 rounded to nearest (below pi / 2)

// The block of polar_point_interaction from cos theta, sin theta and 1 / rho.
Eigen::Matrix<double, 2, 6> polar_block(double rho, double ir, double c, double s, double Z) {
  const double iz = 1.0 / Z, k = 1.0 + rho * rho;
  Eigen::Matrix<double, 2, 6> L;
  L << -c * iz, -s * iz, rho * iz, k * s, -k * c, 0.0,  //
      s * ir * iz, -c * ir * iz, 0.0, c * ir, s * ir, -1.0;
  return L;
}
}  // namespace

Eigen::Matrix<double, 2, 6> polar_point_interaction(double rho, double theta, double Z) {
  return polar_block(rho, 1.0 / rho, std::cos(theta), std::sin(theta), Z);
}

PolarPointFeatures::PolarPointFeatures(const Camera& camera, InteractionChoice choice)
    : ChoiceFeatureBase(choice),
      camera_(camera.pinhole()),
      inverse_fx_(1.0 / camera.fx()),
      inverse_fy_(1.0 / camera.fy()) {}

void PolarPointFeatures::polar_of(const Eigen::Ref<const Points2>& pixels, Eigen::VectorXd& s,
                                  const char* name) {
  for (Eigen::Index i = 0; i < pixels.rows(); ++i) {
    const double y = (pixels(i, 1) - camera_.cy()) * inverse_fy_;
    const double x = (pixels(i, 0) - camera_.cx() - camera_.skew() * y) * inverse_fx_;
    const double rho = std::sqrt(x * x + y * y);
    if (!(rho >= minimum_radius())) fail_at_principal_point(name, i, rho);
    // One division per point, 1 / rho, for cos, sin and L's second row (three divisions cost
    // a tenth of the control path; results move by rounding only).
    const double ir = 1.0 / rho;
    s(2 * i) = rho;
    s(2 * i + 1) = std::atan2(y, x);
    cos_sin_(i, 0) = x * ir;
    cos_sin_(i, 1) = y * ir;
    inverse_rho_(i) = ir;
  }
}

void PolarPointFeatures::fill_interaction(const Eigen::VectorXd& s,
                                          const Eigen::Ref<const Eigen::VectorXd>& depths,
                                          InteractionMatrix& L) const {
  const Eigen::Index n = depths.size();
  if (L.rows() != 2 * n) L.resize(2 * n, 6);
  for (Eigen::Index i = 0; i < n; ++i) {
    L.middleRows<2>(2 * i) =
        polar_block(s(2 * i), inverse_rho_(i), cos_sin_(i, 0), cos_sin_(i, 1), depths(i));
  }
}

void PolarPointFeatures::set_desired(const Eigen::Ref<const Points2>& pixels,
                                     const Eigen::Ref<const Eigen::VectorXd>& depths) {
  require_pixels_and_depths(pixels, depths);
  const Eigen::Index n = pixels.rows();
  cos_sin_.resize(n, 2);
  inverse_rho_.resize(n);
  Eigen::VectorXd s_star(2 * n);
  polar_of(pixels, s_star, "pixels");
  s_star_ = s_star;
  cos_sin_star_ = cos_sin_;
  fill_interaction(s_star_, depths, L_star_);
  finish_desired(L_star_.allFinite(), "pixels, depths");  // s, e, L zeros until update
  pixels_ws_.setZero(n, 2);
  depths_ws_.setZero(n);
}

void PolarPointFeatures::set_desired_from_points(const Eigen::Ref<const Points3>& points_d) {
  set_desired_from_projection(camera_, points_d, [this](const Points2& pixels, const auto& depths) {
    set_desired(pixels, depths);
  });
}

void PolarPointFeatures::update(const Eigen::Ref<const Points2>& pixels,
                                const Eigen::Ref<const Eigen::VectorXd>& depths) {
  require_desired("update");
  const Eigen::Index n = point_count();
  require_pixels_and_depths(pixels, depths, n);
  update_with_choice("pixels, depths", [&] {
    polar_of(pixels, s_, "pixels");
    if (current_interaction_needed()) fill_interaction(s_, depths, L_);
  });
  // Angular errors on one branch: within pi of their circular mean, arg sum exp(i (theta_i -
  // theta_i*)), from the cosines and sines of both angles (docs/conventions.md: a feature error
  // is a difference on the circle, not of the wrapped values). When every difference d_i is
  // within pi / 2 of zero, so is their circular mean, and each d_i is within pi of it: e_i =
  // d_i, without the mean (an atan2 a tenth of the update).
  // finish_update left the differences d_i = theta_i - theta_i* in e.
  bool near_zero = true;
  for (Eigen::Index i = 0; i < n; ++i)
    near_zero = near_zero && std::abs(e_(2 * i + 1)) < kQuarterTurn;
  if (near_zero) return;
  double c = 0.0, s = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    c += cos_sin_(i, 0) * cos_sin_star_(i, 0) + cos_sin_(i, 1) * cos_sin_star_(i, 1);
    s += cos_sin_(i, 1) * cos_sin_star_(i, 0) - cos_sin_(i, 0) * cos_sin_star_(i, 1);
  }
  const double mean = std::atan2(s, c);
  for (Eigen::Index i = 0; i < n; ++i)
    e_(2 * i + 1) = mean + wrap_angle_period(e_(2 * i + 1) - mean);
}

void PolarPointFeatures::update_from_points(const Eigen::Ref<const Points3>& points_c) {
  update_from_projection(camera_, points_c, point_count(), pixels_ws_, depths_ws_,
                         /*clear_on_overflow=*/false, [this] { update(pixels_ws_, depths_ws_); });
}

std::string PolarPointFeatures::repr() const {
  std::ostringstream os;
  os << "PolarPointFeatures(points=" << point_count() << ", interaction='"
     << interaction_choice_name(choice_) << "', camera=" << camera_.repr() << ")";
  return os.str();
}

}  // namespace visualservo
