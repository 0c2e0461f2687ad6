"""Every notebook under notebooks/ executes headless without error (nbclient, Agg backend)."""

import os
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))
EXPECTED = [
    "00_quickstart.ipynb",
    "01_pixels_and_depth.ipynb",
    "02_stereo.ipynb",
    "03_object_pose.ipynb",
    "04_images.ipynb",
    "05_more_features.ipynb",
    "06_arm_in_the_loop.ipynb",
    "07_keypoints_and_calibration.ipynb",
]


def _snapshot(folder: Path) -> dict:
    """Every file under `folder` with its size and modification time."""
    return {
        str(p.relative_to(folder)): (p.stat().st_size, p.stat().st_mtime_ns)
        for p in sorted(folder.rglob("*"))
        if p.is_file() and ".ipynb_checkpoints" not in p.parts
    }


def test_the_notebooks_exist():
    assert [p.name for p in NOTEBOOKS] == EXPECTED


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_notebook_executes(path, monkeypatch, tmp_path):
    import nbformat
    import visualservo
    from nbclient import NotebookClient

    # The kernel inherits the environment: headless matplotlib and this build of visualservo.
    monkeypatch.setenv("MPLBACKEND", "Agg")
    # Not resolved: a developer build links its .py files next to the compiled module.
    package_parent = str(Path(visualservo.__file__).parent.parent)
    monkeypatch.setenv(
        "PYTHONPATH",
        os.pathsep.join(
            [package_parent] + [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p]
        ),
    )
    if path.name == "06_arm_in_the_loop.ipynb":
        from visualservo.sim.mujoco import _gl

        _gl.choose_backend()  # MUJOCO_GL before MuJoCo is imported (the kernel inherits it)
        pytest.importorskip(
            "mujoco", reason='MuJoCo not installed (pip install "visualservo[mujoco]")'
        )
        if _gl.renderer_error():  # the notebook renders: skip where no headless OpenGL starts
            pytest.skip(_gl.renderer_error())
    book = nbformat.read(path, as_version=4)
    client = NotebookClient(
        book, timeout=600, kernel_name="python3", resources={"metadata": {"path": str(tmp_path)}}
    )
    # Executed in tmp_path: the figures, GIFs and camera files it writes go there, and the
    # copies committed beside the notebooks stay as they are.
    before = _snapshot(ROOT / "notebooks")
    client.execute()
    assert _snapshot(ROOT / "notebooks") == before
    outputs = [o for cell in book.cells if cell.cell_type == "code" for o in cell.outputs]
    assert not [o for o in outputs if o.output_type == "error"]
    text = "".join(o.get("text", "") for o in outputs if o.output_type == "stream")
    assert "converged" in text
