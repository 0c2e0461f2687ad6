#pragma once
// The members of a Servo built from a list of features (bind_task_features.cpp).

#include <pybind11/pybind11.h>

#include "visualservo/servo/feature_stack.hpp"

namespace visualservo::bindings {

/// The feature stack of `features` (a list or tuple): each item a TaskFeature recipe (built
/// with the servo's camera), a feature family object measured as pixels and depths
/// (ImagePointFeatures, ...; its camera must be the servo's), a CentroidDepthFeature, or a
/// Python object with update(measurement) -> (s, L) (and optionally `desired`, `name`).
/// ValueError naming the item for anything else, an empty list or a camera mismatch.
FeatureStack feature_stack_from(const pybind11::handle& features, const Camera& camera,
                                bool uses_rig);

/// One member (see feature_stack_from); `where` names it in errors ("features[2]").
std::unique_ptr<TaskFeature> task_feature_from(const pybind11::handle& item, const Camera& camera,
                                               bool uses_rig, const std::string& where);

/// The component indices of a selection: None (all), a sequence of indices, or a boolean mask
/// (ValueError naming `where` if it leaves no component).
std::vector<Eigen::Index> selection_from(const pybind11::handle& select, const std::string& where);

}  // namespace visualservo::bindings
