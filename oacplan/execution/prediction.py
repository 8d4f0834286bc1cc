"""What the geometric check predicts of a chain (:mod:`oacplan.execution.feasibility`):
each step's nearest approach against its margin, how far the twin trailed it, and why a
step is blocked -- in the run and, read back from its ``feasibility`` record, in
``oacplan show``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from oacplan.world.perception import Pose


@dataclass
class StepGeometry:
    """The predicted nearest approach of one step's sweep, against the margin of the
    part that made it (``margin``): clearance (m), to which obstacle, by which part of
    the arm (``link5``, ``hand``, a carried object); and
    ``lag`` and ``lag_angle``, the largest distance (m) and angle (degrees) by which the
    twin's hand trailed the movement, ``lag_limit`` the most it may (m); ``table``, the
    height (m) of the arm's lowest point over the table top, by which part
    (``table_part``), and the least it may be (``table_margin``)."""

    step: int
    margin: float = 0.0             # m: the nearest part's (its behaviour's for it)
    clearance: float = float("inf")
    obstacle: str | None = None
    part: str | None = None
    lag: float = 0.0
    lag_angle: float = 0.0
    lag_limit: float = float("inf")
    goal_distance: float | None = None     # m, from the hand to the goal there
    table: float = float("inf")
    table_part: str | None = None
    table_margin: float = 0.0
    # m, a grasp's: how far from its grasp point the movement (coupled) has the hand
    # when the fingers start to close; ``tolerance`` the most it may be
    arrival: float | None = None
    tolerance: float = float("inf")
    # m, a grasp's: the nearest approach of the arm to the object it is to close the
    # fingers on, while they are still open (under 0: into it), by which part, and how
    # far into it the arm may run
    touch: float = float("inf")
    touched_by: str | None = None
    touch_margin: float = float("inf")
    # m, a grasp's: how far it is brought back onto its grasp point (None: it is not)
    correction: float | None = None
    # a place's: the next chain's first step (a grasp), predicted from the start
    # posture with this chain's objects where it leaves them, when no approach of it
    # gets through because of where this place sets its object down (the nearest-taught
    # approach's geometry; :mod:`.lookahead`), and the object while whose standing
    # where it stands the place is blocked
    spoils: StepGeometry | None = None
    spoiled_for: str | None = None

    @property
    def runs_into(self) -> bool:
        """Whether the arm runs into the object it grasps (more than its margin)."""
        return self.touch < -self.touch_margin

    @property
    def steered(self) -> bool:
        """Whether the coupling has a grasp's hand off its grasp point (more than its
        tolerance) when the fingers start to close."""
        return self.arrival is not None and self.arrival > self.tolerance

    @property
    def trails(self) -> bool:
        """Whether the twin trailed the movement by more than ``lag_limit``: the arm
        does not reach the movement's poses (run, the step times out)."""
        return self.lag > self.lag_limit

    @property
    def rests(self) -> bool:
        """Whether the arm comes down onto the table (nearer than ``table_margin``):
        pressed on it, the arm stops following its movement."""
        return self.table < self.table_margin

    @property
    def meets(self) -> bool:
        """Whether the sweep meets something: under its margin, steered off its goal,
        into the object it grasps or onto the table."""
        return self.clearance < self.margin or self.runs_into or self.steered or self.rests

    @property
    def blocked(self) -> bool:
        """Meeting something (:attr:`meets`), trailing its movement, or (a place)
        spoiling the next step."""
        return self.meets or self.trails or self.spoils is not None

    def followed(self, parameters) -> bool:
        """Whether the twin followed the step's movement (within the feasibility
        ``parameters``' ``turn_lag`` and ``turn_lag_angle``: a turned movement may ask
        what the arm cannot do)."""
        return self.lag <= parameters.turn_lag and self.lag_angle <= parameters.turn_lag_angle

    @property
    def blocker(self) -> str | None:
        """The obstacle that blocks the step (None: none, or it runs into what it grasps,
        which no obstacle moved away would change, unless it was steered into it); for a
        place that spoils the next step, what that step is blocked by or is to grasp
        (:attr:`spoiled_for`)."""
        if self.spoils is not None:
            return self.spoiled_for
        if self.rests or (self.runs_into and self.correction is None):
            return None     # the table, or the object itself: nothing moved away helps
        if self.trails and not self.meets:
            return None     # the arm's own reach, whatever stands beside
        return self.obstacle

    def prediction(self) -> str:
        """``run ...``, ``pass ...``: what the step would do, blocked (the words after
        "predicted to" in a replan's reason; ``oacplan show`` prints them likewise)."""
        if self.spoils is not None:
            return (f"set its object down where step {self.spoils.step + 1} would "
                    + self.spoils.prediction())
        if self.runs_into:
            back = "" if self.correction is None else \
                f", brought back {1e3 * self.correction:.0f} mm"
            return (f"run its {self.touched_by} {-1e3 * self.touch:.0f} mm "
                    f"into the object it grasps before the fingers close{back}")
        if self.rests:
            if self.table < 0.0:
                return f"run its {self.table_part} {-1e3 * self.table:.0f} mm into the table"
            return f"bring its {self.table_part} down to {1e3 * self.table:.0f} mm over the table"
        if self.clearance < self.margin:
            return f"pass {1e3 * self.clearance:.0f} mm from {self.obstacle} (its {self.part})"
        if self.steered and self.arrival is not None:       # (steered: it has arrived)
            return (f"pass {1e3 * self.clearance:.0f} mm from {self.obstacle} "
                    f"(its {self.part}), steered {1e3 * self.arrival:.0f} mm off its goal")
        # trailing (or a look-ahead's step that gets through only where the arm cannot follow)
        return (f"have the arm trail it by {1e3 * self.lag:.0f} mm and "
                f"{self.lag_angle:.0f} degrees")

    @classmethod
    def from_json(cls, g: dict, margin: float = 0.0) -> StepGeometry:
        """The geometry :meth:`to_json` wrote (``margin``: where it has none, its
        record's)."""
        inf = float("inf")
        return cls(step=g["step"], margin=g.get("margin", margin),
                   clearance=inf if g.get("clearance") is None else g["clearance"],
                   obstacle=g.get("obstacle"), part=g.get("part"),
                   lag=g.get("lag", 0.0), lag_angle=g.get("lag_angle", 0.0),
                   lag_limit=g.get("lag_limit", inf), goal_distance=g.get("goal_distance"),
                   table=g.get("table", inf), table_part=g.get("table_part"),
                   table_margin=g.get("table_margin", 0.0),
                   arrival=g.get("arrival"), tolerance=g.get("tolerance", inf),
                   touch=g.get("touch", inf), touched_by=g.get("touched_by"),
                   touch_margin=g.get("touch_margin", inf), correction=g.get("correction"),
                   spoils=cls.from_json(g["spoils"], margin) if "spoils" in g else None,
                   spoiled_for=g.get("spoiled_for"))

    def to_json(self) -> dict:
        return {"step": self.step, "obstacle": self.obstacle, "part": self.part,
                "clearance": None if not np.isfinite(self.clearance) else self.clearance,
                "margin": self.margin, "lag": self.lag, "lag_angle": self.lag_angle,
                **({"lag_limit": self.lag_limit} if np.isfinite(self.lag_limit) else {}),
                **({"goal_distance": self.goal_distance}
                   if self.goal_distance is not None else {}),
                **({"table": self.table, "table_part": self.table_part,
                    "table_margin": self.table_margin} if np.isfinite(self.table) else {}),
                **({"arrival": self.arrival, "tolerance": self.tolerance}
                   if self.arrival is not None else {}),
                **({"touch": self.touch, "touched_by": self.touched_by,
                    "touch_margin": self.touch_margin} if np.isfinite(self.touch) else {}),
                **({"correction": self.correction} if self.correction is not None else {}),
                **({"spoils": self.spoils.to_json(), "spoiled_for": self.spoiled_for}
                   if self.spoils is not None else {})}


@dataclass
class Prediction:
    """The predicted geometry of a chain, step by step, each against its margin
    (``margin``: the one of steps that do not close the fingers)."""

    steps: list[StepGeometry] = field(default_factory=list)
    margin: float = 0.0
    # the objects the chain sets down, where the sweep leaves them (as they will stand)
    left: dict[str, Pose] = field(default_factory=dict)

    @property
    def infeasible(self) -> StepGeometry | None:
        """The first step under its margin or steered off its goal, or None."""
        return next((s for s in self.steps if s.blocked), None)
