"""The image loop (simulate(..., sensing="image")) has the C++ loop's validation and caps."""

import math

import numpy as np
import pytest
import visualservo as vs

pytest.importorskip("cv2", reason="image sensing needs opencv (pip install 'visualservo[imaging]')")

CAMERA = vs.Camera(600.0, 600.0, 320.0, 240.0, width=640, height=480)
SQUARE = vs.targets.square(0.1, center=True)
CTO = vs.pose([0.01, 0.0, 0.5], [0.0, 0.0, 0.1])
CDTO = vs.pose([0.0, 0.0, 0.4], [0.0, 0.0, 0.0])


@pytest.mark.parametrize(
    "key, value",
    [
        ("max_time", 1e9),  # 2.5e10 steps: beyond the C++ loop's cap of 1e7
        ("max_time", math.inf),  # was an OverflowError
        ("max_time", math.nan),
        ("tolerance_translation", math.nan),
        ("tolerance_rotation", -1.0),
        ("divergence_factor", math.nan),
        ("divergence_factor", 0.5),
        ("gain", math.nan),
        ("dt", math.inf),
    ],
)
def test_image_loop_refuses_what_simulate_refuses(key, value):
    kwargs = {key: value}
    with pytest.raises(ValueError, match=key) as image_error:
        vs.simulate("ibvs", SQUARE, CTO, CDTO, camera=CAMERA, sensing="image", **kwargs)
    with pytest.raises(ValueError, match=key) as core_error:
        vs.simulate("ibvs", SQUARE, CTO, CDTO, camera=CAMERA, **kwargs)
    assert str(image_error.value).partition(":")[0] == str(core_error.value).partition(":")[0]


def test_image_loop_still_runs():
    r = vs.simulate("ibvs", SQUARE, CTO, CDTO, camera=CAMERA, sensing="image", max_time=0.4)
    assert r.status == "max_time" and len(r.t) == 11
    assert np.all(np.isfinite(r.velocity))


@pytest.mark.parametrize("gradient", [(1e300, 0.0), (0.0, -3.0), (1.5, 1.5)])
def test_render_refuses_a_gradient_that_makes_the_gain_negative(gradient):
    from visualservo import imaging as im

    with pytest.raises(ValueError, match="gradient"):
        im.Renderer(CAMERA).render(CTO, im.DotTarget(SQUARE, 0.006), gradient=gradient)


def test_render_with_the_largest_gradient_stays_in_range():
    from visualservo import imaging as im

    image = im.Renderer(CAMERA).render(CTO, im.DotTarget(SQUARE, 0.006), gradient=(2.0, 0.0))
    # The gain runs from 0 at the left edge to 2 at the right: dark at u = 0, saturated at W.
    assert image[:, 0].max() <= 2 and image[:, -1].min() == 255
