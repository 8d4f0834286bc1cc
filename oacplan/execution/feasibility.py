"""The geometry of a bound chain, checked before it runs (task-and-motion feedback).

A plan is symbolic: a grasp at a place is possible, for the planner, whatever stands
beside it. Before a chain of bound steps runs, its movements are rolled out
kinematically -- the sequenced DMPs as bound, with the obstacle coupling they will run
with (Pastor eq. 10), the arm following them by the controller's inverse kinematics on a
twin (:class:`~oacplan.world.kinematics.KinematicTwin`) -- and the arm's links, the hand
and the object it carries are swept through FCL against every object the step may not
touch, at their perceived poses, and the links' lowest point is kept over the table. An
object the hand grasps sits in it as it did when the fingers closed, and is swept from
the end of its grasp; one it releases stays where it is.

A step whose predicted clearance falls under a margin is infeasible (:class:`Prediction`):
the runner then tries the step's alternatives, or tells the planner that this ground
action cannot be done while its obstacle stands where it does, and replans (the failure
feedback of task-and-motion planning: PDDLStream, Garrett et al. 2020; Srivastava et al.
2014 -- the symbolic planner kept, the geometry fed to it).
"""

from __future__ import annotations

import numpy as np

from oacplan.execution.avoidance import coupling_terms
from oacplan.execution.behaviours import Release, fingers_closing
from oacplan.execution.binding import BoundStep
from oacplan.execution.correction import Correction, Corrector
from oacplan.execution.executor import sequence
from oacplan.execution.parameters import ExecutionParameters
from oacplan.execution.prediction import Prediction, StepGeometry
from oacplan.world.arm import ArmState
from oacplan.world.frames import angle_between, from_matrix, to_matrix
from oacplan.world.geometry import GeometryMirror
from oacplan.world.handling import PLACE_GAP
from oacplan.world.kinematics import KinematicTwin
from oacplan.world.perception import Perception, Pose


