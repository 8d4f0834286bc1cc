"""The simulated world: PyBullet workbench with a Franka Panda, task-space control,
friction grasps, particle water, perception, OAC fact checks and an FCL geometry mirror.

This package and ``oacplan.execution`` are the only places that import PyBullet and FCL.

Modules
-------
objects      ObjectSpec (what a task file says) and kinds (``sim/objects/KIND.yaml``)
assets       PyBullet bodies built from kinds: compound containers, discs, balls, boxes, table
scene        World: builds table, arm, objects, water from a layout and specs
placement    the rules objects are checked by before a world is built (no simulator)
filling      water spheres stacked in a container (no simulator)
gripper      the gripper's opening
bullet       PyBullet, imported without its banner
arm          Panda: joints, limits, finger pair, TCP frame
control      TaskSpaceController: resolved-rate DLS IK with quaternion feedback
grasp        approach direction (Pastor IV-B), hand orientation from it, grasp point
particles    water spheres: counting those inside a container
perception   object poses read from the simulator, with optional seeded noise
facts        holding, hand_empty, at, filled, on, observe
geometry     GeometryMirror: FCL distances, nearest points, collisions
scripted     minimum-jerk via-point scripts (test motions, demonstration teacher)
teacher      the seeded teacher that records ``library/demos``
trials       physical trials of learned movements (Pastor versus Ude generalization)
frames       quaternions (w, x, y, z) and the conversion at the PyBullet boundary
"""

from __future__ import annotations

from oacplan.world.objects import ObjectSpec

__all__ = ["ObjectSpec", "World", "load_layout"]


def __getattr__(name: str):
    # The simulator is imported when a world is first asked for: the pure modules
    # (objects, placement, filling, gripper, frames) serve the task loader without it.
    if name in ("World", "load_layout"):
        from oacplan.world import scene
        return getattr(scene, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
