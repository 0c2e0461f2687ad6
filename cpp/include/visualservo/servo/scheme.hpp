#pragma once
/// The servo schemes a simulation can run: the paper's and the classic ones it is compared with.

#include <string>

#include "visualservo/core/enum_names.hpp"

namespace visualservo {

/// The servo schemes; each one's name, summary and traits are its entry of the registry
/// below (EnumNames<Scheme>::table, bound as visualservo.schemes()). kPartitioned runs its
/// partitioned law (Corke and Hutchinson 2001) in Cartesian and joint space; kPhotometric is
/// Servo only (simulate_photometric runs the closed loop on rendered images).
enum class Scheme {
  kIbvs,
  kIbvsDepth,
  kPoints3d,
  kStereoIbvs,
  kStereoDisparity,
  kPoseFp,
  kPbvs,
  kPbvsObject,
  kTwoAndHalfD,
  kPolar,
  kPartitioned,
  kMoments,
  kLines,
  kEllipses,
  kPhotometric
};

/// How a scheme's measurement is given (Measurement's fields): kPixelsAndDepths the pixels
/// (n, 2) and depths (n,) of one camera (the 3D points (n, 3) with a rig); kStereoPixels the
/// left and right pixels; kPose the pose cTo of the object; kImageAndPose an image and the
/// plane's pose cTo.
enum class MeasurementKind { kPixelsAndDepths, kStereoPixels, kPose, kImageAndPose };

template <>
struct EnumNames<MeasurementKind> {
  static constexpr const char* noun = "measurement kind";
  static constexpr const char* argument = "measurement";
  static constexpr EnumName<MeasurementKind> table[] = {
      {MeasurementKind::kPixelsAndDepths, "pixels_and_depths"},
      {MeasurementKind::kStereoPixels, "stereo_pixels"},
      {MeasurementKind::kPose, "pose"},
      {MeasurementKind::kImageAndPose, "image_and_pose"},
  };
};

/// One scheme's entry in the registry: its name and what it needs. `monocular`: runs with one
/// camera; `stereo`: runs with a stereo rig (the controlled frame is then its cyclopean frame;
/// a scheme that is stereo only needs the rig); `pose`: its feature is
/// a pose (it needs a pose estimate, not only pixels); `interaction`: takes the choice of where
/// interaction matrices are evaluated; `needs_model`: its features need the camera (or rig)
/// model, not only the measurement; `simulated`: simulate() and ServoSimulation run it (the
/// others only through Servo); `measurement`: how its measurement is given; `summary`: one
/// line for docstrings and listings.
struct SchemeTraits {
  Scheme value;
  const char* name;
  bool monocular;
  bool stereo;
  bool pose;
  bool interaction;
  bool needs_model;
  bool simulated;
  MeasurementKind measurement;
  const char* summary;
};

// The registry: every scheme once, in the enumeration's order. Adding a scheme is one entry
// here plus its task in servo/scheme_adapters.cpp; every list of the package (docstrings,
// benchmarks, campaigns, the image loop) is read from this table.
template <>
struct EnumNames<Scheme> {
  static constexpr const char* noun = "scheme";
  static constexpr const char* argument = "scheme";
  static constexpr MeasurementKind kPd = MeasurementKind::kPixelsAndDepths;
  static constexpr MeasurementKind kSt = MeasurementKind::kStereoPixels;
  static constexpr MeasurementKind kPo = MeasurementKind::kPose;
  // value, name, monocular, stereo, pose, interaction, needs_model, simulated, measurement
  static constexpr SchemeTraits table[] = {
      {Scheme::kIbvs, "ibvs", true, false, false, true, true, true, kPd, "image points, eq. (2)"},
      {Scheme::kIbvsDepth, "ibvs_depth", true, false, false, false, true, true, kPd,
       "image points with their depths, eq. (4)"},
      {Scheme::kPoints3d, "points3d", true, true, false, false, true, true, kPd,
       "3D points, eq. (16) (triangulated by a rig, or back-projected pixels and depths)"},
      {Scheme::kStereoIbvs, "stereo_ibvs", false, true, false, true, true, true, kSt,
       "left and right image points"},
      {Scheme::kStereoDisparity, "stereo_disparity", false, true, false, false, true, true, kSt,
       "stereo points (u, v, disparity), eq. (12)"},
      {Scheme::kPoseFp, "pose_fp", true, true, true, false, false, true, kPo,
       "object pose in the frame F_p, eqs. (21)-(32)"},
      {Scheme::kPbvs, "pbvs", true, true, true, false, false, true, kPo,
       "classic camera-pose PBVS (straight camera path)"},
      {Scheme::kPbvsObject, "pbvs_object", true, true, true, false, false, true, kPo,
       "object pose in the camera frame, eq. (29)"},
      {Scheme::kTwoAndHalfD, "2.5d", true, true, true, false, false, true, kPo,
       "2 1/2 D (Malis, Chaumette and Boudet 1999): image point and log-depth of the target "
       "centroid, u theta of c*Rc"},
      {Scheme::kPolar, "polar", true, false, false, true, true, true, kPd,
       "polar image points (rho, theta)"},
      {Scheme::kPartitioned, "partitioned", true, false, false, false, true, true, kPd,
       "partitioned IBVS (Corke and Hutchinson 2001), its partitioned law"},
      {Scheme::kMoments, "moments", true, false, false, false, true, true, kPd,
       "discrete image moments of the points (Tahri and Chaumette 2005)"},
      {Scheme::kLines, "lines", true, true, false, true, true, true, kPd,
       "image lines (rho, theta) of the target polygon's edges"},
      {Scheme::kEllipses, "ellipses", true, true, false, true, true, true, kPd,
       "image ellipses of the circles through consecutive point triples"},
      {Scheme::kPhotometric, "photometric", true, false, false, true, true, false,
       MeasurementKind::kImageAndPose,
       "the image intensities (Collewet and Marchand 2011), Gauss-Newton law"},
  };
};

/// The registry entry of `scheme`.
const SchemeTraits& scheme_traits(Scheme scheme);

/// The name of a measurement kind ("pixels_and_depths", "stereo_pixels", "pose",
/// "image_and_pose").
const char* measurement_kind_name(MeasurementKind kind);

/// The name of `scheme` (its registry entry's name).
const char* scheme_name(Scheme scheme);

/// The scheme of a name; throws std::invalid_argument listing the valid names otherwise.
Scheme scheme_from_name(const std::string& name);

/// The valid names, comma separated, for messages.
const char* scheme_names();

/// True for the schemes that need a stereo rig (the registry's `stereo`).
bool is_stereo(Scheme scheme);

/// True for the schemes whose feature is a pose (the registry's `pose`).
bool is_pose_scheme(Scheme scheme);

/// True for the schemes measured by one camera's pixels (and depths) only: they need a camera
/// (points3d, lines and ellipses run with a rig as well; the pose schemes need only a pose).
bool is_monocular_image_scheme(Scheme scheme);

}  // namespace visualservo
