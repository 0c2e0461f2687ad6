"""Python help speaks Python: every parameter of every public call of visualservo and its public
subpackages is documented in the numpydoc "Parameters" (or "Other Parameters") section of its
docstring, and no public docstring or signature shows a C++ identifier."""

import ast
import importlib
import inspect
import pkgutil
import re

import pytest
import visualservo as vs

docscrape = pytest.importorskip("numpydoc.docscrape", reason="numpydoc parses the docstrings")

#: Subpackages whose import needs an optional dependency (they are walked when it is there).
OPTIONAL = {"ros2": "rclpy", "sim": "mujoco"}

#: A pybind11 signature line: "name(arguments) -> returns", "1. name(...)" for an overload.
SIGNATURE = re.compile(r"^(?:\d+\. )?(\w+)\((.*)\)(?: -> .*)?$")

#: C++ spellings a Python reader should never meet: namespaces, Class::member, kEnumerators.
CPP = re.compile(r"\b(?:std|Eigen)::\w+|\b[A-Z]\w*::\w+|(?<![\w'\"`.])k[A-Z][a-z]\w*\b")


def _modules():
    out = [vs, vs.targets]
    for info in pkgutil.iter_modules(vs.__path__):
        if info.name.startswith("_") or not info.ispkg:
            continue
        if info.name in OPTIONAL:
            try:
                importlib.import_module(OPTIONAL[info.name])
            except ImportError:
                continue
        out.append(importlib.import_module(f"visualservo.{info.name}"))
    return out


def _public(module):
    names = getattr(module, "__all__", None)
    if names is None:
        names = [n for n in dir(module) if not n.startswith("_")]
    for name in names:
        obj = getattr(module, name, None)
        if inspect.isclass(obj) or inspect.isroutine(obj):
            if (getattr(obj, "__module__", "") or "").startswith("visualservo"):
                yield f"{module.__name__}.{name}", obj


def _calls():
    """(qualified name, callable, docstrings that may document its parameters)."""
    seen = set()
    for module in _modules():
        for name, obj in _public(module):
            if id(obj) in seen:
                continue
            seen.add(id(obj))
            if inspect.isclass(obj):
                init = obj.__dict__.get("__init__")
                docs = [obj.__doc__, getattr(init, "__doc__", None)]
                yield name, obj, docs
                for attr, member in vars(obj).items():
                    if attr.startswith("_"):
                        continue
                    if isinstance(member, (staticmethod, classmethod)):
                        member = member.__func__
                    if inspect.isroutine(member):
                        yield f"{name}.{attr}", member, [member.__doc__]
            else:
                yield name, obj, [obj.__doc__]


def _signature_names(line: str) -> list[str]:
    m = SIGNATURE.match(line.strip())
    try:
        tree = ast.parse(f"def f({m.group(2)}): pass")
    except SyntaxError:
        return []
    a = tree.body[0].args
    return [x.arg for x in a.posonlyargs + a.args + a.kwonlyargs]


def _parameters(obj) -> set[str]:
    """The names a caller passes: self, cls, *args and **kwargs left out."""
    target = obj.__init__ if inspect.isclass(obj) and "__signature__" not in vars(obj) else obj
    try:
        signature = inspect.signature(obj)
    except (ValueError, TypeError):
        names = []
        for line in (target.__doc__ or "").splitlines():
            if SIGNATURE.match(line.strip()):
                names += _signature_names(line)
        return {n for n in names if n not in ("self", "cls", "arg0")} - {"args", "kwargs"}
    return {
        p.name
        for p in signature.parameters.values()
        if p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD) and p.name not in ("self", "cls")
    }


def _documented(docs, attributes=False) -> set[str]:
    """The names of the Parameters sections (and, for a record type whose constructor takes its
    fields, of its Attributes section)."""
    out = set()
    for doc in docs:
        if not doc:
            continue
        lines = [line for line in doc.splitlines() if not SIGNATURE.match(line.strip())]
        parsed = docscrape.NumpyDocString(inspect.cleandoc("\n".join(lines)))
        sections = ("Parameters", "Other Parameters") + (("Attributes",) if attributes else ())
        for section in sections:
            for p in parsed[section]:
                for name in p.name.split(","):
                    out.add(name.strip().lstrip("*"))
    return out


