#include "visualservo/features/ellipse_features.hpp"

#include <sstream>

#include "visualservo/core/checks.hpp"
#include "visualservo/features/degenerate_feature.hpp"

namespace visualservo {

Eigen::Matrix<double, 5, 6> ellipse_interaction(const Eigen::Matrix<double, 1, 5>& e,
                                                const Eigen::Vector3d& plane) {
  // The chain of the header (raw moments' eq. 13 of Chaumette 2004, with the uniform
  // ellipse's moments up to order 3) expanded and factored: Chaumette 2004's closed forms,
  // with 1/Z_g = A x_g + B y_g + C.
  const double xg = e(0), yg = e(1), n20 = e(2), n11 = e(3), n02 = e(4);
  const double A = plane(0), B = plane(1), C = plane(2);
  const double izg = A * xg + B * yg + C;
  Eigen::Matrix<double, 5, 6> L;
  L << -izg, 0.0, xg * izg + 4.0 * (A * n20 + B * n11), xg * yg + 4.0 * n11,
      -(1.0 + xg * xg + 4.0 * n20), yg,  //
      0.0, -izg, yg * izg + 4.0 * (A * n11 + B * n02), 1.0 + yg * yg + 4.0 * n02,
      -(xg * yg + 4.0 * n11), -xg,  //
      -2.0 * (A * n20 + B * n11), 0.0,
      2.0 * (2.0 * A * n20 * xg + B * n11 * xg + B * n20 * yg + C * n20),
      2.0 * (n11 * xg + n20 * yg), -4.0 * n20 * xg, 2.0 * n11,  //
      -(A * n11 + B * n02), -(A * n20 + B * n11),
      3.0 * A * n11 * xg + A * n20 * yg + B * n02 * xg + 3.0 * B * n11 * yg + 2.0 * C * n11,
      n02 * xg + 3.0 * n11 * yg, -(3.0 * n11 * xg + n20 * yg), n02 - n20,  //
      0.0, -2.0 * (A * n11 + B * n02),
      2.0 * (A * n02 * xg + A * n11 * yg + 2.0 * B * n02 * yg + C * n02), 4.0 * n02 * yg,
      -2.0 * (n02 * xg + n11 * yg), -2.0 * n11;
  return L;
}

void require_ellipses(const Eigen::Ref<const Ellipses>& ellipses, const char* name,
                      bool degenerate) {
  require_finite(ellipses, name);
  for (Eigen::Index i = 0; i < ellipses.rows(); ++i) {
    const double n20 = ellipses(i, 2), n11 = ellipses(i, 3), n02 = ellipses(i, 4);
    const double tr = n20 + n02;
    if (!(n20 > 0.0) || !(n02 > 0.0) || !(n20 * n02 - n11 * n11 > 1e-12 * tr * tr)) {
      std::ostringstream os;
      os << "ellipse " << i
         << " is degenerate (n20 n02 - n11^2 <= 0: a segment, as for a circle seen edge-on)";
      if (degenerate) fail_degenerate(name, os.str());
      fail_argument(name, os.str());
    }
  }
}

EllipseFeatures::EllipseFeatures(InteractionChoice choice) : ChoiceFeatureBase(choice) {}

void EllipseFeatures::set_desired(const Eigen::Ref<const Ellipses>& ellipses,
                                  const Eigen::Ref<const InverseDepthPlanes>& planes) {
  if (ellipses.rows() < 1) fail_argument("ellipses", "has no ellipses; at least 1 is needed");
  if (planes.rows() != ellipses.rows()) {
    fail_argument("planes", "must have one row per ellipse");
  }
  require_ellipses(ellipses, "ellipses");
  require_finite(planes, "planes");
  const Eigen::Index n = ellipses.rows();
  s_star_.resize(5 * n);
  L_star_.resize(5 * n, 6);
  for (Eigen::Index i = 0; i < n; ++i) {
    s_star_.segment<5>(5 * i) = ellipses.row(i).transpose();
    L_star_.middleRows<5>(5 * i) = ellipse_interaction(ellipses.row(i), planes.row(i).transpose());
  }
  finish_desired(L_star_.allFinite(), "ellipses, planes");  // s, e, L zeros until update
  ellipses_ws_.setZero(n, 5);
  planes_ws_.setZero(n, 3);
}

void EllipseFeatures::set_desired_from_circles(const Eigen::Ref<const Circles3>& circles_d) {
  require_projectable_circles(circles_d, "circles_d");
  Ellipses e;
  InverseDepthPlanes p;
  try_project_circles(circles_d, e, p);
  naming_errors("circles_d", [&] { set_desired(e, p); });
}

void EllipseFeatures::update(const Eigen::Ref<const Ellipses>& ellipses,
                             const Eigen::Ref<const InverseDepthPlanes>& planes) {
  require_desired("update");
  const Eigen::Index n = ellipse_count();
  if (ellipses.rows() != n) fail_argument("ellipses", "must have one row per desired ellipse");
  if (planes.rows() != n) fail_argument("planes", "must have one row per desired ellipse");
  require_ellipses(ellipses, "ellipses", true);
  require_finite(planes, "planes");
  update_with_choice("ellipses, planes", [&] {
    for (Eigen::Index i = 0; i < n; ++i) {
      s_.segment<5>(5 * i) = ellipses.row(i).transpose();
      if (current_interaction_needed()) {
        L_.middleRows<5>(5 * i) = ellipse_interaction(ellipses.row(i), planes.row(i).transpose());
      }
    }
  });
}

void EllipseFeatures::update_from_circles(const Eigen::Ref<const Circles3>& circles_c) {
  require_desired("update_from_circles");
  if (circles_c.rows() != ellipse_count()) {
    fail_argument("circles_c", "must have one row per desired ellipse");
  }
  if (!try_project_circles(circles_c, ellipses_ws_, planes_ws_)) {
    require_projectable_circles(circles_c, "circles_c");
  }
  naming_errors("circles_c", [&] { update(ellipses_ws_, planes_ws_); });
}

std::string EllipseFeatures::repr() const {
  std::ostringstream os;
  os << "EllipseFeatures(ellipses=" << ellipse_count() << ", interaction='"
     << interaction_choice_name(choice_) << "')";
  return os.str();
}

}  // namespace visualservo
