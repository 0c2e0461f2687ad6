"""The named schemes as stacks of smaller families: the members a user sees, and the same stack
built by hand from those members giving the same e and L to 0 ulp and the same twist."""

import pickle

import numpy as np
import pytest
import visualservo as vs

CAMERA = vs.Camera(800.0, 780.0, 320.0, 240.0, 0.3, width=640, height=480)
TARGET = np.asarray(vs.targets.tetrahedron(0.1), dtype=float) + [0.01, -0.02, 0.005]
cTo0 = vs.pose([0.03, -0.02, 0.7], [0.1, -0.15, 0.3])
cdTo = vs.pose([0.01, 0.02, 0.5], [0.05, 0.1, -0.2])


def measurement(cTo):
    p = vs.transform_points(cTo, TARGET)
    return dict(pixels=CAMERA.project(p), depths=p[:, 2].copy(), points=p, cTo=cTo)


def both(scheme, members):
    named = vs.Servo(scheme, camera=CAMERA, target=TARGET)
    by_hand = vs.Servo(members, camera=CAMERA, target=TARGET)
    for servo in (named, by_hand):
        servo.set_desired_pose(cdTo)
    m = measurement(cTo0)
    return named, named.update(**m), by_hand, by_hand.update(**m)


def test_each_decomposed_scheme_names_its_members():
    expected = {
        "ibvs": ["ibvs"],
        "ibvs_depth": ["scaled_image_points", "point_depths"],
        "pbvs": ["camera_translation", "camera_thetau"],
        "pbvs_object": ["object_translation", "object_thetau"],
        "2.5d": ["reference_point", "reference_log_depth", "camera_thetau"],
        "pose_fp": ["pose_fp"],
        "polar": ["polar"],
    }
    for scheme, names in expected.items():
        assert vs.Servo(scheme, camera=CAMERA, target=TARGET).feature_names == names, scheme
    rig = vs.StereoRig(vs.Camera(300.0, 450.0, 100.0, 100.0, width=200, height=200), 0.118)
    assert vs.Servo("stereo_ibvs", rig=rig, target=TARGET).feature_names == [
        "left_image_points",
        "right_image_points",
    ]
    assert vs.Servo("stereo_disparity", rig=rig, target=TARGET).feature_names == [
        "scaled_cyclopean_points",
        "inverse_disparities",
    ]


def test_points_with_depth_by_hand_are_the_named_rows_interleaved():
    named, a, by_hand, b = both(
        "ibvs_depth", [vs.scaled_image_point_task_feature(), vs.point_depth_task_feature()]
    )
    n = len(TARGET)
    # The named scheme keeps eq. (4)'s order (u Z, v Z, Z) per point; the hand stack puts all
    # (u Z, v Z) first, then all Z.
    order = np.concatenate([[2 * i, 2 * i + 1, 2 * n + i] for i in range(n)])
    assert np.array_equal(a.error, b.error[order])
    assert np.array_equal(a.interaction_matrix, b.interaction_matrix[order])
    assert np.array_equal(named.value, by_hand.value[order])
    # Z_i and its row (0, 0, -1, -Y_i, X_i, 0), independently of the library.
    p = vs.transform_points(cTo0, TARGET)
    assert np.allclose(by_hand.value[2 * n :], p[:, 2], rtol=0, atol=1e-15)
    rows = np.column_stack([0 * p[:, 0], 0 * p[:, 0], -np.ones(n), -p[:, 1], p[:, 0], 0 * p[:, 0]])
    assert np.allclose(b.interaction_matrix[2 * n :], rows, rtol=0, atol=1e-15)
    # The same law on the rows in another order: the SVD of permuted rows is not bit-identical,
    # the twist agrees to rounding (1.2e-11 relative here, L's condition number 1.6e3; the C++
    # stack interleaved as the named scheme gives the very same twist, tests/cpp).
    assert np.linalg.norm(a.twist - b.twist) < 1e-9 * np.linalg.norm(a.twist)


@pytest.mark.parametrize(
    "scheme, members",
    [
        ("pbvs", lambda: [vs.camera_translation_task_feature(), vs.camera_thetau_task_feature()]),
        (
            "pbvs_object",
            lambda: [vs.object_translation_task_feature(), vs.object_thetau_task_feature()],
        ),
        (
            "2.5d",
            lambda: [
                vs.reference_point_task_feature(TARGET.mean(axis=0)),
                vs.reference_log_depth_task_feature(TARGET.mean(axis=0)),
                vs.camera_thetau_task_feature(two_and_half_d=True),
            ],
        ),
    ],
)
def test_pose_schemes_by_hand_have_the_named_e_and_L(scheme, members):
    named, a, by_hand, b = both(scheme, members())
    assert np.array_equal(a.error, b.error)
    assert np.array_equal(a.interaction_matrix, b.interaction_matrix)
    # The named scheme runs the closed-form inverse (eq. 72), the hand stack the pseudo-inverse
    # of the same L: the same twist to rounding.
    assert np.allclose(a.twist, b.twist, rtol=0, atol=1e-12 * np.linalg.norm(a.twist))
    assert a.status == b.status == "ok"


def test_the_two_and_half_d_rows_against_their_closed_form():
    *_, b = both(
        "2.5d",
        [
            vs.reference_point_task_feature(TARGET.mean(axis=0)),
            vs.reference_log_depth_task_feature(TARGET.mean(axis=0)),
        ],
    )
    p = vs.transform_points(cTo0, TARGET.mean(axis=0)[None, :])[0]
    pd = vs.transform_points(cdTo, TARGET.mean(axis=0)[None, :])[0]
    x, y, Z = p[0] / p[2], p[1] / p[2], p[2]
    s = np.array([x, y, np.log(Z)])
    s_star = np.array([pd[0] / pd[2], pd[1] / pd[2], np.log(pd[2])])
    assert np.allclose(b.error, s - s_star, rtol=0, atol=1e-14)
    L = np.array(
        [
            [-1 / Z, 0, x / Z, x * y, -(1 + x * x), y],
            [0, -1 / Z, y / Z, 1 + y * y, -x * y, -x],
            [0, 0, -1 / Z, -y, x, 0],
        ]
    )
    assert np.allclose(b.interaction_matrix, L, rtol=0, atol=1e-13)


def test_member_recipes_pickle_and_refuse_bad_reference_points():
    members = [
        vs.scaled_image_point_task_feature(),
        vs.point_depth_task_feature(),
        vs.camera_translation_task_feature(),
        vs.camera_thetau_task_feature(two_and_half_d=True),
        vs.object_translation_task_feature(),
        vs.object_thetau_task_feature(),
        vs.reference_point_task_feature([0.0, 0.01, 0.0]),
        vs.reference_log_depth_task_feature([0.0, 0.01, 0.0]),
    ]
    for member in members:
        copy = pickle.loads(pickle.dumps(member))
        assert repr(copy) == repr(member)
    servo = vs.Servo(members[:2], camera=CAMERA, target=TARGET)
    servo.set_desired_pose(cdTo)
    copy = pickle.loads(pickle.dumps(servo))
    m = measurement(cTo0)
    assert np.array_equal(copy.update(**m).twist, servo.update(**m).twist)
    with pytest.raises(ValueError, match="reference_o"):
        vs.reference_point_task_feature([np.nan, 0.0, 0.0])
    with pytest.raises(ValueError, match="reference_o"):
        vs.reference_log_depth_task_feature([0.0, 0.0])
