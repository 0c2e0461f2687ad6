"""Inputs at the edges: sizes whose square overflows, campaign options that only the runs
would refuse, a spec that is not text, YAML booleans in a calibration, and CLI commands whose
--out is a file."""

import pytest
import visualservo as vs
from visualservo import campaign as C

SPEC = (
    "[campaign]\nschemes = ['ibvs']\nseeds = 1\n[tasks.t]\nkind = 'benchmark'\n"
    "benchmark = 'table1'\n"
)


def test_dot_radius_and_marker_side_are_bounded_like_coordinates():
    im = pytest.importorskip("visualservo.imaging")
    pytest.importorskip("cv2", reason="marker textures need opencv")
    model = vs.targets.square(0.1, center=True)
    for radius in (1e101, 1e300):  # radius ** 2 overflowed in the renderer (OverflowError)
        with pytest.raises(ValueError, match="radius"):
            im.DotTarget(model, radius)
        with pytest.raises(ValueError, match="radius"):
            im.DotTarget(model, radius, shape="sphere")
    with pytest.raises(ValueError, match="side"):
        im.MarkerTarget("DICT_4X4_50", 1, 1e300)
    camera = vs.Camera(600.0, 600.0, 320.0, 240.0, width=640, height=480)
    # At the bound, a marker around the camera renders (its centre bits fill the view).
    image = im.render(
        camera, vs.pose([0, 0, 0.5], [0.3, 0, 0]), im.MarkerTarget("DICT_4X4_50", 1, 1e100)
    )
    assert image.shape == (480, 640)


def _campaign(tmp_path, text=SPEC):
    spec = tmp_path / "spec.toml"
    spec.write_text(text)
    return C.Campaign(*C.load_spec(spec))


def test_a_spec_dt_that_makes_too_many_steps_is_named_up_front(tmp_path):
    # Every run was invalid_setup and the command exited 0.
    with pytest.raises(ValueError, match=r"options\.dt: .*1e7 steps"):
        _campaign(tmp_path, SPEC + "[options]\ndt = 1e-300\n")


def test_a_chunk_size_of_zero_is_refused_not_the_default(tmp_path):
    campaign = _campaign(tmp_path)
    with pytest.raises(ValueError, match="chunk_size: must be >= 1, got 0"):
        campaign.chunks(0)
    with pytest.raises(TypeError, match="chunk_size"):
        campaign.chunks(2.5)
    assert campaign.chunks(None) == campaign.chunks(campaign.chunk_size)


def test_too_many_workers_are_refused_not_run_one_at_a_time(tmp_path):
    with pytest.raises(ValueError, match="workers: must be <= 4096"):
        C.run_campaign(_campaign(tmp_path), out=tmp_path / "o", workers=10**12, progress=False)
    assert not (tmp_path / "o").exists()  # refused before anything is written


def test_a_spec_that_is_not_text_names_its_file(tmp_path):
    spec = tmp_path / "binary.toml"
    spec.write_bytes(b"\xff\xfe\x00garbage")
    with pytest.raises(ValueError, match=r"spec: .*binary\.toml is not UTF-8"):
        C.load_spec(spec)


@pytest.mark.parametrize("command", ["demo", "reproduce"])
def test_out_an_existing_file_is_a_user_error(command, tmp_path, capsys):
    from visualservo.cli import main

    a_file = tmp_path / "a_file"
    a_file.write_text("x")
    extra = ["--quick", "--no-progress"] if command == "reproduce" else []
    with pytest.raises(SystemExit) as exit_:
        main([command, "--out", str(a_file), *extra])
    assert exit_.value.code == 2
    err = capsys.readouterr().err
    assert "error:" in err and "Traceback" not in err and str(a_file) in err


@pytest.mark.parametrize(
    ("width", "k22", "key"),
    [(640, "true", "camera_matrix.data"), ("true", "1", "image_width")],
)
def test_read_camera_refuses_yaml_booleans(width, k22, key, tmp_path):
    pytest.importorskip("cv2", reason="read_camera parses with opencv")
    # OpenCV reads true / false as the integers 1 / 0: the camera was returned.
    path = tmp_path / "camera.yaml"
    path.write_text(
        f"image_width: {width}\nimage_height: 480\ncamera_matrix:\n  rows: 3\n  cols: 3\n"
        f"  data: [600, 0, 320, 0, 600, 240,\n    0, 0, {k22}]  # true in a comment is fine\n"
        "distortion_coefficients:\n  rows: 1\n  cols: 5\n  data: [0, 0, 0, 0, 0]\n"
    )
    with pytest.raises(ValueError, match=rf"'{key}' of .*line \d+ must hold numbers only.*'true'"):
        vs.read_camera(path)
    path.write_text(path.read_text().replace("true]", "1]").replace("width: true", "width: 640"))
    assert vs.read_camera(path).width == 640
