// The named schemes as stacks of smaller families (servo/scheme_stack.hpp). Every member
// repeats, expression for expression, the arithmetic of the family it is taken from, and the
// laws below that of the family's closed-form inverse: any rewriting of these formulas (another
// order of products, a shared sub-expression) changes the last bits of the trajectories.

#include "visualservo/servo/scheme_stack.hpp"

#include <cmath>
#include <string>
#include <utility>

#include "visualservo/core/checks.hpp"
#include "visualservo/features/choice_feature_base.hpp"
#include "visualservo/features/point_interaction.hpp"
#include "visualservo/geometry/l_omega.hpp"
#include "visualservo/geometry/pose.hpp"
#include "visualservo/geometry/rotation.hpp"
#include "visualservo/geometry/skew.hpp"
#include "visualservo/geometry/twist_transform.hpp"
#include "visualservo/servo/task_feature.hpp"

namespace visualservo {

namespace {

// The state of a member: FeatureBase with its protected fields open to the member.
class MemberState : public FeatureBase {
 public:
  using FeatureBase::clear_value;
  using FeatureBase::finish_desired;
  using FeatureBase::finish_update;
  using FeatureBase::L_;
  using FeatureBase::require_desired;
  using FeatureBase::s_;
  using FeatureBase::s_star_;
};

// As PoseFeatureBase::require_pose.
void require_pose(const Pose& cTo, const char* name) {
  if (!cTo.matrix().allFinite()) fail_not_finite(name);
  const Eigen::Matrix3d R = cTo.linear();
  if (!is_rotation(R, 1e-6)) fail_argument(name, "rotation block is not a rotation matrix");
}

[[noreturn]] void fail_pose_overflow() {
  fail_argument("cTo", "too large: the interaction matrix or its inverse overflows");
}

// What the linear point families read of a measurement: one camera's pixels and depths
// (PointsWithDepthFeatures: s_i = (u Z, v Z, Z) = K p_i) or the rig's left and right pixels
// (StereoDisparityFeatures: s_i = ((u_l + u_r) / d, (v_l + v_r) / d, 1 / d) = A p_i, eq. 14).
struct PixelsAndDepths {
  static const char* inputs() { return "pixels, depths"; }
  static Eigen::Index check_desired(const Measurement& d) {
    require_pixels_and_depths(d.pixels, d.depths);
    return d.pixels.rows();
  }
  static void check_update(const Measurement& m, Eigen::Index n) {
    require_pixels_and_depths(m.pixels, m.depths, n);
  }
  static void fill(const Measurement& m, Eigen::VectorXd& s) {
    const Eigen::Ref<const Points2> pixels = m.pixels;
    const Eigen::Ref<const Eigen::VectorXd> depths = m.depths;
    for (Eigen::Index i = 0; i < pixels.rows(); ++i) {
      const double Z = depths(i);
      s.segment<3>(3 * i) << pixels(i, 0) * Z, pixels(i, 1) * Z, Z;
    }
  }
};

struct StereoPixels {
  static const char* inputs() { return "left, right"; }
  static Eigen::Index check_desired(const Measurement& d) {
    require_point_count(d.pixels.rows(), 3, "left");
    require_stereo_pairs(d.pixels, d.right);
    return d.pixels.rows();
  }
  static void check_update(const Measurement& m, Eigen::Index n) {
    require_same_count(m.pixels.rows(), n, "left");
    require_stereo_pairs(m.pixels, m.right);
  }
  static void fill(const Measurement& m, Eigen::VectorXd& s) {
    const Points2& left = m.pixels;
    const Points2& right = m.right;
    for (Eigen::Index i = 0; i < left.rows(); ++i) {
      const double inv_d = 1.0 / (left(i, 0) - right(i, 0));
      s.segment<3>(3 * i) << (left(i, 0) + right(i, 0)) * inv_d, (left(i, 1) + right(i, 1)) * inv_d,
          inv_d;
    }
  }
};

// Rows [first, first + count) of each point of a linear point family (s_i = A p_i, L_i = [-A,
// A [p_i]x] with p_i = A^-1 s_i, LinearPointFeatures).
template <class Source>
class LinearPointRows final : public TaskFeature {
 public:
  LinearPointRows(const Eigen::Matrix3d& A, Eigen::Index first, Eigen::Index count,
                  const char* name)
      : name_(name), first_(first), count_(count), A_(A), A_inverse_(A.inverse()) {}
  std::string name() const override { return name_; }
  void set_desired(const Measurement& d) override {
    n_ = Source::check_desired(d);
    s3_.resize(3 * n_);
    Source::fill(d, s3_);
    f_.s_star_.resize(count_ * n_);
    for (Eigen::Index i = 0; i < n_; ++i) {
      f_.s_star_.segment(count_ * i, count_) = s3_.segment(3 * i + first_, count_);
    }
    f_.finish_desired(s3_.allFinite(), Source::inputs());
  }
  void update(const Measurement& m) override {
    f_.require_desired("update");
    Source::check_update(m, n_);
    Source::fill(m, s3_);
    for (Eigen::Index i = 0; i < n_; ++i) {
      const Eigen::Vector3d p = A_inverse_ * s3_.segment<3>(3 * i);
      L3_ = linear_point_interaction(A_, p);
      f_.s_.segment(count_ * i, count_) = s3_.segment(3 * i + first_, count_);
      f_.L_.middleRows(count_ * i, count_) = L3_.middleRows(first_, count_);
    }
    f_.finish_update(Source::inputs());
  }
  const FeatureBase* features() const override { return &f_; }

