// Python bindings of cpp/include/visualservo/features/*.hpp.

#include <pybind11/stl.h>

#include <sstream>

#include "bind_areas.hpp"
#include "casters.hpp"
#include "integer_caster.hpp"
#include "line_ellipse_casters.hpp"
#include "pickling.hpp"
#include "visualservo/camera/textured_plane.hpp"
#include "visualservo/core/checks.hpp"
#include "visualservo/features/ellipse_features.hpp"
#include "visualservo/features/feature_base.hpp"
#include "visualservo/features/image_point_features.hpp"
#include "visualservo/features/line_features.hpp"
#include "visualservo/features/linear_point_features.hpp"
#include "visualservo/features/pbvs_camera_pose_features.hpp"
#include "visualservo/features/pbvs_object_pose_features.hpp"
#include "visualservo/features/photometric_features.hpp"
#include "visualservo/features/point_interaction.hpp"
#include "visualservo/features/points_3d_features.hpp"
#include "visualservo/features/points_with_depth_features.hpp"
#include "visualservo/features/pose_feature_base.hpp"
#include "visualservo/features/pose_fp_features.hpp"
#include "visualservo/features/stereo_disparity_features.hpp"
#include "visualservo/features/stereo_image_point_features.hpp"
#include "vs_doc.hpp"
// The polar, partitioned and moment families.
#include "visualservo/features/degenerate_feature.hpp"
#include "visualservo/features/partitioned_ibvs_features.hpp"
#include "visualservo/features/point_moment_features.hpp"
#include "visualservo/features/polar_point_features.hpp"
#include "visualservo/features/two_and_half_d_features.hpp"
#include "visualservo/geometry/circles.hpp"
#include "visualservo/geometry/lines.hpp"

namespace visualservo::bindings {
namespace {

constexpr const char* kPixelsDepthsDoc = R"doc(

Parameters
----------
pixels : array_like, shape (n, 2)
    (u, v) pixels of the n points.
depths : array_like, shape (n,)
    Depth Z of each point in the camera frame, metres (> 0): an estimate in practice.

Raises
------
ValueError
    Wrong shapes, a number of points different from the desired features (or fewer than 3
    for set_desired), NaN/inf, or a depth <= 0.
)doc";

constexpr const char* kPointsCurrentDoc = R"doc(

Parameters
----------
points_c : array_like, shape (n, 3)
    Points in the current camera frame, metres, Z > 0.

Raises
------
ValueError
    Wrong shape or number of points, NaN/inf, or a point at or behind the camera.
)doc";

constexpr const char* kPointsDesiredDoc = R"doc(

Parameters
----------
points_d : array_like, shape (n, 3)
    Points in the desired camera frame, metres, Z > 0.

Raises
------
ValueError
    Wrong shape or number of points, NaN/inf, or a point at or behind the camera.
)doc";

constexpr const char* kLeftRightDoc = R"doc(

Parameters
----------
left, right : array_like, shape (n, 2) each
    Left and right pixels of the n points, matched row by row; u_l - u_r > 0.

Raises
------
ValueError
    Wrong shapes or numbers of points, NaN/inf, or a disparity u_l - u_r <= 0.
)doc";

// The methods of PixelDepthPointFeatures<F>, bound on each family (the base is not a Python class).
template <typename F>
void def_pixel_depth_methods(py::class_<F, LinearPointFeatures>& c) {
  c.def("set_desired", recorded<F>(&F::set_desired, "set_desired", CallSlot::kDesired),
        py::arg("pixels"), py::arg("depths"), named_errors,
        vs_doc(doc::PixelDepthPointFeatures::set_desired, kPixelsDepthsDoc))
      .def("update", recorded<F>(&F::update, "update", CallSlot::kUpdate), py::arg("pixels"),
           py::arg("depths"), named_errors,
           vs_doc(doc::PixelDepthPointFeatures::update, kPixelsDepthsDoc))
      .def_property_readonly("camera", &F::camera, doc::PixelDepthPointFeatures::camera);
}

}  // namespace

void bind_features_a(py::module_& m);  // the polar, partitioned and moment families: below
// Lines, ellipses, the textured plane and the photometric features.

namespace {

const std::string kLinesCurrentDoc = std::string(R"doc(

Parameters
----------
lines_c : array_like, shape (n, 6)
)doc") + vs_entry(doc::Lines3) +
                                     R"doc(
Raises
------
ValueError
    Wrong shape or number of lines, NaN/inf, a point at or behind the camera, coincident points,
    or a line whose image is degenerate (through the optical centre: a point).
)doc";

const std::string kLinesDesiredDoc = std::string(R"doc(

Parameters
----------
lines_d : array_like, shape (n, 6)
)doc") + vs_entry(doc::Lines3) +
                                     R"doc(
Raises
------
ValueError
    Wrong shape or number of lines, NaN/inf, a point at or behind the camera, coincident points,
    or a line whose image is degenerate (through the optical centre: a point).
)doc";

constexpr const char* kRhoThetaDoc = R"doc(

Parameters
----------
rho_theta : array_like, shape (n, 2)
    Image lines x cos(theta) + y sin(theta) = rho, normalized coordinates (rho unitless,
    theta in radians; either representative of (rho, theta) ~ (-rho, theta + pi)).
planes : array_like, shape (n, 4)
    (A, B, C, D) of a plane A X + B Y + C Z + D = 0 holding each 3D line, camera frame, D != 0.

Raises
------
ValueError
    Wrong shapes or number of lines, NaN/inf, or a plane through the optical centre (D = 0).
)doc";

const std::string kCirclesCurrentDoc = std::string(R"doc(

Parameters
----------
circles_c : array_like, shape (n, 7)
)doc") + vs_entry(doc::Circles3) +
                                       R"doc(
Raises
------
ValueError
    Wrong shape or number of circles, NaN/inf, a radius <= 0, a non-unit normal, a circle not
    wholly in front of the camera, or one seen edge-on (its image is a segment).
)doc";

const std::string kCirclesDesiredDoc = std::string(R"doc(

Parameters
----------
circles_d : array_like, shape (n, 7)
)doc") + vs_entry(doc::Circles3) +
                                       R"doc(
