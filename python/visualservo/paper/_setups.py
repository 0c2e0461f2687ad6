"""Setups: the tasks of Tables 1 and 2, the schemes each experiment compares, and the
parameters of the monocular and stereo experiments (`MonocularSetup`, `StereoSetup`)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .. import _core as core
from .. import paper, targets

#: Schemes of each experiment, in the paper's order.
MONOCULAR_SCHEMES = {
    "pixels_and_depth": ("ibvs", "ibvs_depth", "points3d"),
    "object_pose": ("pbvs", "ibvs", "pose_fp"),
}
#: Stereo runs: (label, scheme, gain).
STEREO_RUNS = (
    ("stereo_ibvs", "stereo_ibvs", 0.5),
    ("stereo_ibvs_lambda0.1", "stereo_ibvs", 0.1),
    ("points3d", "points3d", 0.5),
    ("stereo_disparity", "stereo_disparity", 0.5),
)
#: The tasks of Tables 1 and 2 as (cTo, cdTo), object pose in the initial / desired camera.
TASKS = {
    "pixels_and_depth": (
        core.inverse(paper.TABLE1_INITIAL_oTc),
        core.inverse(paper.TABLE1_DESIRED_oTc),
    ),
    "object_pose": (core.inverse(paper.TABLE2_INITIAL_oTc), core.inverse(paper.TABLE2_DESIRED_oTc)),
}
#: simulate's default convergence tolerances (SimulationOptions in
#: cpp/include/visualservo/simulation/simulation_options.hpp): 0.1 mm and 0.01 deg.
LIBRARY_TOLERANCES = {"tolerance_translation": 1e-4, "tolerance_rotation": math.radians(0.01)}
#: Status of a sweep cell whose desired view does not hold the whole target (no task).
INFEASIBLE = "infeasible"


@dataclass(frozen=True)
class MonocularSetup:
    """Parameters of a monocular experiment (defaults: see the module docstring).

    Lengths in metres, angles in degrees, rates in Hz, pixels in px.
    """

    focal_px: float = paper.MONOCULAR_FOCAL_PX
    image_size: tuple = paper.MONOCULAR_IMAGE_SIZE
    edge_m: float = paper.TETRAHEDRON_EDGE_M
    travel_m: float = 1.0
    wrist_deg: float = 170.0
    gain: float = 0.5
    dt: float = 0.04
    rate_2d: float = 25.0
    rate_3d: float = 12.5
    noise_px: float = 0.5
    quantization: float = 1.0
    tolerance_translation: float = 5e-3
    tolerance_rotation_deg: float = 0.5
    max_time: float = 40.0
    seed: int = 1
    #: Measurement delay in control steps: 0, or 1 (the pixels reach the controller one step
    #: late, as on a platform with image-processing latency).
    delay: float = 0.0

    def camera(self) -> core.Camera:
        return paper.monocular_camera(self.focal_px, self.image_size)

    def target(self) -> np.ndarray:
        return targets.tetrahedron(self.edge_m)

    def robot(self) -> core.CartesianGantry:
        return gantry(self.travel_m, self.wrist_deg)

    def kwargs(self, seed: int | None = None) -> dict:
        """Keywords of `visualservo.simulate` for this setup."""
        return dict(
            camera=self.camera(),
            robot=self.robot(),
            gain=self.gain,
            dt=self.dt,
            rate_2d=self.rate_2d,
            rate_3d=self.rate_3d,
            three_d="estimated",
            quantization=self.quantization,
            noise=core.PixelNoise.uniform(
                self.noise_px, self.noise_px, seed=self.seed if seed is None else seed
            ),
            tolerance_translation=self.tolerance_translation,
            tolerance_rotation=math.radians(self.tolerance_rotation_deg),
            max_time=self.max_time,
            delay=self._delay(),
        )

    def _delay(self) -> bool:
        if self.delay not in (0, 1):
            raise ValueError(f"delay: 0 or 1 control step, got {self.delay!r}")
        return bool(self.delay)


@dataclass(frozen=True)
class StereoSetup:
    """Parameters of the stereo experiment (Section 4.2 and documented defaults)."""

    dt: float = 1.0 / paper.STEREO_RATE_HZ
    noise_px: tuple = paper.STEREO_NOISE_PX
    quantization: float = 1.0
    desired_depth_m: float = 0.5
    camera_offset_m: float = 0.1
    tolerance_translation: float = 5e-3
    tolerance_rotation_deg: float = 1.0
    max_time: float = 60.0
    max_time_slow: float = 150.0
    seed: int = 3
    motion_seed: int = 6
    motion_samples: int = 20000

    def eTc(self) -> np.ndarray:
        return core.pose([0.0, 0.0, self.camera_offset_m], [0.0, 0.0, 0.0])

    def kwargs(self, gain: float, seed: int | None = None) -> dict:
        return dict(
            rig=paper.stereo_rig(),
            robot=core.Pa10Arm(),
            eTc=self.eTc(),
            gain=gain,
            dt=self.dt,
            rate_2d=paper.STEREO_RATE_HZ,
            three_d="estimated",
            quantization=self.quantization,
            noise=core.PixelNoise.uniform(*self.noise_px, seed=self.seed if seed is None else seed),
            tolerance_translation=self.tolerance_translation,
            tolerance_rotation=math.radians(self.tolerance_rotation_deg),
            max_time=self.max_time if gain >= 0.5 else self.max_time_slow,
        )


def gantry(travel_m: float = 1.0, wrist_deg: float = 170.0) -> core.CartesianGantry:
    """The Cartesian gantry with symmetric limits: +-travel_m (m) on x, y, z, +-wrist_deg on
    the three wrist joints, started at q = 0 (the camera at the base origin, looking along z)."""
    upper = np.r_[[travel_m] * 3, np.radians([wrist_deg] * 3)]
    return core.CartesianGantry(lower_limits=-upper, upper_limits=upper)


def desired_border_distance(target, cdTo, camera) -> float:
    """Distance (px) of the target's desired image to the border (negative: not in view; None
    when a point is at or behind the camera: no image, docs/conventions.md)."""
    points = core.transform_points(cdTo, target)
    if np.any(points[:, 2] <= 0):
        return None
    return float(camera.border_distance(camera.project(points)))


#: A task where classic PBVS does lose the target (found by a seeded search, see
#: tests/python/test_simulation.py): an 800 px camera, the target 0.6 m ahead at the start; at
#: the goal the camera is 0.39 m from the target after a 0.47 m move and an 83 deg rotation,
#: with the target well inside the desired image (> 30 px).
FOV_CASE_FOCAL_PX = 800.0
FOV_CASE_TASK = (
    core.pose([0.0, 0.0, 0.6], [0.0, 0.0, 0.0]),
    core.inverse(core.pose([-0.096, -0.292, -0.241], [-0.43, 0.823, 1.109])),
)
