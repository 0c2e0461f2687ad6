#include "visualservo/estimation/posit.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "visualservo/core/checks.hpp"
#include "visualservo/estimation/reprojection_error.hpp"
#include "visualservo/geometry/rotation.hpp"

namespace visualservo {
namespace {

/// Normalized coordinates of the pixels seen by a virtual camera v rotated from the real one
/// so that its optical axis goes through the mean image point (a pure rotation of the camera
/// maps normalized coordinates by a homography). POSIT's first, scaled orthographic, step is
/// then centred, which removes the off-axis part of the perspective distortion and widens the
/// region from which the iteration reaches the exact pose. Computed on the fly (no buffer).
struct Normalizer {
  /// Up to this many points, the normalized coordinates are computed once, in the constructor,
  /// and read back by every iteration (a stack buffer of 8 KB: no allocation); beyond, on the
  /// fly (at 128, n = 200 spent a quarter of its time recomputing them).
  static constexpr Eigen::Index kCached = 512;
  double fx, fy, cx, cy, skew;
  Eigen::Matrix3d vRc;
  bool valid;
  bool cached;
  double xy[2 * kCached];
  /// max(|x_i|, |y_i|) of the cached points: the weight of point i in an iteration's
  /// stopping test (see iteration_sums).
  double weight[kCached];
  Normalizer(const Camera& c, const Eigen::Ref<const Points2>& m)
      : fx(c.fx()), fy(c.fy()), cx(c.cx()), cy(c.cy()), skew(c.skew()) {
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
      const double y = (m(i, 1) - cy) / fy;
      d += Eigen::Vector3d((m(i, 0) - cx - skew * y) / fx, y, 1.0).normalized();
    }
    d.normalize();
    const Eigen::Vector3d axis = d.cross(Eigen::Vector3d::UnitZ());
    const double sin_angle = axis.norm();
    vRc = sin_angle > 1e-15 ? rotation(axis * (std::atan2(sin_angle, d.z()) / sin_angle))
                            : Eigen::Matrix3d::Identity();
    valid = d.allFinite();
    cached = m.rows() <= kCached;
    for (Eigen::Index i = 0; i < m.rows() && valid; ++i) {
      double x, y;
      valid = compute(m, i, x, y);
      if (cached) {
        xy[2 * i] = x;
        xy[2 * i + 1] = y;
        weight[i] = std::max(std::abs(x), std::abs(y));
      }
    }
  }
  /// Normalized coordinates of pixel i in the virtual camera; false if behind it.
  bool compute(const Eigen::Ref<const Points2>& m, Eigen::Index i, double& x, double& y) const {
    const double yc = (m(i, 1) - cy) / fy;
    const double xc = (m(i, 0) - cx - skew * yc) / fx;
    const Eigen::Vector3d h = vRc.col(0) * xc + vRc.col(1) * yc + vRc.col(2);
    x = h.x() / h.z();
    y = h.y() / h.z();
    return h.z() > 0.0;
  }
  /// The same, from the cache when there is one (valid normalizers only).
  void operator()(const Eigen::Ref<const Points2>& m, Eigen::Index i, double& x, double& y) const {
    if (cached) {
      x = xy[2 * i];
      y = xy[2 * i + 1];
    } else {
      compute(m, i, x, y);
    }
  }
};

/// The sums of one POSIT iteration: for eps_i = q_i . w (w = k / Tz of the previous iteration),
/// sum_i q_i x_i (1 + eps_i), sum_i q_i y_i (1 + eps_i), the means of the corrected image
/// points, and the largest move (pixels) of a corrected image point since w_previous.
struct IterationSums {
  Eigen::Vector3d sx_q, sy_q;
  double mean_x, mean_y;
  double largest_move;
};

/// What the iterations need of an image, summed over its points once: eps_i = q_i . w enters
/// the sums linearly, so that sum_i x_i (1 + eps_i) q_i = a_x + M_x w and
/// sum_i x_i (1 + eps_i) = s_x + a_x . w, with a_x = sum_i x_i q_i and M_x = sum_i x_i q_i q_i^t
/// (the same for y). An iteration is then a few 3 x 3 products instead of a pass over the
/// points with every sum (which was half of an estimate, a coplanar one running two branches
/// of 4 to 9 iterations each); only its stopping test, a maximum, still reads the points.
struct ImageSums {
  double s_x = 0.0, s_y = 0.0;
  Eigen::Vector3d a_x = Eigen::Vector3d::Zero(), a_y = Eigen::Vector3d::Zero();
  Eigen::Matrix3d M_x = Eigen::Matrix3d::Zero(), M_y = Eigen::Matrix3d::Zero();
  double count = 0.0;
  double pixel_scale = 0.0;
};

ImageSums image_sums(const Points3& q, const Eigen::Ref<const Points2>& pixels,
                     const Normalizer& norm) {
  ImageSums s;
  // The upper triangles of M_x and M_y as six running sums each.
  double mx[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0}, my[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  const Eigen::Index n = q.rows();
  for (Eigen::Index i = 0; i < n; ++i) {
    const double q0 = q(i, 0), q1 = q(i, 1), q2 = q(i, 2);
    double x, y;
    norm(pixels, i, x, y);
    s.s_x += x;
    s.s_y += y;
    s.a_x += x * Eigen::Vector3d(q0, q1, q2);
    s.a_y += y * Eigen::Vector3d(q0, q1, q2);
    const double qq[6] = {q0 * q0, q0 * q1, q0 * q2, q1 * q1, q1 * q2, q2 * q2};
    for (int e = 0; e < 6; ++e) {
      mx[e] += x * qq[e];
      my[e] += y * qq[e];
    }
  }
  const auto fill = [](const double* m, Eigen::Matrix3d& M) {
    M << m[0], m[1], m[2], m[1], m[3], m[4], m[2], m[4], m[5];
  };
  fill(mx, s.M_x);
  fill(my, s.M_y);
  s.count = static_cast<double>(n);
  s.pixel_scale = std::max(norm.fx, norm.fy) + std::abs(norm.skew);
  return s;
}

IterationSums iteration_sums(const ImageSums& image, const Points3& q,
                             const Eigen::Ref<const Points2>& pixels, const Normalizer& norm,
                             const Eigen::Vector3d& w, const Eigen::Vector3d& w_previous) {
  IterationSums s;
  s.sx_q.noalias() = image.a_x + image.M_x * w;
  s.sy_q.noalias() = image.a_y + image.M_y * w;
  s.mean_x = (image.s_x + image.a_x.dot(w)) / image.count;
  s.mean_y = (image.s_y + image.a_y.dot(w)) / image.count;
  // The corrected point i moved by x_i q_i . (w - w_previous) (and y_i the same).
  const Eigen::Vector3d dw = w - w_previous;
  double move = 0.0;
  if (!dw.isZero(0.0)) {
    const Eigen::Index n = q.rows();
    const double* qi = q.data();  // row-major (n, 3)
    for (Eigen::Index i = 0; i < n; ++i, qi += 3) {
      double weight;
      if (norm.cached) {
        weight = norm.weight[i];
      } else {
        double x, y;
        norm(pixels, i, x, y);
        weight = std::max(std::abs(x), std::abs(y));
      }
      const double v = weight * std::abs(qi[0] * dw.x() + qi[1] * dw.y() + qi[2] * dw.z());
      move = v > move ? v : move;
    }
  }
  s.largest_move = move * image.pixel_scale;
  return s;
}

/// The principal square root re + i im of a + i b (re >= 0), as std::sqrt of a
/// std::complex<double> (whose csqrt and hypot were a fifth of a coplanar iteration), without
/// cancellation: the larger of re and |im| from r + |a|, the other from b = 2 re im. Returns
/// r = |a + i b|.
double principal_sqrt(double a, double b, double& re, double& im) {
  double r = std::sqrt(a * a + b * b);
  if (!(r < std::numeric_limits<double>::infinity()) || r < 1e-150) r = std::hypot(a, b);
  if (a >= 0.0) {
    re = std::sqrt(0.5 * (r + a));
    im = re > 0.0 ? 0.5 * b / re : 0.0;
  } else {
    im = std::copysign(std::sqrt(0.5 * (r - a)), b);
    re = 0.5 * b / im;
  }
  return r;
}

/// A pose in the principal frame q of the model: rows i, j, k of cRq and Tz, with the
/// translation c_t_q = Tz (mean_x, mean_y, 1).
struct FramePose {
  Eigen::Vector3d i, j, k;
  double Tz;
  double mean_x, mean_y;
};

/// The pose cTo of a FramePose, with i and j made orthonormal symmetrically (the closest
/// orthonormal pair, both rotated by the same angle in their plane).
Pose to_pose(const FramePose& f, const Pose& qTo, const Eigen::Matrix3d& vRc) {
  const Eigen::Vector3d a = (f.i + f.j).normalized();
  const Eigen::Vector3d b = (f.i - f.j).normalized();
  const double h = std::sqrt(0.5);
  const Eigen::Vector3d i = h * (a + b);
  const Eigen::Vector3d j = h * (a - b);
  Pose cTq = Pose::Identity();
  cTq.linear().row(0) = i.transpose();
  cTq.linear().row(1) = j.transpose();
  cTq.linear().row(2) = i.cross(j).transpose();
  cTq.translation() = f.Tz * Eigen::Vector3d(f.mean_x, f.mean_y, 1.0);
  Pose cTv = Pose::Identity();
  cTv.linear() = vRc.transpose();
  return cTv * cTq * qTo;
}

/// The tolerance of the POSIT iterations: with refinement, the iteration only has to bring the
/// pose into the basin of Levenberg-Marquardt, which converges quadratically from there.
double posit_tolerance(const PositOptions& options) {
  return options.refine ? std::max(options.tolerance, kRefineHandoffTolerance) : options.tolerance;
}

void require_options(const PositOptions& options) {
  if (options.max_iterations < 1) {
    fail_argument("max_iterations", "must be >= 1, got " + std::to_string(options.max_iterations));
  }
  require_positive(options.tolerance, "tolerance");
  if (options.refine) {
    if (options.refine_options.max_iterations < 1) {
      fail_argument("refine_options.max_iterations", "must be >= 1");
    }
    // Checked by hand: a long argument name would cost a std::string allocation per call.
    if (!(options.refine_options.tolerance > 0.0) ||
        !std::isfinite(options.refine_options.tolerance)) {
      fail_argument("refine_options.tolerance", "must be finite and > 0");
    }
  }
}

/// Fills result.cTo, reprojection_rms, candidates[0] from one pose, with the behind-camera
/// check.
void set_single(PoseEstimate& result, const Pose& cTo, double rms) {
  result.cTo = cTo;
  result.reprojection_rms = rms;
  result.candidates[0] = {cTo, rms};
  result.candidate_count = 1;
}

bool same_pose(const Pose& a, const Pose& b) {
  const double dr = (a.linear() - b.linear()).cwiseAbs().maxCoeff();
  const double dt = (a.translation() - b.translation()).norm();
  return dr < 1e-9 && dt < 1e-9 * std::max(1.0, a.translation().norm());
}

}  // namespace

const char* to_string(ModelKind kind) { return enum_name(kind); }

Posit::Posit(const Eigen::Ref<const Points3>& object_points, PositMethod method,
             double planarity_tolerance)
    : object_points_(object_points) {
  const Eigen::Index n = object_points.rows();
  if (n < 4) fail_argument("object_points", "needs at least 4 points, got " + std::to_string(n));
  require_bounded_coordinates(object_points, "object_points");
  require_finite(planarity_tolerance, "planarity_tolerance");
  if (planarity_tolerance < 0.0 || planarity_tolerance >= 1.0) {
    fail_argument("planarity_tolerance", "must be in [0, 1)");
  }
  const Eigen::RowVector3d centroid = object_points.colwise().mean();
  const Points3 centred = object_points.rowwise() - centroid;
  const Eigen::Matrix3d scatter = centred.transpose() * centred;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter);
  if (eig.info() != Eigen::Success) {
    // A scatter beyond the range of doubles (require_bounded_coordinates keeps it finite; this
    // guards what the solver itself refuses): its outputs are undefined.
    fail_argument("object_points", "has a scatter matrix the eigensolver cannot decompose");
  }
  // Principal axes, largest extent first; a right-handed frame.
  Eigen::Matrix3d V;
  V << eig.eigenvectors().col(2), eig.eigenvectors().col(1), eig.eigenvectors().col(0);
  if (V.determinant() < 0.0) V.col(2) = -V.col(2);
  const Eigen::Vector3d lambda(std::max(eig.eigenvalues()(2), 0.0),
                               std::max(eig.eigenvalues()(1), 0.0),
                               std::max(eig.eigenvalues()(0), 0.0));
  extents_ = (lambda / static_cast<double>(n)).cwiseSqrt();
  if (!(extents_(0) > 0.0) || !(extents_(1) > 1e-6 * extents_(0))) {
    fail_argument("object_points",
                  "is collinear or coincident: POSIT needs 4 or more points not all on a line");
  }
  const bool coplanar = extents_(2) <= planarity_tolerance * extents_(0);
  const bool exactly_coplanar = extents_(2) <= 1e-6 * extents_(0);
  switch (method) {
    case PositMethod::kAuto:
      kind_ = coplanar                                           ? ModelKind::kCoplanar
              : extents_(2) < kNearlyCoplanarRatio * extents_(1) ? ModelKind::kNearlyCoplanar
                                                                 : ModelKind::kNonCoplanar;
      break;
    case PositMethod::kNonCoplanar:
      if (exactly_coplanar) {
        fail_argument("object_points",
                      "is coplanar: the non-coplanar POSIT needs points off a common plane; use "
                      "the coplanar method or automatic dispatch");
      }
      kind_ = ModelKind::kNonCoplanar;
      break;
    case PositMethod::kCoplanar:
      if (!coplanar) {
        std::ostringstream os;
        os << "is not coplanar: its thinnest principal extent is " << extents_(2) / extents_(0)
           << " of its largest, above planarity_tolerance = " << planarity_tolerance;
        fail_argument("object_points", os.str());
      }
      kind_ = ModelKind::kCoplanar;
      break;
  }
  q_ = centred * V;
  if (kind_ == ModelKind::kCoplanar) q_.col(2).setZero();  // the model flattened on its plane
  inverse_scatter_ = lambda.cwiseInverse();
  if (kind_ == ModelKind::kCoplanar) inverse_scatter_(2) = 0.0;
  if (kind_ == ModelKind::kNearlyCoplanar) {
    q_flat_ = q_;
    q_flat_.col(2).setZero();
    inverse_scatter_flat_ = inverse_scatter_;
    inverse_scatter_flat_(2) = 0.0;
  }
  qTo_ = Pose::Identity();
  qTo_.linear() = V.transpose();
  qTo_.translation() = -(V.transpose() * centroid.transpose());
}

