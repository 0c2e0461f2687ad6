"""The arm in 3D in a Rerun recording of a simulated run: one strip a cycle, on the physics."""

import numpy as np
import pytest
from visualservo.sim.mujoco import _gl

_gl.choose_backend()  # MUJOCO_GL must be set before MuJoCo is imported
pytest.importorskip("mujoco", reason='MuJoCo is not installed (pip install "visualservo[mujoco]")')
rr = pytest.importorskip("rerun", reason="Rerun files need pip install 'visualservo[ros2]'")

import visualservo as vs  # noqa: E402
from visualservo import runtime  # noqa: E402
from visualservo.imaging import DotTarget, DotTracker  # noqa: E402
from visualservo.sim import mujoco as vsm  # noqa: E402

CAMERA = vs.Camera(300.0, 290.0, 163.0, 118.0, width=320, height=240)
DOTS = DotTarget(
    [[-0.05, -0.04, 0.0], [0.045, -0.035, 0.0], [0.04, 0.05, 0.0], [-0.035, 0.03, 0.0]],
    radius=0.008,
)
CDTO = vs.pose([0.015, -0.01, 0.3], [0.08, -0.06, 0.25])
# Rerun stores positions as float32: 1 m is held to about 6e-8 m.
FLOAT32 = 1e-6


def _rows(chunks, entity, column):
    rows = []
    for chunk in chunks:
        if chunk.entity_path == entity:
            batch = chunk.to_record_batch().to_pydict()
            rows += [(t.total_seconds(), v) for t, v in zip(batch["time"], batch[column])]
    return sorted(rows, key=lambda row: row[0])


@pytest.mark.parametrize("scene_class", [vsm.PandaScene, vsm.UR5eScene])
def test_the_arm_is_drawn_every_cycle_on_the_physics_pose(tmp_path, scene_class):
    if not hasattr(rr, "chunk") or not hasattr(rr.chunk, "RrdReader"):
        pytest.skip("this rerun-sdk has no RrdReader")
    error = _gl.renderer_error()
    if error:
        pytest.skip(error)
    scene = scene_class(CAMERA, DOTS)
    try:
        eTc = vs.inverse(scene.wTe()) @ scene.wTc()
        servo = vs.Servo(
            "ibvs", camera=CAMERA, target=DOTS.points, eTc=eTc, gain=1.0, three_d="estimated"
        )
        servo.set_desired_pose(CDTO)
        path = tmp_path / "run.rrd"
        result = runtime.run(
            servo, scene, scene, DotTracker(CAMERA, DOTS.points), rate=25.0, max_time=0.6,
            cdTo=CDTO, record=path,
        )  # fmt: skip
        history = result.history
        assert len(history) >= 10
        # the arm moved: the drawing is not of one pose
        moved = np.linalg.norm(history[-1].bTe[:3, 3] - history[0].bTe[:3, 3])
        assert moved > 1e-3
        # the physics now: link_origins' end is the scene's own bTe, and the physics is untouched
        q, bTe = scene.q, scene.bTe()
        np.testing.assert_allclose(scene.link_origins()[-1], bTe[:3, 3], atol=1e-12)
        np.testing.assert_array_equal(scene.q, q)
        np.testing.assert_array_equal(scene.bTe(), bTe)
        # at other joint positions: the pose the physics takes there, the physics untouched
        q_other = np.clip(q + 0.1, scene.limits.q_min, scene.limits.q_max)
        drawn = scene.link_origins(q_other)
        np.testing.assert_array_equal(scene.q, q)
        scene.reset(q_other)
        np.testing.assert_allclose(drawn, scene.link_origins(), atol=1e-12)
        np.testing.assert_allclose(drawn[-1], scene.bTe()[:3, 3], atol=1e-12)
        assert np.linalg.norm(drawn[-1] - bTe[:3, 3]) > 1e-3
        with pytest.raises(ValueError, match="q"):
            scene.link_origins(np.full(scene.n, np.nan))
    finally:
        scene.close()
    chunks = list(rr.chunk.RrdReader(path).stream())
    strips = _rows(chunks, "/world/arm", "LineStrips3D:strips")
    ends = _rows(chunks, "/world/arm/end_effector", "Points3D:positions")
    assert len(strips) == len(ends) == len(history)
    n_links = len(scene.link_origins())
    for cycle, (t, strip), (t_end, end) in zip(history, strips, ends):
        assert t == pytest.approx(cycle.t, abs=1e-9) and t_end == pytest.approx(cycle.t, abs=1e-9)
        points = np.array(strip[0])
        assert points.shape == (n_links, 3)
        # cycle.bTe is the physics' pose of the flange site at the cycle (the scene's state)
        np.testing.assert_allclose(points[-1], cycle.bTe[:3, 3], atol=FLOAT32)
        np.testing.assert_allclose(end[0], cycle.bTe[:3, 3], atol=FLOAT32)
        np.testing.assert_allclose(points[0], 0.0, atol=FLOAT32)  # the base frame's origin
