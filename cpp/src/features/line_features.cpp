#include "visualservo/features/line_features.hpp"

#include <cmath>
#include <sstream>

#include "visualservo/core/checks.hpp"
#include "visualservo/features/degenerate_feature.hpp"

namespace visualservo {

Eigen::Matrix<double, 2, 6> line_interaction(double rho, double theta,
                                             const Eigen::Vector4d& plane) {
  const double c = std::cos(theta), s = std::sin(theta);
  const double lr = (plane(0) * rho * c + plane(1) * rho * s + plane(2)) / plane(3);
  const double lt = (plane(0) * s - plane(1) * c) / plane(3);
  const double q = 1.0 + rho * rho;
  Eigen::Matrix<double, 2, 6> L;
  L << lr * c, lr * s, -lr * rho, q * s, -q * c, 0.0,  //
      lt * c, lt * s, -lt * rho, -rho * c, -rho * s, -1.0;
  return L;
}

LineFeatures::LineFeatures(InteractionChoice choice) : ChoiceFeatureBase(choice) {}

void LineFeatures::require_planes(const Eigen::Ref<const Planes4>& planes, const char* name,
                                  bool degenerate) const {
  require_finite(planes, name);
  for (Eigen::Index i = 0; i < planes.rows(); ++i) {
    const double abc2 = planes.row(i).head<3>().squaredNorm();
    if (!(abc2 > 0.0) || !(planes(i, 3) * planes(i, 3) > 1e-24 * abc2)) {
      std::ostringstream os;
      os << "plane " << i
         << " passes through the optical centre (D = 0) or has (A, B, C) = 0: choose a plane "
            "holding the line that misses the optical centre";
      if (degenerate) fail_degenerate(name, os.str());
      fail_argument(name, os.str());
    }
  }
}

void LineFeatures::set_desired(const Eigen::Ref<const Points2>& rho_theta,
                               const Eigen::Ref<const Planes4>& planes) {
  if (rho_theta.rows() < 1) fail_argument("rho_theta", "has no lines; at least 1 is needed");
  if (planes.rows() != rho_theta.rows()) {
    fail_argument("planes", "must have one row per line of rho_theta");
  }
  require_finite(rho_theta, "rho_theta");
  require_planes(planes, "planes");
  const Eigen::Index n = rho_theta.rows();
  s_star_.resize(2 * n);
  L_star_.resize(2 * n, 6);
  for (Eigen::Index i = 0; i < n; ++i) {
    s_star_(2 * i) = rho_theta(i, 0);
    s_star_(2 * i + 1) = wrap_angle(rho_theta(i, 1));
    L_star_.middleRows<2>(2 * i) =
        line_interaction(s_star_(2 * i), s_star_(2 * i + 1), planes.row(i).transpose());
  }
  finish_desired(L_star_.allFinite(), "rho_theta, planes");  // s, e, L zeros until update
  rho_theta_ws_.setZero(n, 2);
  planes_ws_.setZero(n, 4);
}

void LineFeatures::set_desired_from_lines(const Eigen::Ref<const Lines3>& lines_d) {
  require_projectable_lines(lines_d, "lines_d");
  Points2 rt;
  Planes4 planes;
  try_project_lines(lines_d, rt, planes);
  naming_errors("lines_d", [&] { set_desired(rt, planes); });
}

void LineFeatures::update(const Eigen::Ref<const Points2>& rho_theta,
                          const Eigen::Ref<const Planes4>& planes) {
  require_desired("update");
  const Eigen::Index n = line_count();
  if (rho_theta.rows() != n) fail_argument("rho_theta", "must have one row per desired line");
  if (planes.rows() != n) fail_argument("planes", "must have one row per desired line");
  require_finite(rho_theta, "rho_theta");
  require_planes(planes, "planes", true);
  update_with_choice("rho_theta, planes", [&] {
    for (Eigen::Index i = 0; i < n; ++i) {
      double rho = rho_theta(i, 0);
      double theta = rho_theta(i, 1);
      // The representative with |theta - theta*| <= pi/2 (see the class comment).
      double dt = theta - s_star_(2 * i + 1);
      if (!(std::abs(dt) <= 3.0 * M_PI)) dt = std::remainder(dt, 2.0 * M_PI);
      while (dt > M_PI) dt -= 2.0 * M_PI;
      while (dt <= -M_PI) dt += 2.0 * M_PI;
      if (dt > 0.5 * M_PI) {
        dt -= M_PI;
        rho = -rho;
      } else if (dt < -0.5 * M_PI) {
        dt += M_PI;
        rho = -rho;
      }
      theta = s_star_(2 * i + 1) + dt;
      s_(2 * i) = rho;
      s_(2 * i + 1) = theta;
      if (current_interaction_needed()) {
        L_.middleRows<2>(2 * i) = line_interaction(rho, theta, planes.row(i).transpose());
      }
    }
  });
}

void LineFeatures::update_from_lines(const Eigen::Ref<const Lines3>& lines_c) {
  require_desired("update_from_lines");
  if (lines_c.rows() != line_count()) {
    fail_argument("lines_c", "must have one row per desired line");
  }
  if (!try_project_lines(lines_c, rho_theta_ws_, planes_ws_)) {
    require_projectable_lines(lines_c, "lines_c");
  }
  naming_errors("lines_c", [&] { update(rho_theta_ws_, planes_ws_); });
}

std::string LineFeatures::repr() const {
  std::ostringstream os;
  os << "LineFeatures(lines=" << line_count() << ", interaction='"
     << interaction_choice_name(choice_) << "')";
  return os.str();
}

}  // namespace visualservo