PoseEstimate Posit::estimate(const Eigen::Ref<const Points2>& image_points, const Camera& camera,
                             const PositOptions& options) const {
  if (image_points.rows() != object_points_.rows()) {
    fail_argument("image_points", "has " + std::to_string(image_points.rows()) +
                                      " points but the model has " +
                                      std::to_string(object_points_.rows()));
  }
  require_bounded_coordinates(image_points, "image_points");
  require_options(options);
  PoseEstimate result;
  switch (kind_) {
    case ModelKind::kCoplanar:
      result = estimate_coplanar(q_, inverse_scatter_, image_points, camera, options);
      break;
    case ModelKind::kNearlyCoplanar:
      result = estimate_nearly_coplanar(image_points, camera, options);
      break;
    case ModelKind::kNonCoplanar:
      result = estimate_non_coplanar(image_points, camera, options);
      break;
  }
  finish_reprojection(result);  // never +inf in an output (docs/conventions.md)
  return result;
}

void Posit::check_fixed_point(PoseEstimate& result, const Eigen::Ref<const Points2>& image_points,
                              const Camera& camera, const PositOptions& options) const {
  if (options.refine || result.status != PoseStatus::kConverged) return;
  const double rms = result.reprojection_rms;
  // Refinement lowers the RMS by at most the RMS itself: at or below the minimum gain, or
  // within the POSIT tolerance, nothing can be flagged.
  if (!(rms > 10.0 * options.tolerance) || !(rms > kFixedPointCheckMinimumGainPx)) return;
  // A refinement that cannot reach the flagging level gives up there (refine_pose_against):
  // on a fixed point that explains the image, after one linearisation instead of up to
  // kFixedPointCheckIterations + 1.
  const double flag_below = std::min(0.5 * rms, rms - kFixedPointCheckMinimumGainPx);
  RefineOptions local;
  local.max_iterations = kFixedPointCheckIterations;
  // The other candidate first: that is where a better pose usually is.
  for (int c = result.candidate_count - 1; c >= 0; --c) {
    const PoseEstimate refined = refine_pose_against(object_points_, image_points, camera,
                                                     result.candidates[c].cTo, local, flag_below);
    if (refined.reprojection_rms < 0.5 * rms &&
        rms - refined.reprojection_rms > kFixedPointCheckMinimumGainPx) {
      result.status = PoseStatus::kSpuriousFixedPoint;
      return;
    }
  }
}

