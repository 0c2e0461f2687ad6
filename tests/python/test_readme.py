"""The README's example runs as written, and its two commands are where CI reads them."""

import re
from pathlib import Path

import numpy as np
import visualservo as vs

README = Path(__file__).resolve().parents[2] / "README.md"


def test_readme_example_runs():
    code = re.findall(r"```python\n(.*?)```", README.read_text(), re.S)[0]
    namespace: dict = {}
    exec(compile(code, str(README), "exec"), namespace)
    assert namespace["result"].status == "converged"
    assert namespace["r"].status == "converged"
    assert namespace["twist"].shape == (6,)
    # The README's loop on Servo reaches the goal: 500 steps of lambda = 0.5, dt = 0.04 s leave
    # exp(-10) of the Table 1 error (simulate converges to 0.1 mm in 433 steps).
    cdTc = vs.compose(namespace["cdTo"], namespace["oTc"])
    assert np.linalg.norm(cdTc[:3, 3]) < 1e-4
    assert namespace["out"].status == "ok"


def test_readme_image_example_runs(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # it writes calib.yaml
    code = re.findall(r"```python\n(.*?)```", README.read_text(), re.S)[1]
    namespace: dict = {}
    exec(compile(code, str(README), "exec"), namespace)
    assert namespace["run"].status == "converged"
    assert namespace["found"].valid
    assert namespace["image_twist"].shape == (6,)


def test_readme_starts_with_the_two_commands():
    text = README.read_text()
    assert text.index("<!-- main-command -->") < text.index("<!-- test-command -->")
    assert "python -m pytest" in text.split("<!-- test-command -->")[1].split("```")[1]


def block(marker):
    """The fenced block after <!-- marker --> (what .ci/run runs)."""
    return README.read_text().split(f"<!-- {marker} -->\n")[1].split("```")[1].split("\n", 1)[1]


def test_readme_cpp_commands_install_what_they_use_first():
    """Followed in a fresh venv, the C++ commands must not use cmeel before installing it."""
    lines = [line for line in block("cpp-commands").splitlines() if line.strip()]
    assert lines[0].split()[:2] == ["pip", "install"] and "cmeel-eigen" in lines[0].split()
    assert "cmake" in lines[0].split()  # CMake from PyPI too: no system CMake needed
    assert any("python -m cmeel cmake" in line for line in lines[1:])


def test_readme_docs_command_builds_with_warnings_as_errors():
    command = block("docs-command").strip()
    assert command.startswith('pip install ".[docs]" && ') and " -W " in command


def test_readme_robot_example_runs():
    """The MuJoCo arm in the loop of the README converges on the physics' true pose, and its
    composed task is a Servo of two stacked features."""
    import pytest

    pytest.importorskip(
        "mujoco", reason='MuJoCo is not installed (pip install "visualservo[mujoco]")'
    )
    from visualservo.sim.mujoco import _gl

    error = _gl.renderer_error()
    if error:
        pytest.skip(error)
    code = re.findall(r"```python\n(.*?)```", README.read_text(), re.S)[2]
    namespace: dict = {}
    exec(compile(code, str(README), "exec"), namespace)
    run, scene = namespace["arm_run"], namespace["scene"]
    assert run.status == "converged"
    cdTc = vs.compose(namespace["cdTo"], vs.inverse(scene.true_cTo()))
    assert np.linalg.norm(cdTc[:3, 3]) < 2e-3  # metres, from the physics' own pose
    assert namespace["task"].feature_names == ["image_points", "centroid_depth"]


def test_readme_calibrate_then_keypoints_example_runs():
    """Calibrated from rendered boards, the keypoint servo on texture reaches its goal."""
    import pytest

    pytest.importorskip("cv2", reason="perception needs OpenCV (pip install '.[perception]')")
    code = re.findall(r"```python\n(.*?)```", README.read_text(), re.S)[3]
    namespace: dict = {}
    exec(compile(code, str(README), "exec"), namespace)
    run, lens, calibrated = namespace["run"], namespace["lens"], namespace["model"]
    assert run.status == "converged"
    assert run.final_translation_error < 3e-3
    np.testing.assert_allclose(np.asarray(calibrated.K), np.asarray(lens.K), rtol=5e-3, atol=1.0)
