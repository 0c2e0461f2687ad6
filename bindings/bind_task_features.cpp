// Python bindings of the members of a task stack (servo/task_feature.hpp, feature_stack.hpp):
// the built-in recipes, the families accepted as members, and a user's Python feature.

#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <functional>
#include <sstream>

#include "bind_areas.hpp"
#include "casters.hpp"
#include "integer_caster.hpp"
#include "pickling.hpp"
#include "task_features.hpp"
#include "visualservo/core/checks.hpp"
#include "visualservo/features/centroid_depth_feature.hpp"
#include "visualservo/features/generic_feature.hpp"
#include "visualservo/features/image_point_features.hpp"
#include "visualservo/features/point_moment_features.hpp"
#include "visualservo/features/points_3d_features.hpp"
#include "visualservo/features/points_with_depth_features.hpp"
#include "visualservo/features/polar_point_features.hpp"
#include "visualservo/servo/scheme_stack.hpp"
#include "vs_doc.hpp"

namespace visualservo::bindings {
namespace {

/// A built-in member as Python holds it: a recipe that builds the C++ member with the servo's
/// camera (each Servo gets its own member: the same recipe serves many servos), and the
/// factory call that made it (its pickled state). A Python subclass has no `make`: the
/// subclass's update(measurement) -> (s, L) is the member.
struct TaskFeatureRecipe {
  std::string name;
  std::function<std::unique_ptr<TaskFeature>(const Camera&, bool)> make;
  std::string factory;
  py::tuple args;
};

/// The factories whose recipes pickle (their module function of that name).
bool is_recipe_factory(const std::string& name) {
  return name == "image_point_task_feature" || name == "points_with_depth_task_feature" ||
         name == "points_3d_task_feature" || name == "centroid_depth_task_feature" ||
         name == "target_line_task_feature" || name == "scaled_image_point_task_feature" ||
         name == "point_depth_task_feature" || name == "camera_translation_task_feature" ||
         name == "camera_thetau_task_feature" || name == "object_translation_task_feature" ||
         name == "object_thetau_task_feature" || name == "reference_point_task_feature" ||
         name == "reference_log_depth_task_feature";
}

bool is_python_subclass(const py::handle& item) {
  return !py::type::handle_of(item).is(py::type::of<TaskFeatureRecipe>());
}

bool same_camera(const Camera& a, const Camera& b) {
  return a.fx() == b.fx() && a.fy() == b.fy() && a.cx() == b.cx() && a.cy() == b.cy() &&
         a.skew() == b.skew() && a.width() == b.width() && a.height() == b.height();
}

py::dict measurement_dict(const Measurement& m) {
  py::dict d;
  if (m.pixels.rows() > 0) d["pixels"] = py::cast(Eigen::MatrixXd(m.pixels));
  if (m.depths.size() > 0) d["depths"] = py::cast(Eigen::VectorXd(m.depths));
  if (m.right.rows() > 0) d["right"] = py::cast(Eigen::MatrixXd(m.right));
  if (m.points.rows() > 0) d["points"] = py::cast(Eigen::MatrixXd(m.points));
  d["cTo"] = py::cast(Eigen::Matrix4d(m.cTo.matrix()));
  if (m.image.size() > 0) d["image"] = py::cast(Eigen::MatrixXd(m.image.cast<double>()));
  return d;
}

/// A user's feature written in Python: update(measurement) -> (s, L), measurement a dict of
/// the sample's fields (pixels, depths, right, points, cTo, image; the ones given).
class PythonTaskFeature final : public TaskFeature {
 public:
  PythonTaskFeature(py::object obj, std::string name)
      : obj_(std::move(obj)), name_(std::move(name)), f_(name_) {}
  std::string name() const override { return name_; }
  void set_desired(const Measurement& d) override {
    py::gil_scoped_acquire gil;
    py::object desired = py::getattr(obj_, "desired", py::none());
    if (!desired.is_none() && PyCallable_Check(desired.ptr()))
      desired = desired(measurement_dict(d));
    if (desired.is_none()) {
      auto [s, L] = call(d);
      f_.set_desired(s);
      return;
    }
    f_.set_desired(vector_of(desired, "desired"));
  }
  void update(const Measurement& m) override {
    py::gil_scoped_acquire gil;
    auto [s, L] = call(m);
    f_.update(s, L);
  }
  const FeatureBase* features() const override { return f_.has_desired() ? &f_ : nullptr; }

