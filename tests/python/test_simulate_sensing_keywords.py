"""simulate's keywords of the image and keypoint loops: real parameters of its signature with the
defaults those loops use, routed to them, and refused for a sensing that does not take them."""

import inspect

import pytest
import visualservo as vs
from visualservo import imaging
from visualservo.perception import simulate_keypoints

IMAGE_ONLY = ["image_target", "dot_radius", "render_options"]
KEYPOINTS_ONLY = ["detector", "features", "depth", "redetect_below", "tolerance_px"]
CAMERA = vs.Camera(300.0, 300.0, 79.5, 59.5, width=160, height=120)
SQUARE = vs.targets.square(0.1)
CDTO = vs.pose([0.0, 0.0, 0.5], [0.0, 0.0, 0.0])
START = vs.pose([0.01, 0.0, 0.55], [0.0, 0.0, 0.05])


def test_the_loops_keywords_are_in_the_signature_with_their_loops_defaults():
    shown = inspect.signature(vs.simulate).parameters
    assert not any(p.kind is p.VAR_KEYWORD for p in shown.values())
    for names, loop in (
        (IMAGE_ONLY, imaging.simulate_images),
        (KEYPOINTS_ONLY, simulate_keypoints),
    ):
        defaults = inspect.signature(loop).parameters
        for name in names:
            assert shown[name].kind is inspect.Parameter.KEYWORD_ONLY, name
            assert shown[name].default == defaults[name].default, name
    # the real function takes them as it shows them (not only through **kwargs)
    code = vs.simulate.__code__
    real = code.co_varnames[code.co_argcount : code.co_argcount + code.co_kwonlyargcount]
    assert set(IMAGE_ONLY + KEYPOINTS_ONLY) <= set(real)
    for name in IMAGE_ONLY + KEYPOINTS_ONLY:
        assert f"\n{name} : " in vs.simulate.__doc__, name


NON_DEFAULT = {
    "image_target": imaging.DotTarget(SQUARE, 0.01),
    "dot_radius": 0.01,
    "render_options": {"noise": 1.0},
    "detector": "sift",
    "features": 100,
    "depth": "desired",
    "redetect_below": 10,
    "tolerance_px": 2.0,
}


@pytest.mark.parametrize("name", IMAGE_ONLY + KEYPOINTS_ONLY)
def test_points_sensing_refuses_them_naming_the_keyword(name):
    with pytest.raises(ValueError, match=f"^{name}: sensing='points' does not take it"):
        vs.simulate("ibvs", SQUARE, START, CDTO, camera=CAMERA, **{name: NON_DEFAULT[name]})


@pytest.mark.parametrize("name", KEYPOINTS_ONLY)
def test_image_sensing_refuses_the_keypoint_keywords(name):
    with pytest.raises(ValueError, match=f"^{name}: sensing='image' does not take it"):
        vs.simulate(
            "ibvs", SQUARE, START, CDTO, camera=CAMERA, sensing="image", **{name: NON_DEFAULT[name]}
        )


@pytest.mark.parametrize("name", IMAGE_ONLY)
def test_keypoint_sensing_refuses_the_image_keywords(name):
    with pytest.raises(ValueError, match=f"^{name}: sensing='keypoints' does not take it"):
        vs.simulate("ibvs", None, START, CDTO, sensing="keypoints", **{name: NON_DEFAULT[name]})


def test_their_defaults_given_explicitly_change_nothing_for_points():
    a = vs.simulate("ibvs", SQUARE, START, CDTO, camera=CAMERA, max_time=0.4)
    b = vs.simulate(
        "ibvs", SQUARE, START, CDTO, camera=CAMERA, max_time=0.4, detector="orb", dot_radius=None
    )
    assert a.iterations == b.iterations and (a.velocity == b.velocity).all()


def test_dot_radius_reaches_the_image_loop():
    # dots of 0.1 mm are below one pixel at 0.55 m: none is detected, the run ends at once
    lost = vs.simulate(
        "ibvs", SQUARE, START, CDTO, camera=CAMERA, sensing="image", dot_radius=1e-4, max_time=0.2
    )
    assert lost.status == "tracking_lost" and not lost.detected.any()
    seen = vs.simulate(
        "ibvs", SQUARE, START, CDTO, camera=CAMERA, sensing="image", dot_radius=0.01, max_time=0.2
    )
    assert seen.status != "tracking_lost" and seen.detected.all()
