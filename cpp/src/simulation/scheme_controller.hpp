#pragma once
// Private to the simulation: one controller per scheme, turning a Measurement into a twist with
// the feature classes of features/ and the ControlLaw of control/.

#include <memory>
#include <optional>

#include "visualservo/camera/camera.hpp"
#include "visualservo/camera/stereo_rig.hpp"
#include "visualservo/control/control_law.hpp"
#include "visualservo/simulation/scheme.hpp"
#include "visualservo/simulation/servo_simulation.hpp"

namespace visualservo {

/// The features of one scheme and the law that closes the loop on them.
class SchemeController {
 public:
  virtual ~SchemeController() = default;
  /// Sets s* from the measurement at the desired pose (teaching by showing).
  virtual void set_desired(const Measurement& desired) = 0;
  /// Updates s, e and L from a measurement and returns the law's output.
  virtual const ControlOutput& control(const Measurement& m, ControlLaw& law) = 0;
  /// s and e of the last control.
  virtual const Eigen::VectorXd& value() const = 0;
  virtual const Eigen::VectorXd& error() const = 0;
};

/// The controller of `scheme` using the controller's camera model (monocular schemes) or rig
/// model (stereo schemes, and points3d when `rig` is given).
std::unique_ptr<SchemeController> make_scheme_controller(Scheme scheme,
                                                         InteractionChoice interaction,
                                                         const Camera& camera,
                                                         const std::optional<StereoRig>& rig);

}  // namespace visualservo
