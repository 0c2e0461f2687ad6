"""``visualservo arm``: a short run on the MuJoCo Panda writes its files and reports its end.

The printed final error is checked against the recording's own last true pose; the user's
errors exit with status 2 and an ``error:`` message, a missing MuJoCo names the extra.
"""

from __future__ import annotations

import math
import sys

import numpy as np
import pytest
from visualservo.sim.mujoco import _gl

_gl.choose_backend()  # MUJOCO_GL must be set before MuJoCo is imported
pytest.importorskip("mujoco", reason='MuJoCo is not installed (pip install "visualservo[mujoco]")')

import visualservo as vs  # noqa: E402
from visualservo import cli, runtime  # noqa: E402
from visualservo.sim import arm_demo  # noqa: E402

FILES = ["joints.png", "joints.svg", "errors.png", "errors.svg", "run.gif", "run.parquet"]


def test_a_short_run_writes_its_figures_gif_and_recording(tmp_path, capsys):
    error = _gl.renderer_error()  # the run renders: skip where no headless OpenGL starts
    if error:
        pytest.skip(error)
    out = tmp_path / "arm"
    # Gain 5: the dots task converges in about 22 cycles (0.9 s of simulated time).
    task = "--scheme ibvs --target dots --arm panda --configuration eye_in_hand --gain 5"
    code = cli.main(["arm", *task.split(), "--out", str(out)])
    printed = capsys.readouterr().out
    assert code == 0, printed
    for name in FILES:
        assert (out / name).stat().st_size > 0, name
    assert (out / "joints.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert (out / "run.gif").read_bytes()[:6] == b"GIF89a"
    assert "<svg" in (out / "errors.svg").read_text()[:2000]
    lines = printed.splitlines()
    assert lines[0].startswith("status: converged ("), lines
    # The printed final error is the recording's last true pose against the goal.
    cycles, _ = runtime.read_recording(out / "run.parquet")
    cdTo = arm_demo.default_goal("eye_in_hand")
    dTc = cdTo @ vs.inverse(cycles[-1].true_cTo)
    t_err = np.linalg.norm(dTc[:3, 3])
    r_err = math.degrees(np.linalg.norm(vs.thetau(dTc[:3, :3])))
    assert lines[1] == f"final true pose error: {t_err * 1e3:.3f} mm, {r_err:.3f} deg"
    assert t_err < 1.5e-3 and r_err < 0.4
    assert f"run.parquet to {out}" in lines[2]


@pytest.mark.parametrize(
    "arguments, message",
    [
        (["--gain", "0"], "--gain: expected a number > 0"),
        (["--max-time", "nan"], "--max-time: expected a number > 0"),
        (["--rate", "-25"], "--rate: expected a number > 0"),
    ],
)
def test_bad_values_exit_2_with_an_error(tmp_path, capsys, arguments, message):
    code = cli.main(["arm", "--out", str(tmp_path / "out"), "--no-gif"] + arguments)
    captured = capsys.readouterr()
    assert code == 2
    assert captured.err.startswith("visualservo arm: error: ") and message in captured.err
    assert captured.out == ""


def test_an_out_that_is_a_file_is_an_error(tmp_path, capsys):
    path = tmp_path / "taken"
    path.write_text("not a folder")
    assert cli.main(["arm", "--out", str(path)]) == 2
    assert "--out: " in capsys.readouterr().err
    assert path.read_text() == "not a folder"


@pytest.mark.parametrize("option", ["--arm kuka", "--target circles", "--scheme stereo_ibvs",
                                    "--configuration on_the_table"])  # fmt: skip
def test_unknown_choices_exit_2(tmp_path, capsys, option):
    with pytest.raises(SystemExit) as exit_:
        cli.main(["arm", "--out", str(tmp_path)] + option.split())
    assert exit_.value.code == 2
    assert "error: argument " + option.split()[0] in capsys.readouterr().err


def test_missing_mujoco_names_the_extra(tmp_path, capsys, monkeypatch):
    monkeypatch.setitem(sys.modules, "mujoco", None)  # import mujoco now raises ImportError
    assert cli.main(["arm", "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err
    assert 'pip install "visualservo[mujoco]"' in err and err.startswith("visualservo arm: error:")
    assert not (tmp_path / "out").exists()
