#include "visualservo/simulation/photometric_simulation.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>

#include "visualservo/core/checks.hpp"
#include "visualservo/estimation/pose_estimate.hpp"
#include "visualservo/geometry/exp_twist.hpp"
#include "visualservo/geometry/rotation.hpp"

namespace visualservo {

namespace {

void require_pose(const Pose& T, const char* name) {
  require_finite(T.matrix(), name);
  const Eigen::Matrix3d R = T.linear();
  if (!is_rotation(R, 1e-6)) require_rotation(R, std::string(name) + " (rotation block)");
}

// Largest pixel displacement of the texture's corners between two views; kNoReprojection
// (finite, docs/conventions.md) if a corner is at or behind either camera.
double corner_error(const Camera& camera, const TexturedPlane& plane, const Pose& cTo,
                    const Pose& cdTo) {
  double worst = 0.0;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d p(((i & 1) ? 0.5 : -0.5) * plane.width(),
                            ((i & 2) ? 0.5 : -0.5) * plane.height(), 0.0);
    const Eigen::Vector3d a = cTo * p, b = cdTo * p;
    if (!(a.z() > 0.0) || !(b.z() > 0.0)) return kNoReprojection;
    const Eigen::Vector3d pa = camera.K() * (a / a.z()), pb = camera.K() * (b / b.z());
    worst = std::max(worst, (pa - pb).head<2>().norm());
  }
  return std::isfinite(worst) ? worst : kNoReprojection;
}

}  // namespace

void validate_photometric_options(const PhotometricOptions& o) {
  require_positive(o.gain, "gain");
  require_positive(o.dt, "dt");
  require_non_negative(o.mu, "mu");
  if (o.border < 1) fail_argument("border", "must be >= 1");
  if (o.max_iterations < 1) fail_argument("max_iterations", "must be >= 1");
  require_positive(o.tolerance_translation, "tolerance_translation");
  require_positive(o.tolerance_rotation, "tolerance_rotation");
  if (!(o.min_coverage >= 0.0 && o.min_coverage <= 1.0)) {
    fail_argument("min_coverage", "must be in [0, 1]");
  }
  if (!(o.divergence_factor > 1.0) || !std::isfinite(o.divergence_factor)) {
    fail_argument("divergence_factor", "must be finite and > 1");
  }
}

PhotometricServo::PhotometricServo(const Camera& camera, const TexturedPlane& plane,
                                   const Pose& cTo, const Pose& cdTo,
                                   const PhotometricOptions& options)
    : camera_(camera),
      plane_(plane),
      cTo_(cTo),
      cdTo_(cdTo),
      options_(options),
      features_(camera, options.border, options.interaction) {
  validate_photometric_options(options);
  require_pose(cTo, "cTo");
  require_pose(cdTo, "cdTo");
  const GrayImage desired = plane_.render(camera_, cdTo_);
  features_.set_desired(desired, TexturedPlane::inverse_depth_plane(cdTo_));
  image_.resize(camera_.height(), camera_.width());
  max_distance_ =
      options.divergence_factor * std::max(cTo.translation().norm(), cdTo.translation().norm());
  if (options.record_history) {
    result_.cost_history.reserve(options.max_iterations);
    result_.twists.reserve(options.max_iterations);
    result_.positions.reserve(options.max_iterations);
  }
}

double PhotometricServo::cost() const { return features_.has_value() ? features_.cost() : 0.0; }

void PhotometricServo::finish(SimulationStatus status) { status_ = status; }

SimulationStatus PhotometricServo::step() {
  if (status_ != SimulationStatus::kRunning) return status_;
  const Pose cdTc = cdTo_ * cTo_.inverse(Eigen::Isometry);
  if (cdTc.translation().norm() < options_.tolerance_translation &&
      thetau(cdTc.linear()).norm() < options_.tolerance_rotation) {
    finish(SimulationStatus::kConverged);
    return status_;
  }
  if (iterations_ >= options_.max_iterations) {
    finish(SimulationStatus::kMaxTime);
    return status_;
  }
  if (!(cTo_.translation().norm() < max_distance_)) {
    finish(SimulationStatus::kDiverged);
    return status_;
  }
  const Eigen::Vector3d n = cTo_.linear().col(2);
  if (!(std::abs(n.dot(cTo_.translation())) > 1e-9) ||
      plane_.render_into(camera_, cTo_, image_) < options_.min_coverage) {
    finish(SimulationStatus::kLeftFieldOfView);
    return status_;
  }
  try {
    features_.update(image_, n / n.dot(cTo_.translation()));
  } catch (
      const DegenerateFeature& degenerate) {  // a constant view: singular; an overflow: diverged
    const bool overflow = dynamic_cast<const FeatureOverflow*>(&degenerate) != nullptr;
    finish(overflow ? SimulationStatus::kDiverged : SimulationStatus::kSingular);
    return status_;
  }
  Matrix6d A = features_.normal_matrix();
  A.diagonal() *= (1.0 + options_.mu);
  const Eigen::LDLT<Matrix6d> ldlt(A);
  const double dmax = ldlt.vectorD().cwiseAbs().maxCoeff();
  if (ldlt.info() != Eigen::Success || !(dmax > 0.0) ||
      !(ldlt.vectorD().minCoeff() > 1e-12 * dmax)) {
    finish(SimulationStatus::kSingular);
    return status_;
  }
  const Twist v = -options_.gain * ldlt.solve(features_.projected_error());
  if (!v.allFinite()) {
    finish(SimulationStatus::kDiverged);
    return status_;
  }
  const Pose next = exp_twist(v, options_.dt).inverse(Eigen::Isometry) * cTo_;
  if (!next.matrix().allFinite() || !(next.translation().norm() < max_distance_)) {
    // A step out of the finite numbers (a huge gain or dt): the run ends at the last finite pose.
    finish(SimulationStatus::kDiverged);
    return status_;
  }
  cTo_ = next;
  ++iterations_;
  if (options_.record_history) {
    result_.cost_history.push_back(features_.cost());
    result_.twists.push_back(v);
    result_.positions.push_back((cdTo_ * cTo_.inverse(Eigen::Isometry)).translation());
  }
  return status_;
}

PhotometricResult PhotometricServo::result() const {
  PhotometricResult r = result_;
  r.status = status_;
  r.iterations = iterations_;
  const Pose cdTc = cdTo_ * cTo_.inverse(Eigen::Isometry);
  r.translation_error = cdTc.translation().norm();
  r.rotation_error = thetau(cdTc.linear()).norm();
  r.corner_error_px = corner_error(camera_, plane_, cTo_, cdTo_);
  r.cost = cost();
  r.cTo = cTo_;
  return r;
}

PhotometricResult simulate_photometric(const Camera& camera, const TexturedPlane& plane,
                                       const Pose& cTo, const Pose& cdTo,
                                       const PhotometricOptions& options) {
  PhotometricServo servo(camera, plane, cTo, cdTo, options);
  while (servo.step() == SimulationStatus::kRunning) {
  }
  return servo.result();
}

}  // namespace visualservo
