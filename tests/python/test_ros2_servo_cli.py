"""``visualservo ros2 servo``'s options: the target (dots, an ArUco marker), the command kind."""

import argparse

import numpy as np
import pytest

pytest.importorskip("cyclonedds", reason="the ROS 2 bridge needs pip install 'visualservo[ros2]'")

import visualservo as vs
from visualservo.ros2 import _cli, _node


def _parse(*argv):
    parser = argparse.ArgumentParser()
    _cli.add_parser(parser.add_subparsers(dest="command"))
    args = parser.parse_args(["ros2", "servo", *argv])
    assert args.command == "ros2"  # the top-level subcommand is not overwritten by --command
    return _cli.servo_arguments(args)


def test_an_aruco_target_a_desired_pose_and_twist_commands():
    kwargs = _parse(
        "--target",
        "aruco:DICT_4X4_50:7:0.08",
        "--desired",
        "0.01,0.02,0.35,0.1,-0.2,0.05",
        "--command",
        "twist",
        "--twist-topic",
        "/my_servo/twist",
    )
    assert kwargs["target"] == "aruco:DICT_4X4_50:7:0.08" and kwargs["target_points"] is None
    np.testing.assert_array_equal(kwargs["cdTo"], vs.pose([0.01, 0.02, 0.35], [0.1, -0.2, 0.05]))
    assert kwargs["command"] == "twist" and kwargs["twist_topic"] == "/my_servo/twist"
    assert (kwargs["max_linear_speed"], kwargs["max_angular_speed"]) == (0.1, 0.5)


def test_the_node_builds_the_marker_detector_of_the_target():
    # what run_servo does with the camera_info's model: visualservo track's parse_target
    pytest.importorskip("cv2", reason="markers need opencv")
    from visualservo.imaging.track import parse_target

    camera = vs.Camera(300.0, 300.0, 160.0, 120.0, width=320, height=240)
    detector, points = parse_target("aruco:DICT_4X4_50:7:0.08", camera)
    assert type(detector).__name__ == "MarkerDetector" and not hasattr(detector, "reset")
    # the four corners of a 0.08 m square in its plane
    np.testing.assert_allclose(np.abs(points[:, :2]), 0.04)
    np.testing.assert_array_equal(points[:, 2], 0.0)


def test_a_pose_given_to_target_is_the_desired_pose_as_before():
    kwargs = _parse("--target", "0.015,-0.01,0.3,0.08,-0.06,0.25")
    assert kwargs["target"] is None and kwargs["command"] == "joint"
    np.testing.assert_array_equal(kwargs["cdTo"], vs.pose([0.015, -0.01, 0.3], [0.08, -0.06, 0.25]))
    assert np.array_equal(_parse()["cdTo"], kwargs["cdTo"])  # the default


def test_conflicting_or_bad_options_are_refused(tmp_path):
    dots = tmp_path / "dots.txt"
    np.savetxt(dots, np.eye(4, 3))
    with pytest.raises(ValueError, match="--dots"):
        _parse("--target", "aruco:DICT_4X4_50:7:0.08", "--dots", str(dots))
    with pytest.raises(ValueError, match="--desired"):
        _parse("--target", "0,0,0.3,0,0,0", "--desired", "0,0,0.3,0,0,0")
    with pytest.raises(ValueError, match="--desired: expected x,y,z,rx,ry,rz"):
        _parse("--desired", "0,0,0.3")
    with pytest.raises(SystemExit):
        _parse("--command", "cartesian")
    with pytest.raises(ValueError, match="command: expected 'joint' or 'twist'"):
        _node.run_servo(cdTo=np.eye(4), command="cartesian")
    with pytest.raises(TypeError, match="lock_to_images"):
        _node.run_servo(cdTo=np.eye(4), lock_to_images="yes")
    with pytest.raises(ValueError, match="target: give target or target_points"):
        _node.run_servo(
            cdTo=np.eye(4), target="aruco:DICT_4X4_50:7:0.08", target_points=np.eye(4, 3)
        )