Raises
------
ValueError
    Wrong shape or number of circles, NaN/inf, a radius <= 0, a non-unit normal, a circle not
    wholly in front of the camera, or one seen edge-on (its image is a segment).
)doc";

constexpr const char* kEllipsesDoc = R"doc(

Parameters
----------
ellipses : array_like, shape (n, 5)
    (x_g, y_g, n20, n11, n02): centroid and normalised centred moments mu_ij / area, normalized
    coordinates.
planes : array_like, shape (n, 3)
    (A, B, C) with 1/Z = A x + B y + C on each circle's plane (1/m).

Raises
------
ValueError
    Wrong shapes or number of ellipses, NaN/inf, or a degenerate ellipse (n20 n02 - n11^2 <= 0:
    a circle seen edge-on).
)doc";

constexpr const char* kImageDoc = R"doc(

Parameters
----------
image : array_like, shape (H, W)
    Grey levels (any numeric dtype, used as float64), H = camera.height, W = camera.width.
plane : array_like, shape (3,)
    (A, B, C) with 1/Z = A x + B y + C for the scene plane in this view (1/m), e.g.
    ``TexturedPlane.inverse_depth_plane(cTo)``.

Raises
------
ValueError
    Wrong shapes, NaN/inf, or (set_desired) an image without gradient inside the border
    (constant, or empty).
)doc";

