#pragma once
/// The 6x6 transformation of velocity screws between two rigidly attached frames.

#include "visualservo/core/types.hpp"

namespace visualservo {

/// aVb = [[aRb, [a_t_b]x aRb], [0, aRb]]: maps the twist (v, omega) of a rigid body expressed in
/// frame b to the same motion expressed in frame a, translation first. For an eye-in-hand camera,
/// e_v = twist_transform(eTc) * c_v.
Matrix6d twist_transform(const Pose& aTb);

}  // namespace visualservo
