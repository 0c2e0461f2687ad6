#pragma once
// Type casters (the style of casters.hpp) of the array types of the line, ellipse and
// photometric families, float64 in and out:
//
//   Lines3              (n, 6)   3D lines by two points
//   Planes4             (n, 4)   planes A X + B Y + C Z + D = 0
//   Circles3            (n, 7)   3D circles (centre, unit normal, radius)
//   Ellipses            (n, 5)   image ellipses (x_g, y_g, n20, n11, n02)
//   InverseDepthPlanes  (n, 3)   planes 1/Z = A x + B y + C (the type of Points3: its caster)
//   GrayImage           (n, m)   grey-level images (H, W), any real dtype (uint8 included)
//
// Include after casters.hpp in every bind_*.cpp that uses these types.

#include "casters.hpp"
#include "visualservo/camera/textured_plane.hpp"
#include "visualservo/geometry/circles.hpp"
#include "visualservo/geometry/lines.hpp"

namespace pybind11::detail {

template <>
struct type_caster<visualservo::Lines3>
    : visualservo::bindings::PlainCaster<visualservo::Lines3, false> {};
template <>
struct type_caster<Eigen::Ref<const visualservo::Lines3>>
    : visualservo::bindings::RefCaster<visualservo::Lines3> {};
template <>
struct type_caster<visualservo::Planes4>
    : visualservo::bindings::PlainCaster<visualservo::Planes4, false> {};
template <>
struct type_caster<Eigen::Ref<const visualservo::Planes4>>
    : visualservo::bindings::RefCaster<visualservo::Planes4> {};
template <>
struct type_caster<visualservo::Circles3>
    : visualservo::bindings::PlainCaster<visualservo::Circles3, false> {};
template <>
struct type_caster<Eigen::Ref<const visualservo::Circles3>>
    : visualservo::bindings::RefCaster<visualservo::Circles3> {};
template <>
struct type_caster<visualservo::Ellipses>
    : visualservo::bindings::PlainCaster<visualservo::Ellipses, false> {};
template <>
struct type_caster<Eigen::Ref<const visualservo::Ellipses>>
    : visualservo::bindings::RefCaster<visualservo::Ellipses> {};
template <>
struct type_caster<visualservo::GrayImage>
    : visualservo::bindings::PlainCaster<visualservo::GrayImage, false> {};
template <>
struct type_caster<Eigen::Ref<const visualservo::GrayImage>>
    : visualservo::bindings::RefCaster<visualservo::GrayImage> {};

}  // namespace pybind11::detail
