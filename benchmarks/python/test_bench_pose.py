"""`bench_pose` (the pose rows of ``python benchmarks/python/bench.py``), run once in a short
mode to keep it working: the figures are printed, never asserted against a speed."""

import math

import bench_pose


def test_the_goal_rows_print_each_size_and_the_python_row_with_their_goals():
    lines = []
    figures = bench_pose.goal_rows(lines.append, batches=1, sizes=(4, 20))
    assert {k for k in figures if k.startswith("coplanar_refined_us/")} == {
        "coplanar_refined_us/4",
        "coplanar_refined_us/20",
    }
    assert "posit_python_us/4" in figures
    assert all(math.isfinite(v) and v > 0.0 for v in figures.values())
    text = "\n".join(lines)
    assert "faster than SQPnP" in text
    assert f"<= {bench_pose.GOAL_COPLANAR_N20_US:g} us" in text
    assert f"goal <= {bench_pose.GOAL_PYTHON_POSIT_US:g} us" in text
    # one line per size, each with its verdict (or the note that cv2 is missing)
    for n in (4, 20):
        row = next(line for line in lines if line.split() and line.split()[0] == str(n))
        assert "met" in row or "cv2 missing" in row