 private:
  const char* name_;
  Eigen::Index first_, count_, n_ = 0;
  Eigen::Matrix3d A_, A_inverse_;
  Eigen::VectorXd s3_;  // s_i of every point, as the family's s
  Eigen::Matrix<double, 3, 6> L3_;
  MemberState f_;
};

// The pose members: s* from the desired cTo (the family's dTo), s and L from the measured cTo.
class PoseMember : public TaskFeature {
 public:
  explicit PoseMember(const char* name) : name_(name) {}
  std::string name() const override { return name_; }
  void set_desired(const Measurement& d) override {
    require_pose(d.cTo, "dTo");
    dTo_ = d.cTo;
    f_.s_star_.resize(3);
    desired(f_.s_star_);
    f_.finish_desired(true, "dTo");
  }
  void update(const Measurement& m) override {
    require_pose(m.cTo, "cTo");
    if (!two_and_half_d_) {
      compute(m.cTo);
      f_.finish_update("cTo");
      return;
    }
    // As TwoAndHalfDFeatures::update: every error of the computation from cTo (an overflow
    // too) is an invalid cTo.
    try {
      compute(m.cTo);
      f_.finish_update("x, y, depth_ratio");
    } catch (const std::invalid_argument& error) {
      throw std::invalid_argument(std::string("cTo: ") + error.what());
    }
  }
  const FeatureBase* features() const override { return f_.has_desired() ? &f_ : nullptr; }

 protected:
  bool two_and_half_d_ = false;  // a member of 2 1/2 D
  virtual void desired(Eigen::VectorXd& s_star) const = 0;
  virtual void compute(const Pose& cTo) = 0;
  const char* name_;
  Pose dTo_ = Pose::Identity();
  MemberState f_;
};

// PbvsCameraPoseFeatures' rows: dTc = dTo cTo^-1, s = (d_t_c, theta-u of dRc).
class CameraTranslation final : public PoseMember {
 public:
  CameraTranslation() : PoseMember("camera_translation") {}
  const Eigen::Matrix3d& R() const { return R_; }

 private:
  void desired(Eigen::VectorXd& s_star) const override { s_star.setZero(); }
  void compute(const Pose& cTo) override {
    dTc_ = dTo_ * cTo.inverse(Eigen::Isometry);
    if (!dTc_.translation().allFinite()) {
      f_.clear_value();
      fail_pose_overflow();
    }
    R_ = dTc_.linear();
    f_.s_ = dTc_.translation();
    f_.L_.setZero();
    f_.L_.leftCols<3>() = R_;
  }
  Pose dTc_ = Pose::Identity();
  Eigen::Matrix3d R_ = Eigen::Matrix3d::Identity();
};

class CameraThetaU final : public PoseMember {
 public:
  explicit CameraThetaU(bool two_and_half_d) : PoseMember("camera_thetau") {
    two_and_half_d_ = two_and_half_d;
  }
  const Eigen::Vector3d& thetau() const { return w_; }