CALLS = list(_calls())
NAMES = {c[0] for c in CALLS}

#: Parameters not documented yet, by call: this list may only shrink (document them and
#: remove the entry); a parameter missing elsewhere fails the test.
KNOWN_UNDOCUMENTED = {
    "visualservo.AdaptiveGain": ("lambda_",),
    "visualservo.AdaptiveGain.adaptive": ("gain_at_infinity", "gain_at_zero", "slope_at_zero"),
    "visualservo.Camera.all_in_view": ("margin", "pixels"),
    "visualservo.Camera.border_distance": ("pixels",),
    "visualservo.Camera.denormalize": ("normalized",),
    "visualservo.Camera.distort": ("undistorted",),
    "visualservo.Camera.from_matrix": ("K", "height", "width"),
    "visualservo.Camera.in_view": ("margin", "pixels"),
    "visualservo.Camera.normalize": ("pixels",),
    "visualservo.Camera.sees": ("margin", "points_c"),
    "visualservo.CartesianGantry.inverse_kinematics": ("bTe",),
    "visualservo.ControlLaw.compute_with_inverse": ("L_inverse", "e"),
    "visualservo.ControlLaw.set_saturation": ("max_angular_speed", "max_linear_speed"),
    "visualservo.EllipseFeatures.set_desired_from_circles": ("circles_d",),
    "visualservo.EllipseFeatures.update_from_circles": ("circles_c",),
    "visualservo.EyeInHand.bTc": ("robot",),
    "visualservo.EyeInHand.camera_jacobian": ("robot",),
    "visualservo.EyeInHand.camera_twist": ("e_twist",),
    "visualservo.EyeInHand.end_effector_twist": ("c_twist",),
    "visualservo.ImagePointFeatures.set_desired_from_points": ("points_d",),
    "visualservo.ImagePointFeatures.update_from_points": ("points_c",),
    "visualservo.LineFeatures.set_desired_from_lines": ("lines_d",),
    "visualservo.LineFeatures.update_from_lines": ("lines_c",),
    "visualservo.LinearPointFeatures.set_desired_from_points": ("points_d",),
    "visualservo.LinearPointFeatures.update_from_points": ("points_c",),
    "visualservo.PartitionedIbvsFeatures.set_desired_from_points": ("points_d",),
    "visualservo.PartitionedIbvsFeatures.update_from_points": ("points_c",),
    "visualservo.PixelNoise.apply": ("pixels",),
    "visualservo.PixelNoise.gaussian": ("seed", "sigma_u", "sigma_v"),
    "visualservo.PixelNoise.reseed": ("seed",),
    "visualservo.PixelNoise.uniform": ("half_width_u", "half_width_v", "seed"),
    "visualservo.PointMomentFeatures.set_desired_from_points": ("points_d",),
    "visualservo.PointMomentFeatures.update_from_points": ("points_c",),
    "visualservo.PolarPointFeatures.set_desired_from_points": ("points_d",),
    "visualservo.PolarPointFeatures.update_from_points": ("points_c",),
    "visualservo.Robot.joint_limit_distance": ("q",),
    "visualservo.Robot.set_joint_limits": ("lower_limits", "upper_limits"),
    "visualservo.Robot.set_velocity_limits": ("velocity_limits",),
    "visualservo.Robot.velocity_scale": ("qdot",),
    "visualservo.Robot.within_limits": ("q",),
    "visualservo.StereoImagePointFeatures.set_desired_from_points": ("points_d",),
    "visualservo.StereoImagePointFeatures.update_from_points": ("points_c",),
    "visualservo.StereoRig.disparity_features": ("left", "right"),
    "visualservo.StereoRig.triangulate": ("left", "right"),
    "visualservo.TexturedPlane.coverage": ("cTo", "camera"),
    "visualservo.TexturedPlane.inverse_depth_plane": ("cTo",),
    "visualservo.TexturedPlane.render": ("cTo", "camera"),
    "visualservo.TwoAndHalfDFeatures.update_from_ratio": ("dRc", "depth_ratio", "x", "y"),
    "visualservo._core.targets.circle": ("radius",),
    "visualservo._core.targets.circle_pair": ("radius", "spacing", "tilt"),
    "visualservo._core.targets.cube": ("edge",),
    "visualservo._core.targets.square": ("center", "side"),
    "visualservo._core.targets.square_lines": ("side",),
    "visualservo._core.targets.tetrahedron": ("edge",),
    "visualservo.centroid_velocity": ("points_c", "twist"),
    "visualservo.compose": ("aTb", "bTc"),
    "visualservo.depth_moment_matrix": ("K", "cRo", "points_o"),
    "visualservo.exact_screw": ("cTo", "dTo", "gain"),
    "visualservo.is_isotropic_target": ("points_o", "tolerance"),
    "visualservo.is_rotation": ("R", "tolerance"),
    "visualservo.linear_point_interaction": ("A", "p"),
    "visualservo.normalized_point_interaction": ("Z", "x", "y"),
    "visualservo.pixel_point_interaction": ("Z", "camera", "u", "v"),
    "visualservo.points_3d_pseudo_inverse": ("cTo", "points_o"),
    "visualservo.points_with_depth_pseudo_inverse": ("K", "cTo", "points_o"),
    "visualservo.pose_fp_screw": ("cTo", "dTo", "gain"),
    "visualservo.pose_from_rvec_tvec": ("rvec", "tvec"),
    "visualservo.pose_to_rvec_tvec": ("cTo",),
    "visualservo.pose_vector": ("T",),
    "visualservo.predict_camera_pose": ("cTo0", "dTo", "gain", "times", "wTo"),
    "visualservo.predict_image_points": ("cTo0", "dTo", "gain", "points_o", "times"),
    "visualservo.predict_object_points": ("cTo0", "dTo", "gain", "points_o", "times"),
    "visualservo.predicted_centroid_velocity": ("gain", "points_c", "points_d"),
    "visualservo.project_circles": ("circles_c",),
    "visualservo.project_lines": ("lines_c",),
    "visualservo.pseudo_inverse": ("L", "relative_threshold"),
    "visualservo.quantize": ("pixels", "step"),
    "visualservo.reprojection_rms": ("cTo", "camera", "image_points", "object_points"),
    "visualservo.sinc": ("theta",),
    "visualservo.small_rotation_screw": ("cTo", "dTo", "gain"),
    "visualservo.target_moment_matrix": ("points_o",),
    "visualservo.transform_circles": ("aTo", "circles_o"),
    "visualservo.transform_lines": ("aTo", "lines_o"),
}