void def_line_features(py::module_& m) {
  py::class_<LineFeatures, FeatureBase>(m, "LineFeatures", vs_doc(doc::LineFeatures::doc, R"doc(
Parameters
----------
interaction : {'current', 'desired', 'mean'}, default 'current'
)doc"))
      .def(py::init([](const std::string& interaction) {
             return LineFeatures(interaction_choice_from_name(interaction));
           }),
           py::arg("interaction") = "current")
      .def("set_desired",
           recorded<LineFeatures>(&LineFeatures::set_desired, "set_desired", CallSlot::kDesired),
           py::arg("rho_theta"), py::arg("planes"), named_errors,
           vs_doc(doc::LineFeatures::set_desired, kRhoThetaDoc))
      .def("set_desired_from_lines",
           recorded<LineFeatures>(&LineFeatures::set_desired_from_lines, "set_desired_from_lines",
                                  CallSlot::kDesired),
           py::arg("lines_d"), named_errors,
           vs_doc(doc::LineFeatures::set_desired_from_lines, kLinesDesiredDoc))
      .def("update", recorded<LineFeatures>(&LineFeatures::update, "update", CallSlot::kUpdate),
           py::arg("rho_theta"), py::arg("planes"), named_errors,
           vs_doc(doc::LineFeatures::update, kRhoThetaDoc))
      .def("update_from_lines",
           recorded<LineFeatures>(&LineFeatures::update_from_lines, "update_from_lines",
                                  CallSlot::kUpdate),
           py::arg("lines_c"), named_errors,
           vs_doc(doc::LineFeatures::update_from_lines, kLinesCurrentDoc))
      .def_property_readonly("line_count", &LineFeatures::line_count)
      .def_property_readonly(
          "interaction", [](const LineFeatures& f) { return interaction_choice_name(f.choice()); })
      .def("__repr__", &LineFeatures::repr);
}

void def_ellipse_features(py::module_& m) {
  py::class_<EllipseFeatures, FeatureBase>(m, "EllipseFeatures",
                                           vs_doc(doc::EllipseFeatures::doc, R"doc(
Parameters
----------
interaction : {'current', 'desired', 'mean'}, default 'current'
)doc"))
      .def(py::init([](const std::string& interaction) {
             return EllipseFeatures(interaction_choice_from_name(interaction));
           }),
           py::arg("interaction") = "current")
      .def("set_desired",
           recorded<EllipseFeatures>(&EllipseFeatures::set_desired, "set_desired",
                                     CallSlot::kDesired),
           py::arg("ellipses"), py::arg("planes"), named_errors,
           vs_doc(doc::EllipseFeatures::set_desired, kEllipsesDoc))
      .def("set_desired_from_circles",
           recorded<EllipseFeatures>(&EllipseFeatures::set_desired_from_circles,
                                     "set_desired_from_circles", CallSlot::kDesired),
           py::arg("circles_d"), named_errors,
           vs_doc(doc::EllipseFeatures::set_desired_from_circles, kCirclesDesiredDoc))
      .def("update",
           recorded<EllipseFeatures>(&EllipseFeatures::update, "update", CallSlot::kUpdate),
           py::arg("ellipses"), py::arg("planes"), named_errors,
           vs_doc(doc::EllipseFeatures::update, kEllipsesDoc))
      .def("update_from_circles",
           recorded<EllipseFeatures>(&EllipseFeatures::update_from_circles, "update_from_circles",
                                     CallSlot::kUpdate),
           py::arg("circles_c"), named_errors,
           vs_doc(doc::EllipseFeatures::update_from_circles, kCirclesCurrentDoc))
      .def_property_readonly("ellipse_count", &EllipseFeatures::ellipse_count)
      .def_property_readonly(
          "interaction",
          [](const EllipseFeatures& f) { return interaction_choice_name(f.choice()); })
      .def("__repr__", &EllipseFeatures::repr);
}

void def_textured_plane(py::module_& m) {
  py::class_<TexturedPlane>(m, "TexturedPlane", vs_doc(doc::TexturedPlane::doc, R"doc(
Parameters
----------
texture : array_like, shape (rows, cols)
    Grey levels (float64; any real dtype is converted).
width, height : float
    Size of the textured area, metres (> 0).
background : float, default 0
)doc"))
      .def(py::init<const GrayImage&, double, double, double>(), py::arg("texture"),
           py::arg("width"), py::arg("height"), py::arg("background") = 0.0, named_errors,
           doc::TexturedPlane::ctor)
      .def(
          "render",
          [](const TexturedPlane& p, const Camera& camera, const Pose& cTo) {
            return p.render(camera, cTo);
          },
          py::arg("camera"), py::arg("cTo"), named_errors, vs_doc(doc::TexturedPlane::render, R"doc(
Parameters
----------
camera : Camera
    The camera (its K and image size; the image is camera.height x camera.width).
cTo : array_like, shape (4, 4)
    Pose of the plane's object frame o in the camera frame c.
)doc"))
      .def(
          "coverage",
          [](const TexturedPlane& p, const Camera& camera, const Pose& cTo) {
            GrayImage image;
            return p.render_into(camera, cTo, image);
          },
          py::arg("camera"), py::arg("cTo"), named_errors,
          vs_doc("Fraction of the camera's pixels that see the texture at cTo (4, 4).", R"doc(
Parameters
----------
camera : Camera
    The camera (its K and image size).
cTo : array_like, shape (4, 4)
    Pose of the plane's object frame o in the camera frame c.
)doc"))
      .def_static("inverse_depth_plane", &TexturedPlane::inverse_depth_plane, py::arg("cTo"),
                  named_errors, vs_doc(doc::TexturedPlane::inverse_depth_plane, R"doc(
Parameters
----------
cTo : array_like, shape (4, 4)
    Pose of the plane's object frame o in the camera frame c (metres).

Raises
------
ValueError
    The plane passes through the optical centre.
)doc"))
      .def_property_readonly("texture", &TexturedPlane::texture)
      .def_property_readonly("width", &TexturedPlane::width)
      .def_property_readonly("height", &TexturedPlane::height)
      .def_property_readonly("background", &TexturedPlane::background)
      .def("__repr__", &TexturedPlane::repr);
}

void def_photometric_features(py::module_& m) {
  py::class_<PhotometricFeatures, FeatureBase>(
      m, "PhotometricFeatures",
      vs_doc(doc::PhotometricFeatures::doc,
             std::string(R"doc(
Parameters
----------
camera : Camera
border : int, default 2
)doc") + vs_entry(doc::PhotometricOptions::border) +
                 R"doc(interaction : {'desired', 'current', 'mean'}, default 'desired'
)doc"))
      .def(py::init([](const Camera& camera, Integer<int> border, const std::string& interaction) {
             return PhotometricFeatures(camera, border, interaction_choice_from_name(interaction));
           }),
           py::arg("camera"), py::arg("border") = 2, py::arg("interaction") = "desired",
           named_errors, doc::PhotometricFeatures::ctor)
      .def("set_desired",
           recorded<PhotometricFeatures>(&PhotometricFeatures::set_desired, "set_desired",
                                         CallSlot::kDesired),
           py::arg("image"), py::arg("plane"), named_errors,
           vs_doc(doc::PhotometricFeatures::set_desired, kImageDoc))
      .def("update",
           recorded<PhotometricFeatures>(&PhotometricFeatures::update, "update", CallSlot::kUpdate),
           py::arg("image"), py::arg("plane"), named_errors,
           vs_doc(doc::PhotometricFeatures::update, kImageDoc))
      .def_property_readonly("normal_matrix", &PhotometricFeatures::normal_matrix,
                             doc::PhotometricFeatures::normal_matrix)
      .def_property_readonly("projected_error", &PhotometricFeatures::projected_error,
                             doc::PhotometricFeatures::projected_error)
      .def_property_readonly("cost", &PhotometricFeatures::cost, doc::PhotometricFeatures::cost)
      .def_property_readonly("camera", &PhotometricFeatures::camera)
      .def_property_readonly("border", &PhotometricFeatures::border)
      .def_property_readonly(
          "interaction",
          [](const PhotometricFeatures& f) { return interaction_choice_name(f.choice()); })
      .def("__repr__", &PhotometricFeatures::repr);
}

void bind_lines_ellipses_photometric(py::module_& m) {
  py::module_ targets = m.attr("targets").cast<py::module_>();
  targets.def("square_lines", &square_lines, py::arg("side"), named_errors,
              vs_doc(doc::square_lines, R"doc(
Parameters
----------
side : float
    Side length, metres (> 0).
)doc"));
  targets.def("circle", &circle, py::arg("radius"), named_errors, vs_doc(doc::circle, R"doc(
Parameters
----------
radius : float
    Metres (> 0).
)doc"));
  targets.def("circle_pair", &circle_pair, py::arg("radius") = 0.03, py::arg("spacing") = 0.12,
              py::arg("tilt") = 0.0, named_errors, vs_doc(doc::circle_pair, R"doc(
Parameters
----------
radius : float, default 0.03
    Radius of the first circle, metres (> 0).
spacing : float, default 0.12
    Distance between the two centres, metres (> 0).
tilt : float, default 0.0
    Rotation of the second circle's normal about x, rad.
)doc"));
  m.def("transform_lines", &transform_lines, py::arg("aTo"), py::arg("lines_o"), named_errors,
        vs_doc(doc::transform_lines, R"doc(
Parameters
----------
aTo : array_like, shape (4, 4)
    Pose of frame o in frame a (metres).
lines_o : array_like, shape (n, 6)
    Lines in frame o, each by two points (X1, Y1, Z1, X2, Y2, Z2), metres.
)doc"));
  m.def(
      "project_lines",
      [](const Eigen::Ref<const Lines3>& lines_c) {
        require_projectable_lines(lines_c, "lines_c");
        Points2 rt;
        Planes4 planes;
        try_project_lines(lines_c, rt, planes);
        return py::make_tuple(py::cast(rt), py::cast(planes));
      },
      py::arg("lines_c"), named_errors,
      vs_doc(
          "Image lines of 3D lines of the camera frame (a Python function over try_project_lines).",
          R"doc(
Returns
-------
rho_theta : numpy.ndarray, shape (n, 2)
    Canonical (rho >= 0, theta in (-pi, pi]) lines x cos(theta) + y sin(theta) = rho in
    normalized coordinates.
planes : numpy.ndarray, shape (n, 4)
    Planes (A, B, C, D) holding each line, perpendicular to its interpretation plane, with
    ``|(A, B, C)| = 1`` and D < 0.
)doc",
          kLinesCurrentDoc));
  m.def("transform_circles", &transform_circles, py::arg("aTo"), py::arg("circles_o"), named_errors,
        vs_doc(doc::transform_circles, R"doc(
Parameters
----------
aTo : array_like, shape (4, 4)
    Pose of frame o in frame a (metres).
circles_o : array_like, shape (n, 7)
    Circles in frame o: centre (X, Y, Z), unit normal (nx, ny, nz), radius r, metres.
)doc"));
  m.def(
      "project_circles",
      [](const Eigen::Ref<const Circles3>& circles_c) {
        require_projectable_circles(circles_c, "circles_c");
        Ellipses e;
        InverseDepthPlanes p;
        try_project_circles(circles_c, e, p);
        return py::make_tuple(py::cast(e), py::cast(p));
      },
      py::arg("circles_c"), named_errors,
      vs_doc("Image ellipses of 3D circles of the camera frame (exact conic section; a Python "
             "function over try_project_circles).",
             R"doc(
Returns
-------
ellipses : numpy.ndarray, shape (n, 5)
    (x_g, y_g, n20, n11, n02) in normalized coordinates (n_ij = mu_ij / area; the centroid is
    not the projection of the circle's centre).
planes : numpy.ndarray, shape (n, 3)
    (A, B, C) with 1/Z = A x + B y + C on each circle's plane.
)doc",
             kCirclesCurrentDoc));

  def_line_features(m);
  def_ellipse_features(m);
  def_textured_plane(m);
  def_photometric_features(m);
}

void def_feature_base(py::module_& m) {
  py::class_<FeatureBase>(m, "FeatureBase", py::dynamic_attr(), vs_doc(doc::FeatureBase::doc, R"doc(
Notes
-----
The arrays (``value``, ``desired``, ``error``, ``interaction_matrix``) are copies.
)doc"))
      .def_property_readonly("dimension", &FeatureBase::dimension, doc::FeatureBase::dimension)
      .def_property_readonly("has_desired", &FeatureBase::has_desired,
                             doc::FeatureBase::has_desired)
      .def_property_readonly("has_value", &FeatureBase::has_value, doc::FeatureBase::has_value)
      .def_property_readonly("value", &FeatureBase::value, doc::FeatureBase::value)
      .def_property_readonly("desired", &FeatureBase::desired, doc::FeatureBase::desired)
      .def_property_readonly("error", &FeatureBase::error, doc::FeatureBase::error)
      .def_property_readonly("interaction_matrix", &FeatureBase::interaction_matrix,
                             doc::FeatureBase::interaction_matrix)
      .def("__repr__", [](const FeatureBase& f) {
        return "FeatureBase(dimension=" + std::to_string(f.dimension()) + ")";
      });
}

void def_linear_point_features(py::module_& m) {
  py::class_<LinearPointFeatures, FeatureBase>(m, "LinearPointFeatures",
                                               doc::LinearPointFeatures::doc)
      .def("set_desired_from_points",
           recorded<LinearPointFeatures>(&LinearPointFeatures::set_desired_from_points,
                                         "set_desired_from_points", CallSlot::kDesired),
           py::arg("points_d"), named_errors,
           vs_doc(doc::LinearPointFeatures::set_desired_from_points, kPointsDesiredDoc))
      .def("update_from_points",
           recorded<LinearPointFeatures>(&LinearPointFeatures::update_from_points,
                                         "update_from_points", CallSlot::kUpdate),
           py::arg("points_c"), named_errors,
           vs_doc(doc::LinearPointFeatures::update_from_points, kPointsCurrentDoc))
      .def_property_readonly("feature_matrix", &LinearPointFeatures::feature_matrix,
                             doc::LinearPointFeatures::feature_matrix)
      .def_property_readonly("point_count", &LinearPointFeatures::point_count,
                             doc::LinearPointFeatures::point_count)
      .def_property_readonly("points", &LinearPointFeatures::points,
                             doc::LinearPointFeatures::points)
      .def("__repr__", [](const LinearPointFeatures& f) {
        return "LinearPointFeatures(points=" + std::to_string(f.point_count()) + ")";
      });
}

void def_image_point_features(py::module_& m) {
  py::class_<ImagePointFeatures, FeatureBase>(m, "ImagePointFeatures",
                                              vs_doc(doc::ImagePointFeatures::doc, R"doc(
Parameters
----------
camera : Camera
interaction : {'current', 'desired', 'mean'}, default 'current'
    L at the current pixels and depths, at the desired ones (constant L*), or (L + L*) / 2.
)doc"))
      .def(py::init<const Camera&, InteractionChoice>(), py::arg("camera"),
           py::arg("interaction") = InteractionChoice::kCurrent, named_errors)
      .def("set_desired",
           recorded<ImagePointFeatures>(&ImagePointFeatures::set_desired, "set_desired",
                                        CallSlot::kDesired),
           py::arg("pixels"), py::arg("depths"), named_errors,
           vs_doc(doc::ImagePointFeatures::set_desired, kPixelsDepthsDoc))
      .def("set_desired_from_points",
           recorded<ImagePointFeatures>(&ImagePointFeatures::set_desired_from_points,
                                        "set_desired_from_points", CallSlot::kDesired),
           py::arg("points_d"), named_errors,
           vs_doc(doc::ImagePointFeatures::set_desired_from_points, kPointsDesiredDoc))
      .def("update",
           recorded<ImagePointFeatures>(&ImagePointFeatures::update, "update", CallSlot::kUpdate),
           py::arg("pixels"), py::arg("depths"), named_errors,
           vs_doc(doc::ImagePointFeatures::update, kPixelsDepthsDoc))
      .def("update_from_points",
           recorded<ImagePointFeatures>(&ImagePointFeatures::update_from_points,
                                        "update_from_points", CallSlot::kUpdate),
           py::arg("points_c"), named_errors,
           vs_doc(doc::ImagePointFeatures::update_from_points, kPointsCurrentDoc))
      .def_property_readonly("camera", &ImagePointFeatures::camera, doc::ImagePointFeatures::camera)
      .def_property_readonly("point_count", &ImagePointFeatures::point_count,
                             doc::ImagePointFeatures::point_count)
      .def_property_readonly("interaction", &ImagePointFeatures::choice)
      .def("__repr__", &ImagePointFeatures::repr);
}

void def_points_with_depth_features(py::module_& m) {
  py::class_<PointsWithDepthFeatures, LinearPointFeatures> c(
      m, "PointsWithDepthFeatures", vs_doc(doc::PointsWithDepthFeatures::doc, R"doc(
Parameters
----------
camera : Camera
)doc"));
  c.def(py::init<const Camera&>(), py::arg("camera"));
  def_pixel_depth_methods(c);
  c.def("__repr__", &PointsWithDepthFeatures::repr);
}

void def_points_3d_features(py::module_& m) {
  py::class_<Points3DFeatures, LinearPointFeatures> c(m, "Points3DFeatures",
                                                      vs_doc(doc::Points3DFeatures::doc, R"doc(
Parameters
----------
camera : Camera
  Used only to back-project pixels and depths (update / set_desired); update_from_points
  takes points from any reconstruction (triangulation, pose estimation).
)doc"));
  c.def(py::init<const Camera&>(), py::arg("camera"), doc::Points3DFeatures::ctor);
  def_pixel_depth_methods(c);
  c.def("__repr__", &Points3DFeatures::repr);
}

void def_stereo_image_point_features(py::module_& m) {
  py::class_<StereoImagePointFeatures, FeatureBase>(
      m, "StereoImagePointFeatures", vs_doc(doc::StereoImagePointFeatures::doc, R"doc(
Parameters
----------
rig : StereoRig
interaction : {'current', 'desired', 'mean'}, default 'current'
)doc"))
      .def(py::init<const StereoRig&, InteractionChoice>(), py::arg("rig"),
           py::arg("interaction") = InteractionChoice::kCurrent, named_errors)
      .def("set_desired",
           recorded<StereoImagePointFeatures>(&StereoImagePointFeatures::set_desired, "set_desired",
                                              CallSlot::kDesired),
           py::arg("left"), py::arg("right"), named_errors,
           vs_doc(doc::StereoImagePointFeatures::set_desired, kLeftRightDoc))
      .def("set_desired_from_points",
           recorded<StereoImagePointFeatures>(&StereoImagePointFeatures::set_desired_from_points,
                                              "set_desired_from_points", CallSlot::kDesired),
           py::arg("points_d"), named_errors,
           vs_doc(doc::StereoImagePointFeatures::set_desired_from_points, kPointsDesiredDoc))
      .def("update",
           recorded<StereoImagePointFeatures>(&StereoImagePointFeatures::update, "update",
                                              CallSlot::kUpdate),
           py::arg("left"), py::arg("right"), named_errors,
           vs_doc(doc::StereoImagePointFeatures::update, kLeftRightDoc))
      .def("update_from_points",
           recorded<StereoImagePointFeatures>(&StereoImagePointFeatures::update_from_points,
                                              "update_from_points", CallSlot::kUpdate),
           py::arg("points_c"), named_errors,
           vs_doc(doc::StereoImagePointFeatures::update_from_points, kPointsCurrentDoc))
      .def_property_readonly("rig", &StereoImagePointFeatures::rig)
      .def_property_readonly("point_count", &StereoImagePointFeatures::point_count)
      .def_property_readonly("interaction", &StereoImagePointFeatures::choice)
      .def("__repr__", &StereoImagePointFeatures::repr);
}

void def_stereo_disparity_features(py::module_& m) {
  py::class_<StereoDisparityFeatures, LinearPointFeatures>(
      m, "StereoDisparityFeatures", vs_doc(doc::StereoDisparityFeatures::doc, R"doc(
Parameters
----------
rig : StereoRig
)doc"))
      .def(py::init<const StereoRig&>(), py::arg("rig"))
      .def("set_desired",
           recorded<StereoDisparityFeatures>(&StereoDisparityFeatures::set_desired, "set_desired",
                                             CallSlot::kDesired),
           py::arg("left"), py::arg("right"), named_errors,
           vs_doc(doc::StereoDisparityFeatures::set_desired, kLeftRightDoc))
      .def("update",
           recorded<StereoDisparityFeatures>(&StereoDisparityFeatures::update, "update",
                                             CallSlot::kUpdate),
           py::arg("left"), py::arg("right"), named_errors,
           vs_doc(doc::StereoDisparityFeatures::update, kLeftRightDoc))
      .def_property_readonly("rig", &StereoDisparityFeatures::rig)
      .def("__repr__", &StereoDisparityFeatures::repr);
}

void def_pose_feature_base(py::module_& m) {
  py::class_<PoseFeatureBase, FeatureBase>(m, "PoseFeatureBase", doc::PoseFeatureBase::doc)
      .def_property_readonly("dTo", &PoseFeatureBase::dTo, doc::PoseFeatureBase::dTo)
      .def_property_readonly("interaction_matrix_inverse",
                             &PoseFeatureBase::interaction_matrix_inverse,
                             doc::PoseFeatureBase::interaction_matrix_inverse)
      .def("__repr__", [](const PoseFeatureBase&) { return std::string("PoseFeatureBase()"); });
}

/// The parameters and errors of the pose families' `update`.
std::string update_pose_doc() {
  return std::string(R"doc(
Parameters
----------
cTo : array_like, shape (4, 4)
)doc") + vs_entry(doc::PbvsCameraPoseFeatures::update) +
         R"doc(
Raises
------
ValueError
    Wrong shape, NaN/inf, or a rotation block that is not a rotation.
)doc";
}

void def_pose_fp_features(py::module_& m) {
  py::class_<PoseFpFeatures, PoseFeatureBase>(m, "PoseFpFeatures",
                                              vs_doc(doc::PoseFpFeatures::doc, std::string(R"doc(
Parameters
----------
dTo : array_like, shape (4, 4)
)doc") + vs_entry(doc::PoseFeatureBase::dTo) + R"doc()doc"))
      .def(py::init<const Pose&>(), py::arg("dTo"), named_errors, doc::PoseFpFeatures::ctor)
      .def("update", recorded<PoseFpFeatures>(&PoseFpFeatures::update, "update", CallSlot::kUpdate),
           py::arg("cTo"), named_errors, vs_doc(doc::PoseFpFeatures::update, update_pose_doc()))
      .def_property_readonly("pTo", &PoseFpFeatures::pTo, doc::PoseFpFeatures::pTo)
      .def_property_readonly("interaction_matrix_fp", &PoseFpFeatures::interaction_matrix_fp,
                             doc::PoseFpFeatures::interaction_matrix_fp)
      .def_property_readonly("interaction_matrix_fp_inverse",
                             &PoseFpFeatures::interaction_matrix_fp_inverse,
                             doc::PoseFpFeatures::interaction_matrix_fp_inverse)
      .def("__repr__", &PoseFpFeatures::repr);
}

void def_pbvs_camera_pose_features(py::module_& m) {
  py::class_<PbvsCameraPoseFeatures, PoseFeatureBase>(
      m, "PbvsCameraPoseFeatures", vs_doc(doc::PbvsCameraPoseFeatures::doc, R"doc(
Parameters
----------
dTo : array_like, shape (4, 4)
)doc"))
      .def(py::init<const Pose&>(), py::arg("dTo"), named_errors)
      .def("update",
           recorded<PbvsCameraPoseFeatures>(&PbvsCameraPoseFeatures::update, "update",
                                            CallSlot::kUpdate),
           py::arg("cTo"), named_errors,
           vs_doc(doc::PbvsCameraPoseFeatures::update, update_pose_doc()))
      .def_property_readonly("dTc", &PbvsCameraPoseFeatures::dTc, doc::PbvsCameraPoseFeatures::dTc)
      .def("__repr__", &PbvsCameraPoseFeatures::repr);
}

void def_two_and_half_d_features(py::module_& m) {
  py::class_<TwoAndHalfDFeatures, PoseFeatureBase>(
      m, "TwoAndHalfDFeatures",
      vs_doc(doc::TwoAndHalfDFeatures::doc,
             std::string(R"doc(
Parameters
----------
dTo : array_like, shape (4, 4)
)doc") + vs_entry(doc::PoseFeatureBase::dTo) +
                 R"doc(reference_o : array_like, shape (3,), default (0, 0, 0)
    The reference point in the object frame, metres (the centroid of a centred target).
)doc"))
      .def(py::init<const Pose&, const Eigen::Vector3d&>(), py::arg("dTo"),
           py::arg("reference_o") = Eigen::Vector3d::Zero(), named_errors,
           doc::TwoAndHalfDFeatures::ctor)
      .def("update",
           recorded<TwoAndHalfDFeatures>(&TwoAndHalfDFeatures::update, "update", CallSlot::kUpdate),
           py::arg("cTo"), named_errors,
           vs_doc(doc::TwoAndHalfDFeatures::update, update_pose_doc()))
      .def("update_from_ratio",
           recorded<TwoAndHalfDFeatures>(&TwoAndHalfDFeatures::update_from_ratio,
                                         "update_from_ratio", CallSlot::kUpdate),
           py::arg("x"), py::arg("y"), py::arg("depth_ratio"), py::arg("dRc"), named_errors,
           vs_doc(doc::TwoAndHalfDFeatures::update_from_ratio, R"doc(
Parameters
----------
x, y : float
    Normalized coordinates of the reference point in the current image.
depth_ratio : float
    rho = Z / Z*, > 0.
dRc : array_like, shape (3, 3)
    Rotation of the current camera frame in the desired camera frame.
)doc"))
      .def_property_readonly("desired_depth", &TwoAndHalfDFeatures::desired_depth,
                             doc::TwoAndHalfDFeatures::desired_depth)
      .def_property_readonly("depth", &TwoAndHalfDFeatures::depth, doc::TwoAndHalfDFeatures::depth)
      .def_property_readonly("reference_o", &TwoAndHalfDFeatures::reference_o,
                             doc::TwoAndHalfDFeatures::reference_o)
      .def("__repr__", &TwoAndHalfDFeatures::repr);
}

void def_pbvs_object_pose_features(py::module_& m) {
  py::class_<PbvsObjectPoseFeatures, PoseFeatureBase>(
      m, "PbvsObjectPoseFeatures", vs_doc(doc::PbvsObjectPoseFeatures::doc, R"doc(
Parameters
----------
dTo : array_like, shape (4, 4)
)doc"))
      .def(py::init<const Pose&>(), py::arg("dTo"), named_errors)
      .def("update",
           recorded<PbvsObjectPoseFeatures>(&PbvsObjectPoseFeatures::update, "update",
                                            CallSlot::kUpdate),
           py::arg("cTo"), named_errors,
           vs_doc(doc::PbvsObjectPoseFeatures::update, update_pose_doc()))
      .def("__repr__", &PbvsObjectPoseFeatures::repr);
}

}  // namespace

void bind_features(py::module_& m) {
  def_feature_base(m);
  def_linear_point_features(m);
  def_image_point_features(m);
  def_points_with_depth_features(m);
  def_points_3d_features(m);
  def_stereo_image_point_features(m);
  def_stereo_disparity_features(m);
  def_pose_feature_base(m);
  def_pose_fp_features(m);
  def_pbvs_camera_pose_features(m);
  def_two_and_half_d_features(m);
  def_pbvs_object_pose_features(m);

  m.def(
      "normalized_point_interaction",
      [](double x, double y, double Z) {
        require_finite(x, "x");
        require_finite(y, "y");
        require_positive(Z, "Z");
        const Eigen::Matrix<double, 2, 6> L = normalized_point_interaction(x, y, Z);
        require_finite_result(L, "x, y, Z", "the matrix overflows (x, y too large or Z too small)");
        return L;
      },
      py::arg("x"), py::arg("y"), py::arg("Z"), vs_doc(doc::normalized_point_interaction, R"doc(
Parameters
----------
x, y : float
    Normalized image coordinates (X / Z, Y / Z), finite.
Z : float
    Depth of the point in the camera frame, metres (> 0).
)doc"));
  m.def(
      "pixel_point_interaction",
      [](const Camera& camera, double u, double v, double Z) {
        require_finite(u, "u");
        require_finite(v, "v");
        require_positive(Z, "Z");
        const Eigen::Matrix<double, 2, 6> L = pixel_point_interaction(camera, u, v, Z);
        require_finite_result(L, "u, v, Z", "the matrix overflows (u, v too large or Z too small)");
        return L;
      },
      py::arg("camera"), py::arg("u"), py::arg("v"), py::arg("Z"),
      vs_doc(doc::pixel_point_interaction, R"doc(
Parameters
----------
camera : Camera
    Its K gives a_u, a_v, a_uv and the principal point.
u, v : float
    The pixel, finite.
Z : float
    Depth of the point in the camera frame, metres (> 0).
)doc"));
  m.def(
      "linear_point_interaction",
      [](const Eigen::Matrix3d& A, const Eigen::Vector3d& p) {
        require_finite(A, "A");
        require_finite(p, "p");
        const Eigen::Matrix<double, 3, 6> L = linear_point_interaction(A, p);
        require_finite_result(L, "A, p", "the matrix overflows (A or p too large)");
        return L;
      },
      py::arg("A"), py::arg("p"), named_errors, vs_doc(doc::linear_point_interaction, R"doc(
Parameters
----------
A : array_like, shape (3, 3)
    The linear map of the feature (K, the stereo A or the identity).
p : array_like, shape (3,)
    The point in the camera frame, metres.
)doc"));
  bind_features_a(m);
  bind_lines_ellipses_photometric(m);
}

// Polar points, partitioned IBVS, point moments.

namespace {

constexpr const char* kFeaturesAPixelsDepthsDoc = R"doc(

Parameters
----------
pixels : array_like, shape (n, 2)
    (u, v) pixels of the n points.
depths : array_like, shape (n,)
    Depth Z of each point in the camera frame, metres (> 0): an estimate in practice.

Raises
------
DegenerateFeature
    (a ValueError) The feature is undefined at this configuration (see the class).
ValueError
    Wrong shapes, a number of points different from the desired features (or fewer than 3
    for set_desired), NaN/inf, or a depth <= 0.
)doc";

constexpr const char* kFeaturesAPointsCurrentDoc = R"doc(

Parameters
----------
points_c : array_like, shape (n, 3)
    Points in the current camera frame, metres, Z > 0.

Raises
------
DegenerateFeature
    (a ValueError) The feature is undefined at this configuration.
ValueError
    Wrong shape or number of points, NaN/inf, or a point at or behind the camera.
)doc";

constexpr const char* kFeaturesAPointsDesiredDoc = R"doc(

Parameters
----------
points_d : array_like, shape (n, 3)
    Points in the desired camera frame, metres, Z > 0.

Raises
------
DegenerateFeature
    (a ValueError) The feature is undefined at this configuration.
ValueError
    Wrong shape or number of points, NaN/inf, or a point at or behind the camera.
)doc";

/// set_desired / set_desired_from_points / update / update_from_points from pixels and depths;
/// the descriptions of F's four methods from its header (doc::F::set_desired, ...).
struct UpdateDocs {
  const char* set_desired;
  const char* set_desired_from_points;
  const char* update;
  const char* update_from_points;
  const char* camera;
};

template <typename F, typename C>
void def_features_a_updates(C& c, const UpdateDocs& docs) {
  c.def("set_desired", recorded<F>(&F::set_desired, "set_desired", CallSlot::kDesired),
        py::arg("pixels"), py::arg("depths"), named_errors,
        vs_doc(docs.set_desired, kFeaturesAPixelsDepthsDoc))
      .def("set_desired_from_points",
           recorded<F>(&F::set_desired_from_points, "set_desired_from_points", CallSlot::kDesired),
           py::arg("points_d"), named_errors,
           vs_doc(docs.set_desired_from_points, kFeaturesAPointsDesiredDoc))
      .def("update", recorded<F>(&F::update, "update", CallSlot::kUpdate), py::arg("pixels"),
           py::arg("depths"), named_errors, vs_doc(docs.update, kFeaturesAPixelsDepthsDoc))
      .def("update_from_points",
           recorded<F>(&F::update_from_points, "update_from_points", CallSlot::kUpdate),
           py::arg("points_c"), named_errors,
           vs_doc(docs.update_from_points, kFeaturesAPointsCurrentDoc))
      .def_property_readonly("camera", &F::camera, docs.camera)
      .def_property_readonly("point_count", &F::point_count)
      .def("__repr__", &F::repr);
}

void def_polar_point_features(py::module_& m) {
  py::class_<PolarPointFeatures, FeatureBase> c(m, "PolarPointFeatures",
                                                vs_doc(doc::PolarPointFeatures::doc, R"doc(
Parameters
----------
camera : Camera
interaction : {'current', 'desired', 'mean'}, default 'current'
  L at the current features and depths, at the desired ones (constant L*), or (L + L*) / 2.

Notes
-----
A point at the principal point (rho < minimum_radius, normalized units) has no angle:
set_desired / update raise DegenerateFeature (a ValueError); in a Servo task or a simulate run
it is the status 'singular'.
)doc"));
  c.def(py::init([](const Camera& camera, const std::string& interaction) {
          return PolarPointFeatures(camera, interaction_choice_from_name(interaction));
        }),
        py::arg("camera"), py::arg("interaction") = "current");
  def_features_a_updates<PolarPointFeatures>(
      c, {doc::PolarPointFeatures::set_desired, doc::PolarPointFeatures::set_desired_from_points,
          doc::PolarPointFeatures::update, doc::PolarPointFeatures::update_from_points,
          doc::PolarPointFeatures::camera});
  c.def_property_readonly(
       "interaction",
       [](const PolarPointFeatures& f) { return interaction_choice_name(f.choice()); })
      .def_property_readonly_static(
          "minimum_radius", [](const py::object&) { return PolarPointFeatures::minimum_radius(); },
          doc::PolarPointFeatures::minimum_radius);
}

void def_partitioned_ibvs_features(py::module_& m) {
  py::class_<PartitionedIbvsFeatures, FeatureBase> c(
      m, "PartitionedIbvsFeatures", vs_doc(doc::PartitionedIbvsFeatures::doc, R"doc(
Parameters
----------
camera : Camera

Notes
-----
Collinear image points (no polygon area) raise DegenerateFeature (a ValueError); in a Servo
task or a simulate run it is the status 'singular'. The camera does not retreat on the
optical-axis rotation tasks (tests: at most 0.35 mm against 5 cm to unbounded for classic IBVS).
)doc"));
  c.def(py::init<const Camera&>(), py::arg("camera"));
  def_features_a_updates<PartitionedIbvsFeatures>(
      c,
      {doc::PartitionedIbvsFeatures::set_desired,
       doc::PartitionedIbvsFeatures::set_desired_from_points, doc::PartitionedIbvsFeatures::update,
       doc::PartitionedIbvsFeatures::update_from_points, doc::PartitionedIbvsFeatures::camera});
  c.def_property_readonly("control_matrix", &PartitionedIbvsFeatures::control_matrix,
                          doc::PartitionedIbvsFeatures::control_matrix)
      .def_property_readonly("control_error", &PartitionedIbvsFeatures::control_error,
                             doc::PartitionedIbvsFeatures::control_error)
      .def_property_readonly(
          "segment",
          [](const PartitionedIbvsFeatures& f) {
            return py::make_tuple(f.segment_first(), f.segment_second());
          },
          doc::PartitionedIbvsFeatures::segment_first)
      .def_property_readonly("area", &PartitionedIbvsFeatures::area,
                             doc::PartitionedIbvsFeatures::area)
      .def_property_readonly("desired_area", &PartitionedIbvsFeatures::desired_area)
      .def_property_readonly("hull_size", &PartitionedIbvsFeatures::hull_size,
                             doc::PartitionedIbvsFeatures::hull_size);
}

void def_point_moment_features(py::module_& m) {
  py::class_<PointMomentFeatures, FeatureBase> c(m, "PointMomentFeatures",
                                                 vs_doc(doc::PointMomentFeatures::doc, R"doc(
Parameters
----------
camera : Camera
orientation : {'auto', 'second', 'third', 'fourth'}, default 'auto'
  The complex moment c_20, c_30 or c_40 of alpha; 'auto': chosen from the desired points.
invariants : {'auto', 'asymmetric', 'symmetric'}, default 'auto'
  (P_x, P_y) of Tahri and Chaumette or (S_x, S_y) from c_30; 'auto': chosen from the desired
  points.

Notes
-----
Coincident points, or an orientation moment that vanishes (e.g. c_20 of a square seen
fronto-parallel with orientation='second'; no moment up to order 4 with 'auto') raise
DegenerateFeature (a ValueError; in a run the status 'singular'). Six features of 2n point
coordinates do not determine the pose globally: from large tilts a servo can converge to another
pose with the same moments (see the tests), and a symmetric target's symmetry is one of s.
)doc"));
  c.def(py::init([](const Camera& camera, const std::string& orientation,
                    const std::string& invariants) {
          return PointMomentFeatures(camera, enum_from_name<MomentOrientation>(orientation),
                                     enum_from_name<MomentInvariants>(invariants));
        }),
        py::arg("camera"), py::arg("orientation") = "auto", py::arg("invariants") = "auto",
        doc::PointMomentFeatures::ctor);
  def_features_a_updates<PointMomentFeatures>(
      c, {doc::PointMomentFeatures::set_desired, doc::PointMomentFeatures::set_desired_from_points,
          doc::PointMomentFeatures::update, doc::PointMomentFeatures::update_from_points,
          doc::PointMomentFeatures::camera});
  c.def("update_with_plane",
        recorded<PointMomentFeatures>(&PointMomentFeatures::update_with_plane, "update_with_plane",
                                      CallSlot::kUpdate),
        py::arg("pixels"), py::arg("plane"), named_errors,
        vs_doc(doc::PointMomentFeatures::update_with_plane, R"doc(
Parameters
----------
pixels : array_like, shape (n, 2)
plane : array_like, shape (3,)
  (A, B, C) with 1/Z = A x + B y + C for normalized (x, y), 1/m (plane_inverse_depth).

Raises
------
ValueError
  Wrong shapes, NaN/inf, or a plane that puts a point at or behind the camera.
)doc"))
      .def_property_readonly("second_order_moments", &PointMomentFeatures::second_order_moments,
                             doc::PointMomentFeatures::second_order_moments)
      .def_property_readonly(
          "centroid", [](const PointMomentFeatures& f) { return Eigen::VectorXd(f.centroid()); },
          doc::PointMomentFeatures::centroid)
      .def_property_readonly("desired_depth", &PointMomentFeatures::desired_depth,
                             doc::PointMomentFeatures::desired_depth)
      .def_property_readonly(
          "orientation",
          [](const PointMomentFeatures& f) { return std::string(enum_name(f.orientation())); },
          doc::PointMomentFeatures::orientation)
      .def_property_readonly(
          "invariants",
          [](const PointMomentFeatures& f) { return std::string(enum_name(f.invariants())); },
          doc::PointMomentFeatures::invariants)
      .def_property_readonly("full_turn", &PointMomentFeatures::full_turn,
                             doc::PointMomentFeatures::full_turn)
      .def_property_readonly("alpha_period", &PointMomentFeatures::alpha_period,
                             doc::PointMomentFeatures::alpha_period);
}

}  // namespace

void bind_features_a(py::module_& m) {
  py::register_exception<DegenerateFeature>(m, "DegenerateFeature", PyExc_ValueError);

  def_polar_point_features(m);
  m.def(
      "polar_point_interaction",
      [](double rho, double theta, double Z) {
        require_positive(rho, "rho");
        require_finite(theta, "theta");
        require_positive(Z, "Z");
        const Eigen::Matrix<double, 2, 6> L = polar_point_interaction(rho, theta, Z);
        // rho near 1e300 (1 + rho^2), or rho, Z so small that 1 / (rho Z) overflows.
        require_finite_result(L, "rho, Z", "the interaction matrix overflows");
        return L;
      },
      py::arg("rho"), py::arg("theta"), py::arg("Z"), vs_doc(doc::polar_point_interaction, R"doc(
Parameters
----------
rho : float
    Radius of the normalized point, > 0.
theta : float
    Angle, rad.
Z : float
    Depth, metres, > 0.
)doc"));

  def_partitioned_ibvs_features(m);
  def_point_moment_features(m);
  m.def("plane_inverse_depth", &plane_inverse_depth, py::arg("p_c"), py::arg("n_c"), named_errors,
        vs_doc(doc::plane_inverse_depth, R"doc(
Parameters
----------
p_c, n_c : array_like, shape (3,)
    A point of the plane and its normal, camera frame (metres).

Raises
------
ValueError
    A zero normal or a plane through the camera centre.
)doc"));
}

}  // namespace visualservo::bindings