 private:
  void desired(Eigen::VectorXd& s_star) const override { s_star.setZero(); }
  void compute(const Pose& cTo) override {
    if (two_and_half_d_) {  // TwoAndHalfDFeatures
      const Eigen::Matrix3d dRc = dTo_.linear() * cTo.linear().transpose();
      require_finite(dRc, "dRc");
      require_rotation(dRc, "dRc");
      w_ = thetau_unchecked(dRc);
    } else {  // PbvsCameraPoseFeatures
      const Pose dTc = dTo_ * cTo.inverse(Eigen::Isometry);
      if (!dTc.translation().allFinite()) {
        f_.clear_value();
        fail_pose_overflow();
      }
      const Eigen::Matrix3d R = dTc.linear();
      w_ = thetau_unchecked(R);
    }
    f_.s_ = w_;
    f_.L_.setZero();
    f_.L_.rightCols<3>() = l_omega(w_).transpose();
  }
  Eigen::Vector3d w_ = Eigen::Vector3d::Zero();
};

// PbvsObjectPoseFeatures' rows: s = (c_t_o, theta-u of cRo).
class ObjectTranslation final : public PoseMember {
 public:
  ObjectTranslation() : PoseMember("object_translation") {}
  const Eigen::Vector3d& t() const { return t_; }

 private:
  void desired(Eigen::VectorXd& s_star) const override { s_star = dTo_.translation(); }
  void compute(const Pose& cTo) override {
    t_ = cTo.translation();
    f_.s_ = t_;
    f_.L_.setZero();
    f_.L_.leftCols<3>() = -Eigen::Matrix3d::Identity();
    f_.L_.rightCols<3>() = skew(t_);
  }
  Eigen::Vector3d t_ = Eigen::Vector3d::Zero();
};

class ObjectThetaU final : public PoseMember {
 public:
  ObjectThetaU() : PoseMember("object_thetau") {}
  const Eigen::Vector3d& thetau() const { return w_; }

 private:
  void desired(Eigen::VectorXd& s_star) const override {
    s_star = visualservo::thetau(dTo_.linear());
  }
  void compute(const Pose& cTo) override {
    w_ = thetau_unchecked(cTo.linear());
    f_.s_ = w_;
    f_.L_.setZero();
    f_.L_.rightCols<3>() = -l_omega(w_);
  }
  Eigen::Vector3d w_ = Eigen::Vector3d::Zero();
};

// TwoAndHalfDFeatures' point rows: the reference point p = cTo P (x = X / Z, y = Y / Z) at the
// depth Z = (p_z / Z*) Z* of the family's update_from_ratio.
class ReferencePointRows final : public PoseMember {
 public:
  ReferencePointRows(const Eigen::Vector3d& reference_o, bool log_depth)
      : PoseMember(log_depth ? "reference_log_depth" : "reference_point"),
        reference_o_(reference_o),
        log_depth_(log_depth) {
    require_finite(reference_o, "reference_o");
    two_and_half_d_ = true;
  }
  void set_desired(const Measurement& d) override {
    require_pose(d.cTo, "dTo");
    const Eigen::Vector3d p = d.cTo * reference_o_;
    if (!(p.z() > 0.0)) {
      fail_argument("reference_o", "the reference point is at or behind the desired camera");
    }
    desired_depth_ = p.z();
    PoseMember::set_desired(d);
  }
  double x() const { return x_; }
  double y() const { return y_; }
  double depth() const { return Z_; }

