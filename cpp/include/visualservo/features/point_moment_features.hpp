#pragma once
/// Image moments of a set of points (discrete moments), after Tahri and Chaumette 2005,
/// "Point-based and region-based image moments for visual servoing of planar objects", IEEE
/// T-RO 21(6): six combinations of the moments of the normalized image points chosen so that
/// the interaction matrix is nearly block-diagonal (translation decoupled from rotation) when
/// the target plane is parallel to the image plane.

#include <Eigen/Core>
#include <string>

#include "visualservo/camera/camera.hpp"
#include "visualservo/core/enum_names.hpp"
#include "visualservo/features/degenerate_feature.hpp"
#include "visualservo/features/feature_base.hpp"

namespace visualservo {

/// Which complex moment gives the orientation alpha (the last feature).
///
/// kSecondOrder: c_20 = (mu_20 - mu_02) + 2i mu_11, alpha = arg(c_20) / 2, the principal axis of
/// Tahri and Chaumette 2005 (defined modulo pi); kThirdOrder: c_30 = sum z^3 (z = X + iY the
/// centred point), alpha = arg(c_30) / 3 (modulo 2 pi / 3: sets with a 3-fold symmetry);
/// kFourthOrder: c_40 = sum z^4, alpha = arg(c_40) / 4 (modulo pi / 2: the square). kAuto
/// chooses from the desired points (PointMomentFeatures).
enum class MomentOrientation { kAuto, kSecondOrder, kThirdOrder, kFourthOrder };

template <>
struct EnumNames<MomentOrientation> {
  static constexpr const char* noun = "orientation";
  static constexpr const char* argument = "orientation";
  static constexpr EnumName<MomentOrientation> table[] = {
      {MomentOrientation::kAuto, "auto"},
      {MomentOrientation::kSecondOrder, "second"},
      {MomentOrientation::kThirdOrder, "third"},
      {MomentOrientation::kFourthOrder, "fourth"},
  };
};

/// Which two invariants control omega_x, omega_y: kAsymmetric, the P_x, P_y of Tahri and
/// Chaumette 2005 (for sets without symmetry); kSymmetric, S_x, S_y from the third-order moment
/// c_30 (for symmetric sets, whose odd moments vanish); kAuto chooses from the desired points.
enum class MomentInvariants { kAuto, kAsymmetric, kSymmetric };

template <>
struct EnumNames<MomentInvariants> {
  static constexpr const char* noun = "invariants";
  static constexpr const char* argument = "invariants";
  static constexpr EnumName<MomentInvariants> table[] = {
      {MomentInvariants::kAuto, "auto"},
      {MomentInvariants::kAsymmetric, "asymmetric"},
      {MomentInvariants::kSymmetric, "symmetric"},
  };
};

/// Discrete image moments of a point set (Tahri and Chaumette 2005, IEEE T-RO 21(6)), with the
/// invariants and orientations for symmetric objects.
///
/// s = (x_n, y_n, a_n, s_4, s_5, alpha) from the centred moments mu_ij = sum_k X_k^i Y_k^j of
/// the n normalized points (X_k = x_k - x_g, Y_k = y_k - y_g), or the complex moments
/// c_pq = sum_k z_k^p conj(z_k)^q, z_k = X_k + i Y_k (Chaumette 2004, IEEE T-RO 20(4), and
/// Tahri and Chaumette 2005 build their invariants from the same moments):
/// - centroid x_g = m_10 / n, y_g = m_01 / n; a = mu_20 + mu_02 (m_00 = n is constant for
///   points, so a replaces the area of the region case);
/// - a_n = Z* sqrt(a* / a), x_n = a_n x_g, y_n = a_n y_g (Z* the mean desired depth, the depth
///   of the desired plane when it is parallel to the image plane): then x_n, y_n, a_n move as
///   -v_x, -v_y, -v_z for such a plane;
/// - asymmetric invariants (Tahri and Chaumette's): s_4 = P_x = I_1 / I_3^2 and
///   s_5 = P_y = I_2 / I_3^3, I_1 = (mu_20 - mu_02)^2 + 4 mu_11^2 = |c_20|^2,
///   I_2 = (mu_03 - 3 mu_21)^2 + (mu_30 - 3 mu_12)^2 = |c_30|^2, I_3 = a: invariant to image
///   translation, rotation and scale;
/// - symmetric invariants: s_4 + i s_5 = S = w exp(-i k alpha) / a^(3/2), a third-order
///   moment seen in the frame of the orientation: w = c_30 with k = 4 (alpha modulo pi or
///   pi / 2) or k = 3 (full-turn alpha); with the orientation c_30 (3-fold symmetric sets,
///   whose c_30 does not vanish and |c_30| / a^(3/2) is stationary) w = c_21, k = 0 (or 1 for
///   a full-turn alpha). Invariant to translation and scale, and to rotation when k equals the
///   harmonic of w (3 for c_30, 1 for c_21); otherwise S turns as exp(i (3 - k) angle) or
///   exp(i (1 - k) angle). The idea is Tahri and Chaumette's S_x, S_y for symmetric objects
///   (third-order moments combined with the second-order orientation, which vanish for a
///   centrally symmetric set and move at first order with omega_x, omega_y, where P_x, P_y
///   are stationary); this form (valid with any of the orientations) is ours, as only
///   descriptions of their definition could be read;
/// - alpha = arg(o) / h, o the orientation moment of MomentOrientation (c_20, h = 2: the
///   alpha = atan2(2 mu_11, mu_20 - mu_02) / 2 of the paper; c_30, h = 3; c_40, h = 4), defined
///   modulo 2 pi / h. When the desired set's c_21 = sum z |z|^2 is not negligible
///   (|c_21| >= 0.05 sum |z|^3, a set without central symmetry) alpha is made a full-turn
///   angle: of its h branches alpha + 2 pi j / h, the one for which c_21 exp(-i alpha) is
///   nearest the desired one in direction (ViSP's vpMomentAlpha resolves alpha from the
///   third-order moments of a reference in the same spirit; this rule is ours). The error on
///   alpha is taken modulo its period, in (-period / 2, period / 2].
///
/// The choices are the data's unless set (constructor): with r_2 = |c_20| / a,
/// r_3 = |c_30| / sum |z|^3 and r_4 = |c_40| / sum |z|^4 (each in [0, 1], 1 for points on a
/// line or a regular 4-gon) of the desired points, the orientation is c_20 if r_2 >= 0.2, else
/// c_40 if r_4 >= 0.2, else c_30 if r_3 >= 0.2, else the strongest of the three if it exceeds
/// 1e-6 (else DegenerateFeature: no orientation from moments up to order 4, e.g. a regular
/// pentagon seen fronto-parallel); c_40 before c_30 because the tetrahedron's c_30 vanishes
/// where it is seen along a 2-fold axis (the initial poses of Tables 1 and 2); the invariants are
/// P_x, P_y if r_2 >= 0.2 and r_3 >= 0.2 (the gradients of P_x and P_y are proportional to c_20 and
/// c_30), else S_x, S_y. So a square seen fronto-parallel (c_20 = c_30 = 0) gets alpha from c_40
/// and S from c_30, the tetrahedron (nearly isotropic second-order moments, eq. 52 of the
/// reproduced paper) alpha from c_40 and S; a set without symmetry keeps the paper's features. The
/// point-set symmetry is a symmetry of every such feature: a square turned by 90 degrees about the
/// optical axis, or the tetrahedron by 180, gives the same s.
///
/// L (6 x 6) is exact for any point set: the chain rule from the point velocities of eq. (2),
/// each point at its own depth (a non-coplanar target), or at the depth of a plane
/// 1/Z = A x + B y + C (the coplanar case of Tahri and Chaumette, update_with_plane). For a
/// plane parallel to the image plane its first three columns are [-I_3; 0] and its last
/// (y_n, -x_n, 0, 0, 0, -1) whenever s_4, s_5 are rotation invariant or vanish (the P
/// invariants; S = 0 at a symmetric desired pose): L is block-triangular, [[-I, B], [0, C]].
///
/// Limits: at least 3 points. Coincident points, or an orientation moment o that vanishes
/// (|o|^2 <= 1e-12 a^h, e.g. c_20 of a square seen fronto-parallel when the orientation is set
/// to "second"), throw DegenerateFeature (a std::invalid_argument; a Servo task reports the
/// status "singular"). No heap allocation per update once the number of points is set.
class PointMomentFeatures : public FeatureBase {
 public:
  /// The orientation and the invariants: chosen from the desired points by set_desired (auto)
  /// or the given ones.
  explicit PointMomentFeatures(const Camera& camera,
                               MomentOrientation orientation = MomentOrientation::kAuto,
                               MomentInvariants invariants = MomentInvariants::kAuto);

