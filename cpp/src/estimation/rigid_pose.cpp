#include "visualservo/estimation/rigid_pose.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "visualservo/core/checks.hpp"

namespace visualservo {

Pose fit_rigid_pose(const Eigen::Ref<const Points3>& model_points_o,
                    const Eigen::Ref<const Points3>& measured_points_c) {
  const Eigen::Index n = model_points_o.rows();
  if (n < 3) fail_argument("model_points_o", "needs at least 3 points, got " + std::to_string(n));
  if (measured_points_c.rows() != n) {
    fail_argument("measured_points_c", "has " + std::to_string(measured_points_c.rows()) +
                                           " points but model_points_o has " + std::to_string(n));
  }
  require_finite(model_points_o, "model_points_o");
  require_finite(measured_points_c, "measured_points_c");

  // Coordinates are bounded by 1e100 m (docs/conventions.md), as in every other function.
  for (const auto& [points, name] : {std::pair{&model_points_o, "model_points_o"},
                                     std::pair{&measured_points_c, "measured_points_c"}}) {
    if (!(points->cwiseAbs().maxCoeff() <= kCoordinateBound)) {
      fail_argument(name, "has coordinates above 1e100 in magnitude");
    }
  }
  // Each cloud in units of its largest coordinate (a power of two: exact): the scatter and
  // cross-covariance are sums of products of coordinates, which underflow below about 1e-154
  // m (an undefined SVD out); the rotation does not depend on either unit.
  const auto unit = [](const Eigen::Ref<const Points3>& points) {
    const double largest = points.cwiseAbs().maxCoeff();
    if (!(largest > 0.0)) return 1.0;
    int exponent = 0;
    std::frexp(largest, &exponent);
    return std::ldexp(1.0, exponent - 1);  // in (largest / 2, largest]
  };
  const double model_scale = unit(model_points_o), measured_scale = unit(measured_points_c);
  const Points3 model = model_points_o / model_scale;
  const Points3 measured = measured_points_c / measured_scale;
  const Eigen::RowVector3d model_centroid = model.colwise().mean();
  const Eigen::RowVector3d measured_centroid = measured.colwise().mean();
  // Cross-covariance C = sum_i (p_i - p_bar)(P_i - P_bar)^t and the model's scatter.
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector3d P = (model.row(i) - model_centroid).transpose();
    const Eigen::Vector3d p = (measured.row(i) - measured_centroid).transpose();
    C.noalias() += p * P.transpose();
    S.noalias() += P * P.transpose();
  }
  // Collinear or coincident model: the rotation about the line is undetermined.
  const Eigen::JacobiSVD<Eigen::Matrix3d> model_svd(S);
  const Eigen::Vector3d extent = model_svd.singularValues();
  if (model_svd.info() != Eigen::Success || !(extent(1) > 1e-12 * extent(0)) ||
      !(extent(0) > 0.0)) {
    fail_argument("model_points_o", "is collinear or coincident: the rotation is undetermined");
  }
  // R = U diag(1, 1, det(U V^t)) V^t maximises trace(R^t C) over rotations.
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(C, Eigen::ComputeFullU | Eigen::ComputeFullV);
  if (svd.info() != Eigen::Success) {
    fail_argument("measured_points_c", "gives a cross-covariance the SVD cannot decompose");
  }
  Eigen::Vector3d d(1.0, 1.0, 1.0);
  if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0.0) d(2) = -1.0;
  Pose cTo = Pose::Identity();
  cTo.linear() = svd.matrixU() * d.asDiagonal() * svd.matrixV().transpose();
  cTo.translation() = measured_scale * measured_centroid.transpose() -
                      cTo.linear() * (model_scale * model_centroid.transpose());
  if (!cTo.matrix().allFinite()) {
    fail_argument("measured_points_c", "gives a translation beyond the range of doubles");
  }
  return cTo;
}

double rigid_fit_rms(const Eigen::Ref<const Points3>& model_points_o,
                     const Eigen::Ref<const Points3>& measured_points_c, const Pose& cTo) {
  const Eigen::Index n = model_points_o.rows();
  if (n < 1) fail_argument("model_points_o", "needs at least 1 point");
  if (measured_points_c.rows() != n) {
    fail_argument("measured_points_c", "has " + std::to_string(measured_points_c.rows()) +
                                           " points but model_points_o has " + std::to_string(n));
  }
  double sum = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector3d p = cTo * model_points_o.row(i).transpose().eval();
    sum += (p - measured_points_c.row(i).transpose()).squaredNorm();
  }
  return std::sqrt(sum / static_cast<double>(n));
}

}  // namespace visualservo