 private:
  void desired(Eigen::VectorXd& s_star) const override {
    const Eigen::Vector3d p = dTo_ * reference_o_;
    if (log_depth_) {
      s_star.resize(1);
      s_star << std::log(p.z());
    } else {
      s_star.resize(2);
      s_star << p.x() / p.z(), p.y() / p.z();
    }
  }
  void compute(const Pose& cTo) override {
    const Eigen::Vector3d p = cTo * reference_o_;
    if (!(p.z() > 0.0)) fail_argument("the reference point", "it is at or behind the camera");
    const double x = p.x() / p.z(), y = p.y() / p.z(), depth_ratio = p.z() / desired_depth_;
    require_finite(x, "x");
    require_finite(y, "y");
    require_positive(depth_ratio, "depth_ratio");
    const double Z = depth_ratio * desired_depth_;
    x_ = x;
    y_ = y;
    Z_ = Z;
    Eigen::Matrix3d A, B;
    A << -1.0, 0.0, x, 0.0, -1.0, y, 0.0, 0.0, -1.0;
    B << x * y, -(1.0 + x * x), y, 1.0 + y * y, -x * y, -x, -y, x, 0.0;
    const Eigen::Index first = log_depth_ ? 2 : 0, count = log_depth_ ? 1 : 2;
    if (log_depth_) {
      f_.s_ << std::log(Z);
    } else {
      f_.s_ << x, y;
    }
    f_.L_.leftCols<3>() = (A / Z).middleRows(first, count);
    f_.L_.rightCols<3>() = B.middleRows(first, count);
  }
  Eigen::Vector3d reference_o_;
  bool log_depth_;
  double desired_depth_ = 1.0;
  double x_ = 0.0, y_ = 0.0, Z_ = 1.0;
};

// One camera's rows of StereoImagePointFeatures: s_i = (u, v) of that camera, L_i =
// L_pixel(u, v, Z) xVc with Z = a_u b / (u_l - u_r).
class StereoCameraPoints final : public TaskFeature {
 public:
  StereoCameraPoints(const StereoRig& rig, bool right, InteractionChoice choice)
      : rig_(rig),
        right_(right),
        V_xc_(twist_transform(inverse(right ? rig.cTr() : rig.cTl()))),
        f_(choice) {}
  std::string name() const override { return right_ ? "right_image_points" : "left_image_points"; }
  void set_desired(const Measurement& d) override {
    require_point_count(d.pixels.rows(), 3, "left");
    require_stereo_pairs(d.pixels, d.right);
    f_.set_desired(*this, d.pixels, d.right);
  }
  void update(const Measurement& m) override {
    f_.require_desired("update");
    require_same_count(m.pixels.rows(), f_.dimension() / 2, "left");
    require_stereo_pairs(m.pixels, m.right);
    f_.update(*this, m.pixels, m.right);
  }
  const FeatureBase* features() const override { return &f_; }

 private:
  class State final : public ChoiceFeatureBase {
   public:
    explicit State(InteractionChoice choice) : ChoiceFeatureBase(choice) {}
    using FeatureBase::require_desired;
    void set_desired(const StereoCameraPoints& p, const Points2& left, const Points2& right) {
      const Eigen::Index n = left.rows();
      s_star_.resize(2 * n);
      L_star_.resize(2 * n, 6);
      p.fill(left, right, s_star_, &L_star_);
      finish_desired(L_star_.allFinite(), "left, right");
    }
    void update(const StereoCameraPoints& p, const Points2& left, const Points2& right) {
      update_with_choice("left, right", [&] {
        p.fill(left, right, s_, current_interaction_needed() ? &L_ : nullptr);
      });
    }
  };
  void fill(const Points2& left, const Points2& right, Eigen::VectorXd& s,
            InteractionMatrix* L) const {
    const Eigen::Index n = left.rows();
    const Camera& cam = rig_.camera();
    const double fb = cam.fx() * rig_.baseline();
    const Points2& own = right_ ? right : left;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double Z = fb / (left(i, 0) - right(i, 0));
      s.segment<2>(2 * i) << own(i, 0), own(i, 1);
      if (L == nullptr) continue;
      L->middleRows<2>(2 * i).noalias() =
          pixel_point_interaction(cam, own(i, 0), own(i, 1), Z) * V_xc_;
    }
  }
  StereoRig rig_;
  bool right_;
  Matrix6d V_xc_;
  State f_;
};

// The closed-form inverses of the pose families, eq. (72), from the members' states.
class PbvsLaw final : public StackLaw {
 public:
  void update(const FeatureStack& stack) override {
    const Eigen::Matrix3d R = static_cast<const CameraTranslation&>(stack.member(0)).R();
    const Eigen::Vector3d& w = static_cast<const CameraThetaU&>(stack.member(1)).thetau();
    L_inverse_.setZero();
    L_inverse_.topLeftCorner<3, 3>() = R.transpose();
    L_inverse_.bottomRightCorner<3, 3>() = l_omega_inverse(w).transpose();
    if (!L_inverse_.allFinite()) fail_inverse();
  }
  const Matrix6d* interaction_matrix_inverse() const override { return &L_inverse_; }

