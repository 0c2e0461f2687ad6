"""The classic visual-servoing problem tasks as named, documented setups, and a scoreboard.

The tasks come from three sources:

- Chaumette, "Potential problems of stability and convergence in image-based and position-based
  visual servoing", in *The Confluence of Vision and Control*, LNCIS 237, Springer, 1998: the
  rotation of 180 degrees about the optical axis (IBVS with the current interaction matrix makes
  the camera retreat) and PBVS losing the target.
- Gans, Hutchinson and Corke, "Performance tests for visual servo control systems, with
  application to partitioned approaches to image-based visual servo control", IJRR 22(10-11),
  2003: optical-axis rotation, optical-axis translation, rotation about an axis parallel to the
  image plane, the combined and the general motion.
- The paper reproduced by this package (Cervera et al., IJRR 2003): the Table 1 and Table 2 tasks
  and the stereo task of Section 4.2 (on the PA-10, as in the reproduction).

On the robots the world is placed so that the robot starts where the task needs it: the gantry at
q = 0 (as in the reproduction) and the PA-10 either at its home configuration (the stereo task,
as in the reproduction) or, for every other task, at the joint configuration (inverse kinematics
from home, same branch) that puts the *middle* of the task's camera motion at the home pose, so
that both ends lie inside the arm's reach (`BenchmarkTask.robot`).

What each task takes from its paper is the *kind* of motion (and, for Tables 1 and 2, the poses);
the sizes (target, distances, angles, camera) are ours unless the docstring says otherwise,
because those papers sweep them or give them in units of a camera we do not model. Every task is
a `BenchmarkTask`: a target (object frame, metres), the initial and desired poses ``cTo`` and
``cdTo`` of the object in the camera frame, the camera, and the stereo baseline used by the
stereo schemes (the rig is two copies of the task's camera, ``baseline`` apart, controlled in its
cyclopean frame).

`run` runs every scheme on every task, free-flying and on the robots, and `score` turns one run
into the scoreboard's metrics, after Gans et al. where they apply (time to converge, feature and
camera excursions) plus the path ratio, image path length, closest approach to the image border,
largest joint excursion and peak speeds. `write_report` writes the table (CSV), a figure and a
markdown report of which scheme solves which classic problem; ``visualservo benchmark`` runs it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from . import _core as core
from . import _task_literature, paper, targets
from ._extras import require

# The scheme names and default options live below this module, so that the suite's platforms
# (visualservo.sim._suite_platform) share them without importing it.
from ._scheme_names import DEFAULT_OPTIONS as DEFAULT_OPTIONS
from ._scheme_names import core_scheme_names as core_scheme_names
from ._scheme_names import parse_scheme as parse_scheme
from .paper._setups import StereoSetup
from .paper._stereo_motion import stereo_motion

__all__ = [
    "BenchmarkTask",
    "PLATFORMS",
    "SCHEMES",
    "SCORE_FIELDS",
    "TASKS",
    "chaumette_local_minimum",
    "chaumette_pbvs_field_of_view",
    "chaumette_rotation_180",
    "gans_combined",
    "gans_general",
    "gans_optical_axis_rotation",
    "gans_optical_axis_translation",
    "gans_rotation_parallel_to_image",
    "get_task",
    "parse_scheme",
    "run",
    "score",
    "stereo_experiment",
    "table1",
    "table2",
    "write_report",
]

#: Schemes of the scoreboard: every simulated scheme of the registry (`visualservo.schemes`), so
#: that a new scheme appears by itself, plus two IBVS variants. "ibvs:desired" and "ibvs:mean" are
#: IBVS with the interaction matrix at the desired pose and the mean of the current and desired ones
#: (Chaumette 1998 discusses both); plain "ibvs" uses the current one. "moments": the discrete image
#: moments of Tahri and Chaumette 2005 with the invariants for symmetric objects
#: (`PointMomentFeatures`); they converge on the square's approach, tilt and local-minimum tasks and
#: on the tetrahedron's Tables 1 and 2; a rotation about the optical axis that is a symmetry of the
#: target (90 or 180 degrees for the square) leaves s unchanged, so those runs end ``max_time`` at
#: the pose that looks the same; on the PBVS field-of-view task s -> s* at another pose (an alias).
SCHEMES = (
    "ibvs",
    "ibvs:desired",
    "ibvs:mean",
    *(name for name in core_scheme_names() if name != "ibvs"),
)
#: Platforms: a free-flying camera, the Cartesian gantry and the PA-10 arm (default limits and
#: configurations of `CartesianGantry` and `Pa10Arm`, eTc = identity).
PLATFORMS = ("free", "gantry", "pa10")


@dataclass(frozen=True)
class BenchmarkTask:
    """A named servo task.

    Attributes
    ----------
    name, source, description : str
        Identifier, where the task comes from, and what it tests (which values are the paper's
        and which are ours).
    target : numpy.ndarray, shape (n, 3)
        Target points in the object frame, metres.
    cTo, cdTo : numpy.ndarray, shape (4, 4)
        Initial and desired poses of the object in the camera frame (the rig's cyclopean frame
        for stereo schemes).
    camera : Camera
        The camera (both cameras of the rig for stereo schemes).
    baseline : float
        Stereo baseline, metres.
    expected : dict
        Known outcomes {scheme: status} on the free-flying camera, asserted by the tests.
    eTc : numpy.ndarray (4, 4), optional
        Pose of the camera (rig) in the end-effector frame on the robots; default identity.
    sensor : {'camera', 'rig'}
        'rig': every scheme sees through the stereo rig (as in the paper's stereo experiment,
        where points3d comes from triangulation); 'camera': only the stereo schemes do.
    pa10_start : {'centred', 'home'}
        Initial configuration of the PA-10: 'home' (`Pa10Arm.home`, as the reproduction's
        stereo experiment) or 'centred': the middle of the camera motion at the home pose (see
        `robot`).
    rig_model : StereoRig, optional
        The rig when it is not two copies of `camera` (the paper's stereo rig has fu != fv).
    """

    name: str
    source: str
    description: str
    target: np.ndarray
    cTo: np.ndarray
    cdTo: np.ndarray
    camera: core.Camera
    baseline: float = paper.STEREO_BASELINE_M
    expected: dict = field(default_factory=dict)
    eTc: np.ndarray | None = None
    sensor: str = "camera"
    pa10_start: str = "centred"
    rig_model: core.StereoRig | None = None

    def rig(self) -> core.StereoRig:
        """The stereo rig: `rig_model`, or two copies of `camera`, `baseline` apart."""
        if self.rig_model is not None:
            return self.rig_model
        return core.StereoRig(self.camera, self.baseline)

    def pa10_q0(self) -> np.ndarray:
        """Initial PA-10 joints (6,), rad: home, or the 'centred' start (see `robot`).

        Centred: with M = bTe(home) eTc the camera pose at home and (t, theta u) the pose vector
        of the camera motion c0Tc* = cTo cdTo^-1, the start camera pose is M D^-1 with
        D = pose(t / 2, theta u / 2), so the motion runs from M D^-1 to M D^-1 c0Tc*, about
        half of it on either side of home; q0 is its inverse kinematics started at home.
        """
        home = np.asarray(core.Pa10Arm.home(), dtype=float)
        if self.pa10_start == "home":
            return home
        arm = core.Pa10Arm()
        eTc = np.eye(4) if self.eTc is None else np.asarray(self.eTc, dtype=float)
        motion = np.asarray(core.pose_vector(np.asarray(self.cTo) @ core.inverse(self.cdTo)))
        half = core.pose(0.5 * motion[:3], 0.5 * motion[3:])
        start = np.asarray(arm.bTe) @ eTc @ core.inverse(half)
        ik = arm.solve_inverse_kinematics(start @ core.inverse(eTc), home)
        if not ik.converged or not arm.within_limits(ik.q):
            return home  # unreachable start: home, and the run reports what happens
        return np.asarray(ik.q, dtype=float)

    def robot(self, platform: str):
        """None (free), the gantry at q = 0 or the PA-10 at `pa10_q0`.

        Why the PA-10 does not start at home on the monocular tasks: from home, the Table 1
        and Table 2 motions put the wrist centre 0.937 m and 1.008 m from the shoulder, beyond
        the arm's reach a2 + d4 = 0.93 m, so the elbow straightens (q3 -> 0) and every scheme
        ends robot_singular. Centred on home, both ends are within reach.
        """
        if platform == "pa10":
            return core.Pa10Arm(q=self.pa10_q0())
        return platform_robot(platform)

    def kwargs(self, scheme: str, platform: str = "free", **options) -> dict:
        """Keywords of `visualservo.simulate` for `scheme` on `platform`.

        Parameters
        ----------
        scheme : str
            A name of `SCHEMES` (or of `simulate`).
        platform : {'free', 'gantry', 'pa10'}
        **options
            Keywords of `simulate` that replace `DEFAULT_OPTIONS`.
        """
        base, extra = parse_scheme(scheme)
        kwargs = dict(DEFAULT_OPTIONS)
        kwargs.update(extra)
        kwargs.update(options)
        if not core.scheme(base).monocular or self.sensor == "rig":
            kwargs["rig"] = self.rig()
        else:
            kwargs["camera"] = self.camera
        robot = self.robot(platform)
        if robot is not None:
            kwargs["robot"] = robot
            if self.eTc is not None:
                kwargs["eTc"] = self.eTc
        return kwargs

    def simulate(self, scheme: str, platform: str = "free", **options):
        """Run `scheme` on this task (full history); returns a `SimulationResult`."""
        base, _ = parse_scheme(scheme)
        return core.simulate(
            base, self.target, self.cTo, self.cdTo, **self.kwargs(scheme, platform, **options)
        )

    def __repr__(self) -> str:
        return f"BenchmarkTask(name='{self.name}', source='{self.source}')"


def platform_robot(platform: str):
    """None (free-flying), a `CartesianGantry` or a `Pa10Arm` in its default configuration."""
    if platform == "free":
        return None
    if platform == "gantry":
        return core.CartesianGantry()
    if platform == "pa10":
        return core.Pa10Arm()
    raise ValueError(f"platform: unknown platform '{platform}'; valid: {', '.join(PLATFORMS)}")


def _camera() -> core.Camera:
    return paper.monocular_camera()


def _square(side: float = 0.2) -> np.ndarray:
    return np.asarray(core.targets.square(side), dtype=float)


def chaumette_rotation_180(depth_m: float = 0.6, side_m: float = 0.2) -> BenchmarkTask:
    """Chaumette 1998: a pure rotation of 180 degrees about the optical axis.

    From the paper: four coplanar points, the image plane parallel to the target, the desired
    and initial views differ by a rotation of pi about the optical axis only. Ours: a square of
    `side_m` (0.2 m) at `depth_m` (0.6 m), the 640 x 480, 500 px camera of `paper`.
    Known outcome (Chaumette 1998): IBVS with the current interaction matrix moves the image
    points on straight lines through the image centre, so the camera only retreats along its
    axis, without rotating, and the run fails (here: ``diverged``, the camera 10 times farther
    away). Section 2.3.2 of the reproduced paper: 3D points do not rotate at exactly 180
    degrees (the rotation term vanishes), while the pose in F_p converges (eq. 31).
    """
    return BenchmarkTask(
        name="chaumette_rotation_180",
        source="Chaumette 1998 (motion); sizes ours",
        description="pure 180 deg rotation about the optical axis, 4 coplanar points",
        target=_square(side_m),
        cTo=core.pose([0.0, 0.0, depth_m], [0.0, 0.0, math.pi]),
        cdTo=core.pose([0.0, 0.0, depth_m], [0.0, 0.0, 0.0]),
        camera=_camera(),
        expected={
            "ibvs": "diverged",
            "points3d": "max_time",
            "pose_fp": "converged",
            "moments": "max_time",  # the half turn is a symmetry of the square: e = 0 at once
        },
    )


#: The local-minimum task: a pair (start, goal) built as Chaumette 1998 explains local minima of
#: IBVS (an error e != 0 in the kernel of L^+, so v = -lambda L^+ e = 0, eq. 2), found by the
#: construction described in `chaumette_local_minimum`; the poses are rounded to 1 mm / 1 mrad.
_LOCAL_MINIMUM_cTo = core.pose([0.081, -0.019, 0.875], [-0.486, 0.244, -1.253])
_LOCAL_MINIMUM_cdTo = core.pose([0.107, 0.024, 0.828], [0.409, -0.094, -1.490])


def _scaled(T, factor: float) -> np.ndarray:
    out = np.array(T, dtype=float)
    out[:3, 3] *= factor
    return out


def chaumette_local_minimum(side_m: float = 0.1) -> BenchmarkTask:
    """Chaumette 1998: IBVS with 4 points reaches a local minimum.

    From the paper: the phenomenon and its cause. With four points the interaction matrix L is
    8 x 6, so L^+ has a two-dimensional kernel; wherever the error e = s - s* lies in it, the
    IBVS twist v = -lambda L^+ e (eq. 2 of the reproduced paper) vanishes while e does not: the
    error stops decreasing at a nonzero value, the camera stops, far from the goal. The paper's
    own poses could not be read (only its abstract is available to us), so the task is OURS,
    built on that principle: for a camera pose P viewing the square, take the kernel K of
    L(P)^T (normalized coordinates, current depths) and solve for a in R^2 such that
    s(P) - K a is the image of the square from some pose P* (the homography of s(P) - K a
    must be a scaled rotation: 2 equations in a); P is then an equilibrium of IBVS towards P*.
    Of the equilibria found that way, this one (the goal 22 deg oblique to the square, the
    local minimum 51 deg and, for the 0.2 m square, 0.74 m from it) is an attractive one; the
    start is P moved by (4, -3, 0) cm and 12 deg about its optical axis, and IBVS runs from it
    into the minimum.
    Ours too: the 640 x 480, 500 px camera and a square of side `side_m` (0.1 m): the poses
    were found for 0.2 m and their translations are scaled by side_m / 0.2, which leaves every
    image, hence the IBVS run in normalized coordinates, unchanged (IBVS is scale-invariant);
    at 0.1 m the camera moves 0.39 m, within the PA-10's reach.

    Known outcome (tested by its defining property): IBVS with the current L ends ``max_time``
    with ``|e|`` about 12 px, ``|v|`` below 1e-5 and the camera 0.37 m / 51 deg from the goal,
    at a pose where L^T e = 0; from the same start IBVS with the desired or the mean L, points
    with depth, 3D points, the pose in F_p and PBVS converge (free-flying and on both robots).
    """
    return BenchmarkTask(
        name="chaumette_local_minimum",
        source="Chaumette 1998 (phenomenon and its cause); poses ours (constructed)",
        description="IBVS with current L stops at a nonzero error (e in the kernel of L^+)",
        target=_square(side_m),
        cTo=_scaled(_LOCAL_MINIMUM_cTo, side_m / 0.2),
        cdTo=_scaled(_LOCAL_MINIMUM_cdTo, side_m / 0.2),
        camera=_camera(),
        expected={
            "ibvs": "max_time",
            "ibvs:desired": "converged",
            "ibvs:mean": "converged",
            "ibvs_depth": "converged",
            "points3d": "converged",
            "pose_fp": "converged",
            "pbvs": "converged",
            "moments": "converged",
        },
    )


#: The task where PBVS loses the target: found by the reproduction's seeded search over large
#: displacements (800 px camera, 10 cm tetrahedron 0.6 m ahead), see experiments FOV_CASE_TASK.
_FOV_cTo = core.pose([0.0, 0.0, 0.6], [0.0, 0.0, 0.0])
_FOV_cdTo = core.inverse(core.pose([-0.096, -0.292, -0.241], [-0.43, 0.823, 1.109]))


def chaumette_pbvs_field_of_view() -> BenchmarkTask:
    """Chaumette 1998: position-based servoing loses the target (no control in the image).

    From the paper: the problem (a straight camera path whose rotation swings the target out
    of view). Ours: the reproduction's supplementary Table 2 task (a seeded search found it), an
    800 px 640 x 480 camera, a 10 cm regular tetrahedron 0.6 m ahead, a desired pose 83 degrees
    rotated. Known outcome: PBVS (camera pose) ends with ``left_field_of_view``.
    """
    width, height = paper.MONOCULAR_IMAGE_SIZE
    return BenchmarkTask(
        name="chaumette_pbvs_field_of_view",
        source="Chaumette 1998 (problem); task from this package's seeded search",
        description="large rotation and translation: the straight PBVS path loses the target",
        target=np.asarray(core.targets.tetrahedron(paper.TETRAHEDRON_EDGE_M)),
        cTo=_FOV_cTo,
        cdTo=_FOV_cdTo,
        camera=core.Camera(800.0, 800.0, width / 2, height / 2, width=width, height=height),
        # moments: e -> 0 at another pose with the same moments, 33 degrees away (an alias).
        expected={"pbvs": "left_field_of_view", "moments": "max_time"},
    )


def gans_optical_axis_rotation(angle_deg: float = 150.0, depth_m: float = 0.6) -> BenchmarkTask:
    """Gans et al. 2003: rotation about the optical axis.

    From the paper: the test motion (a pure rotation about the optical axis; they sweep the
    angle). Ours: `angle_deg` (150 degrees), a 0.2 m square at `depth_m` (0.6 m), the 500 px
    camera. IBVS with the current L retreats along the axis while it rotates (at this angle,
    far enough to leave the workspace of the gantry).
    """
    return BenchmarkTask(
        name="gans_optical_axis_rotation",
        source="Gans et al. 2003 (motion); angle and sizes ours",
        description=f"pure {angle_deg:g} deg rotation about the optical axis",
        target=_square(),
        cTo=core.pose([0.0, 0.0, depth_m], [0.0, 0.0, math.radians(angle_deg)]),
        cdTo=core.pose([0.0, 0.0, depth_m], [0.0, 0.0, 0.0]),
        camera=_camera(),
        # moments: alpha of the square is defined modulo 90 degrees; 150 = 180 - 30, so the
        # camera turns by -30 degrees to the pose 180 degrees away, which looks the same.
        expected={"moments": "max_time"},
    )


def gans_optical_axis_translation(
    initial_depth_m: float = 1.2, desired_depth_m: float = 0.5
) -> BenchmarkTask:
    """Gans et al. 2003: translation along the optical axis.

    From the paper: the test motion (a pure translation along the optical axis). Ours: from
    `initial_depth_m` (1.2 m) to `desired_depth_m` (0.5 m), a 0.2 m square, the 500 px camera.
    """
    return BenchmarkTask(
        name="gans_optical_axis_translation",
        source="Gans et al. 2003 (motion); distances ours",
        description=f"pure translation along the optical axis, {initial_depth_m:g} to "
        f"{desired_depth_m:g} m",
        target=_square(),
        cTo=core.pose([0.0, 0.0, initial_depth_m], [0.0, 0.0, 0.0]),
        cdTo=core.pose([0.0, 0.0, desired_depth_m], [0.0, 0.0, 0.0]),
        camera=_camera(),
        expected={"moments": "converged"},
    )


def gans_rotation_parallel_to_image(angle_deg: float = 20.0, depth_m: float = 0.6):
    """Gans et al. 2003: rotation about an axis parallel to the image plane (the camera y axis).

    From the paper: the test motion (the camera rotates about its own y axis, its centre fixed,
    so the target moves sideways in the image). Ours: `angle_deg` (20 degrees; the target
    leaves a 65-degree field of view beyond about 23), a 0.2 m square at `depth_m` (0.6 m).
    """
    # The initial camera is the desired one rotated about its y axis: cTo = cRd * dTo.
    cRd = core.pose([0.0, 0.0, 0.0], [0.0, -math.radians(angle_deg), 0.0])
    cdTo = core.pose([0.0, 0.0, depth_m], [0.0, 0.0, 0.0])
    return BenchmarkTask(
        name="gans_rotation_parallel_to_image",
        source="Gans et al. 2003 (motion); angle and sizes ours",
        description=f"{angle_deg:g} deg rotation about the camera y axis (parallel to the image)",
        target=_square(),
        cTo=cRd @ cdTo,
        cdTo=cdTo,
        camera=_camera(),
        expected={"moments": "converged"},
    )


def gans_combined(angle_deg: float = 90.0, initial_depth_m: float = 1.0, desired_depth_m=0.6):
    """Gans et al. 2003: combined rotation about and translation along the optical axis.

    From the paper: the test motion. Ours: 90 degrees about the axis while the depth goes from
    `initial_depth_m` (1.0 m) to `desired_depth_m` (0.6 m), a 0.2 m square.
    """
    return BenchmarkTask(
        name="gans_combined",
        source="Gans et al. 2003 (motion); sizes ours",
        description=f"{angle_deg:g} deg about and {initial_depth_m - desired_depth_m:g} m along "
        "the optical axis",
        target=_square(),
        cTo=core.pose([0.0, 0.0, initial_depth_m], [0.0, 0.0, math.radians(angle_deg)]),
        cdTo=core.pose([0.0, 0.0, desired_depth_m], [0.0, 0.0, 0.0]),
        camera=_camera(),
        # moments: 90 degrees is a symmetry of the square; only the approach is seen.
        expected={"moments": "max_time"},
    )


def gans_general() -> BenchmarkTask:
    """Gans et al. 2003: a general motion (translation and rotation about all axes).

    From the paper: the kind of test. Ours: the object at (0.05, -0.04, 0.8) m rotated by
    u theta = (15, -20, 60) degrees in the initial camera, centred at 0.55 m in the desired one;
    a 0.2 m square, the 500 px camera.
    """
    return BenchmarkTask(
        name="gans_general",
        source="Gans et al. 2003 (kind of motion); poses ours",
        description="translation and rotation about all three axes",
        target=_square(),
        cTo=core.pose([0.05, -0.04, 0.8], np.radians([15.0, -20.0, 60.0])),
        cdTo=core.pose([0.0, 0.0, 0.55], [0.0, 0.0, 0.0]),
        camera=_camera(),
        # moments: the 60 degrees about the axis are seen as -30 (modulo 90): the run ends with
        # e = 0 at the pose 90 degrees away, which looks the same.
        expected={"moments": "max_time"},
    )


def table1() -> BenchmarkTask:
    """The reproduced paper's Table 1 task (Cervera et al. 2003; after Malis et al. 1999).

    From the paper: the initial and desired camera poses (mm and degrees, converted in
    `visualservo.paper`). Ours: the 640 x 480, 500 px camera and the 10 cm regular
    tetrahedron (the paper gives neither).
    """
    return BenchmarkTask(
        name="table1",
        source="Cervera et al. 2003, Table 1 (poses); camera and target ours",
        description="large displacement (the Table 1 task of the reproduced paper)",
        target=np.asarray(core.targets.tetrahedron(paper.TETRAHEDRON_EDGE_M)),
        cTo=core.inverse(paper.TABLE1_INITIAL_oTc),
        cdTo=core.inverse(paper.TABLE1_DESIRED_oTc),
        camera=_camera(),
        expected={
            "ibvs": "converged",
            "points3d": "converged",
            "pose_fp": "converged",
            "moments": "converged",
        },
    )


def table2() -> BenchmarkTask:
    """The reproduced paper's Table 2 task (Cervera et al. 2003).

    From the paper: the initial and desired camera poses ("-626-50" read as (-6, 26, -50)
    degrees). Ours: the 640 x 480, 500 px camera and the 10 cm regular tetrahedron.
    """
    return BenchmarkTask(
        name="table2",
        source="Cervera et al. 2003, Table 2 (poses); camera and target ours",
        description="the target ends about 26 deg off axis (the Table 2 task)",
        target=np.asarray(core.targets.tetrahedron(paper.TETRAHEDRON_EDGE_M)),
        cTo=core.inverse(paper.TABLE2_INITIAL_oTc),
        cdTo=core.inverse(paper.TABLE2_DESIRED_oTc),
        camera=_camera(),
        expected={"pose_fp": "converged", "pbvs": "converged", "moments": "converged"},
    )


def stereo_experiment() -> BenchmarkTask:
    """The reproduced paper's stereo task (Section 4.2), on the PA-10 as in the reproduction.

    From the paper: the rig (fu = 300, fv = 450 px, 200 x 200, baseline 0.118 m), the 11 cm
    square, the size of the motion (rotation (72, 57, 50) deg, 250 mm). Ours (the
    reproduction's reading, `visualservo.paper.experiments.stereo_motion`): the direction of the
    motion, the rig 0.1 m in front of the flange (eTc), the PA-10 at home at the start. Every
    scheme sees through the rig (points3d from triangulation).
    """
    setup = StereoSetup()
    motion = stereo_motion(setup)
    rig = paper.stereo_rig()
    return BenchmarkTask(
        name="stereo_experiment",
        source="Cervera et al. 2003, Section 4.2 (rig, target, motion size); direction ours",
        description="the stereo task of the reproduced paper (PA-10 at home, rig on the flange)",
        target=np.asarray(targets.square(paper.STEREO_SQUARE_SIDE_M, center=True), dtype=float),
        cTo=np.asarray(motion["cTo"], dtype=float),
        cdTo=np.asarray(motion["cdTo"], dtype=float),
        camera=rig.camera,
        baseline=rig.baseline,
        eTc=setup.eTc(),
        sensor="rig",
        pa10_start="home",
        rig_model=rig,
        expected={"stereo_ibvs": "converged", "points3d": "converged"},
    )


#: Every named task: {name: factory}. The factories take the documented keyword parameters.
TASKS = {
    "chaumette_rotation_180": chaumette_rotation_180,
    "chaumette_local_minimum": chaumette_local_minimum,
    "chaumette_pbvs_field_of_view": chaumette_pbvs_field_of_view,
    "gans_optical_axis_rotation": gans_optical_axis_rotation,
    "gans_optical_axis_translation": gans_optical_axis_translation,
    "gans_rotation_parallel_to_image": gans_rotation_parallel_to_image,
    "gans_combined": gans_combined,
    "gans_general": gans_general,
    "table1": table1,
    "table2": table2,
    "stereo_experiment": stereo_experiment,
}


def get_task(name: str, **parameters) -> BenchmarkTask:
    """The task `name` of `TASKS`, built with `parameters`; ValueError naming ``task``."""
    if name not in TASKS:
        raise ValueError(f"task: unknown task '{name}'; valid: {', '.join(TASKS)}")
    return TASKS[name](**parameters)


#: Columns of the scoreboard (`score`), SI units except pixels; None where a metric does not
#: apply (time to converge of a failed run, joint figures without a robot).
SCORE_FIELDS = (
    "task",
    "scheme",
    "platform",
    "status",
    "converged",
    "time_to_converge_s",
    "path_ratio",
    "max_camera_excursion_m",
    "max_retreat_m",
    "image_path_px",
    "max_feature_excursion_px",
    "min_border_distance_px",
    "max_joint_excursion",
    "min_joint_limit_distance",
    "peak_linear_speed_m_s",
    "peak_angular_speed_deg_s",
    "final_translation_error_m",
    "final_rotation_error_deg",
    "converged_late_s",
    "note",
    "literature",
    "agrees_with_literature",
)

#: Status of a run whose error vanished at a pose that looks like the goal (`lookalike`): the
#: final pose is the desired one composed with a symmetry of the target, not the desired one.
LOOKALIKE_STATUS = "converged_lookalike"

#: A run that ends ``max_time`` is run again with this many times the time budget; the
#: scoreboard's ``converged_late_s`` is its time to converge (None if it still does not).
LATE_BUDGET_FACTOR = 4.0


def lookalike(cTo, task: BenchmarkTask, tolerance_m: float = 1e-3) -> bool:
    """True if the object pose `cTo` (4, 4) shows the target as at the goal, up to a symmetry.

    S = cdTo^-1 cTo is the rigid motion of the object frame between the goal and `cTo`: the
    camera sees the same point set when S maps the target onto itself (each moved point within
    `tolerance_m`, metres, of a target point), as the square's quarter turns do. The identity
    (the goal itself, S within `tolerance_m` of the identity on every point) is not a look-alike.
    """
    target = np.asarray(task.target, dtype=float)
    S = np.asarray(core.inverse(task.cdTo)) @ np.asarray(cTo, dtype=float)
    moved = target @ S[:3, :3].T + S[:3, 3]
    if np.max(np.linalg.norm(moved - target, axis=1)) <= tolerance_m:
        return False  # the goal, not a look-alike
    distance = np.linalg.norm(moved[:, None, :] - target[None, :, :], axis=2)
    return bool(np.all(distance.min(axis=1) <= tolerance_m))


def gantry_goal_joints(task: BenchmarkTask) -> tuple:
    """(q, reachable): the gantry joints (6,) at the task's goal, started at q = 0, and whether
    some wrist branch of them lies within the default limits (wrist +-170 deg each).

    The goal end-effector pose is bTe* = bTe(0) eTc c0Tc* eTc^-1 with c0Tc* = cTo cdTo^-1; the
    Z-Y-X wrist reaches it as (yaw, pitch, roll) or (yaw + pi, pi - pitch, roll + pi).
    """
    gantry = core.CartesianGantry()
    eTc = np.eye(4) if task.eTc is None else np.asarray(task.eTc, dtype=float)
    motion = np.asarray(task.cTo) @ np.asarray(core.inverse(task.cdTo))
    goal = np.asarray(gantry.bTe) @ eTc @ motion @ np.asarray(core.inverse(eTc))
    q = np.asarray(gantry.inverse_kinematics(goal), dtype=float)
    limits = core.CartesianGantry.default_limits()
    lower, upper = np.asarray(limits.lower, dtype=float), np.asarray(limits.upper, dtype=float)
    other = q.copy()
    other[3:] = q[3:] + np.array([math.pi, 0.0, math.pi])
    other[4] = math.pi - q[4]
    other[3:] = (other[3:] + math.pi) % (2 * math.pi) - math.pi
    for candidate in (q, other):
        if np.all(candidate >= lower) and np.all(candidate <= upper):
            return candidate, True
    return q, False


def score(result, task: BenchmarkTask | None = None) -> dict:
    """The scoreboard metrics of one run (needs its history).

    After Gans et al. 2003: time to converge; maximum camera excursion (largest distance of the
    camera from its initial position, m); maximum feature excursion (largest distance of an
    image point from the principal point, px). Also: the camera path ratio (path length over
    the start-goal distance), the largest retreat (largest increase of the camera-target
    distance over its initial value, m; Chaumette's camera retreat), the mean image path
    length of the points (px), the closest approach of a point to the image border (px,
    negative once outside), the largest joint excursion (max over joints of the range swept,
    as a fraction of the joint's range), the closest approach to a joint limit (fraction of
    the range) and the peak linear (m/s) and angular (deg/s) speeds of the commanded twist.
    A metric that does not apply is None (docs/conventions.md, "Missing measurements and
    metrics that do not apply"): the time to converge and the path ratio of a run that did not
    converge, the motion metrics of a run that ended at its first sample, the
    joint figures without a robot (or without finite limits), the metrics of
    ``SimulationResult.metrics`` that are None.

    Parameters
    ----------
    result : SimulationResult
        A run with ``record_history=True``.
    task : BenchmarkTask, optional
        Gives the principal point for the feature excursion (default: the image centre).
    """
    if result.samples == 0 or result.t is None or len(result.t) == 0:
        raise ValueError("result: needs a run with record_history=True")
    wTc = np.asarray(result.wTc)
    cTo = np.asarray(result.cTo)
    pixels = np.asarray(result.pixels)
    velocity = np.asarray(result.velocity)
    m = result.metrics
    positions = wTc[:, :3, 3]
    distance = np.linalg.norm(cTo[:, :3, 3], axis=1)
    if task is not None:
        centre = np.array([task.camera.cx, task.camera.cy])
    else:
        centre = np.asarray(result.image_size, float) / 2.0
    steps = np.linalg.norm(np.diff(pixels, axis=0), axis=2) if len(pixels) > 1 else np.zeros(1)
    row = {
        "scheme": result.scheme,
        "status": result.status,
        "converged": bool(result.converged),
        "time_to_converge_s": _number(m["time_to_converge"]),
        "path_ratio": _number(m["path_ratio"]),
        "max_camera_excursion_m": float(np.max(np.linalg.norm(positions - positions[0], axis=1))),
        "max_retreat_m": float(max(0.0, np.max(distance - distance[0]))),
        "image_path_px": float(np.mean(np.sum(steps, axis=0))),
        "max_feature_excursion_px": float(np.max(np.linalg.norm(pixels - centre, axis=2))),
        "min_border_distance_px": _number(m["min_border_distance"]),
        "max_joint_excursion": None,
        "min_joint_limit_distance": _number(m["min_joint_limit_distance"]),
        "peak_linear_speed_m_s": float(np.max(np.linalg.norm(velocity[:, :3], axis=1))),
        "peak_angular_speed_deg_s": float(
            np.degrees(np.max(np.linalg.norm(velocity[:, 3:], axis=1)))
        ),
        "final_translation_error_m": float(m["final_translation_error"]),
        "final_rotation_error_deg": float(np.degrees(m["final_rotation_error"])),
        "converged_late_s": None,
        "note": None,
    }
    if not result.converged:
        # A path that did not reach the goal has no ratio to the straight start-goal distance
        # (0.0 for a run that stopped at once would read as the best path).
        row["path_ratio"] = None
    if len(result.t) <= 1:  # ended before its first motion: the motion metrics do not apply
        for key in _MOTION_FIELDS:
            row[key] = None
    if task is not None and result.status == "max_time" and _error_vanished(result):
        if lookalike(cTo[-1], task):
            row["status"] = LOOKALIKE_STATUS
            row["note"] = "e = 0 at a pose that looks like the goal (a symmetry of the target)"
    if result.q is not None:
        q = np.asarray(result.q)
        lower, upper = (np.asarray(v) for v in result.joint_limits)
        finite = np.isfinite(upper - lower)  # joints with a finite range only
        if finite.any():
            row["max_joint_excursion"] = float(
                np.max((q.max(axis=0) - q.min(axis=0))[finite] / (upper - lower)[finite])
            )
    return row


#: The metrics of the camera's and image's motion: None for a run that ended before moving.
_MOTION_FIELDS = (
    "max_camera_excursion_m",
    "max_retreat_m",
    "image_path_px",
    "max_feature_excursion_px",
    "max_joint_excursion",
    "peak_linear_speed_m_s",
    "peak_angular_speed_deg_s",
)


def _error_vanished(result, relative: float = 1e-6) -> bool:
    """True if the run's last error e is zero to `relative` of its largest norm (or of 1)."""
    e = np.asarray(result.error, dtype=float)
    if e.ndim != 2 or len(e) == 0:
        return False
    norms = np.linalg.norm(e, axis=1)
    return bool(norms[-1] <= relative * max(1.0, float(norms.max())))


def _converged_late(task, scheme, platform, options):
    """Time to converge (s) with `LATE_BUDGET_FACTOR` times the budget; None if it does not."""
    budget = options.get("max_time", DEFAULT_OPTIONS["max_time"]) * LATE_BUDGET_FACTOR
    late = dict(options, max_time=budget, record_history=False)
    result = task.simulate(scheme, platform, **late)
    return _number(result.metrics["time_to_converge"]) if result.converged else None


def _gantry_note(q) -> str:
    """Why no scheme can reach the goal on the gantry: the wrist joints beyond +-170 deg."""
    names = ("yaw", "pitch", "roll")
    beyond = [
        f"{names[i]} {math.degrees(q[3 + i]):.0f} deg"
        for i in range(3)
        if abs(math.degrees(q[3 + i])) > 170.0
    ]
    return "goal outside the gantry's +-170 deg wrist: " + ", ".join(beyond)


def _number(value):
    """A metric as a float, None where it does not apply."""
    return None if value is None else float(value)


def run(schemes=SCHEMES, tasks=None, platforms=PLATFORMS, progress=None, **options) -> list[dict]:
    """Every scheme on every task and platform; returns the scoreboard rows (`SCORE_FIELDS`).

    Parameters
    ----------
    schemes : sequence of str
        Names of `SCHEMES` (or of `simulate`).
    tasks : sequence of str or BenchmarkTask, optional
        Default: every task of `TASKS` with its default parameters.
    platforms : sequence of {'free', 'gantry', 'pa10', 'panda_mujoco'}
        'panda_mujoco': the MuJoCo Panda (``visualservo.sim._suite_platform``), opt-in.
    progress : callable(done, total, message), optional
    **options
        Keywords of `simulate` that replace `DEFAULT_OPTIONS` in every run.
    """
    from .sim import _suite_platform  # the MuJoCo Panda (pip install "visualservo[mujoco]")

    for s in schemes:
        parse_scheme(s)
    for p in platforms:
        if p != _suite_platform.PLATFORM:
            platform_robot(p)
    built = [get_task(t) if isinstance(t, str) else t for t in (tasks or TASKS)]
    rows = []
    total = len(built) * len(schemes) * len(platforms)
    for task in built:
        for platform in platforms:
            for scheme in schemes:
                if progress is not None:
                    progress(len(rows), total, f"{task.name} {platform} {scheme}")
                try:
                    if platform == _suite_platform.PLATFORM:
                        row = _suite_platform.run_row(task, scheme, SCORE_FIELDS, **options)
                    else:
                        result = task.simulate(scheme, platform, **options)
                        row = score(result, task)
                except ValueError as error:  # e.g. the target not in view of a stereo camera
                    row = dict.fromkeys(SCORE_FIELDS)  # no metric applies
                    row.update(status="invalid_setup", converged=False, error=str(error))
                else:
                    if row["status"] == "max_time":
                        row["converged_late_s"] = _converged_late(task, scheme, platform, options)
                    if platform == "gantry" and not row["converged"]:
                        q, reachable = gantry_goal_joints(task)
                        if not reachable:
                            row["note"] = _gantry_note(q)
                row.update(task=task.name, scheme=scheme, platform=platform)
                row.update(_literature_columns(task.name, scheme, platform, row["status"]))
                rows.append(row)
    if progress is not None:
        progress(total, total, "done")
    return rows


def _literature_columns(task: str, scheme: str, platform: str, status: str) -> dict:
    """The scoreboard's 'literature' (what is reported, with the reference) and
    'agrees_with_literature' (None where the literature reports nothing)."""
    entry = _task_literature.expected(task, scheme, platform)
    if entry is None:
        return {"literature": None, "agrees_with_literature": None}
    outcome, what, reference = entry
    return {
        "literature": f"{what} ({reference})",
        "agrees_with_literature": _task_literature.agrees(outcome, status),
    }


def _literature_lines(rows) -> list[str]:
    """benchmark.md's comparison with the literature, with the reason of every disagreement
    computed from the run's metrics."""
    lines = [
        "",
        "## Against the literature",
        "",
        "What the papers report for the kind of task (their sizes differ from ours), against the",
        "run; the reason of a disagreement comes from the run's own metrics.",
        "",
        "| task | platform | scheme | expected from the literature | status | agrees | reason |",
        "|---|---|---|---|---|---|---|",
    ]
    agree = total = 0
    for r in rows:
        entry = _task_literature.expected(r["task"], r["scheme"], r["platform"])
        if entry is None:
            continue
        ok = _task_literature.agrees(entry[0], r["status"])
        total += 1
        agree += ok
        reason = "" if ok else _task_literature.disagreement_reason(entry[0], r)
        lines.append(
            f"| {r['task']} | {r['platform']} | {r['scheme']} | {entry[1]} ({entry[2]}) | "
            f"{r['status']} | {'yes' if ok else 'no'} | {reason} |"
        )
    lines += ["", f"{agree} of {total} runs agree with the literature."]
    return lines


_STATUS_COLORS = {
    "converged": "#4daf4a",
    LOOKALIKE_STATUS: "#b3de69",
    "max_time": "#ffff99",
    "left_field_of_view": "#e41a1c",
    "joint_limit": "#ff7f00",
    "diverged": "#984ea3",
    "singular": "#a65628",
    "robot_singular": "#f781bf",
    "estimation_failed": "#999999",
    "invalid_setup": "#ffffff",
}


def _fmt(value, digits=2) -> str:
    if isinstance(value, bool):
        return "yes" if value else "no"
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "-"
    if isinstance(value, float):
        return f"{value:.{digits}f}"
    return str(value)


def _wrap(text: str, width: int = 10) -> str:
    """`text` on lines of at most `width` characters (whole words)."""
    lines = []
    for word in text.split():
        if lines and len(lines[-1]) + 1 + len(word) <= width:
            lines[-1] += " " + word
        else:
            lines.append(word)
    return "\n".join(lines)


def _cell_label(row) -> str:
    """A cell of the figure: the time to converge, or the full status (one word per line)."""
    if row["converged"]:
        return f"{row['time_to_converge_s']:.1f} s"
    label = _wrap(str(row["status"]).replace("_", " "))
    if row.get("converged_late_s") is not None:
        label += f"\n({row['converged_late_s']:.0f} s)"
    return label


def _scoreboard_figure(rows, tasks, schemes, platforms, path_png):
    """The scoreboard figure: one panel per platform, tasks by schemes, coloured by status."""
    plt = require("matplotlib.pyplot")
    lookup = {(r["task"], r["scheme"], r["platform"]): r for r in rows}
    cell_w, cell_h = 0.72, 0.42
    width = cell_w * len(schemes) + 2.9
    height = (cell_h * len(tasks) + 0.5) * len(platforms) + 2.0
    fig, axes = plt.subplots(
        len(platforms), 1, figsize=(width, height), squeeze=False, layout="constrained"
    )
    panels = axes[:, 0]
    for ax, platform in zip(panels, platforms):
        for i, task in enumerate(tasks):
            for j, scheme in enumerate(schemes):
                r = lookup.get((task, scheme, platform))
                if r is None:
                    continue
                colour = _STATUS_COLORS.get(r["status"], "#cccccc")
                ax.add_patch(plt.Rectangle((j, i), 1, 1, facecolor=colour, edgecolor="0.5"))
                ax.text(j + 0.5, i + 0.5, _cell_label(r), ha="center", va="center", fontsize=6.5)
        ax.set_xlim(0, len(schemes))
        ax.set_ylim(len(tasks), 0)
        ax.set_xticks(np.arange(len(schemes)) + 0.5)
        last = ax is panels[-1]
        ax.set_xticklabels(schemes if last else [], rotation=45, ha="right", fontsize=9)
        ax.set_yticks(np.arange(len(tasks)) + 0.5)
        ax.set_yticklabels(tasks, fontsize=9)
        if last:
            ax.set_xlabel("scheme", fontsize=10)
        ax.set_ylabel("task", fontsize=10)
        ax.set_title(f"{platform}: outcome (time to converge, s)", fontsize=10)
    used = dict.fromkeys(r["status"] for r in rows)
    handles = [
        plt.Rectangle((0, 0), 1, 1, facecolor=c, edgecolor="0.5", label=s.replace("_", " "))
        for s, c in _STATUS_COLORS.items()
        if s in used
    ]
    fig.legend(handles=handles, loc="outside lower center", ncol=min(6, len(handles)), fontsize=8)
    fig.savefig(path_png, dpi=150)
    fig.savefig(Path(path_png).with_suffix(".svg"))
    plt.close(fig)


def _scoreboard_html(rows, tasks, schemes, platforms, perturbed=None) -> str:
    """The board as an HTML page: one coloured table per platform, the notes, then the
    perturbed success rates (converged / runs, 95 % Wilson interval) when given."""
    import html

    lookup = {(r["task"], r["scheme"], r["platform"]): r for r in rows}
    parts = [
        "<!DOCTYPE html><html><head><meta charset='utf-8'><title>visualservo scoreboard</title>",
        "<style>body{font-family:sans-serif}table{border-collapse:collapse;margin:1em 0}"
        "td,th{border:1px solid #888;padding:3px 6px;font-size:13px;text-align:center}"
        "th{background:#eee}</style></head><body>",
        "<h1>Classic visual-servoing problems: scoreboard</h1>",
        "<p>Cells: time to converge (s), or the status; in parentheses the time to converge with "
        f"{LATE_BUDGET_FACTOR:g} times the budget of a run that ended max_time. A dashed outline: "
        "the run disagrees with what the literature reports (the reference in the cell's "
        "tooltip; the reasons in benchmark.md).</p>",
    ]
    for platform in platforms:
        parts.append(f"<h2>{html.escape(platform)}</h2><table><tr><th>task</th>")
        parts += [f"<th>{html.escape(s)}</th>" for s in schemes]
        parts.append("</tr>")
        for task in tasks:
            parts.append(f"<tr><th>{html.escape(task)}</th>")
            for scheme in schemes:
                r = lookup.get((task, scheme, platform))
                if r is None:
                    parts.append("<td></td>")
                    continue
                colour = _STATUS_COLORS.get(r["status"], "#cccccc")
                text = _cell_label(r).replace("\n", " ")
                title = r.get("note") or r["status"]
                style = f"background:{colour}"
                if r.get("literature"):
                    title += f"; literature: {r['literature']}"
                    if r.get("agrees_with_literature") is False:
                        style += ";outline:2px dashed #000;outline-offset:-3px"
                        text += " (disagrees with the literature)"
                parts.append(
                    f"<td style='{style}' title='{html.escape(title)}'>{html.escape(text)}</td>"
                )
            parts.append("</tr>")
        parts.append("</table>")
    notes = _notes(rows)
    if notes:
        parts.append("<h2>Notes</h2><ul>")
        parts += [f"<li>{html.escape(f'{p}, {t}: {n}')}</li>" for p, t, n in notes]
        parts.append("</ul>")
    if perturbed:
        names = list(dict.fromkeys(r["scheme"] for r in perturbed))
        parts.append("<h2>Perturbed tasks (converged / runs, Wilson 95 %)</h2><table><tr>")
        parts += ["<th>task</th><th>perturbation</th>"] + [
            f"<th>{html.escape(n)}</th>" for n in names
        ]
        parts.append("</tr>")
        by = {(r["task"], r["perturbation"], r["scheme"]): r for r in perturbed}
        for task, kind in dict.fromkeys((r["task"], r["perturbation"]) for r in perturbed):
            size = by[(task, kind, names[0])]["size"]
            parts.append(f"<tr><th>{html.escape(task)}</th><th>{kind} = {size:g}</th>")
            for n in names:
                r = by.get((task, kind, n))
                if r is None:
                    parts.append("<td></td>")
                    continue
                shade = int(255 - 130 * r["success_rate"])  # greener with the rate
                parts.append(
                    f"<td style='background:rgb({shade},255,{shade})' title='{r['statuses']}'>"
                    f"{r['converged']}/{r['runs']}<br>[{r['wilson_low']:.2f}, "
                    f"{r['wilson_high']:.2f}]</td>"
                )
            parts.append("</tr>")
        parts.append("</table>")
    parts.append("</body></html>")
    return "\n".join(parts)


def _notes(rows) -> list:
    """(platform, task, note) once each; a look-alike note names its scheme."""
    out = set()
    for r in rows:
        if r.get("note"):
            note = f"{r['scheme']}: {r['note']}" if r["status"] == LOOKALIKE_STATUS else r["note"]
            out.add((r["platform"], r["task"], note))
    return sorted(out)


def _partitioned_onset(partitioned) -> str:
    """The first angle whose sideways swing exceeds 100 times the offset, as a sentence."""
    over = [r for r in partitioned if r["offset_sideways_m"] > 100 * r["offset_m"] > 0]
    if not over:
        return "No angle run swings the camera sideways by more than 100 times the offset."
    first = min(over, key=lambda r: r["angle_deg"])
    below = [r["angle_deg"] for r in partitioned if r["angle_deg"] < first["angle_deg"]]
    failed = [r["angle_deg"] for r in partitioned if r["offset_status"] != "converged"]
    text = (
        f"Onset: the swing exceeds 100 times the offset from {first['angle_deg']:g} deg"
        + (f" (not at {max(below):g} deg)" if below else "")
        + "."
    )
    if failed:
        text += f" The run no longer converges from {min(failed):g} deg."
    return text + " The law's docstring (`PartitionedIbvsFeatures`) states the limit."


def _perturbed_lines(perturbed) -> list[str]:
    """The perturbed section of benchmark.md: success counts with Wilson intervals."""
    lines = [
        "",
        "## Perturbed tasks",
        "",
        "Each kind of perturbation alone (`visualservo.perturbations`), free-flying, one seeded",
        "variant per seed; cells: converged / runs and the 95 % Wilson interval of the rate.",
        "",
    ]
    schemes = list(dict.fromkeys(r["scheme"] for r in perturbed))
    lines.append("| task | perturbation | " + " | ".join(schemes) + " |")
    lines.append("|" + "---|" * (len(schemes) + 2))
    lookup = {(r["task"], r["perturbation"], r["scheme"]): r for r in perturbed}
    for task, kind in dict.fromkeys((r["task"], r["perturbation"]) for r in perturbed):
        size = lookup[(task, kind, schemes[0])]["size"]
        cells = []
        for s in schemes:
            r = lookup.get((task, kind, s))
            cells.append(
                "-"
                if r is None
                else f"{r['converged']}/{r['runs']} [{r['wilson_low']:.2f}, {r['wilson_high']:.2f}]"
            )
        lines.append(f"| {task} | {kind} = {size:g} | " + " | ".join(cells) + " |")
    return lines


def write_report(rows: list[dict], out_dir, perturbed=None, partitioned=None) -> list[str]:
    """Write the scoreboard (CSV, PNG, SVG, HTML) and benchmark.md to `out_dir`; return the names.

    The figure has one panel per platform: tasks by schemes, coloured by outcome, labelled with
    the time to converge (s) or the full status. The report lists, per task, which schemes solve
    it on which platform, the notes (look-alike poses, the gantry's wrist range), the full
    table, and the perturbed success rates when given.

    Parameters
    ----------
    rows : list of dict
        `run`'s rows.
    out_dir : str or Path
    perturbed : list of dict, optional
        `visualservo.perturbations.run_perturbed`'s rows (written to perturbed.csv too).
    partitioned : list of dict, optional
        `visualservo.perturbations.partitioned_lateral_offset`'s rows.
    """
    matplotlib = require("matplotlib")

    matplotlib.use("Agg")
    pd = require("pandas")

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    frame = pd.DataFrame(rows)
    columns = [c for c in SCORE_FIELDS if c in frame.columns]
    frame[columns].to_csv(out / "scoreboard.csv", index=False)
    tasks = list(dict.fromkeys(frame["task"]))
    schemes = list(dict.fromkeys(frame["scheme"]))
    platforms = list(dict.fromkeys(frame["platform"]))
    files = ["scoreboard.csv", "scoreboard.png", "scoreboard.svg", "scoreboard.html"]
    _scoreboard_figure(rows, tasks, schemes, platforms, out / "scoreboard.png")
    (out / "scoreboard.html").write_text(
        _scoreboard_html(rows, tasks, schemes, platforms, perturbed)
    )
    lookup = {(r["task"], r["scheme"], r["platform"]): r for r in rows}

    lines = [
        "# Classic visual-servoing problems: scoreboard",
        "",
        "Every scheme on every task of `visualservo.tasks` (tasks of Chaumette 1998, Gans,",
        "Hutchinson and Corke 2003, and the reproduced paper's Tables 1 and 2; the docstrings say",
        "which values are the papers' and which are ours), free-flying and on the robots, no",
        "noise, true 3D data. ![scoreboard](scoreboard.png) (also scoreboard.html).",
        "",
        f"`{LOOKALIKE_STATUS}`: the error vanished at a pose that is the goal composed with a",
        "symmetry of the target (the square's quarter turns): the camera sees the goal image but",
        "is not at the goal. `converged_late_s`: a run that ended `max_time`, run again with",
        f"{LATE_BUDGET_FACTOR:g} times the budget, converges after that many seconds (slow, not",
        "failing).",
        "",
        "## Which scheme solves which problem",
        "",
    ]
    for task in tasks:
        built = get_task(task) if task in TASKS else None
        header = f"- **{task}**" + (f" ({built.description}; {built.source})" if built else "")
        lines.append(header + ":")
        for platform in platforms:
            solved = [
                s for s in schemes if lookup.get((task, s, platform), {}).get("converged", False)
            ]
            failed = [
                f"{s} ({lookup[(task, s, platform)]['status']})"
                for s in schemes
                if (task, s, platform) in lookup and s not in solved
            ]
            lines.append(
                f"  - {platform}: solved by {', '.join(solved) or 'none'}"
                + (f"; fails: {', '.join(failed)}" if failed else "")
            )
    lines += _literature_lines(rows)
    notes = _notes(rows)
    if notes:
        lines += ["", "## Notes", ""]
        lines += [f"- {p}, {t}: {n}" for p, t, n in notes]
    if partitioned:
        lines += [
            "",
            "## Partitioned IBVS with the target off the rotation axis",
            "",
            "A rotation about the optical axis (`gans_optical_axis_rotation`) with the target",
            "shifted sideways: the largest sideways camera excursion and the outcome.",
            "",
            "| angle (deg) | offset (mm) | centred: status | sideways (m) | offset: status "
            "| sideways (m) | time (s) |",
            "|---|---|---|---|---|---|---|",
        ]
        for r in partitioned:
            lines.append(
                f"| {r['angle_deg']:g} | {1000 * r['offset_m']:g} | {r['centred_status']} | "
                f"{r['centred_sideways_m']:.3f} | {r['offset_status']} | "
                f"{r['offset_sideways_m']:.3f} | {_fmt(r['offset_time_s'], 1)} |"
            )
        lines += ["", _partitioned_onset(partitioned)]
    if perturbed:
        pd.DataFrame(perturbed).to_csv(out / "perturbed.csv", index=False)
        files.append("perturbed.csv")
        lines += _perturbed_lines(perturbed)
    lines += ["", "## Scoreboard", ""]
    shown = [c for c in columns if c not in ("converged", "note", "literature")]
    lines.append("| " + " | ".join(shown) + " |")
    lines.append("|" + "---|" * len(shown))
    for r in rows:
        lines.append("| " + " | ".join(_fmt(r.get(c)) for c in shown) + " |")
    lines += [
        "",
        "Units: s, m, px, deg/s; joint figures are fractions of the joint's range; '-' where a",
        "metric does not apply (a run that did not converge has no time to converge).",
        "",
    ]
    (out / "benchmark.md").write_text("\n".join(lines))
    files.append("benchmark.md")
    return files
