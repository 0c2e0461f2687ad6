// Python bindings of cpp/include/visualservo/camera/*.hpp.

#include <pybind11/stl.h>

#include "bind_areas.hpp"
#include "casters.hpp"
#include "fast_function.hpp"
#include "integer_caster.hpp"
#include "visualservo/camera/camera.hpp"
#include "visualservo/camera/pixel_noise.hpp"
#include "visualservo/camera/stereo_rig.hpp"
#include "visualservo/core/checks.hpp"
#include "vs_doc.hpp"

namespace visualservo::bindings {
namespace {

/// OpenCV's distortion coefficients from (n,), (1, n) or (n, 1) array_like, or None.
Eigen::VectorXd distortion_from_python(const py::object& obj, const std::string& name) {
  if (obj.is_none()) return Eigen::VectorXd();
  const auto a = real_array(obj, name);
  const bool vector = a.ndim() == 1 || (a.ndim() == 2 && (a.shape(0) == 1 || a.shape(1) == 1));
  if (!vector) {
    throw py::value_error(name + ": expected shape (n,), (1, n) or (n, 1) (n = 4, 5, 8, 12 or " +
                          "14 coefficients), got " + shape_text(a));
  }
  return Eigen::Map<const Eigen::VectorXd>(a.data(), static_cast<Eigen::Index>(a.size()));
}

// Camera.project written straight into the numpy array it returns.
py::array_t<double> project_to_python(const Camera& camera,
                                      const Eigen::Ref<const Points3>& points_c) {
  auto [array, view] = new_points_array<Points2>(points_c.rows());
  camera.project(points_c, view);
  return std::move(array);
}

/// (width, height) from a sequence of two integers.
std::pair<int, int> image_size_from_python(const py::object& obj, const std::string& name) {
  if (!py::isinstance<py::sequence>(obj) || py::isinstance<py::str>(obj) || py::len(obj) != 2) {
    throw py::value_error(name + ": expected (width, height)");
  }
  const py::sequence seq = obj;
  // Any Python integer is read (2**31 too), so that a side out of range is refused with its
  // bound rather than as "not an integer".
  const auto side = [&](py::handle v, const char* which) {
    if (PyBool_Check(v.ptr()) || !PyIndex_Check(v.ptr())) {
      throw py::type_error(name + ": " + which + " must be an integer, got " +
                           Py_TYPE(v.ptr())->tp_name);
    }
    const auto i = py::reinterpret_steal<py::int_>(PyNumber_Index(v.ptr()));
    if (!i) throw py::error_already_set();
    if (i < py::int_(1) || i > py::int_(Camera::kMaxImageSide)) {
      throw py::value_error(name + ": " + which + " must be in [1, " +
                            std::to_string(Camera::kMaxImageSide) + "], got " +
                            std::string(py::str(i)));
    }
    return i.cast<int>();
  };
  return {side(seq[0], "width"), side(seq[1], "height")};
}

/// An image side: an integer in [1, Camera::kMaxImageSide].
using ImageSide = Integer<int, 1, Camera::kMaxImageSide>;
/// A generator's seed: any integer in [0, 2**64).
using Seed = Integer<std::uint64_t>;

void def_camera(py::module_& m) {
  py::class_<Camera>(m, "Camera", vs_doc(doc::Camera::doc, R"doc(
Parameters
----------
fx, fy : float
    Focal lengths a_u, a_v in pixels (> 0).
cx, cy : float
    Principal point u0, v0 in pixels.
skew : float, default 0
    a_uv of the paper's A (eq. 3), pixels.
width, height : int, keyword-only
    Image size in pixels.
distortion : array_like, optional, keyword-only
    OpenCV's coefficients (k1, k2, p1, p2[, k3[, k4, k5, k6[, s1, s2, s3, s4[, tau_x, tau_y]]]])
    (4, 5, 8, 12 or 14; tau_x = tau_y = 0); default none. For ``model="fisheye"`` the 4
    coefficients (k1, k2, k3, k4) of ``cv2.fisheye`` (default zeros: the equidistant model).
    Each of magnitude at most 1e6 (ValueError naming the coefficient beyond).
model : {'pinhole', 'fisheye'}, default 'pinhole', keyword-only
    The lens model: OpenCV's standard one, or its fisheye (Kannala-Brandt) model, whose
    ``cv2.fisheye`` alpha is skew / fx.
)doc"))
      .def(py::init([](double fx, double fy, double cx, double cy, double skew, ImageSide width,
                       ImageSide height, const py::object& distortion, LensModel model) {
             Eigen::VectorXd d = distortion_from_python(distortion, "distortion");
             if (model == LensModel::kFisheye && distortion.is_none()) d = Eigen::VectorXd::Zero(4);
             return Camera(fx, fy, cx, cy, skew, width, height, d, model);
           }),
           py::arg("fx"), py::arg("fy"), py::arg("cx"), py::arg("cy"), py::arg("skew") = 0.0,
           py::kw_only(), py::arg("width"), py::arg("height"), py::arg("distortion") = py::none(),
           py::arg("model") = LensModel::kPinhole, named_errors, doc::Camera::ctor)
      .def_static(
          "from_opencv",
          [](const Eigen::Matrix3d& K, const py::object& dist, const py::object& image_size,
             LensModel model) {
            const auto [width, height] = image_size_from_python(image_size, "image_size");
            Eigen::VectorXd d = distortion_from_python(dist, "dist");
            if (model == LensModel::kFisheye && dist.is_none()) d = Eigen::VectorXd::Zero(4);
            return renaming(
                {{"width", "image_size"}, {"height", "image_size"}, {"distortion", "dist"}},
                [&] { return Camera::from_opencv(K, d, width, height, model); });
          },
          py::arg("K"), py::arg("dist"), py::arg("image_size"),
          py::arg("model") = LensModel::kPinhole, named_errors,
          vs_doc(doc::Camera::from_opencv, R"doc(
Parameters
----------
K : array_like, shape (3, 3)
    Camera matrix [[fx, skew, cx], [0, fy, cy], [0, 0, 1]], pixels.
dist : array_like, shape (n,), (1, n) or (n, 1), or None
    Distortion coefficients in OpenCV's order, n = 4, 5, 8, 12 or 14 (tau_x, tau_y = 0); for
    ``model="fisheye"`` the 4 of ``cv2.fisheye`` (k1, k2, k3, k4).
image_size : (int, int)
    (width, height) in pixels, OpenCV's order.
model : {'pinhole', 'fisheye'}, default 'pinhole'
    The lens model (``cv2`` or ``cv2.fisheye``).

Returns
-------
Camera
)doc"))
      .def(
          "to_opencv",
          [](const Camera& c) {
            return py::make_tuple(c.K(), c.distortion(), py::make_tuple(c.width(), c.height()));
          },
          R"doc(OpenCV's (K (3, 3), dist (5,), (8,) or (12,), (width, height)) of this camera.

The inverse of from_opencv: cv2.projectPoints(points, rvec, tvec, K, dist) gives project's pixels.
For a fisheye camera dist is (4,) and cv2.fisheye.projectPoints(points, rvec, tvec, K, dist,
alpha=K[0, 1] / K[0, 0]) gives them (cv2.fisheye reads the skew from alpha, not from K).
)doc")
      .def_property_readonly("model", &Camera::model, doc::Camera::model)
      .def_property_readonly("max_angle", &Camera::max_angle, doc::Camera::max_angle)
      .def(
          "distortion_jacobian",
          [](const Camera& c, const Eigen::Ref<const Points2>& normalized) {
            const py::array a = py::cast(c.distortion_jacobian(normalized));
            return a.attr("reshape")(normalized.rows(), 2, 2);
          },
          py::arg("normalized"), named_errors, vs_doc(doc::Camera::distortion_jacobian, R"doc(
Parameters
----------
normalized : array_like, shape (n, 2)
    Undistorted normalized coordinates (x, y).

Returns
-------
numpy.ndarray, shape (n, 2, 2)
    d(xd, yd)/d(x, y) per point (the identity without distortion).
)doc"))
      .def(
          "normalize_jacobian",
          [](const Camera& c, const Eigen::Ref<const Points2>& pixels) {
            const py::array a = py::cast(c.normalize_jacobian(pixels));
            return a.attr("reshape")(pixels.rows(), 2, 2);
          },
          py::arg("pixels"), named_errors, vs_doc(doc::Camera::normalize_jacobian, R"doc(
Parameters
----------
pixels : array_like, shape (n, 2)
    Pixels as the image shows them.

Returns
-------
numpy.ndarray, shape (n, 2, 2)
    d(x, y)/d(u, v) per pixel, 1/pixels.
)doc"))
      .def(
          "project_jacobian",
          [](const Camera& c, const Eigen::Ref<const Points3>& points_c) {
            const py::array a = py::cast(c.project_jacobian(points_c));
            return a.attr("reshape")(points_c.rows(), 2, 3);
          },
          py::arg("points_c"), named_errors, vs_doc(doc::Camera::project_jacobian, R"doc(
Parameters
----------
points_c : array_like, shape (n, 3)
    Metres, camera frame, Z > 0.

Returns
-------
numpy.ndarray, shape (n, 2, 3)
    d(u, v)/d(X, Y, Z) per point, pixels per metre.
)doc"))
      .def_property_readonly("distortion", &Camera::distortion, doc::Camera::distortion)
      .def_property_readonly("has_distortion", &Camera::has_distortion, doc::Camera::has_distortion)
      .def("pinhole", &Camera::pinhole, doc::Camera::pinhole)
      .def("undistort", &Camera::undistort, py::arg("pixels"), named_errors,
           vs_doc(doc::Camera::undistort, R"doc(
Parameters
----------
pixels : array_like, shape (n, 2)
    Pixels as the image shows them.

Returns
-------
numpy.ndarray, shape (n, 2)
    The pixels of a distortion-free camera with the same K: what the features take.

Raises
------
ValueError
    Wrong shape, NaN/inf, or a pixel where the model cannot be inverted.
)doc"))
      .def("distort", &Camera::distort, py::arg("undistorted"), named_errors,
           vs_doc(doc::Camera::distort, R"doc(
Parameters
----------
undistorted : array_like, shape (n, 2)
    Pixels of the distortion-free camera with the same K (what `undistort` returns).
)doc"))
      .def_static(
          "from_matrix",
          [](const Eigen::Matrix3d& K, ImageSide width, ImageSide height) {
            return Camera::from_matrix(K, width, height);
          },
          py::arg("K"), py::arg("width"), py::arg("height"), named_errors,
          vs_doc(doc::Camera::from_matrix, R"doc(
Parameters
----------
K : array_like, shape (3, 3)
    Upper-triangular camera matrix, pixels, K[2, 2] = 1, focal lengths > 0.
width, height : int
    Image size, pixels (> 0, at most 32768).
)doc"))
      .def_property_readonly("fx", &Camera::fx)
      .def_property_readonly("fy", &Camera::fy)
      .def_property_readonly("cx", &Camera::cx)
      .def_property_readonly("cy", &Camera::cy)
      .def_property_readonly("skew", &Camera::skew)
      .def_property_readonly("width", &Camera::width)
      .def_property_readonly("height", &Camera::height)
      .def_property_readonly("K", &Camera::K, doc::Camera::K)
      .def_property_readonly("K_inverse", &Camera::K_inverse, doc::Camera::K_inverse)
      .def("project",
           py::overload_cast<const Eigen::Ref<const Points3>&>(&Camera::project, py::const_),
           py::arg("points_c"), named_errors, vs_doc(doc::Camera::project, R"doc(
Parameters
----------
points_c : array_like, shape (n, 3)
    Metres, camera frame, Z > 0.

Returns
-------
numpy.ndarray, shape (n, 2)
    (u, v) pixels.

Raises
------
ValueError
    Wrong shape, NaN/inf, or a point at or behind the camera (Z <= 0).
)doc"))
      .def("normalize", &Camera::normalize, py::arg("pixels"), named_errors,
           vs_doc(doc::Camera::normalize, R"doc(
Parameters
----------
pixels : array_like, shape (n, 2)
    Pixels (u, v) as the image shows them.
)doc"))
      .def("denormalize", &Camera::denormalize, py::arg("normalized"), named_errors,
           vs_doc(doc::Camera::denormalize, R"doc(
Parameters
----------
normalized : array_like, shape (n, 2)
    Undistorted normalized coordinates (x, y) = (X / Z, Y / Z), camera frame.
)doc"))
      .def("in_view", &Camera::in_view, py::arg("pixels"), py::arg("margin") = 0.0, named_errors,
           vs_doc(doc::Camera::in_view, R"doc(
Parameters
----------
pixels : array_like, shape (n, 2)
    Pixels (u, v).
margin : float, default 0.0
    Pixels a point must keep from the border (negative: allowed outside).
)doc"))
      .def("all_in_view", &Camera::all_in_view, py::arg("pixels"), py::arg("margin") = 0.0,
           named_errors, vs_doc(doc::Camera::all_in_view, R"doc(
Parameters
----------
pixels : array_like, shape (n, 2)
    Pixels (u, v).
margin : float, default 0.0
    Pixels every point must keep from the border (as `in_view`).
)doc"))
      .def("border_distance", &Camera::border_distance, py::arg("pixels"), named_errors,
           vs_doc(doc::Camera::border_distance, R"doc(
Parameters
----------
pixels : array_like, shape (n, 2)
    Pixels (u, v), at least one.
)doc"))
      .def("sees", &Camera::sees, py::arg("points_c"), py::arg("margin") = 0.0, named_errors,
           vs_doc(doc::Camera::sees, R"doc(
Parameters
----------
points_c : array_like, shape (n, 3)
    Points in the camera frame, metres.
margin : float, default 0.0
    Pixels the projection must keep from the border (as `in_view`).
)doc"))
      .def_property_readonly("horizontal_fov", &Camera::horizontal_fov, doc::Camera::horizontal_fov)
      .def_property_readonly("vertical_fov", &Camera::vertical_fov, doc::Camera::vertical_fov)
      .def("__repr__", &Camera::repr);
}

void def_pixel_noise(py::module_& m) {
  py::class_<PixelNoise>(m, "PixelNoise", vs_doc(doc::PixelNoise::doc, R"doc(
Parameters
----------
kind : {'none', 'uniform', 'gaussian'}
amplitude_u, amplitude_v : float
    Pixels (>= 0): half-width of the uniform noise, or standard deviation of the Gaussian.
seed : int
    Seed of the object's own generator: the same seed gives the same noise, bit for bit.
)doc"))
      .def(py::init([](NoiseKind kind, double amplitude_u, double amplitude_v, Seed seed) {
             return PixelNoise(kind, amplitude_u, amplitude_v, seed);
           }),
           py::arg("kind"), py::arg("amplitude_u"), py::arg("amplitude_v"), py::arg("seed") = 0,
           named_errors, doc::PixelNoise::ctor)
      .def_static(
          "uniform", [](double u, double v, Seed seed) { return PixelNoise::uniform(u, v, seed); },
          py::arg("half_width_u"), py::arg("half_width_v"), py::arg("seed") = 0, named_errors,
          vs_doc(doc::PixelNoise::uniform, R"doc(
Parameters
----------
half_width_u, half_width_v : float
    Half-widths of the noise on u and on v, pixels, in [0, 1e6].
seed : int, default 0
    Seed of the object's own generator.
)doc"))
      .def_static(
          "gaussian",
          [](double u, double v, Seed seed) { return PixelNoise::gaussian(u, v, seed); },
          py::arg("sigma_u"), py::arg("sigma_v"), py::arg("seed") = 0, named_errors,
          vs_doc(doc::PixelNoise::gaussian, R"doc(
Parameters
----------
sigma_u, sigma_v : float
    Standard deviations of the noise on u and on v, pixels, in [0, 1e6].
seed : int, default 0
    Seed of the object's own generator.
)doc"))
      .def_static("none", &PixelNoise::none, doc::PixelNoise::none)
      .def("apply", &PixelNoise::apply, py::arg("pixels"), named_errors,
           vs_doc(doc::PixelNoise::apply, R"doc(
Parameters
----------
pixels : array_like, shape (n, 2)
    Pixels (u, v); left unchanged (a copy is returned).
)doc"))
      .def(
          "reseed", [](PixelNoise& noise, Seed seed) { noise.reseed(seed); }, py::arg("seed"),
          named_errors, vs_doc(doc::PixelNoise::reseed, R"doc(
Parameters
----------
seed : int
    The generator's new seed (same seed, same noise from here on).
)doc"))
      .def_property_readonly("kind", &PixelNoise::kind)
      .def_property_readonly("amplitude_u", &PixelNoise::amplitude_u)
      .def_property_readonly("amplitude_v", &PixelNoise::amplitude_v)
      .def_property_readonly("seed", &PixelNoise::seed)
      .def("__repr__", &PixelNoise::repr);
}

void def_stereo_rig(py::module_& m) {
  py::class_<StereoRig>(m, "StereoRig", vs_doc(doc::StereoRig::doc, R"doc(
Parameters
----------
camera : Camera
    Intrinsics and image size shared by both cameras.
baseline : float
    b, metres (> 0).
)doc"))
      .def(py::init<const Camera&, double>(), py::arg("camera"), py::arg("baseline"),
           doc::StereoRig::ctor)
      .def_property_readonly("camera", &StereoRig::camera)
      .def_property_readonly("baseline", &StereoRig::baseline)
      .def_property_readonly("cTl", &StereoRig::cTl, doc::StereoRig::cTl)
      .def_property_readonly("cTr", &StereoRig::cTr, doc::StereoRig::cTr)
      .def("project", &StereoRig::project, py::arg("points_c"), named_errors,
           vs_doc(doc::StereoRig::project, R"doc(
Parameters
----------
points_c : array_like, shape (n, 3)

Returns
-------
(left, right) : tuple of numpy.ndarray, each shape (n, 2)
)doc"))
      .def("triangulate", &StereoRig::triangulate, py::arg("left"), py::arg("right"), named_errors,
           vs_doc(doc::StereoRig::triangulate, R"doc(
Parameters
----------
left, right : array_like, shape (n, 2)
    Pixels (u, v) of the same n points in the left and right images.
)doc"))
      .def_property_readonly("disparity_matrix", &StereoRig::disparity_matrix,
                             doc::StereoRig::disparity_matrix)
      .def("disparity_features", &StereoRig::disparity_features, py::arg("left"), py::arg("right"),
           named_errors, vs_doc(doc::StereoRig::disparity_features, R"doc(
Parameters
----------
left, right : array_like, shape (n, 2)
    Pixels (u, v) of the same n points in the left and right images.
)doc"))
      .def("__repr__", &StereoRig::repr);
}

}  // namespace

void bind_camera(py::module_& m) {
  def_camera(m);
  def_pixel_noise(m);

  m.def("quantize", &quantize, py::arg("pixels"), py::arg("step") = 1.0, named_errors,
        vs_doc(doc::quantize, R"doc(
Parameters
----------
pixels : array_like, shape (n, 2)
    Pixels (u, v), finite.
step : float, default 1.0
    Quantisation step, pixels (finite, > 0).
)doc"));

  // The per-iteration call of a Python loop, without pybind11's dispatcher.
  fast_method(m.attr("Camera"), "project", &project_to_python);

  def_stereo_rig(m);
}

}  // namespace visualservo::bindings
