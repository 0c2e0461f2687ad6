#include "scheme_controller.hpp"

#include "visualservo/features/image_point_features.hpp"
#include "visualservo/features/pbvs_camera_pose_features.hpp"
#include "visualservo/features/pbvs_object_pose_features.hpp"
#include "visualservo/features/points_3d_features.hpp"
#include "visualservo/features/points_with_depth_features.hpp"
#include "visualservo/features/pose_fp_features.hpp"
#include "visualservo/features/stereo_disparity_features.hpp"
#include "visualservo/features/stereo_image_point_features.hpp"

namespace visualservo {
namespace {

// Features measured from pixels and depths (image points, points with depth, 3D points).
template <class Features>
class PixelDepthController final : public SchemeController {
 public:
  template <class... Args>
  explicit PixelDepthController(Args&&... args) : f_(std::forward<Args>(args)...) {}
  void set_desired(const Measurement& d) override { f_.set_desired(d.pixels, d.depths); }
  const ControlOutput& control(const Measurement& m, ControlLaw& law) override {
    f_.update(m.pixels, m.depths);
    return law.compute(f_.interaction_matrix(), f_.error());
  }
  const Eigen::VectorXd& value() const override { return f_.value(); }
  const Eigen::VectorXd& error() const override { return f_.error(); }

 private:
  Features f_;
};

// 3D points triangulated by a stereo rig.
class StereoPointsController final : public SchemeController {
 public:
  explicit StereoPointsController(const Camera& camera) : f_(camera) {}
  void set_desired(const Measurement& d) override { f_.set_desired_from_points(d.points); }
  const ControlOutput& control(const Measurement& m, ControlLaw& law) override {
    f_.update_from_points(m.points);
    return law.compute(f_.interaction_matrix(), f_.error());
  }
  const Eigen::VectorXd& value() const override { return f_.value(); }
  const Eigen::VectorXd& error() const override { return f_.error(); }

 private:
  Points3DFeatures f_;
};

// Features measured from left and right pixels.
template <class Features>
class StereoPixelController final : public SchemeController {
 public:
  template <class... Args>
  explicit StereoPixelController(Args&&... args) : f_(std::forward<Args>(args)...) {}
  void set_desired(const Measurement& d) override { f_.set_desired(d.pixels, d.right); }
  const ControlOutput& control(const Measurement& m, ControlLaw& law) override {
    f_.update(m.pixels, m.right);
    return law.compute(f_.interaction_matrix(), f_.error());
  }
  const Eigen::VectorXd& value() const override { return f_.value(); }
  const Eigen::VectorXd& error() const override { return f_.error(); }

 private:
  Features f_;
};

// Pose features with their closed-form inverse interaction matrix, eq. (72).
template <class Features>
class PoseController final : public SchemeController {
 public:
  void set_desired(const Measurement& d) override { f_.emplace(d.cTo); }
  const ControlOutput& control(const Measurement& m, ControlLaw& law) override {
    f_->update(m.cTo);
    return law.compute_with_inverse(f_->interaction_matrix_inverse(), f_->error());
  }
  const Eigen::VectorXd& value() const override { return f_->value(); }
  const Eigen::VectorXd& error() const override { return f_->error(); }

 private:
  std::optional<Features> f_;
};

}  // namespace

std::unique_ptr<SchemeController> make_scheme_controller(Scheme scheme,
                                                         InteractionChoice interaction,
                                                         const Camera& camera,
                                                         const std::optional<StereoRig>& rig) {
  switch (scheme) {
    case Scheme::kIbvs:
      return std::make_unique<PixelDepthController<ImagePointFeatures>>(camera, interaction);
    case Scheme::kIbvsDepth:
      return std::make_unique<PixelDepthController<PointsWithDepthFeatures>>(camera);
    case Scheme::kPoints3d:
      if (rig) return std::make_unique<StereoPointsController>(camera);
      return std::make_unique<PixelDepthController<Points3DFeatures>>(camera);
    case Scheme::kStereoIbvs:
      return std::make_unique<StereoPixelController<StereoImagePointFeatures>>(*rig, interaction);
    case Scheme::kStereoDisparity:
      return std::make_unique<StereoPixelController<StereoDisparityFeatures>>(*rig);
    case Scheme::kPoseFp:
      return std::make_unique<PoseController<PoseFpFeatures>>();
    case Scheme::kPbvs:
      return std::make_unique<PoseController<PbvsCameraPoseFeatures>>();
    case Scheme::kPbvsObject:
      return std::make_unique<PoseController<PbvsObjectPoseFeatures>>();
  }
  return nullptr;
}

}  // namespace visualservo