PoseEstimate Posit::estimate_nearly_coplanar(const Eigen::Ref<const Points2>& image_points,
                                             const Camera& camera,
                                             const PositOptions& options) const {
  PoseEstimate full = estimate_non_coplanar(image_points, camera, options);
  PoseEstimate flat =
      estimate_coplanar(q_flat_, inverse_scatter_flat_, image_points, camera, options);
  // Usable results first (a pose that explains the image), then by reprojection error.
  const auto usable = [](const PoseEstimate& e) {
    return std::isfinite(e.reprojection_rms) &&
           (e.status == PoseStatus::kConverged || e.status == PoseStatus::kMaxIterations);
  };
  const bool flat_first =
      usable(flat) != usable(full) ? usable(flat) : flat.reprojection_rms < full.reprojection_rms;
  PoseEstimate& best = flat_first ? flat : full;
  const PoseEstimate& other = flat_first ? full : flat;
  best.coplanar = flat_first;
  // The other estimator's best pose becomes the second candidate when it is in front and new.
  if (std::isfinite(other.reprojection_rms) &&
      !same_pose(other.candidates[0].cTo, best.candidates[0].cTo)) {
    best.candidates[1] = other.candidates[0];
    best.candidate_count = 2;
  }
  return best;
}

PoseEstimate Posit::estimate_non_coplanar(const Eigen::Ref<const Points2>& image_points,
                                          const Camera& camera, const PositOptions& options) const {
  const Normalizer norm(camera, image_points);
  const double tolerance = posit_tolerance(options);
  PoseEstimate result;
  result.coplanar = false;
  if (!norm.valid) {
    result.status = PoseStatus::kDegenerate;
    set_single(result, Pose::Identity(), std::numeric_limits<double>::infinity());
    return result;
  }
  result.status = PoseStatus::kMaxIterations;
  const ImageSums image = image_sums(q_, image_points, norm);
  FramePose f{};
  bool have_pose = false;
  Eigen::Vector3d w = Eigen::Vector3d::Zero(), w_previous = Eigen::Vector3d::Zero();
  int iteration = 0;
  while (iteration < options.max_iterations) {
    ++iteration;
    const IterationSums s = iteration_sums(image, q_, image_points, norm, w, w_previous);
    const Eigen::Vector3d I = s.sx_q.cwiseProduct(inverse_scatter_);
    const Eigen::Vector3d J = s.sy_q.cwiseProduct(inverse_scatter_);
    const double nI = I.norm(), nJ = J.norm();
    Eigen::Vector3d k = I.cross(J);
    const double nk = k.norm();
    if (!std::isfinite(nI) || !std::isfinite(nJ) || !(nk > 1e-12 * nI * nJ) ||
        !std::isfinite(s.mean_x) || !std::isfinite(s.mean_y)) {
      result.status = have_pose ? PoseStatus::kDiverged : PoseStatus::kDegenerate;
      break;
    }
    k /= nk;
    const double scale = 0.5 * (nI + nJ);
    f = FramePose{I / nI, J / nJ, k, 1.0 / scale, s.mean_x, s.mean_y};
    have_pose = true;
    w_previous = w;
    w = k * scale;
    if (iteration > 1 && s.largest_move < tolerance) {
      result.status = PoseStatus::kConverged;
      break;
    }
  }
  result.iterations = iteration;
  if (!have_pose) {
    set_single(result, Pose::Identity(), std::numeric_limits<double>::infinity());
    return result;
  }
  const Pose cTo = to_pose(f, qTo_, norm.vRc);
  set_single(result, cTo, reprojection_rms_unchecked(object_points_, image_points, camera, cTo));
  if (!std::isfinite(result.reprojection_rms)) {
    result.status = PoseStatus::kBehindCamera;
    return result;
  }
  if (options.refine) {
    const PoseEstimate refined =
        refine_pose_unchecked(object_points_, image_points, camera, cTo, options.refine_options);
    set_single(result, refined.cTo, refined.reprojection_rms);
    result.refinement_iterations = refined.iterations;
    result.status = refined.status;
  }
  return result;
}

