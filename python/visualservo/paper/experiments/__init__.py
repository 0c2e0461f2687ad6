"""The experiments of the paper's Section 4, in simulation, with sensitivity sweeps.

Each experiment function returns its runs (`SimulationResult`, full history); ``reproduce``
runs them all and writes figures (PNG and SVG), ``summary.csv``, ``summary.json``, one CSV per
sweep and ``report.md``.

Experiments (Cervera et al., IJRR 2003, Section 4):

1. `pixels_and_depth` (Table 1, Figs. 2-3): tetrahedron, monocular eye-in-hand camera on the
   Cartesian gantry; schemes 'ibvs', 'ibvs_depth', 'points3d'.
2. `stereo` (Figs. 4-8): the PA-10 arm with the stereo rig of Section 4.2; schemes
   'stereo_ibvs' (lambda 0.5 and 0.1), 'points3d' (3D points triangulated from the noisy pixels)
   and 'stereo_disparity'.
3. `object_pose` (Table 2, Figs. 9-10): tetrahedron, monocular gantry; schemes 'pbvs', 'ibvs',
   'pose_fp'.

Documented defaults for what the paper does not give (`MonocularSetup`, `StereoSetup`):

- monocular camera: 640 x 480 px, focal length 500 px, principal point at the centre
  (horizontal field of view 65 deg); tetrahedron of edge 0.1 m centred on its centroid (the
  object frame); gantry travel +-1 m on each prismatic joint, wrist +-170 deg, started at q = 0;
- monocular sensing: 2D features at 25 Hz (every 0.04 s control step), 3D features at 12.5 Hz
  from POSIT on the measured pixels (``three_d='estimated'``, every scheme, also the depths of
  'ibvs'), pixels with uniform noise +-0.5 px then quantized to 1 px;
- convergence tolerances 5 mm and 0.5 deg on the true camera pose: with 1-px pixels the pose
  is known only to a few mm / tenths of a degree at 0.5 m, so the library's default tolerances
  (0.1 mm, 0.01 deg) would never be met;
- stereo: the rig, noise (+-1 px on u, +-2 px on v, uniform), 1-px quantization and 30 Hz of
  Section 4.2; the rig's cyclopean frame 0.1 m in front of the PA-10 flange (eTc), the arm at its
  home configuration at the start; tolerances 5 mm and 1 deg (the v noise is +-2 px).
- the stereo motion is OUR READING (see `stereo_motion`): the paper gives only its size, a
  rotation (phi, theta, psi) = (72, 57, 50) deg and a 250 mm translation.

Layout: this package is a facade over private modules of one job each, behind these public names:
``visualservo.paper._setups`` (tasks, schemes, `MonocularSetup`, `StereoSetup`) and
``visualservo.paper._stereo_motion`` (our reading of the stereo motion), one level down because the
classic task suite (`visualservo.tasks`) builds on them too; ``_runs`` (the experiments),
``_summary`` (summary rows), ``_sweeps`` (sensitivity sweeps, `wilson_interval`), ``_fov_search``
(the seeded search of tasks where PBVS loses the target), ``_border`` (Table 1's "the object moves
towards the border of the image", measured per scheme over focal length and target size),
``_pose_noise`` (POSIT's pose error from the experiments' pixels, behind the tolerances),
``_stereo_findings``, ``_robustness`` (report section 5: calibration errors), ``_analytic`` (the
closed forms of Sections 2-3 on the runs), ``_figures``, ``_report`` (report.md: the
introduction and the sections in order, one module per section: ``_report_table1``,
``_report_stereo``, ``_report_table2``, ``_report_analytic``, with ``_report_sweeps`` and
``_report_text`` shared by them) and ``_reproduce`` (`reproduce`). Import from
``visualservo.paper.experiments``, never from the private modules.
"""

from .._setups import (
    FOV_CASE_FOCAL_PX,
    FOV_CASE_TASK,
    INFEASIBLE,
    MONOCULAR_SCHEMES,
    STEREO_RUNS,
    TASKS,
    MonocularSetup,
    StereoSetup,
    desired_border_distance,
    gantry,
)
from .._stereo_motion import (
    STEREO_ROTATION_ANGLE,
    STEREO_TRANSLATION_M,
    stereo_candidates,
    stereo_motion,
)
from ._analytic import predicted_paths, rotation_speed_rows
from ._fov_search import fov_search
from ._reproduce import reproduce
from ._runs import object_pose, object_pose_fov_case, pixels_and_depth, run_monocular, stereo
from ._summary import SUMMARY_FIELDS, origin_deviations, summary_row
from ._sweeps import SWEEP_LABELS, SWEEP_VALUES, sweep, sweep_stereo_motions, wilson_interval

__all__ = [
    "FOV_CASE_FOCAL_PX",
    "FOV_CASE_TASK",
    "INFEASIBLE",
    "MONOCULAR_SCHEMES",
    "MonocularSetup",
    "STEREO_ROTATION_ANGLE",
    "STEREO_RUNS",
    "STEREO_TRANSLATION_M",
    "SUMMARY_FIELDS",
    "SWEEP_LABELS",
    "SWEEP_VALUES",
    "StereoSetup",
    "TASKS",
    "desired_border_distance",
    "fov_search",
    "gantry",
    "object_pose",
    "object_pose_fov_case",
    "origin_deviations",
    "pixels_and_depth",
    "predicted_paths",
    "reproduce",
    "rotation_speed_rows",
    "run_monocular",
    "stereo",
    "stereo_candidates",
    "stereo_motion",
    "summary_row",
    "sweep",
    "sweep_stereo_motions",
    "wilson_interval",
]
