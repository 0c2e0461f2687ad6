#pragma once
/// Conversions between poses and OpenCV's (rvec, tvec) pair.

#include <utility>

#include "visualservo/core/types.hpp"

namespace visualservo {

/// OpenCV's pose representation of cTo: rvec = u theta of cRo (Rodrigues axis-angle, radians,
/// theta in [0, pi]) and tvec = c_t_o (metres), as cv2.solvePnP returns them.
std::pair<Eigen::Vector3d, Eigen::Vector3d> pose_to_rvec_tvec(const Pose& cTo);

/// The pose cTo with rotation R(rvec) (eq. 68) and translation tvec. Throws
/// std::invalid_argument for non-finite input.
Pose pose_from_rvec_tvec(const Eigen::Vector3d& rvec, const Eigen::Vector3d& tvec);

}  // namespace visualservo
