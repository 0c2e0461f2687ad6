#pragma once
/// The fixed-size decompositions the control layer keeps as members, compiled once: each is
/// instantiated in src/core/decompositions.cpp and declared extern here, so that the units which
/// hold or run one (the pseudo-inverse, the control law, Servo, the bindings) do not each compile
/// its templates again. Include this header instead of <Eigen/SVD> or <Eigen/LU> for them.

#include <Eigen/Core>
#include <Eigen/LU>
#include <Eigen/SVD>

#include "visualservo/core/types.hpp"

extern template class Eigen::JacobiSVD<visualservo::Matrix6d>;
extern template class Eigen::PartialPivLU<visualservo::Matrix6d>;