class FeasibilityCheck:
    """Predicts the sweep of bound chains in a world (one twin for a run).

    Parameters
    ----------
    world : World
    parameters : ExecutionParameters
    avoid : bool
        Whether the movements run with the obstacle coupling (as the executor's).
    """

    def __init__(self, world, parameters: ExecutionParameters, avoid: bool = True):
        self.world, self.parameters, self.avoid = world, parameters, avoid
        self.dt = world.dt * parameters.feasibility.ticks
        self.twin = KinematicTwin(self.dt, world.controller.gains)
        self.mirror = GeometryMirror(Perception(world))
        self.supposed: dict[str, Pose] = {}

    def close(self) -> None:
        self.twin.close()

    def predict(self, steps: list[BoundStep], start: ArmState | None = None,
                supposed: dict[str, Pose] | None = None) -> Prediction:
        """Roll ``steps`` out from the arm's state now (or ``start``) and sweep them, up
        to the end of the first step under its margin (the steps after it keep no
        clearance); ``supposed``: objects supposed elsewhere than perceived."""
        p = self.parameters
        world, twin = self.world, self.twin
        self.supposed = supposed or {}
        self.mirror.update()
        for name, pose in self.supposed.items():
            self.mirror.set_pose(name, pose)
        arm = start or world.arm.state()
        twin.start(arm.q, arm.opening)
        sequencer = sequence(steps, p.chain)
        state = sequencer.initial_state(start_position=arm.position,
                                        start_quaternion=arm.orientation,
                                        start_gripper=[arm.opening])
        held = self._attached(steps[0].carried) if steps[0].carried else {}
        taken: dict[str, tuple[np.ndarray, np.ndarray]] = {}     # by a grasp of the chain
        prediction = Prediction([StepGeometry(b.index, b.behaviour.clearance_margin,
                                              tolerance=b.behaviour.arrival_tolerance,
                                              touch_margin=p.feasibility.touch_margin,
                                              lag_limit=p.feasibility.follow_lag,
                                              table_margin=p.feasibility.margin)
                                 for b in steps], p.feasibility.margin)
        limit = int(sum(p.chain.timeout * b.tau for b in steps) / self.dt)
        clearances = self._sweep(steps[0], held, prediction.steps[0])
        corrector = Corrector(p.chain)
        for tick in range(limit):
            k = state.index
            bound = steps[k]
            if corrector.active is None:
                cs = state.cartesian
                # the obstacle coupling acts as it will when the step runs (Pastor eq. 10)
                terms = coupling_terms(clearances, cs.position, bound.tau,
                                       bound.behaviour.coupling_scale(bound, cs),
                                       bound.influence, p.avoidance) \
                    if self.avoid else []
                state = sequencer.step(state, self.dt, coupling=terms or None)
                if state.index != k:
                    self._steered(bound, prediction.steps[k],
                                  bound.behaviour.end_arrival(bound, state.cartesian))
                    if prediction.steps[k].blocked:
                        break       # the chain stops there: what follows is not swept
                    held = self._hand_over(steps[state.index], held, taken, prediction.left)
            active = steps[state.index]
            state, correcting = corrector.held(state, active,
                                               lambda g=active.goal.position: g, tick * self.dt)
            cs = state.cartesian
            if correcting is not None:
                clearances = self._brought_back(active, cs, correcting, corrector.active,
                                                prediction.steps[state.index], held)
                continue
            record = prediction.steps[state.index]
            clearances = self._follow(active, cs, record, held, taken)
            if state.index + 1 == len(steps) and cs.linear.phase <= p.chain.end_phase:
                self._steered(active, record, active.behaviour.end_arrival(active, cs))
                break
        return prediction

    def _follow(self, active: BoundStep, cs, record: StepGeometry, held: dict,
                taken: dict) -> list:
        """The twin follows the movement in ``cs`` of step ``active`` (predicted in
        ``record``) for a tick: its arrival and lag, what its fingers take
        (``taken``), its clearances."""
        self.twin.follow(cs.position, cs.quaternion, cs.velocity, cs.angular_velocity,
                         float(cs.gripper[0]))
        self._steered(active, record, active.behaviour.arrival(active, cs))
        tcp, hand = self._lagged(record, cs.position, cs.quaternion)
        open_ = not fingers_closing(active, cs)
        if not open_ and active.target is not None and active.target not in taken:
            # where it sits in the hand: where the hand is as the fingers close on it
            # (swept from the next step: lifted off where it stands, it starts as near
            # its neighbours as it stood)
            taken.update(self._attached(active.target))
        return self._sweep(active, held, record, (tcp, hand), open_)

    def _brought_back(self, active: BoundStep, cs, way: tuple[np.ndarray, np.ndarray],
                      correction: Correction | None, record: StepGeometry,
                      held: dict) -> list:
        """The twin follows the ``way`` back (the hand's position and velocity on it now)
        of step ``active`` onto where it acts for a tick, its phase held in ``cs``,
        uncoupled: its lag and its clearances."""
        if record.correction is None and correction is not None:
            # what the steered hand or its way back touches is pushed sideways
            record.correction = correction.distance
            record.touch_margin = self.parameters.feasibility.corrected_touch_margin
        self.twin.follow(way[0], cs.quaternion, way[1], np.zeros(3), active.start.gripper)
        return self._sweep(active, held, record, self._lagged(record, way[0], cs.quaternion))

    def _lagged(self, record: StepGeometry, position, quaternion
                ) -> tuple[np.ndarray, np.ndarray]:
        """The twin's hand pose now, its lag behind ``position`` and ``quaternion`` kept
        in ``record`` if the largest."""
        tcp, hand = self.twin.tcp_pose()
        record.lag = max(record.lag, float(np.linalg.norm(tcp - position)))
        record.lag_angle = max(record.lag_angle,
                               float(np.degrees(angle_between(hand, quaternion))))
        return tcp, hand

    def _steered(self, bound: BoundStep, record: StepGeometry, arrival: float | None) -> None:
        """Keep ``arrival`` (m off where the step acts) as the step's if it is the first
        and the coupling has acted on the step: an uncoupled movement started elsewhere
        than taught arrives some mm off too, and the phase waits for it."""
        if record.arrival is None and self.avoid and \
                record.clearance < bound.influence:
            record.arrival = arrival

    def _attached(self, name: str) -> dict[str, tuple[np.ndarray, np.ndarray]]:
        """Object ``name`` attached to the twin's hand where it is now: its pose in the
        hand frame (position, rotation)."""
        tcp, hand = self.twin.tcp_pose()
        pose = self.supposed.get(name) or Perception(self.world).pose(name)
        to_hand = to_matrix(hand).T
        return {name: (to_hand @ (pose.position - tcp), to_hand @ to_matrix(pose.orientation))}

    def _hand_over(self, start: BoundStep, held: dict, taken: dict,
                   left: dict[str, Pose]) -> dict[str, tuple[np.ndarray, np.ndarray]]:
        """What the hand carries when ``start`` begins: what it held when the chain
        began, or what a grasp took (as it sat in the hand when the fingers closed);
        nothing once it lets go (what it held is ``left`` where it is, dropped the gap
        it was set down over)."""
        if isinstance(start.behaviour, Release):
            for name, pose in self._carried(held).items():
                left[name] = Pose(pose.position - [0.0, 0.0, PLACE_GAP], pose.orientation)
            return {}
        if start.carried is not None and start.carried not in held:
            return {start.carried: taken[start.carried]} if start.carried in taken else \
                self._attached(start.carried)
        return held

    def _carried(self, held: dict, pose: tuple[np.ndarray, np.ndarray] | None = None
                 ) -> dict[str, Pose]:
        """Where the ``held`` objects are with the twin's hand at ``pose`` (now)."""
        tcp, hand = self.twin.tcp_pose() if pose is None else pose
        rotation = to_matrix(hand)
        return {name: Pose(tcp + rotation @ offset, from_matrix(rotation @ turn))
                for name, (offset, turn) in held.items()}

    def _sweep(self, bound: BoundStep, held: dict, record: StepGeometry,
               pose: tuple[np.ndarray, np.ndarray] | None = None, open_: bool = True) -> list:
        """The twin's clearances to ``bound``'s obstacles now (``pose``: its hand's, if
        read already this tick); the nearest is kept, its lowest point over the table,
        and while the fingers are ``open_`` the nearest approach to the object they are
        to close on."""
        touching = bound.target is not None and open_
        tcp, hand = self.twin.tcp_pose() if pose is None else pose
        geometry = self.twin.geometry
        geometry.update()
        height, part = geometry.lowest()        # over the table top, the plane z = 0
        if height < record.table:
            record.table, record.table_part = height, part
        if not (bound.obstacles or touching):
            return []
        if touching:
            touch = geometry.clearances(self.mirror, [bound.target], couple=0.0)
            if touch and touch[0].distance < record.touch:
                record.touch, record.touched_by = touch[0].distance, touch[0].part
        if not bound.obstacles:
            return []
        for name, carried in self._carried(held, (tcp, hand)).items():
            self.mirror.set_pose(name, carried)
        clearances = geometry.clearances(self.mirror, bound.obstacles, tuple(held),
                                         couple=bound.influence)
        behaviour = bound.behaviour
        for c in clearances:
            # the hand's margin holds for what it closes on or holds, the step's for links
            margin = behaviour.link_margin if c.part.startswith("link") else \
                behaviour.clearance_margin
            if c.distance - margin < record.clearance - record.margin:
                record.clearance, record.obstacle, record.part = c.distance, c.obstacle, c.part
                record.margin = margin
                record.goal_distance = float(np.linalg.norm(tcp - bound.goal.position))
        return clearances
