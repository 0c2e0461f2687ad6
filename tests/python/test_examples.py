"""examples/servo_loop.py runs as a user's driver loop and converges on both robots."""

import importlib.util
from pathlib import Path

import numpy as np
import visualservo as vs
from visualservo import runtime

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "servo_loop.py"


def test_servo_loop_example_converges_on_the_free_flying_camera_and_the_pa10(tmp_path):
    spec = importlib.util.spec_from_file_location("servo_loop", EXAMPLE)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    results = module.main(record_dir=tmp_path)
    assert set(results) == {"free-flying camera, Cartesian", "PA-10, joint space"}
    cdTo = vs.pose([-0.03, 0.02, 0.45], [-0.05, 0.1, -0.1])
    for result in results.values():
        assert result.status == "converged"
        last = result.history[-1]
        assert np.linalg.norm(last.error) < 1e-3
        # The error norm said converged: the true pose agrees to about a millimetre.
        assert np.linalg.norm((last.true_cTo @ vs.inverse(cdTo))[:3, 3]) < 2e-3
    joint = [c for c in results["PA-10, joint space"].history if c.command_kind == "joint"]
    twist = [
        c for c in results["free-flying camera, Cartesian"].history if c.command_kind == "twist"
    ]
    assert joint and all(c.command.shape == (6,) and c.qdot.shape == (6,) for c in joint)
    assert twist and all(c.qdot is None for c in twist)
    # Each run was recorded, and the recording replays.
    cycles, settings = runtime.read_recording(tmp_path / "Pa10Arm.parquet")
    assert len(cycles) == results["PA-10, joint space"].samples
    assert settings["scheme"] == "points3d"
