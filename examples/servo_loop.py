"""A servo loop as a robot driver runs it: `visualservo.runtime.run` on a sensor and a robot.

The "hardware" here is simulated (a camera model projecting the target, the robot models of the
library, on a simulated clock), but the loop only sees what a real driver gives: a sensor whose
``grab()`` returns pixels and a time stamp, a robot whose ``state()`` returns q, bTe and eJe and
which takes joint velocities (joint-space control) or an end-effector twist (Cartesian control)
at a fixed rate. Replace ``KinematicRobot`` and ``ProjectionSensor`` by your drivers
(docs/runtime.md says what they must implement); the loop, its safety limits, its watchdog and
its recording stay the same.

Run: ``python examples/servo_loop.py`` (prints the status and final error of both loops).
"""

from __future__ import annotations

import numpy as np
import visualservo as vs
from visualservo import runtime

RATE_HZ = 25.0


def main(record_dir=None) -> dict:
    camera = vs.Camera(500.0, 500.0, 320.0, 240.0, width=640, height=480)
    target = vs.targets.tetrahedron(0.1)
    cTo = vs.pose([0.02, -0.01, 0.55], [0.1, -0.15, 0.3])
    cdTo = vs.pose([-0.03, 0.02, 0.45], [-0.05, 0.1, -0.1])
    eTc = vs.pose([0.0, 0.0, 0.05], [0.0, 0.0, 0.0])
    results = {}
    for name, model, joint_space in [
        ("free-flying camera, Cartesian", vs.FreeFlyingCamera(), False),
        ("PA-10, joint space", vs.Pa10Arm(), True),
    ]:
        # The drivers: a robot that is its own clock, a camera that sees the target from it.
        robot = runtime.KinematicRobot(model, dt=1.0 / RATE_HZ)
        sensor = runtime.ProjectionSensor(camera, target, robot, cTo, eTc=eTc)
        # 3D from the pixels by POSIT, a smooth start (zero first twist) at mu = 2 / s.
        servo = vs.Servo(
            "points3d",
            camera=camera,
            target=target,
            eTc=eTc,
            gain=0.8,
            three_d="estimated",
            smooth_start=2.0,
        )
        servo.set_desired_pose(cdTo)
        # Without `cdTo` the loop judges convergence on the error norm, as a real robot must.
        record = None if record_dir is None else f"{record_dir}/{model.name}.parquet"
        result = runtime.run(
            servo,
            sensor,
            robot,
            rate=RATE_HZ,
            max_time=30.0,
            joint_space=joint_space,
            error_tolerance=1e-3,
            record=record,
        )
        results[name] = result
        last = result.history[-1]
        truth = last.true_cTo @ vs.inverse(cdTo)
        print(
            f"{name}: status {result.status} after {result.iterations} commands, "
            f"||e|| = {np.linalg.norm(last.error):.2e} m, "
            f"true position error {np.linalg.norm(truth[:3, 3]) * 1000:.2f} mm"
        )
    return results


if __name__ == "__main__":
    main()
