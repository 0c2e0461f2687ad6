"""``track --prior``: a symmetric dot model is associated by the user's prior (a pose or the
first frame's pixels) or the desired pose, the same way for the desired image and the video, so
the task error at the goal frame is about zero; without any, the frames are refused."""

import numpy as np
import pytest
import visualservo as vs
from visualservo import imaging as im

cv2 = pytest.importorskip(
    "cv2", reason="track reads videos with opencv (pip install 'visualservo[imaging]')"
)

CAMERA = vs.Camera(400.0, 400.0, 160.0, 120.0, width=320, height=240)
START = vs.pose_vector(vs.pose([0.02, -0.01, 0.5], [0.1, -0.1, 0.4]))
GOAL = vs.pose_vector(vs.pose([0.0, 0.0, 0.4], [0.0, 0.0, 0.0]))
FRAMES = 5
MODELS = {"square": vs.targets.square(0.1, center=True), "tetrahedron": vs.targets.tetrahedron(0.1)}


def _pose(vector):
    return vs.pose(vector[:3], vector[3:])


def _frame_pose(k):
    a = k / (FRAMES - 1)  # the last frame is at the goal
    return _pose((1 - a) * START + a * GOAL)


@pytest.fixture(params=list(MODELS))
def clip(request, tmp_path):
    """A clip from START to GOAL, the desired image at GOAL, the calibration and the model."""
    model = MODELS[request.param]
    target = im.DotTarget(model, 0.004)
    renderer = im.Renderer(CAMERA)
    writer = cv2.VideoWriter(
        str(tmp_path / "clip.avi"), cv2.VideoWriter_fourcc(*"MJPG"), 25.0, (320, 240)
    )
    for k in range(FRAMES):
        writer.write(cv2.cvtColor(renderer.render(_frame_pose(k), target), cv2.COLOR_GRAY2BGR))
    writer.release()
    cv2.imwrite(str(tmp_path / "desired.png"), renderer.render(_pose(GOAL), target))
    np.savetxt(tmp_path / "model.txt", model)
    calibration = vs.write_camera(CAMERA, tmp_path / "calib.yaml")
    return tmp_path, calibration, f"dots:{tmp_path / 'model.txt'}", model


def _pixels(rows, n):
    return np.array([[[r[f"u{i}"], r[f"v{i}"]] for i in range(n)] for r in rows])


def _check_to_the_goal(rows, model):
    assert [r["state"] for r in rows] == ["tracking"] * FRAMES
    truth = [CAMERA.project(vs.transform_points(_frame_pose(k), model)) for k in range(FRAMES)]
    np.testing.assert_allclose(_pixels(rows, len(model)), truth, atol=0.5)  # model order
    assert rows[-1]["error_norm"] < 0.5  # pixels: at the goal frame the goal is reached
    assert rows[0]["error_norm"] > 10.0
    assert max(abs(rows[-1][c]) for c in ("vx", "vy", "vz", "wx", "wy", "wz")) < 1e-3


def test_a_prior_pose_resolves_the_video_and_the_desired_image(clip):
    folder, calibration, spec, model = clip
    prior = ",".join(f"{x:.6f}" for x in START + [0.01, 0.0, 0.0, 0.05, 0.0, 0.1])  # rough
    rows = im.track_video(
        folder / "clip.avi", calibration, spec, "ibvs", desired=folder / "desired.png", prior=prior
    )
    _check_to_the_goal(rows, model)


def test_a_prior_of_pixels_resolves_it_too(clip):
    folder, calibration, spec, model = clip
    first = CAMERA.project(vs.transform_points(_frame_pose(0), model))
    np.savetxt(folder / "first.txt", first + 1.5)  # a few pixels off, in model order
    rows = im.track_video(
        folder / "clip.avi",
        calibration,
        spec,
        "ibvs",
        desired=folder / "desired.png",
        prior=folder / "first.txt",
    )
    _check_to_the_goal(rows, model)


def test_a_desired_pose_is_the_prior(clip):
    folder, calibration, spec, model = clip
    rows = im.track_video(
        folder / "clip.avi", calibration, spec, "ibvs", desired=",".join(map(str, GOAL))
    )
    _check_to_the_goal(rows, model)


def test_without_a_prior_the_command_refuses_and_names_the_option(clip, capsys):
    from visualservo.cli import main

    folder, calibration, spec, _ = clip
    rows = im.track_video(folder / "clip.avi", calibration, spec, "ibvs")
    assert all(r["state"] == "ambiguous" and r["vz"] == "" for r in rows)
    argv = ["track", str(folder / "clip.avi"), "--camera", str(calibration), "--target", spec]
    argv += ["--scheme", "ibvs", "--out", str(folder / "out")]
    with pytest.raises(SystemExit) as exit_:
        main(argv + ["--desired", str(folder / "desired.png")])
    assert exit_.value.code == 2
    assert "--prior" in capsys.readouterr().err
    with pytest.raises(SystemExit) as exit_:
        main(argv)
    assert exit_.value.code == 2
    err = capsys.readouterr().err
    assert "symmetric" in err and "--prior" in err and "Traceback" not in err
    # With the prior, the command runs.
    assert main(argv + ["--prior", ",".join(map(str, START))]) == 0


def test_bad_priors_are_refused_naming_the_option(clip, tmp_path):
    folder, calibration, spec, model = clip
    video = folder / "clip.avi"
    np.save(tmp_path / "wrong.npy", np.zeros((3, 3)))
    for prior in ("1,2,3", "a,b,c,d,e,f", "nan,0,0.5,0,0,0", tmp_path / "wrong.npy"):
        with pytest.raises(ValueError, match="prior"):
            im.track_video(video, calibration, spec, "ibvs", prior=prior)
    for missing in (tmp_path / "none.npy", tmp_path / "none.txt"):
        with pytest.raises(ValueError, match="prior: no such file"):
            im.track_video(video, calibration, spec, "ibvs", prior=missing)
    with pytest.raises(ValueError, match="prior"):
        im.track_video(video, calibration, spec, "ibvs", prior=np.full((len(model), 2), np.nan))
    with pytest.raises(ValueError, match="prior"):
        im.track_video(video, calibration, "aruco:DICT_4X4_50:1:0.08", "ibvs", prior="0,0,1,0,0,0")