 private:
  void fail_inverse() {
    L_inverse_.setZero();
    fail_pose_overflow();
  }
  Matrix6d L_inverse_ = Matrix6d::Zero();
};

class PbvsObjectLaw final : public StackLaw {
 public:
  void update(const FeatureStack& stack) override {
    const Eigen::Vector3d t = static_cast<const ObjectTranslation&>(stack.member(0)).t();
    const Eigen::Vector3d w = static_cast<const ObjectThetaU&>(stack.member(1)).thetau();
    const Eigen::Matrix3d T = skew(t);
    const Eigen::Matrix3d Lw_inv = l_omega_inverse(w);
    L_inverse_.setZero();
    L_inverse_.topLeftCorner<3, 3>() = -Eigen::Matrix3d::Identity();
    L_inverse_.topRightCorner<3, 3>() = -T * Lw_inv;
    L_inverse_.bottomRightCorner<3, 3>() = -Lw_inv;
    if (!L_inverse_.allFinite()) {
      L_inverse_.setZero();
      fail_pose_overflow();
    }
  }
  const Matrix6d* interaction_matrix_inverse() const override { return &L_inverse_; }

 private:
  Matrix6d L_inverse_ = Matrix6d::Zero();
};

class TwoAndHalfDLaw final : public StackLaw {
 public:
  void update(const FeatureStack& stack) override {
    const auto& point = static_cast<const ReferencePointRows&>(stack.member(0));
    const Eigen::Vector3d& w = static_cast<const CameraThetaU&>(stack.member(2)).thetau();
    const double x = point.x(), y = point.y(), Z = point.depth();
    Eigen::Matrix3d A_inverse, B;
    A_inverse << -1.0, 0.0, -x, 0.0, -1.0, -y, 0.0, 0.0, -1.0;
    B << x * y, -(1.0 + x * x), y, 1.0 + y * y, -x * y, -x, -y, x, 0.0;
    const Eigen::Matrix3d L_w_inverse = l_omega_inverse(w).transpose();
    L_inverse_.setZero();
    L_inverse_.topLeftCorner<3, 3>() = Z * A_inverse;
    L_inverse_.topRightCorner<3, 3>().noalias() = -Z * A_inverse * B * L_w_inverse;
    L_inverse_.bottomRightCorner<3, 3>() = L_w_inverse;
    if (!L_inverse_.allFinite()) {
      L_inverse_.setZero();
      fail_argument("x, y, depth_ratio",
                    "too large: the interaction matrix or its inverse overflows");
    }
  }
  const Matrix6d* interaction_matrix_inverse() const override { return &L_inverse_; }

 private:
  Matrix6d L_inverse_ = Matrix6d::Zero();
};

}  // namespace

std::unique_ptr<TaskFeature> scaled_image_point_task_feature(const Camera& camera) {
  return std::make_unique<LinearPointRows<PixelsAndDepths>>(camera.K(), 0, 2,
                                                            "scaled_image_points");
}

std::unique_ptr<TaskFeature> point_depth_task_feature(const Camera& camera) {
  return std::make_unique<LinearPointRows<PixelsAndDepths>>(camera.K(), 2, 1, "point_depths");
}

