"""The command line: user errors print ``error: ...`` and exit 2; ``bench`` without the C++
benchmarks module (an installed wheel) still measures."""

import pytest


def test_track_out_an_existing_file_is_a_user_error(tmp_path, capsys):
    pytest.importorskip(
        "cv2", reason="track reads videos with opencv (pip install 'visualservo[imaging]')"
    )
    from visualservo.cli import main

    a_file = tmp_path / "a_file"
    a_file.write_text("x")
    argv = ["track", str(tmp_path / "no_video.avi"), "--camera", str(tmp_path / "cam.yaml")]
    argv += ["--target", "dots:square", "--out", str(a_file)]
    with pytest.raises(SystemExit) as exit_:
        main(argv)
    assert exit_.value.code == 2
    err = capsys.readouterr().err
    assert "error:" in err and "Traceback" not in err


def test_track_video_streams_its_rows_and_refuses_bad_rates(tmp_path, monkeypatch):
    cv2 = pytest.importorskip("cv2", reason="track reads videos with opencv")
    import csv

    import numpy as np
    import visualservo as vs
    from visualservo import imaging as im
    from visualservo.imaging import track

    camera = vs.Camera(300.0, 300.0, 160.0, 120.0, width=320, height=240)
    model = np.array(
        [[-0.04, -0.03, 0.0], [0.05, -0.03, 0.0], [-0.02, 0.04, 0.0], [0.03, 0.03, 0.0]]
    )
    renderer = im.Renderer(camera)
    video = tmp_path / "clip.avi"
    writer = cv2.VideoWriter(str(video), cv2.VideoWriter_fourcc(*"MJPG"), 25.0, (320, 240))
    for k in range(6):
        image = renderer.render(
            vs.pose([0.005 * k, 0.0, 0.4], [0, 0, 0]), im.DotTarget(model, 0.006)
        )
        writer.write(cv2.cvtColor(image, cv2.COLOR_GRAY2BGR))
    writer.release()
    np.savetxt(tmp_path / "dots.txt", model)
    spec = f"dots:{tmp_path / 'dots.txt'}"
    detect, calls = track._detect, []

    def failing(detector, gray):  # the fourth frame fails (a live camera unplugged)
        calls.append(1)
        if len(calls) == 4:
            raise RuntimeError("camera unplugged")
        return detect(detector, gray)

    monkeypatch.setattr(track, "_detect", failing)
    with pytest.raises(RuntimeError, match="unplugged"):
        im.track_video(video, camera, spec, "pbvs", out=tmp_path / "o")
    with open(tmp_path / "o" / "track.csv") as f:
        rows = list(csv.DictReader(f))
    assert [int(r["frame"]) for r in rows] == [0, 1, 2]  # every frame before the failure
    assert all(r["valid"] == "True" for r in rows)
    for bad in (float("nan"), 0.0, -5.0, float("inf")):
        with pytest.raises(ValueError, match="fps"):
            im.track_video(video, camera, spec, "pbvs", fps=bad)
    for bad in (-3, 2.5):
        with pytest.raises(ValueError, match="max_frames"):
            im.track_video(video, camera, spec, "pbvs", max_frames=bad)


def test_plot_camera_trajectories_of_no_run_is_a_clear_error():
    pytest.importorskip("matplotlib", reason="plotting needs matplotlib")
    from visualservo import plotting

    for empty in ([], ()):
        with pytest.raises(ValueError, match="results: no run"):
            plotting.plot_camera_trajectories(empty)
