#pragma once
/// Partitioned IBVS of Corke and Hutchinson 2001 ("A new partitioned approach to image-based
/// visual servo control", IEEE T-RA 17(4), Sec. III): the two motions that classic IBVS gets
/// wrong about the optical axis, omega_z and v_z, are controlled by two features of their own,
/// the orientation theta_z of the feature polygon and the square root sigma of its area, and
/// the four others (v_x, v_y, omega_x, omega_y) by the image points, with the z motion's share
/// of the point velocities removed: r_xy = J_xy^+ (s_dot* - J_z r_z).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "visualservo/camera/camera.hpp"
#include "visualservo/features/degenerate_feature.hpp"
#include "visualservo/features/feature_base.hpp"

namespace visualservo {

/// Partitioned IBVS of Corke and Hutchinson 2001 (IEEE T-RA 17(4), Sec. III).
///
/// s = (u_1, v_1, ..., u_n, v_n, theta_z, ln sigma): the pixels of the n points, then
/// - theta_z = atan2(y_j - y_i, x_j - x_i), the angle of the directed segment from point i to
///   point j in normalized coordinates, (i, j) the longest segment of the desired image (fixed
///   at set_desired; Corke and Hutchinson choose the longest segment for conditioning); its
///   error is taken in (-pi, pi];
/// - ln sigma, sigma^2 the area of the convex hull of the normalized points (the feature
///   polygon: order-free, also for non-coplanar targets).
/// L ((2n + 2) x 6) is the true interaction matrix: eq. (2) for the pixels, and the rows of
/// theta_z and ln sigma from those of the points (chain rule), checked by finite differences.
///
/// The law: with the z motion prescribed as v_z = -lambda e_sigma / L*_sigma,vz and
/// omega_z = -lambda e_theta / L*_theta,wz (L* at the desired pose: about 1 / Z* and -1, so that
/// v_z = lambda Z* ln(sigma* / sigma) and omega_z = lambda (theta_z - theta_z*), the gamma's of
/// Corke and Hutchinson chosen for a first-order decay at rate lambda), the other four
/// components are r_xy = -lambda J_xy^+ (e_points - J_z r_z / (-lambda)). control_matrix() A and
/// control_error() b are built so that the usual law v = -lambda A^+ b (ControlLaw::compute)
/// gives exactly this twist: A = [[J_xy, 0], [0, c I_2]] and b = [e_points - J_z x_z; c x_z]
/// (x_z the raw z components, c = ||J_xy||_F / 2 a scale that keeps A's conditioning that of
/// J_xy). With an adaptive gain, lambda is evaluated at ||b||. ControlLaw::compute_partitioned
/// (a Servo's path) gives the same twist faster, from the 4 columns of J_xy alone.
///
/// Limit, measured (visualservo.perturbations.partitioned_lateral_offset): on a rotation about
/// the optical axis the centred path is unstable sideways. A 0.2 m square 0.6 m ahead, lambda =
/// 0.5, dt = 0.04 s, its centre 1 mm off the rotation axis: the camera swings sideways 0.010,
/// 0.043, 0.135, 0.225, 0.388 and 0.460 m at 30, 40, 50, 60, 90 and 120 deg, and from 140 deg
/// the run ends max_time (30 s); 0.1 mm off the axis, still 0.127 m at 60 deg and 0.359 m at 90;
/// centred, round-off alone gives 0.19 m at 150 deg. Onset (a swing of 100 times a 1 mm offset):
/// between 40 and 50 deg. The swing comes from the x-y part: J_xy^+ acts on the point errors
/// left by the linearized z motion. Rotating the current points by -e_theta and scaling them by
/// sigma* / sigma about the principal point before that part removes it (below 1e-4 m from 60 to
/// 180 deg in a numpy version of the law); the class does not do it.
///
/// Degenerate configurations (collinear points: no polygon area; two points of the segment
/// coincide) throw DegenerateFeature (a std::invalid_argument) naming the pixels; a Servo task
/// reports it as the status "singular". No heap allocation per update
/// once the number of points is set by set_desired.
class PartitionedIbvsFeatures : public FeatureBase {
 public:
  explicit PartitionedIbvsFeatures(const Camera& camera);

  /// Desired pixels (n, 2) and depths Z* (n,) (metres, > 0). At least 3 points.
  void set_desired(const Eigen::Ref<const Points2>& pixels,
                   const Eigen::Ref<const Eigen::VectorXd>& depths);
  /// Desired features of points (n, 3) given in the desired camera frame.
  void set_desired_from_points(const Eigen::Ref<const Points3>& points_d);
  /// Measured pixels (n, 2) and depth estimates Z (n,) (metres, > 0, used by L only).
  void update(const Eigen::Ref<const Points2>& pixels,
              const Eigen::Ref<const Eigen::VectorXd>& depths);
  /// Ground truth: the features of points (n, 3) in the current camera frame.
  void update_from_points(const Eigen::Ref<const Points3>& points_c);

  /// A ((2n + 2) x 6) and b (2n + 2) of the partitioned law, v = -lambda A^+ b.
  const InteractionMatrix& control_matrix() const { return A_; }
  /// b, shape (2n + 2,).
  const Eigen::VectorXd& control_error() const { return b_; }

  /// Indices (i, j) of the directed segment of theta_z.
  Eigen::Index segment_first() const { return seg_i_; }
  Eigen::Index segment_second() const { return seg_j_; }
  /// Current polygon area sigma^2 (normalized units) and its desired value.
  double area() const { return area_; }
  double desired_area() const { return area_star_; }
  /// Number of vertices of the current convex hull.
  Eigen::Index hull_size() const { return hull_size_; }
  /// The pinhole part of the camera the features were made with (Camera::pinhole): the
  /// features are of undistorted pixels, as a Servo measures them.
  const Camera& camera() const { return camera_; }
  Eigen::Index point_count() const { return n_; }
  std::string repr() const;

 private:
  // s (pixels, theta, ln sigma) and L of the measurement; area and hull into members; with A,
  // also the J_xy block of the law's matrix (the top rows, v_z and omega_z columns untouched)
  // and its squared Frobenius norm into xy_norm2_.
  void compute(const Eigen::Ref<const Points2>& pixels,
               const Eigen::Ref<const Eigen::VectorXd>& depths, Eigen::VectorXd& s,
               InteractionMatrix& L, double& area, InteractionMatrix* A);

  Camera camera_;
  double inverse_fx_, inverse_fy_;  // normalized coordinates by products
  Eigen::Index n_ = 0;
  Eigen::Index seg_i_ = 0, seg_j_ = 1;
  double area_ = 0.0, area_star_ = 0.0;
  double gain_vz_ = 0.0, gain_wz_ = 0.0;  // 1 / L*_sigma,vz and 1 / L*_theta,wz
  double xy_norm2_ = 0.0;                 // ||J_xy||_F^2 of the last update
  Eigen::Index hull_size_ = 0;
  InteractionMatrix A_;
  Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor> Ln_;  // normalized-point rows
  Eigen::VectorXd b_;
  Points2 xy_;  // normalized points
  std::vector<int> order_, hull_;
  Points2 pixels_ws_;
  Eigen::VectorXd depths_ws_;
};

}  // namespace visualservo