std::unique_ptr<TaskFeature> scaled_cyclopean_point_task_feature(const StereoRig& rig) {
  return std::make_unique<LinearPointRows<StereoPixels>>(rig.disparity_matrix(), 0, 2,
                                                         "scaled_cyclopean_points");
}

std::unique_ptr<TaskFeature> inverse_disparity_task_feature(const StereoRig& rig) {
  return std::make_unique<LinearPointRows<StereoPixels>>(rig.disparity_matrix(), 2, 1,
                                                         "inverse_disparities");
}

std::unique_ptr<TaskFeature> camera_translation_task_feature() {
  return std::make_unique<CameraTranslation>();
}

std::unique_ptr<TaskFeature> camera_thetau_task_feature(bool two_and_half_d) {
  return std::make_unique<CameraThetaU>(two_and_half_d);
}

std::unique_ptr<TaskFeature> object_translation_task_feature() {
  return std::make_unique<ObjectTranslation>();
}

std::unique_ptr<TaskFeature> object_thetau_task_feature() {
  return std::make_unique<ObjectThetaU>();
}

std::unique_ptr<TaskFeature> reference_point_task_feature(const Eigen::Vector3d& reference_o) {
  return std::make_unique<ReferencePointRows>(reference_o, false);
}

std::unique_ptr<TaskFeature> reference_log_depth_task_feature(const Eigen::Vector3d& reference_o) {
  return std::make_unique<ReferencePointRows>(reference_o, true);
}

std::unique_ptr<TaskFeature> stereo_camera_point_task_feature(const StereoRig& rig, bool right,
                                                              InteractionChoice interaction) {
  return std::make_unique<StereoCameraPoints>(rig, right, interaction);
}

std::unique_ptr<FeatureStack> make_scheme_stack(Scheme scheme, InteractionChoice interaction,
                                                const Camera& camera,
                                                const std::optional<StereoRig>& rig, bool uses_rig,
                                                const Points3& target,
                                                const std::optional<TexturedPlane>& plane) {
  auto stack = std::make_unique<FeatureStack>();
  switch (scheme) {
    case Scheme::kIbvsDepth:  // eq. (4): (u Z, v Z) then Z, point by point
      stack->add(scaled_image_point_task_feature(camera));
      stack->add(point_depth_task_feature(camera));
      stack->interleave({2, 1});
      return stack;
    case Scheme::kPbvs:
      stack->add(camera_translation_task_feature());
      stack->add(camera_thetau_task_feature(false));
      stack->set_law(std::make_unique<PbvsLaw>());
      return stack;
    case Scheme::kPbvsObject:
      stack->add(object_translation_task_feature());
      stack->add(object_thetau_task_feature());
      stack->set_law(std::make_unique<PbvsObjectLaw>());
      return stack;
    case Scheme::kTwoAndHalfD: {
      // The reference point is the centroid of the target model (the origin without one).
      const Eigen::Vector3d reference_o = target.rows() > 0
                                              ? Eigen::Vector3d(target.colwise().mean().transpose())
                                              : Eigen::Vector3d::Zero();
      stack->add(reference_point_task_feature(reference_o));
      stack->add(reference_log_depth_task_feature(reference_o));
      stack->add(camera_thetau_task_feature(true));
      stack->set_law(std::make_unique<TwoAndHalfDLaw>());
      return stack;
    }
    case Scheme::kStereoDisparity:  // eq. (14): ((u_l + u_r) / d, (v_l + v_r) / d) then 1 / d
      stack->add(scaled_cyclopean_point_task_feature(*rig));
      stack->add(inverse_disparity_task_feature(*rig));
      stack->interleave({2, 1});
      return stack;
    case Scheme::kStereoIbvs:  // (u_l, v_l, u_r, v_r), point by point
      stack->add(stereo_camera_point_task_feature(*rig, false, interaction));
      stack->add(stereo_camera_point_task_feature(*rig, true, interaction));
      stack->interleave({2, 2});
      return stack;
    default:  // one family: the scheme's feature, forwarded
      stack->add(make_scheme_feature(scheme, interaction, camera, rig, uses_rig, target, plane));
      return stack;
  }
}

}  // namespace visualservo