 private:
  Eigen::VectorXd vector_of(const py::handle& obj, const char* what) const {
    const std::string where = "feature '" + name_ + "': " + what;
    py::array a;
    try {
      a = py::array_t<double, py::array::forcecast>::ensure(obj);
    } catch (const py::error_already_set&) {
    }
    if (!a || a.ndim() != 1) {
      throw py::type_error(where + ": must be a 1-D array of float");
    }
    return a.cast<Eigen::VectorXd>();
  }
  std::pair<Eigen::VectorXd, Eigen::MatrixXd> call(const Measurement& m) {
    py::object out = obj_.attr("update")(measurement_dict(m));
    if (!py::isinstance<py::tuple>(out) || py::len(out) != 2) {
      throw py::type_error("feature '" + name_ + "': update must return a tuple (s, L)");
    }
    Eigen::VectorXd s = vector_of(out[py::int_(0)], "s");
    py::array L = py::array_t<double, py::array::forcecast>::ensure(out[py::int_(1)]);
    if (!L || L.ndim() != 2) {
      fail_argument("feature '" + name_ + "': L",
                    "must be a 2-D array (m, 6), got " +
                        (L ? std::to_string(L.ndim()) + " dimensions" : std::string("no array")));
    }
    return {s, L.cast<Eigen::MatrixXd>()};
  }
  py::object obj_;
  std::string name_;
  GenericFeature f_;
};

template <class Features>
std::unique_ptr<TaskFeature> family_member(const py::handle& item, const Camera& camera,
                                           const char* name, const std::string& where) {
  const Features& f = item.cast<const Features&>();
  if (!same_camera(f.camera(), camera)) {
    fail_argument(where + " (" + name + ")",
                  "its camera differs from the servo's camera; a task's features must see "
                  "through the camera it controls");
  }
  return std::make_unique<PixelDepthMember<Features>>(name, f);
}

}  // namespace

namespace {

// The members of the decomposed named schemes (servo/scheme_stack.hpp) that see through one
// camera or read the pose: the recipes a user stacks by hand to rebuild a named scheme.
template <typename Make>
TaskFeatureRecipe member_recipe(const char* name, const char* factory, Make make,
                                py::tuple args = py::tuple()) {
  return TaskFeatureRecipe{name, [make](const Camera& camera, bool) { return make(camera); },
                           factory, std::move(args)};
}

const char* const kMemberReturns = R"doc(
Returns
-------
TaskFeature
)doc";

void bind_scheme_members(py::module_& m) {
  m.def(
      "scaled_image_point_task_feature",
      []() {
        return member_recipe("scaled_image_points", "scaled_image_point_task_feature",
                             [](const Camera& c) { return scaled_image_point_task_feature(c); });
      },
      vs_doc(doc::scaled_image_point_task_feature, kMemberReturns));
  m.def(
      "point_depth_task_feature",
      []() {
        return member_recipe("point_depths", "point_depth_task_feature",
                             [](const Camera& c) { return point_depth_task_feature(c); });
      },
      vs_doc(doc::point_depth_task_feature, kMemberReturns));
  m.def(
      "camera_translation_task_feature",
      []() {
        return member_recipe("camera_translation", "camera_translation_task_feature",
                             [](const Camera&) { return camera_translation_task_feature(); });
      },
      vs_doc(doc::camera_translation_task_feature, kMemberReturns));
  m.def(
      "camera_thetau_task_feature",
      [](bool two_and_half_d) {
        return member_recipe(
            "camera_thetau", "camera_thetau_task_feature",
            [two_and_half_d](const Camera&) { return camera_thetau_task_feature(two_and_half_d); },
            py::make_tuple(two_and_half_d));
      },
      py::arg("two_and_half_d") = false, named_errors,
      vs_doc(doc::camera_thetau_task_feature, R"doc(
Parameters
----------
two_and_half_d : bool, default False
    Form dRc as the 2 1/2 D family does (dRo cRo^t) rather than as classic PBVS (the rotation of
    dTo cTo^-1); the two differ in the last bit.

Returns
-------
TaskFeature
)doc"));
  m.def(
      "object_translation_task_feature",
      []() {
        return member_recipe("object_translation", "object_translation_task_feature",
                             [](const Camera&) { return object_translation_task_feature(); });
      },
      vs_doc(doc::object_translation_task_feature, kMemberReturns));
  m.def(
      "object_thetau_task_feature",
      []() {
        return member_recipe("object_thetau", "object_thetau_task_feature",
                             [](const Camera&) { return object_thetau_task_feature(); });
      },
      vs_doc(doc::object_thetau_task_feature, kMemberReturns));
  const char* const reference_doc = R"doc(
Parameters
----------
reference_o : array_like (3,)
    The reference point in the object frame (metres; the named scheme takes the centroid of
    the target model).

Returns
-------
TaskFeature
)doc";
  m.def(
      "reference_point_task_feature",
      [](const Eigen::Vector3d& reference_o) {
        require_finite(reference_o, "reference_o");
        return member_recipe(
            "reference_point", "reference_point_task_feature",
            [reference_o](const Camera&) { return reference_point_task_feature(reference_o); },
            py::make_tuple(reference_o));
      },
      py::arg("reference_o"), named_errors,
      vs_doc(doc::reference_point_task_feature, reference_doc));
  m.def(
      "reference_log_depth_task_feature",
      [](const Eigen::Vector3d& reference_o) {
        require_finite(reference_o, "reference_o");
        return member_recipe(
            "reference_log_depth", "reference_log_depth_task_feature",
            [reference_o](const Camera&) { return reference_log_depth_task_feature(reference_o); },
            py::make_tuple(reference_o));
      },
      py::arg("reference_o"), named_errors,
      vs_doc(doc::reference_log_depth_task_feature, reference_doc));
}

}  // namespace