PoseEstimate Posit::estimate_coplanar(const Points3& q, const Eigen::Vector3d& inverse_scatter,
                                      const Eigen::Ref<const Points2>& image_points,
                                      const Camera& camera, const PositOptions& options) const {
  const Normalizer norm(camera, image_points);
  const double tolerance = posit_tolerance(options);
  PoseEstimate result;
  result.coplanar = true;
  if (!norm.valid) {
    result.status = PoseStatus::kDegenerate;
    set_single(result, Pose::Identity(), std::numeric_limits<double>::infinity());
    return result;
  }

  // The two solutions of I = I0 + lambda e3, J = J0 + mu e3 with |I| = |J| and I . J = 0, e3
  // the plane normal: (lambda + i mu)^2 = |J0|^2 - |I0|^2 - 2 i I0 . J0. They are mirror
  // images, I = (I0, +-lambda), J = (J0, +-mu): the same norm
  // N = |I| = |J| = sqrt((|I0|^2 + |J0|^2 + |(lambda + i mu)^2|) / 2) = 1 / Tz, and
  // I x J = (+-(I0_y mu - lambda J0_y), +-(lambda J0_x - I0_x mu), I0_x J0_y - I0_y J0_x), of
  // norm N^2. An iteration needs only w = k / Tz = I x J / N of the solution that continues
  // its branch, a short chain of dependent square roots and one division; the rows i, j, k of
  // the pose are formed once, at the end (they were formed at every iteration, for both
  // solutions, on the iteration's critical path).
  struct Solution {
    double a, b, c, d;    // I0 = (a, b), J0 = (c, d)
    double lambda, mu;    // of the solution with the sign +
    double N, inverse_N;  // inverse_N = Tz, computed beside lambda and mu, off their chain
    double mean_x, mean_y;
    Eigen::Vector3d IxJ;  // of the solution with the sign +
    /// w = k / Tz of the solution with this sign (+1 or -1).
    Eigen::Vector3d w(double sign) const {
      return Eigen::Vector3d(sign * IxJ.x(), sign * IxJ.y(), IxJ.z()) * inverse_N;
    }
    FramePose frame(double sign) const {
      const double inverse = inverse_N;
      return FramePose{Eigen::Vector3d(a, b, sign * lambda) * inverse,
                       Eigen::Vector3d(c, d, sign * mu) * inverse,
                       w(sign) * inverse,
                       inverse,
                       mean_x,
                       mean_y};
    }
  };
  const auto solve = [&](const IterationSums& s, Solution& x) -> bool {
    x.a = s.sx_q(0) * inverse_scatter(0);
    x.b = s.sx_q(1) * inverse_scatter(1);
    x.c = s.sy_q(0) * inverse_scatter(0);
    x.d = s.sy_q(1) * inverse_scatter(1);
    const double I0 = x.a * x.a + x.b * x.b, J0 = x.c * x.c + x.d * x.d;
    const double r = principal_sqrt(J0 - I0, -2.0 * (x.a * x.c + x.b * x.d), x.lambda, x.mu);
    x.N = std::sqrt(0.5 * (I0 + J0 + r));
    x.inverse_N = 1.0 / x.N;
    x.IxJ = Eigen::Vector3d(x.b * x.mu - x.lambda * x.d, x.lambda * x.c - x.a * x.mu,
                            x.a * x.d - x.b * x.c);
    x.mean_x = s.mean_x;
    x.mean_y = s.mean_y;
    // |i x j| = |I x J| / N^2 is 1 up to rounding: far below it, the numbers are not a pose.
    return std::isfinite(x.N) && x.N > 0.0 && (x.IxJ / (x.N * x.N)).squaredNorm() > 0.25 &&
           std::isfinite(s.mean_x) && std::isfinite(s.mean_y);
  };

  // First iteration (eps = 0) gives the two branches; each then keeps, at every iteration,
  // the solution that continues it.
  struct Branch {
    Solution solution;
    double sign;
    Eigen::Vector3d w, w_previous;
    int iterations;
    PoseStatus status;
  };
  Branch branches[2];
  const ImageSums image = image_sums(q, image_points, norm);
  {
    const IterationSums s = iteration_sums(image, q, image_points, norm, Eigen::Vector3d::Zero(),
                                           Eigen::Vector3d::Zero());
    Solution first;
    if (!solve(s, first)) {
      result.status = PoseStatus::kDegenerate;
      result.iterations = 1;
      set_single(result, Pose::Identity(), std::numeric_limits<double>::infinity());
      return result;
    }
    for (int b = 0; b < 2; ++b) {
      const double sign = b == 0 ? 1.0 : -1.0;
      branches[b] = Branch{
          first, sign, first.w(sign), Eigen::Vector3d::Zero(), 1, PoseStatus::kMaxIterations};
    }
  }
  for (int b = 0; b < 2; ++b) {
    Branch& br = branches[b];
    while (br.iterations < options.max_iterations) {
      ++br.iterations;
      const IterationSums s = iteration_sums(image, q, image_points, norm, br.w, br.w_previous);
      Solution x;
      if (!solve(s, x)) {
        br.status = PoseStatus::kDiverged;
        break;
      }
      // Each branch follows its own family of solutions: the one whose plane normal is
      // closer to the branch's previous one (w is a positive multiple of it; the two normals
      // differ in the sign of their first two components). The two branches then end at the
      // two poses of coplanar POSIT (the image and its mirrored interpretation) instead of
      // merging.
      br.sign = x.IxJ.x() * br.w.x() + x.IxJ.y() * br.w.y() >= 0.0 ? 1.0 : -1.0;
      br.solution = x;
      br.w_previous = br.w;
      br.w = x.w(br.sign);
      if (s.largest_move < tolerance) {
        br.status = PoseStatus::kConverged;
        break;
      }
    }
  }

  // Candidates: in front of the camera first, then by reprojection error; duplicates removed.
  struct Scored {
    PoseCandidate candidate;
    bool in_front;
    int branch;
    int refinement_iterations;
  };
  Scored scored[2];
  for (int b = 0; b < 2; ++b) {
    const Pose cTo = to_pose(branches[b].solution.frame(branches[b].sign), qTo_, norm.vRc);
    double rms = reprojection_rms_unchecked(object_points_, image_points, camera, cTo);
    scored[b] = Scored{{cTo, rms}, std::isfinite(rms), b, 0};
  }
  if (options.refine) {
    // The candidate that reprojects better first, then the other against it: it stops once it
    // cannot overtake the first (refine_pose_against), and is then only partly refined.
    const int first = scored[1].candidate.reprojection_rms < scored[0].candidate.reprojection_rms;
    double rival_rms = std::numeric_limits<double>::infinity();
    for (const int b : {first, 1 - first}) {
      if (!scored[b].in_front) continue;
      const PoseEstimate refined =
          refine_pose_against(object_points_, image_points, camera, scored[b].candidate.cTo,
                              options.refine_options, rival_rms);
      scored[b].candidate = {refined.cTo, refined.reprojection_rms};
      branches[b].status = refined.status;
      scored[b].refinement_iterations = refined.iterations;
      rival_rms = std::min(rival_rms, refined.reprojection_rms);
    }
  }
  const auto better = [](const Scored& a, const Scored& b) {
    if (a.in_front != b.in_front) return a.in_front;
    return a.candidate.reprojection_rms < b.candidate.reprojection_rms;
  };
  if (better(scored[1], scored[0])) std::swap(scored[0], scored[1]);
  const Scored& best = scored[0];
  result.cTo = best.candidate.cTo;
  result.reprojection_rms = best.candidate.reprojection_rms;
  result.iterations = branches[best.branch].iterations;
  result.refinement_iterations = best.refinement_iterations;
  result.status = best.in_front ? branches[best.branch].status : PoseStatus::kBehindCamera;
  result.candidates[0] = best.candidate;
  result.candidate_count = 1;
  if (scored[1].in_front && !same_pose(scored[1].candidate.cTo, best.candidate.cTo)) {
    result.candidates[1] = scored[1].candidate;
    result.candidate_count = 2;
  }
  check_fixed_point(result, image_points, camera, options);
  return result;
}

std::string Posit::repr() const {
  std::ostringstream os;
  os << "Posit(points=" << size() << ", kind='" << to_string(kind_) << "', extents=[" << extents_(0)
     << ", " << extents_(1) << ", " << extents_(2) << "])";
  return os.str();
}

PoseEstimate posit(const Eigen::Ref<const Points3>& object_points,
                   const Eigen::Ref<const Points2>& image_points, const Camera& camera,
                   const PositOptions& options, PositMethod method) {
  if (object_points.rows() >= 4 && image_points.rows() != object_points.rows()) {
    fail_argument("image_points", "has " + std::to_string(image_points.rows()) +
                                      " points but object_points has " +
                                      std::to_string(object_points.rows()));
  }
  const Posit solver(object_points, method);
  return solver.estimate(image_points, camera, options);
}

}  // namespace visualservo
