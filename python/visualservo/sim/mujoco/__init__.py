"""MuJoCo arms in the loop: physics, rendering, ground truth (`pip install "visualservo[mujoco]"`).

``PandaScene`` and ``UR5eScene`` write their own MJCF (published kinematics, capsule links, a
table; nothing downloaded); ``ArmScene.from_mjcf`` loads a user's model. A scene is a sensor,
a robot and a clock of ``visualservo.runtime`` and knows the true ``cTo``. MuJoCo is imported
headless (``MUJOCO_GL=egl`` when unset, else OSMesa) when a scene is built.

Examples
--------
>>> import visualservo as vs
>>> from visualservo.imaging import DotTarget
>>> from visualservo.sim.mujoco import PandaScene
>>> camera = vs.Camera(300.0, 290.0, 165.0, 115.0, width=320, height=240)
>>> square = DotTarget([[-0.04, -0.04, 0], [0.04, -0.04, 0], [0.04, 0.04, 0], [-0.04, 0.04, 0]],
...                    radius=0.006)
>>> scene = PandaScene(camera, square)
>>> image, t = scene.grab()
"""

from ._arms import PANDA, UR5E, ArmDescription
from ._mjcf import arm_xml
from ._scene import ArmScene, PandaScene, UR5eScene
from ._targets import DiscTarget, SegmentTarget

__all__ = [
    "PANDA",
    "UR5E",
    "ArmDescription",
    "ArmScene",
    "DiscTarget",
    "PandaScene",
    "SegmentTarget",
    "UR5eScene",
    "arm_xml",
]