std::vector<Eigen::Index> selection_from(const py::handle& select, const std::string& where) {
  std::vector<Eigen::Index> out;
  if (select.is_none()) return out;
  if (py::isinstance<py::str>(select) || !py::isinstance<py::sequence>(select)) {
    throw py::type_error(where + ": select must be a sequence of indices or booleans");
  }
  const py::sequence seq = py::reinterpret_borrow<py::sequence>(select);
  bool mask = py::len(seq) > 0;
  for (const auto item : seq) mask = mask && py::isinstance<py::bool_>(item);
  Eigen::Index k = 0;
  for (const auto item : seq) {
    if (mask) {
      if (item.cast<bool>()) out.push_back(k);
    } else {
      if (!py::isinstance<py::int_>(item)) {
        throw py::type_error(where + ": select must hold int indices or booleans");
      }
      out.push_back(item.cast<Eigen::Index>());
    }
    ++k;
  }
  if (out.empty()) fail_argument(where, "select leaves no component of the feature");
  return out;
}

std::unique_ptr<TaskFeature> task_feature_from(const py::handle& item, const Camera& camera,
                                               bool uses_rig, const std::string& where) {
  if (py::isinstance<TaskFeatureRecipe>(item)) {
    const auto& recipe = item.cast<const TaskFeatureRecipe&>();
    if (recipe.make) return recipe.make(camera, uses_rig);
    if (!is_python_subclass(item) || !py::hasattr(item, "update") ||
        !PyCallable_Check(item.attr("update").ptr())) {
      throw py::type_error(where +
                           ": a TaskFeature made directly has no update: subclass it "
                           "and define update(measurement) -> (s, L)");
    }
    std::string text = recipe.name.empty()
                           ? std::string(py::str(py::type::handle_of(item).attr("__name__")))
                           : recipe.name;
    return std::make_unique<PythonTaskFeature>(py::reinterpret_borrow<py::object>(item), text);
  }
  if (py::isinstance<ImagePointFeatures>(item)) {
    return family_member<ImagePointFeatures>(item, camera, "image_points", where);
  }
  if (py::isinstance<PointsWithDepthFeatures>(item)) {
    return family_member<PointsWithDepthFeatures>(item, camera, "points_with_depth", where);
  }
  if (py::isinstance<Points3DFeatures>(item)) {
    return family_member<Points3DFeatures>(item, camera, "points_3d", where);
  }
  if (py::isinstance<PolarPointFeatures>(item)) {
    return family_member<PolarPointFeatures>(item, camera, "polar_points", where);
  }
  if (py::isinstance<PointMomentFeatures>(item)) {
    return family_member<PointMomentFeatures>(item, camera, "point_moments", where);
  }
  if (py::isinstance<CentroidDepthFeature>(item)) {
    return centroid_depth_task_feature(camera, uses_rig);
  }
  if (py::hasattr(item, "update") && PyCallable_Check(item.attr("update").ptr())) {
    py::object name = py::getattr(item, "name", py::none());
    std::string text = name.is_none() || !py::isinstance<py::str>(name)
                           ? std::string(py::str(py::type::handle_of(item).attr("__name__")))
                           : name.cast<std::string>();
    return std::make_unique<PythonTaskFeature>(py::reinterpret_borrow<py::object>(item), text);
  }
  throw py::type_error(where +
                       ": must be a TaskFeature, a feature family (ImagePointFeatures, "
                       "...) or an object with update(measurement) -> (s, L), got " +
                       std::string(py::str(py::type::handle_of(item).attr("__name__"))));
}