  /// Desired pixels (n, 2) and depths Z* (n,) (metres, > 0). At least 3 points.
  void set_desired(const Eigen::Ref<const Points2>& pixels,
                   const Eigen::Ref<const Eigen::VectorXd>& depths);
  /// Desired features of points (n, 3) given in the desired camera frame.
  void set_desired_from_points(const Eigen::Ref<const Points3>& points_d);
  /// Measured pixels (n, 2) and depth estimates Z (n,) of each point (non-coplanar form).
  void update(const Eigen::Ref<const Points2>& pixels,
              const Eigen::Ref<const Eigen::VectorXd>& depths);
  /// Coplanar form: the depths from the plane 1/Z = A x + B y + C of the target in the camera
  /// frame (x, y normalized; `plane` = (A, B, C), 1/m), which must put every point in front.
  void update_with_plane(const Eigen::Ref<const Points2>& pixels, const Eigen::Vector3d& plane);
  /// Ground truth: the features of points (n, 3) in the current camera frame.
  void update_from_points(const Eigen::Ref<const Points3>& points_c);

  /// Centred moments (mu_20, mu_11, mu_02) and centroid (x_g, y_g) of the last update.
  Eigen::Vector3d second_order_moments() const { return mu2_; }
  /// (x_g, y_g) of the last update (normalized).
  Eigen::Vector2d centroid() const { return centroid_; }
  /// Z* of a_n (mean desired depth, metres).
  double desired_depth() const { return depth_star_; }
  /// The orientation in use (chosen at set_desired for kAuto; kAuto until then).
  MomentOrientation orientation() const { return orientation_; }
  /// The invariants in use (chosen at set_desired for kAuto; kAuto until then).
  MomentInvariants invariants() const { return invariants_; }
  /// True if alpha is a full-turn angle (the desired set has no central symmetry).
  bool full_turn() const { return full_turn_; }
  /// The period of alpha (2 pi / h, or 2 pi for a full-turn alpha; radians).
  double alpha_period() const;
  /// The pinhole part of the camera the features were made with (Camera::pinhole): the
  /// features are of undistorted pixels, as a Servo measures them.
  const Camera& camera() const { return camera_; }
  Eigen::Index point_count() const { return n_; }
  std::string repr() const;

