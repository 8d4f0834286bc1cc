"""Other ways to the same goal: a bound movement turned, uncoupled, or set aside.

When the geometric check rules a bound step out (:mod:`.feasibility`), the step's
behaviour offers other approaches (:meth:`~oacplan.execution.behaviours.Behaviour.
approaches`): a grasp, a place or a pour comes in from another side (the movement
turned about the vertical through its goal); a grasp the coupling would steer off its
grasp point runs without it.  A place blocked at its goal may set its object down
elsewhere within its place, away from what blocks it (:mod:`.chains`).  All keep the
step's effects the planner's.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from oacplan.dmp import CartesianDMP
from oacplan.world.frames import from_axis_angle, from_matrix, multiply, to_matrix


@dataclass(frozen=True)
class Approach:
    """How a step's movement differs from its taught one: turned by ``turn`` degrees
    about the vertical through its goal, ``coupled`` to the obstacles (Pastor eq. 10)
    or not, and its goal moved ``shift`` (m, x and y) on the table."""

    turn: float = 0.0
    coupled: bool = True
    shift: tuple[float, float] = (0.0, 0.0)

    @property
    def aside(self) -> np.ndarray:
        """The goal's shift (3,), m."""
        return np.array([self.shift[0], self.shift[1], 0.0])

    def apply(self, dmp: CartesianDMP, offset: np.ndarray) -> tuple[CartesianDMP, np.ndarray]:
        """``dmp`` and its goal ``offset`` (what the taught movement did after its goal
        point, a grasp's lift) changed by this approach."""
        if self.turn:
            vertical = to_matrix(from_axis_angle([0.0, 0.0, 1.0], np.radians(self.turn)))
            dmp, offset = turned(dmp, vertical), vertical @ offset
        if any(self.shift):
            offset = offset + self.aside
        return dmp, offset

    def to_json(self) -> dict:
        """The fields that differ from the taught movement's."""
        return {**({"turn": self.turn} if self.turn else {}),
                **({} if self.coupled else {"coupled": False}),
                **({"shift": list(self.shift)} if any(self.shift) else {})}

    def describe(self) -> str:
        """``turned +40 deg``, ``uncoupled``, ``set down 20 mm aside`` (empty for the
        taught movement)."""
        return describe(self.to_json())


def describe(fields: dict) -> str:
    """:meth:`Approach.describe` of an approach's logged fields."""
    parts = []
    if fields.get("turn"):
        parts.append(f"turned {fields['turn']:+.0f} deg")
    if fields.get("coupled") is False:
        parts.append("uncoupled")
    if fields.get("shift"):
        parts.append(f"set down {1e3 * float(np.hypot(*fields['shift'])):.0f} mm aside")
    return ", ".join(parts)


TAUGHT = Approach()


def turned(dmp: CartesianDMP, rotation: np.ndarray) -> CartesianDMP:
    """The DMP whose movement is ``dmp``'s turned by ``rotation`` (3, 3).

    The transformation system is isotropic (scalar K, D), so turning the forcing
    weights of the position, the orientation's rotation-vector weights, start and goal
    turns the whole movement.
    """
    p = dmp.parameters()
    weights = p["weights"].copy()
    weights[:, :3] = weights[:, :3] @ rotation.T
    p["weights"] = weights
    for key in ("start", "goal"):
        value = p[key].copy()
        value[:3] = rotation @ value[:3]
        p[key] = value
    p["orientation_weights"] = p["orientation_weights"] @ rotation.T
    turn = from_matrix(rotation)
    p["start_quaternion"] = multiply(turn, p["start_quaternion"])
    p["goal_quaternion"] = multiply(turn, p["goal_quaternion"])
    return CartesianDMP.from_parameters(p)