FeatureStack feature_stack_from(const py::handle& features, const Camera& camera, bool uses_rig) {
  if (!py::isinstance<py::list>(features) && !py::isinstance<py::tuple>(features)) {
    throw py::type_error("features: must be a list of features");
  }
  FeatureStack stack;
  if (py::len(features) == 0) fail_argument("features", "a task needs at least one feature");
  std::size_t k = 0;
  for (const auto item : features) {
    const std::string where = "features[" + std::to_string(k++) + "]";
    stack.add(task_feature_from(item, camera, uses_rig, where));
  }
  return stack;
}

void bind_task_features(py::module_& m) {
  py::class_<CentroidDepthFeature>(m, "CentroidDepthFeature",
                                   vs_doc(doc::CentroidDepthFeature::doc, R"doc(
As a member of a `Servo` task (``Servo([..., CentroidDepthFeature()])``) it is measured from the
pixels and depths of the servo's camera (or the rig's 3D points).
)doc"))
      .def(py::init<>())
      .def("set_desired_from_points", &CentroidDepthFeature::set_desired_from_points,
           py::arg("points_d"), named_errors,
           vs_doc(doc::CentroidDepthFeature::set_desired_from_points, R"doc(
Parameters
----------
points_d : array_like (n, 3)
    Points in the desired camera frame, metres.
)doc"))
      .def("update_from_points", &CentroidDepthFeature::update_from_points, py::arg("points_c"),
           named_errors, vs_doc(doc::CentroidDepthFeature::update_from_points, R"doc(
Parameters
----------
points_c : array_like (n, 3)
    Points in the current camera frame, metres.
)doc"))
      .def_property_readonly("value", &CentroidDepthFeature::value)
      .def_property_readonly("desired", &CentroidDepthFeature::desired)
      .def_property_readonly("error", &CentroidDepthFeature::error)
      .def_property_readonly("interaction_matrix", &CentroidDepthFeature::interaction_matrix)
      .def("__repr__", [](const CentroidDepthFeature& f) {
        return "CentroidDepthFeature(has_desired=" +
               std::string(f.has_desired() ? "True" : "False") + ")";
      });

  py::class_<TaskFeatureRecipe>(m, "TaskFeature", vs_doc(doc::TaskFeature::doc, R"doc(
In Python, a built-in member is made by `image_point_task_feature`,
`target_line_task_feature`, `centroid_depth_task_feature`, `points_with_depth_task_feature` or
`points_3d_task_feature`; each `Servo` built from it gets its own member, made with the servo's
camera.

Attributes
----------
name : str
)doc" + vs_entry(doc::TaskFeature::name)))
      .def(py::init([](const py::object& name) {
             if (!name.is_none() && !py::isinstance<py::str>(name)) {
               throw py::type_error("name: must be a str or None");
             }
             return TaskFeatureRecipe{
                 name.is_none() ? std::string() : name.cast<std::string>(), {}, "", py::tuple()};
           }),
           py::arg("name") = py::none(), R"doc(
The base of a user's feature written in Python: subclass it and define
``update(measurement) -> (s, L)`` (measurement: a dict of the sample's fields 'pixels',
'depths', 'right', 'points', 'cTo', 'image'; s (m,), L (m, 6) in the controlled frame) and
optionally ``desired`` (an array (m,), or a method of the desired measurement). In a `Servo`
stack it takes part as a built-in member does; its s and L are checked at every update (a wrong
shape, NaN or inf: ValueError naming the feature).

Parameters
----------
name : str, optional
    The feature's name in error messages; default the subclass's name.
)doc")
      .def_property_readonly(
          "name",
          [](const py::object& self) {
            const auto& r = self.cast<const TaskFeatureRecipe&>();
            if (!r.name.empty()) return py::str(r.name);
            return py::str(py::type::handle_of(self).attr("__name__"));
          },
          doc::TaskFeature::name)
      .def("__repr__",
           [](const py::object& self) {
             return "TaskFeature(name='" + std::string(py::str(self.attr("name"))) + "')";
           })
      .def("__reduce__", [](const py::object& self) -> py::tuple {
        const auto& r = self.cast<const TaskFeatureRecipe&>();
        const py::object rebuild = py::module_::import("visualservo._core").attr("_task_feature");
        const py::tuple state = versioned_state(py::make_tuple(r.factory, r.args, r.name));
        if (!is_python_subclass(self))
          return py::make_tuple(rebuild, py::make_tuple(py::none(), state));
        return py::make_tuple(rebuild, py::make_tuple(py::type::handle_of(self), state),
                              py::getattr(self, "__dict__", py::none()));
      });
  // Rebuilds a pickled TaskFeature: a built-in recipe by its factory, a Python subclass by its
  // class (its __dict__ then restored by pickle).
  m.def("_task_feature", [](const py::object& cls, const py::object& state) -> py::object {
    const py::object p = state_payload(state, "TaskFeature");
    if (!py::isinstance<py::tuple>(p) || py::len(p) != 3 ||
        !py::isinstance<py::str>(p[py::int_(0)]) || !py::isinstance<py::tuple>(p[py::int_(1)]) ||
        !py::isinstance<py::str>(p[py::int_(2)])) {
      throw py::value_error("TaskFeature: cannot unpickle this state: not a task feature");
    }
    const std::string factory = p[py::int_(0)].cast<std::string>();
    const std::string name = p[py::int_(2)].cast<std::string>();
    if (!cls.is_none()) {
      if (!py::isinstance<py::type>(cls) ||
          !PyType_IsSubtype(
              reinterpret_cast<PyTypeObject*>(cls.ptr()),
              reinterpret_cast<PyTypeObject*>(py::type::of<TaskFeatureRecipe>().ptr()))) {
        throw py::value_error("TaskFeature: cannot unpickle this state: not a TaskFeature class");
      }
      py::object obj = cls.attr("__new__")(cls);
      py::type::of<TaskFeatureRecipe>().attr("__init__")(
          obj, name.empty() ? py::none() : py::object(py::str(name)));
      return obj;
    }
    if (!is_recipe_factory(factory)) {
      throw py::value_error("TaskFeature: cannot unpickle this state: unknown factory '" + factory +
                            "'");
    }
    try {
      return py::module_::import("visualservo._core").attr(factory.c_str())(*p[py::int_(1)]);
    } catch (const py::error_already_set& e) {
      throw py::value_error(std::string("TaskFeature: cannot unpickle this state: ") + e.what());
    }
  });

  m.def(
      "image_point_task_feature",
      [](const std::string& interaction) {
        const InteractionChoice c = interaction_choice_from_name(interaction);
        return TaskFeatureRecipe{
            "image_points",
            [c](const Camera& camera, bool) { return image_point_task_feature(camera, c); },
            "image_point_task_feature", py::make_tuple(interaction)};
      },
      py::arg("interaction") = "current", named_errors, vs_doc(doc::image_point_task_feature, R"doc(
Parameters
----------
interaction : {'current', 'desired', 'mean'}, default 'current'
    Where the interaction matrices are evaluated.

Returns
-------
TaskFeature
)doc"));
  m.def(
      "points_with_depth_task_feature",
      []() {
        return TaskFeatureRecipe{
            "points_with_depth",
            [](const Camera& camera, bool) { return points_with_depth_task_feature(camera); },
            "points_with_depth_task_feature", py::tuple()};
      },
      vs_doc(doc::points_with_depth_task_feature, R"doc(
Returns
-------
TaskFeature
)doc"));
  m.def(
      "points_3d_task_feature",
      []() {
        return TaskFeatureRecipe{
            "points_3d", [](const Camera& camera, bool) { return points_3d_task_feature(camera); },
            "points_3d_task_feature", py::tuple()};
      },
      vs_doc(doc::points_3d_task_feature, R"doc(
Returns
-------
TaskFeature
)doc"));
  m.def(
      "centroid_depth_task_feature",
      []() {
        return TaskFeatureRecipe{"centroid_depth",
                                 [](const Camera& camera, bool uses_rig) {
                                   return centroid_depth_task_feature(camera, uses_rig);
                                 },
                                 "centroid_depth_task_feature", py::tuple()};
      },
      vs_doc(doc::centroid_depth_task_feature, R"doc(
Returns
-------
TaskFeature
)doc"));
  m.def(
      "target_line_task_feature",
      [](Integer<Eigen::Index> i_index, Integer<Eigen::Index> j_index,
         const std::string& interaction) {
        const Eigen::Index i = i_index, j = j_index;
        const InteractionChoice c = interaction_choice_from_name(interaction);
        if (i < 0 || j < 0 || i == j) {
          fail_argument("i, j", "a line needs two different target point indices >= 0");
        }
        return TaskFeatureRecipe{"line(" + std::to_string(i) + ", " + std::to_string(j) + ")",
                                 [i, j, c](const Camera& camera, bool uses_rig) {
                                   return target_line_task_feature(camera, i, j, c, uses_rig);
                                 },
                                 "target_line_task_feature", py::make_tuple(i, j, interaction)};
      },
      py::arg("i"), py::arg("j"), py::arg("interaction") = "current", named_errors,
      vs_doc(doc::target_line_task_feature, R"doc(
Parameters
----------
i, j : int
    Indices of the two target points (rows of the measured pixels), different, >= 0.
interaction : {'current', 'desired', 'mean'}, default 'current'

Returns
-------
TaskFeature
)doc"));
  bind_scheme_members(m);
}

}  // namespace visualservo::bindings
