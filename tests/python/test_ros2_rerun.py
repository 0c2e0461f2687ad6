"""The Rerun sink: an .rrd written cycle by cycle reopens with Rerun's own reader."""

import numpy as np
import pytest

rr = pytest.importorskip("rerun", reason="the Rerun sink needs pip install 'visualservo[ros2]'")

import visualservo as vs  # noqa: E402
from visualservo import ros2  # noqa: E402


def _scalars(chunks, entity):
    values, times = [], []
    for chunk in chunks:
        if chunk.entity_path == entity:
            batch = chunk.to_record_batch().to_pydict()
            values += [v[0] for v in batch["Scalars:scalars"]]
            times += [t.total_seconds() for t in batch["time"]]
    order = np.argsort(times)
    return np.array(times)[order], np.array(values)[order]


def test_rrd_is_written_and_reopens_with_the_logged_values(tmp_path):
    if not hasattr(rr, "chunk") or not hasattr(rr.chunk, "RrdReader"):
        pytest.skip("this rerun-sdk has no RrdReader")
    camera = vs.Camera(300.0, 290.0, 160.0, 120.0, width=320, height=240)
    path = tmp_path / "run.rrd"
    rng = np.random.default_rng(0)
    errors, arms, n = [], [], 25
    with ros2.RerunSink(path, camera) as sink:
        for k in range(n):
            e = rng.normal(size=8) * np.exp(-0.1 * k)
            errors.append(e)
            wTc = np.eye(4)
            wTc[:3, 3] = [0.01 * k, 0.0, 0.5]
            arm = np.array([[0.0, 0.0, 0.0], [0.0, 0.0, 0.3], [0.3, 0.0, 0.3 + 0.01 * k]])
            arms.append(arm)
            sink.log_cycle(
                k / 30.0,
                image=rng.integers(0, 256, (240, 320, 3), dtype=np.uint8),
                current=rng.uniform(0, 240, (4, 2)),
                desired=[[100, 100], [200, 100], [200, 200], [100, 200]],
                wTc=wTc,
                arm=arm,
                error=e,
                qdot=rng.normal(size=7),
                qdot_max=np.full(7, 2.175),
                status="ok" if k < n - 1 else "converged",
            )
        assert sink.cycles == n
    data = path.read_bytes()
    assert data[:4] == b"RRF2"  # Rerun's file header
    chunks = list(rr.chunk.RrdReader(path).stream())
    entities = {c.entity_path for c in chunks}
    for entity in [
        "/camera/image",
        "/camera/image/current",
        "/camera/image/desired",
        "/world/camera",
        "/world/camera_path",
        "/world/arm",
        "/world/arm/joints",
        "/world/arm/end_effector",
        "/error/norm",
        "/error/7",
        "/joints/qdot/6",
        "/joints/qdot_max/0",
        "/status",
    ]:
        assert entity in entities, entity
    times, norms = _scalars(chunks, "/error/norm")
    np.testing.assert_allclose(times, np.arange(n) / 30.0, atol=1e-9)
    np.testing.assert_allclose(norms, [np.linalg.norm(e) for e in errors], rtol=1e-12)
    rows = sum(c.num_rows for c in chunks if c.entity_path == "/camera/image")
    assert rows == n
    strips = []
    for chunk in chunks:
        if chunk.entity_path == "/world/arm":
            batch = chunk.to_record_batch().to_pydict()
            strips += list(zip(batch["time"], batch["LineStrips3D:strips"]))
    strips.sort(key=lambda row: row[0])
    assert len(strips) == n
    for (_, strip), arm in zip(strips, arms):
        np.testing.assert_allclose(strip[0], arm, atol=1e-6)  # float32 in the file


def test_bad_cycle_input_is_refused(tmp_path):
    with ros2.RerunSink(tmp_path / "x.rrd") as sink:
        with pytest.raises(ValueError, match="t"):
            sink.log_cycle(float("nan"))
        with pytest.raises(ValueError, match="wTc"):
            sink.log_cycle(0.0, wTc=np.eye(3))
        with pytest.raises(ValueError, match="arm"):
            sink.log_cycle(0.0, arm=np.zeros((1, 3)))
        with pytest.raises(ValueError, match="arm"):
            sink.log_cycle(0.0, arm=np.zeros((4, 2)))
        with pytest.raises(ValueError, match="arm"):
            sink.log_cycle(0.0, arm=[[0.0, 0.0, 0.0], [np.nan, 0.0, 0.0]])
        assert sink.cycles == 0  # nothing of a refused cycle was logged