def test_the_walk_finds_the_public_api():
    names = {name for name, _, _ in CALLS}
    for expected in ("visualservo.simulate", "visualservo.Servo", "visualservo.Servo.update"):
        assert expected in names
    assert len(CALLS) > 300


def _record(obj) -> bool:
    """A dataclass or named tuple: its constructor's parameters are its documented fields."""
    return inspect.isclass(obj) and (
        hasattr(obj, "__dataclass_fields__") or (issubclass(obj, tuple) and hasattr(obj, "_fields"))
    )


def _undocumented(name, obj, docs) -> set[str]:
    return _parameters(obj) - _documented(docs, attributes=_record(obj))


def test_every_parameter_is_documented():
    """No undocumented parameter but those of KNOWN_UNDOCUMENTED, which may only shrink: an
    entry whose parameters became documented must leave the list."""
    found = {}
    for name, obj, docs in CALLS:
        missing = _undocumented(name, obj, docs)
        if missing:
            found[name] = sorted(missing)
    new = {n: m for n, m in found.items() if set(m) - set(KNOWN_UNDOCUMENTED.get(n, ()))}
    assert not new, "document these parameters:\n" + "\n".join(f"{n}: {m}" for n, m in new.items())
    stale = sorted(
        n for n, m in KNOWN_UNDOCUMENTED.items() if set(m) - set(found.get(n, ())) and n in NAMES
    )
    assert not stale, f"documented now, remove from KNOWN_UNDOCUMENTED: {stale}"


def test_no_public_docstring_or_signature_shows_a_cpp_identifier():
    found = []
    for name, obj, docs in CALLS:
        for doc in docs:
            for m in CPP.finditer(doc or ""):
                found.append(f"{name}: {m.group(0)}")
        try:
            text = str(inspect.signature(obj))
        except (ValueError, TypeError):
            continue
        found += [f"{name} (signature): {m.group(0)}" for m in CPP.finditer(text)]
    assert not found, "\n".join(sorted(set(found)))
