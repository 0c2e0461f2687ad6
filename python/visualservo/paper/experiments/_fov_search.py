"""The seeded search behind the supplementary Table 2 task (where PBVS loses the target).

On the Table 2 task PBVS never loses the target in the swept settings (report section 3). To
show the paper's Fig. 9 outcome at all, random tasks of the same kind are drawn and run: the
fraction of them where PBVS leaves the field of view while image points and the pose in F_p
converge says how special that outcome is.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from ... import _core as core
from .._setups import FOV_CASE_FOCAL_PX, MonocularSetup, desired_border_distance
from ._sweeps import wilson_interval

#: Search parameters: the camera starts 0.6 m in front of the target, looking at it. The
#: desired camera looks at the target from a distance uniform in 0.3-0.8 m, from a direction up
#: to 75 deg off the initial optical axis (uniform on that cap), its optical axis up to 12 deg
#: off the target centre and a roll uniform in [-180, 180) deg.
FOV_SEARCH_SEED = 2003
FOV_SEARCH_COUNT = 300
FOV_SEARCH_MARGIN_PX = 30.0
FOV_SEARCH_START = core.pose([0.0, 0.0, 0.6], [0.0, 0.0, 0.0])
FOV_SEARCH_DISTANCE_M = (0.3, 0.8)
FOV_SEARCH_CAP_DEG = 75.0
FOV_SEARCH_AIM_DEG = 12.0


def fov_search(
    setup: MonocularSetup | None = None,
    count: int = FOV_SEARCH_COUNT,
    seed: int = FOV_SEARCH_SEED,
    threads: int = 0,
) -> dict:
    """Draw `count` random tasks and run PBVS, IBVS and the pose in F_p on each.

    Criterion: a candidate is *admissible* when the whole target is at least
    FOV_SEARCH_MARGIN_PX inside the desired image (it is centred in the initial one); it is a
    *PBVS field-of-view case* when PBVS ends 'left_field_of_view' there while IBVS and the pose
    in F_p both converge. Same gantry, sensing, noise and tolerances as the experiments, with
    the 800 px camera of FOV_CASE_TASK.

    Returns
    -------
    dict
        'count', 'admissible', 'pbvs_lost' (PBVS 'left_field_of_view' among the admissible),
        'fov_cases' (the criterion), their Wilson 95 % intervals as fractions of the admissible
        ('pbvs_lost_interval', 'fov_cases_interval'), and 'seed', 'margin_px'.
    """
    base = replace(setup or MonocularSetup(), focal_px=FOV_CASE_FOCAL_PX)
    camera, target = base.camera(), base.target()
    rng = np.random.default_rng(seed)
    desired = []
    for _ in range(count):
        cos_cap = math.cos(math.radians(FOV_SEARCH_CAP_DEG))
        cz = rng.uniform(cos_cap, 1.0)
        phi = rng.uniform(-math.pi, math.pi)
        direction = np.array([math.sqrt(1 - cz * cz) * math.cos(phi), math.sqrt(1 - cz * cz) *
                              math.sin(phi), cz])  # fmt: skip
        centre = (
            -rng.uniform(*FOV_SEARCH_DISTANCE_M) * direction
        )  # camera centre in the object frame
        z = -centre / np.linalg.norm(centre)
        tilt = rng.normal(size=3)
        tilt -= (tilt @ z) * z
        tilt *= math.radians(rng.uniform(0.0, FOV_SEARCH_AIM_DEG)) / max(
            np.linalg.norm(tilt), 1e-300
        )
        z = core.rotation(tilt) @ z
        x = np.cross([0.0, 1.0, 0.0], z)
        x /= np.linalg.norm(x)
        oRcd = np.c_[x, np.cross(z, x), z] @ core.rotation([0.0, 0.0, rng.uniform(-np.pi, np.pi)])
        oTcd = np.eye(4)
        oTcd[:3, :3], oTcd[:3, 3] = oRcd, centre
        cdTo = core.inverse(oTcd)
        border = desired_border_distance(target, cdTo, camera)
        if border is not None and border >= FOV_SEARCH_MARGIN_PX:
            desired.append(cdTo)
    kwargs = base.kwargs()
    statuses = {}
    for scheme in ("pbvs", "ibvs", "pose_fp"):
        if not desired:
            statuses[scheme] = []
            continue
        out = core.simulate_many(
            scheme, target, [FOV_SEARCH_START] * len(desired), desired, threads=threads, **kwargs
        )
        statuses[scheme] = list(out["status"])
    n = len(desired)
    lost = [s == "left_field_of_view" for s in statuses["pbvs"]]
    cases = [
        lost[k] and statuses["ibvs"][k] == "converged" and statuses["pose_fp"][k] == "converged"
        for k in range(n)
    ]
    return {
        "count": count,
        "seed": seed,
        "margin_px": FOV_SEARCH_MARGIN_PX,
        "start_distance_m": float(FOV_SEARCH_START[2, 3]),
        "distance_m": list(FOV_SEARCH_DISTANCE_M),
        "cap_deg": FOV_SEARCH_CAP_DEG,
        "aim_deg": FOV_SEARCH_AIM_DEG,
        "admissible": n,
        "pbvs_lost": int(sum(lost)),
        "fov_cases": int(sum(cases)),
        "pbvs_lost_interval": wilson_interval(int(sum(lost)), n),
        "fov_cases_interval": wilson_interval(int(sum(cases)), n),
    }
