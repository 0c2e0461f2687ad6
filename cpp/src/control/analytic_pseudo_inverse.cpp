#include "visualservo/control/analytic_pseudo_inverse.hpp"

#include <Eigen/LU>
#include <cmath>

#include "visualservo/core/checks.hpp"
#include "visualservo/geometry/rotation.hpp"
#include "visualservo/geometry/skew.hpp"

namespace visualservo {
namespace {

Points3 centred(const Eigen::Ref<const Points3>& points_o, Eigen::Vector3d& centroid) {
  if (points_o.rows() < 3) {
    fail_argument("points_o",
                  "has " + std::to_string(points_o.rows()) + " points; at least 3 are needed");
  }
  require_finite(points_o, "points_o");
  centroid = points_o.colwise().mean().transpose();
  Points3 b = points_o;
  b.rowwise() -= centroid.transpose();
  return b;
}

Eigen::Matrix3d moment(const Points3& b, const Eigen::Matrix3d& R, const Eigen::Matrix3d& A) {
  const Eigen::Matrix3d W = R.transpose() * A.transpose() * A * R;
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  for (Eigen::Index i = 0; i < b.rows(); ++i) {
    const Eigen::Matrix3d B = skew(b.row(i).transpose());
    M += B * W * B;
  }
  return M;
}

Eigen::Matrix3d checked_inverse(const Eigen::Matrix3d& M, double scale, const char* inputs) {
  if (!M.allFinite()) fail_argument(inputs, "too large: the moment matrix M overflows");
  // M is negative semi-definite; singular when the points are collinear.
  if (!(std::abs(M.determinant()) > 1e-12 * std::pow(scale, 3))) {
    fail_argument("points_o", "are collinear: the moment matrix M is singular");
  }
  return M.inverse();
}

Eigen::Matrix<double, 6, Eigen::Dynamic> closed_form(const Eigen::Matrix3d& A, const Pose& cTo,
                                                     const Eigen::Ref<const Points3>& points_o) {
  require_finite(cTo.matrix(), "cTo");
  require_rotation(cTo.linear(), "cTo (rotation block)");
  const bool is_identity = A == Eigen::Matrix3d::Identity();
  Eigen::Vector3d centroid;
  const Points3 b = centred(points_o, centroid);
  const Eigen::Matrix3d R = cTo.linear();
  const Eigen::Vector3d p = cTo * centroid;
  const Eigen::Matrix3d M = moment(b, R, A);
  const Eigen::Matrix3d M_inv =
      checked_inverse(M, M.cwiseAbs().maxCoeff(), is_identity ? "points_o" : "K, points_o");
  const Eigen::Index n = b.rows();
  const Eigen::Matrix3d AtA_inv_At = (A.transpose() * A).inverse() * A.transpose();
  const Eigen::Matrix3d P = skew(p);
  Eigen::Matrix<double, 6, Eigen::Dynamic> Lp(6, 3 * n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Matrix3d T =
        R * M_inv * skew(b.row(i).transpose()) * R.transpose() * A.transpose();
    Lp.block<3, 3>(0, 3 * i) = -AtA_inv_At / static_cast<double>(n) + P * T;
    Lp.block<3, 3>(3, 3 * i) = T;
  }
  require_finite_result(Lp, "cTo, points_o", "too large: the pseudo-inverse overflows");
  return Lp;
}

}  // namespace

Eigen::Matrix3d target_moment_matrix(const Eigen::Ref<const Points3>& points_o) {
  Eigen::Vector3d centroid;
  const Points3 b = centred(points_o, centroid);
  const Eigen::Matrix3d M = moment(b, Eigen::Matrix3d::Identity(), Eigen::Matrix3d::Identity());
  require_finite_result(M, "points_o", "are too large: the moment matrix M overflows");
  return M;
}

Eigen::Matrix3d depth_moment_matrix(const Eigen::Ref<const Points3>& points_o,
                                    const Eigen::Matrix3d& cRo, const Eigen::Matrix3d& K) {
  require_rotation(cRo, "cRo");
  require_camera_matrix(K, "K");
  Eigen::Vector3d centroid;
  const Points3 b = centred(points_o, centroid);
  const Eigen::Matrix3d M = moment(b, cRo, K);
  require_finite_result(M, "points_o, K", "are too large: the moment matrix M overflows");
  return M;
}

bool is_isotropic_target(const Eigen::Ref<const Points3>& points_o, double tolerance) {
  require_non_negative(tolerance, "tolerance");
  Eigen::Vector3d centroid;
  const Points3 b = centred(points_o, centroid);
  const Eigen::Matrix3d C = b.transpose() * b;
  require_finite_result(C, "points_o", "are too large: sum b b^t overflows");
  const double alpha = C.trace() / 3.0;
  if (!(alpha > 0.0)) return false;
  return (C - alpha * Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <= tolerance * alpha;
}

Eigen::Matrix<double, 6, Eigen::Dynamic> points_with_depth_pseudo_inverse(
    const Eigen::Matrix3d& K, const Pose& cTo, const Eigen::Ref<const Points3>& points_o) {
  require_camera_matrix(K, "K");
  return closed_form(K, cTo, points_o);
}

Eigen::Matrix<double, 6, Eigen::Dynamic> points_3d_pseudo_inverse(
    const Pose& cTo, const Eigen::Ref<const Points3>& points_o) {
  return closed_form(Eigen::Matrix3d::Identity(), cTo, points_o);
}

}  // namespace visualservo
