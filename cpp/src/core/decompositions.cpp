#include "visualservo/core/decompositions.hpp"

// The one instantiation of each decomposition the header declares extern.
template class Eigen::JacobiSVD<visualservo::Matrix6d>;
template class Eigen::PartialPivLU<visualservo::Matrix6d>;