 private:
  void compute(const Eigen::Ref<const Points2>& pixels,
               const Eigen::Ref<const Eigen::VectorXd>& depths, Eigen::VectorXd& s,
               InteractionMatrix& L);

  template <int H, bool Symmetric>
  void compute_as(const Eigen::Ref<const Points2>& pixels,
                  const Eigen::Ref<const Eigen::VectorXd>& depths, Eigen::VectorXd& s,
                  InteractionMatrix& L);
  void choose(const Points2& xy);

  Camera camera_;
  double inverse_fx_, inverse_fy_;  // normalized coordinates by products
  MomentOrientation orientation_option_, orientation_ = MomentOrientation::kAuto;
  MomentInvariants invariants_option_, invariants_ = MomentInvariants::kAuto;
  int harmonic_ = 2;             // h of the orientation moment
  int derotation_ = 4;           // k of S = w exp(-i k alpha) / a^(3/2)
  bool first_harmonic_ = false;  // w = c_21 (else c_30)
  bool full_turn_ = false;
  double reference_x_ = 0.0, reference_y_ = 0.0;  // direction of c_21 exp(-i alpha) at s*
  Eigen::Index n_ = 0;
  double depth_star_ = 0.0, a_star_ = 0.0;
  Eigen::Vector3d mu2_ = Eigen::Vector3d::Zero();
  Eigen::Vector2d centroid_ = Eigen::Vector2d::Zero();
  Points2 xy_;
  Points2 pixels_ws_;
  Eigen::VectorXd depths_ws_;
};

/// The plane (A, B, C) with 1/Z = A x + B y + C (x, y normalized) of the plane through the
/// point p_c (camera frame, metres) with normal n_c (camera frame): from n . (X - p) = 0,
/// (A, B, C) = n / (n . p). Throws std::invalid_argument if the plane passes through the
/// camera centre (n . p = 0) or the normal is zero.
Eigen::Vector3d plane_inverse_depth(const Eigen::Vector3d& p_c, const Eigen::Vector3d& n_c);

}  // namespace visualservo
