"""The reproduction's robustness section (experiments._robustness): campaigns of the paper's
three experiments under calibration errors and noise, with intervals and verdicts."""

import matplotlib
import pandas as pd
import pytest
from visualservo import campaign
from visualservo.paper.experiments import _robustness as R

matplotlib.use("Agg")


def rows(*cells):
    return [dict(level=level, rate_low=low, rate_high=high) for level, low, high in cells]


def test_verdicts_order_levels_by_magnitude():
    # Distortion levels are negative (k1 = -0.1, -0.3): the smaller error is -0.1.
    cells = rows((-0.3, 0.0, 0.04), (-0.1, 0.0, 0.04), (0.0, 0.96, 1.0))
    assert R.holds_up_to(cells) == (0.0, -0.1)
    assert R.verdict(cells, "k1") == "holds up to 0 k1, fails from -0.1 k1"


def test_verdicts_from_the_intervals():
    assert R.holds_up_to(rows((0, 0.95, 1), (1, 0.92, 1), (2, 0.5, 0.8))) == (1, 2)
    assert R.verdict(rows((0, 0.95, 1), (1, 0.92, 1)), "px") == "holds at every level tested"
    # 8 of 8 successes: the interval [0.68, 1] straddles 0.9, nothing is decided.
    low, high = campaign.wilson_interval(8, 8)
    assert R.verdict(rows((0, low, high)), "px").startswith("undecided")
    assert R.holds_up_to(rows((0, 0.95, 1), (1, 0.7, 1), (2, 0.0, 0.3))) == (0, 2)
    # 35 of 35 is the smallest all-success sample whose lower bound reaches 0.9.
    assert campaign.wilson_interval(35, 35)[0] >= R.CONFIDENT_RATE
    assert campaign.wilson_interval(34, 34)[0] < R.CONFIDENT_RATE


def test_campaigns_use_the_experiments_setups():
    chosen = R.campaigns(seeds=3, quick=True)
    assert set(chosen) == {"pixels_and_depth", "object_pose", "stereo"}
    mono = chosen["pixels_and_depth"]
    assert mono.options["three_d"] == "estimated" and mono.options["rate_3d"] == 12.5
    assert mono.tasks[0].robot == "gantry" and mono.tasks[0].base.name == "table1"
    stereo = chosen["stereo"]
    assert stereo.tasks[0].robot == "pa10" and stereo.tasks[0].base.sensor == "rig"
    kwargs = stereo._base_kwargs("points3d", stereo.tasks[0])
    assert "rig" in kwargs and "camera" not in kwargs  # points3d from triangulation
    assert {p.kind for p in stereo.perturbations} >= {"stereo_baseline", "hand_eye_rotation"}


def test_a_small_robustness_run_and_its_section(tmp_path):
    results = R.run(seeds=3, quick=True)
    files, lines = R.write(tmp_path, results)
    table = pd.read_csv(tmp_path / "robustness.csv")
    assert set(table["experiment"]) == set(results)
    assert (table["runs"] == 3).all()
    for r in table.itertuples():
        assert (r.rate_low, r.rate_high) == pytest.approx(
            campaign.wilson_interval(r.converged, r.runs)
        )
    text = "\n".join(lines)
    assert text.startswith("## 5. Calibration errors (section 3.5 and the abstract)")
    # How far the statements hold: one verdict per (experiment, error) for the image-based
    # scheme, one per (experiment, scheme, error) for the others.
    summary_line = next(line for line in lines if line.startswith("**How far the statements"))
    n_exp = len(results)
    n_err = len(R.CALIBRATION_ERRORS)
    n_3d = sum(len(set(s["scheme"]) & set(R.THREE_D_SCHEMES)) for _, s in results.values()) * n_err
    assert f"of {n_exp * n_err} (experiment, error) cases" in summary_line
    assert f"of {n_3d} cases" in summary_line
    assert "Classic PBVS, for comparison: " in summary_line
    # The rig has no distortion model: no stereo cell is an invalid setup.
    stereo = table[table["experiment"] == "stereo"]
    assert "distortion" not in set(stereo["perturbation"])
    assert not stereo["statuses"].str.contains("invalid_setup").any()
    for f in files:
        assert (tmp_path / f).stat().st_size > 0
        if f.endswith(".png"):
            assert f"({f})" in text


def test_stereo_campaign_starts_the_pa10_at_home_as_the_experiment():
    import numpy as np
    import visualservo as vs

    c = R.campaigns(seeds=2, quick=True)["stereo"]
    task = next(t for t in c.tasks if t.name == "stereo_motion")
    np.testing.assert_array_equal(task.base.pa10_q0(), np.asarray(vs.Pa10Arm.home()))
