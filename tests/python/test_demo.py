"""``visualservo demo``: a servo run written as a GIF, and the paper's tasks in the cameras."""

import json

import numpy as np
import pytest
import visualservo as vs
from visualservo import demo, paper

Image = pytest.importorskip("PIL.Image", reason="the GIF needs Pillow (extra [plot])")
pytest.importorskip("cv2", reason="the camera's view is rendered by visualservo.imaging")


def test_demo_writes_a_servo_run_that_reaches_the_goal(tmp_path):
    summary = demo.servo_run(tmp_path, frames=12)
    # The run is the library's own: the same call, the same outcome.
    camera = paper.monocular_camera()
    target = vs.targets.tetrahedron(paper.TETRAHEDRON_EDGE_M)
    cTo, cdTo = vs.inverse(paper.TABLE1_INITIAL_oTc), vs.inverse(paper.TABLE1_DESIRED_oTc)
    run = vs.simulate("ibvs", target, cTo, cdTo, camera=camera, gain=0.5, dt=0.04)
    assert summary["status"] == run.status == "converged"
    assert summary["iterations"] == run.iterations
    # At convergence (0.1 mm, 0.01 deg) the image points sit on the desired ones.
    assert summary["final_pixel_error_px"] < 0.05
    desired = camera.project(vs.transform_points(cdTo, target))
    assert np.abs(run.pixels[0] - desired).max() > 50  # it started far from them
    with Image.open(tmp_path / "servo_run.gif") as gif:
        assert gif.n_frames == 12
        first = np.asarray(gif.convert("L")).astype(float)
        gif.seek(gif.n_frames - 1)
        last = np.asarray(gif.convert("L")).astype(float)
    assert first.shape == last.shape
    assert np.count_nonzero(first != last) > 1000  # the view and the path moved


def test_demo_command_writes_its_files(tmp_path):
    from visualservo.cli import main

    assert main(["demo", "--out", str(tmp_path)]) == 0
    summary = json.loads((tmp_path / "demo.json").read_text())
    assert summary["servo_run"]["status"] == "converged"
    assert {p.name for p in tmp_path.iterdir()} >= {"servo_run.gif", "demo.png", "demo.json"}
