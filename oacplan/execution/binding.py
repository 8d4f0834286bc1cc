"""Binding a plan step to a movement: which DMP, from where, to which goal, how fast.

A plan step names a primitive variant and its arguments (``grasp_bottle bottle home``);
the variant's ``movement`` section (:mod:`oacplan.oac.movement`) says how its goal binds
to the objects.  Binding turns that into a DMP instance:

- **start**: the robot's state now (or, inside a chain, the predecessor's state at the
  switch, Pastor section III-C);
- **goal position** from the *perceived* object poses.  A binding names the point where
  the hand acts on the object -- ``pose(?obj).grasp_point`` is where the fingers close,
  ``pose(?to).top`` where a carried object's bottom is set down, ``pose(?cup).pour_point``
  where the hand holds a pourer so that its stream lands in the cup.  The demonstration
  may go on after that instant (a grasp lifts the object), so the DMP's goal is the
  bound point plus what the demonstration did after it:

  .. math:: g = p_\\mathrm{bound} + (y_\\mathrm{demo}(T) - y_\\mathrm{demo}(t_a))

  with :math:`t_a` the instant the fingers start to close for a grasp, the end
  otherwise.  This is Pastor's generalization by the goal (section II): the goal moves
  with the object.  Where the hand must be at the point at :math:`t_a` although the
  movement starts elsewhere than taught, the behaviour sets the offset instead by
  eq. 6's linearity (:meth:`~oacplan.execution.behaviours.Behaviour.goal_offset`,
  :mod:`oacplan.execution.arrival`: a grasp, a pour), once more when the step starts;
- **goal orientation**: ``approach`` propagates the position DMP from the start to the
  goal and points the hand along the average of its velocity at the end of the reach
  (Pastor section IV-B); ``demo`` the demonstrated final one, ``start`` the current one;
- **gripper**: ``width(?obj)`` closes on the object (to the opening the fingers
  measured on it when taught); ``open``, ``closed``, ``start``;
- **tau**: the movement's ``duration``, or longer where that would ask the hand to move
  faster than the arm can follow (:func:`shortest_tau`; a pour also waits at full tilt
  for its water as it runs: :mod:`oacplan.execution.pouring`).

Movements are learned once per run, before it starts (:func:`learned_movements`,
through :class:`oacplan.oac.learned.LearnedMovement`, the library's one way to turn a
movement section into a DMP): a plan that pours three times learns the pour once.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass, field

import numpy as np

from oacplan.dmp import CartesianDMP
from oacplan.execution.approaches import TAUGHT, Approach, turned
from oacplan.execution.behaviours import BEHAVIOURS, Behaviour
from oacplan.execution.parameters import ExecutionParameters, SpeedLimits
from oacplan.oac.demonstration import Demonstration
from oacplan.oac.kinds import read_kind
from oacplan.oac.learned import LearnedMovement
from oacplan.oac.movement import Binding, Movement
from oacplan.world.frames import from_axis_angle, multiply, to_matrix, z_axis
from oacplan.world.grasp import approach_direction, grasp_point, taught_from_above
from oacplan.world.gripper import MAX_OPENING, reach_end
from oacplan.world.handling import PLACE_GAP, POUR_HEIGHT, POUR_SHORT
from oacplan.world.placement import grip_width


def shortest_tau(demo: Demonstration, limits: SpeedLimits = SpeedLimits()) -> float:
    """The shortest duration (s) at which the demonstration's peak speed and turn rate
    stay within ``limits`` (a DMP run at ``tau`` scales the taught velocities by
    ``T / tau``)."""
    dt = np.diff(demo.t)
    speed = np.linalg.norm(np.diff(demo.position, axis=0), axis=1) / dt
    # the angle between samples, 2 asin |vector part of q_{k+1} q_k*|: well conditioned
    # when small (2 acos |q_{k+1} . q_k| is not: the demonstrations' 6 decimals alone
    # read as 0.7 rad/s)
    w, v = demo.orientation[:, :1], demo.orientation[:, 1:]
    relative = w[:-1] * v[1:] - w[1:] * v[:-1] - np.cross(v[1:], v[:-1])
    turn_rate = 2.0 * np.arcsin(np.minimum(1.0, np.linalg.norm(relative, axis=1))) / dt
    duration = float(demo.t[-1] - demo.t[0])
    return duration * max(float(speed.max()) / limits.max_speed,
                          float(turn_rate.max()) / limits.max_turn_rate)


@dataclass(frozen=True)
class Goal:
    """A bound goal: TCP position (3,), orientation ``(w, x, y, z)``, finger opening (m)."""

    position: np.ndarray
    quaternion: np.ndarray
    gripper: float


@dataclass
class BoundStep:
    """One plan step bound to its movement.

    Attributes
    ----------
    index : int
        Position of the step in the plan (0-based).
    action, args : str, tuple of str
        The plan step (schema name and arguments).
    primitive : str
        The primitive's name (``grasp``).
    dmp : CartesianDMP
        The learned movement (position, orientation, one gripper DOF).
    tau : float
        Temporal scaling (s).
    goal : Goal
        The goal at binding time; the position is re-bound every tick
        (:meth:`Binder.goal_position`) so the movement follows a moving object.
    start : Goal
        The start the goal was bound from (predicted for later steps of a chain).
    obstacles : list of str
        Objects this step must stay clear of: all but those its behaviour may touch
        and what is held.
    carried : str or None
        The object the hand carries during the step.
    behaviour : Behaviour
        The kind of step (:mod:`.behaviours`), declared by its primitive.
    follows_hand : bool
        The goal orientation is the hand's when the step starts (``orientation: start``).
    stop : bool
        Whether the movement comes to rest at the end (the next one opens or closes
        the gripper, it comes to rest itself, or it is the last one).
    target : str or None
        The object the step closes the fingers on (a grasp's).
    approach : Approach
        How the movement differs from the taught one (turned, uncoupled): tried when the
        taught one is blocked (:mod:`.chains`).
    """

    index: int
    action: str
    args: tuple[str, ...]
    primitive: str
    movement: Movement
    dmp: CartesianDMP
    demo: Demonstration
    tau: float
    goal: Goal
    start: Goal
    offset: np.ndarray
    behaviour: Behaviour
    obstacles: list[str] = field(default_factory=list)
    carried: str | None = None
    follows_hand: bool = False
    stop: bool = False
    target: str | None = None
    approach: Approach = TAUGHT

    def describe(self) -> str:
        return "(" + " ".join((self.action, *self.args)) + ")"

    @property
    def influence(self) -> float:
        """How near (m) an obstacle must be to couple into the movement: its behaviour's,
        or none for an uncoupled approach."""
        return self.behaviour.influence if self.approach.coupled else 0.0


def movement_key(movement: Movement) -> tuple:
    """What identifies a movement's learned DMP: variants sharing it learn it once."""
    return (movement.demo, movement.dmp, movement.examples)


def learned_movements(task) -> dict[tuple, LearnedMovement]:
    """The learned movement of every variant of ``task``'s library (any of them may be
    bound), keyed by :func:`movement_key`: every file they read is read and checked
    now (:class:`~oacplan.oac.learned.LearnedMovement`)."""
    learned: dict[tuple, LearnedMovement] = {}
    for variant in task.library.variants.values():
        key = movement_key(variant.movement)
        if key not in learned:
            learned[key] = LearnedMovement(variant.movement)
    return learned


class Binder:
    """Binds plan steps of a task to DMP instances in a world.

    Parameters
    ----------
    task : oacplan.oac.Task
    world : oacplan.world.World
    perception : oacplan.world.perception.Perception
        Where object poses come from (never the task file's poses).
    """

    def __init__(self, task, world, perception, movements: dict | None = None,
                 parameters: ExecutionParameters = ExecutionParameters()):
        self.task = task
        self.world = world
        self.perception = perception
        self.parameters = parameters
        self._learned = learned_movements(task) if movements is None else movements

    def seeing(self, perception) -> Binder:
        """This binder reading object poses from ``perception`` instead."""
        other = copy.copy(self)
        other.perception = perception
        return other

    # -- learned movements --------------------------------------------------------

    def learn(self, movement: Movement,
              values: dict[str, str]) -> tuple[CartesianDMP, Demonstration]:
        """The movement's DMP for this step and the demonstration it stands for
        (:class:`oacplan.oac.learned.LearnedMovement`, learned once per movement).

        ``demos``: generalized at the query point read from the perceived world (Ude
        section 3); the demonstration it stands for is the nearest example's recording
        (with the generalized rollout in its place the moving-coaster test's cup missed
        the coaster; not traced further).  Outside the examples' kernel
        support, the nearest example alone (generalized by its goal, Pastor section II).
        """
        learned = self._learned[movement_key(movement)]
        if learned.query_size is None:
            return learned.dmp(), learned.reference()
        if movement.query is None:          # read_movement requires one with demos
            raise ValueError("a movement learned from examples has no query")
        query = self.point(movement.query, values, np.array([1.0, 0, 0, 0]), None, None, None)
        if learned.covers(query):
            return learned.dmp(query), learned.nearest(query)[1]
        return learned.nearest(query)

    # -- goals ----------------------------------------------------------------------

    def _parameters(self, variant, args) -> dict[str, str]:
        return {"?" + name: arg for name, arg in zip(variant.parameters, args, strict=True)}

    def point(self, binding: Binding, values: dict[str, str], orientation: np.ndarray,
              carried: str | None, start: Goal | None,
              demo: Demonstration | None) -> np.ndarray:
        """The bound point of a position binding, from the perceived world now
        (``start`` and ``demo``, the step's, are read by ``relative``; ``demo`` by
        ``top`` too, for how it held what it carries)."""
        if binding.kind == "value":
            return np.asarray(binding.value, dtype=float)
        if binding.kind == "keyword":
            if start is None or demo is None:
                raise ValueError("relative: the step's start and demonstration are needed")
            # relative: the demonstrated displacement, in the hand's frame (backing out of
            # a grasp is along the hand's approach, whichever way the hand points now)
            turn = to_matrix(start.quaternion) @ to_matrix(demo.orientation[0]).T
            return start.position + turn @ (demo.position[-1] - demo.position[0])
        if binding.variable is None:
            raise ValueError(f"a {binding.kind} binding without a parameter")
        name = values[binding.variable]
        attribute = binding.attribute
        if name in self.world.layout.locations:
            base = np.array(self.world.layout.locations[name].position, dtype=float)
            if attribute not in ("position", "top"):
                raise ValueError(f"pose({binding.variable}).{attribute}: {name} is a "
                                 "location, it has only a position and a top")
            pose_position, body = base, None
        else:
            pose = self.perception.pose(name)
            body = self.world.bodies[name]
            pose_position = pose.position
        if attribute == "position":
            return pose_position.copy()
        if attribute in ("grasp_point", "grasp_point_from_above") and body is not None:
            return grasp_point(body, pose_position,     # (a location has none)
                               from_above=attribute == "grasp_point_from_above")
        if attribute == "top":
            top = pose_position.copy()
            if body is not None:
                top = top + z_axis(pose.orientation) * body.height
            if carried is not None:      # the carried object's bottom goes there
                lift = grasp_point(self.world.bodies[carried], np.zeros(3),
                                   from_above=taught_from_above(demo))
                top = top + lift + [0.0, 0.0, PLACE_GAP]
            return top
        if attribute == "pour_point":
            # The pourer is held with the hand's z axis horizontal; tilting it about that
            # axis pours along u = e_z x z_hand (as the teacher poured).
            z_hand = z_axis(orientation)
            u = np.cross([0.0, 0.0, 1.0], z_hand)
            u = u / np.linalg.norm(u)
            point = np.array([pose_position[0], pose_position[1], POUR_HEIGHT])
            return point - POUR_SHORT * u
        raise ValueError(f"pose(?x).{attribute}: not a point")

    def argument(self, bound: BoundStep, variable: str) -> str:
        """The object a step's primitive ``variable`` (``"?cup"``) is bound to."""
        return self._parameters(self.task.variant(bound.action), bound.args)[variable]

    def goal_position(self, bound: BoundStep) -> np.ndarray:
        """The step's goal position from the perceived world now (moving goals)."""
        variant = self.task.variant(bound.action)
        values = self._parameters(variant, bound.args)
        point = self.point(bound.movement.goal["position"], values, bound.goal.quaternion,
                           bound.carried, bound.start, bound.demo)
        return point + bound.offset

    def bind(self, index: int, action: str, args: tuple[str, ...], start: Goal,
             holding: str | None, approach: Approach = TAUGHT) -> BoundStep:
        """Bind plan step ``index`` starting from ``start`` with ``holding`` in the hand,
        its movement made by ``approach`` (one of its behaviour's)."""
        variant = self.task.variant(action)
        movement = variant.movement
        values = self._parameters(variant, args)
        dmp, demo = self.learn(movement, values)
        behaviour = BEHAVIOURS[variant.behaviour](self.parameters)
        offset = demo.position[-1] - demo.position[behaviour.goal_anchor(demo)]
        if movement.goal["position"].kind == "keyword":
            # relative: the taught movement in the hand's frame, turned to the hand now
            dmp = turned(dmp, to_matrix(start.quaternion) @ to_matrix(demo.orientation[0]).T)
        else:
            dmp, offset = approach.apply(dmp, offset)
        carried = behaviour.carried(holding)
        gripper_binding = movement.goal.get("gripper", Binding("keyword", value="start"))
        gripper = self._gripper(gripper_binding, values, start.gripper, demo)
        orientation_binding = movement.goal.get("orientation", Binding("keyword",
                                                                       value="demo"))
        # The pour point depends on the orientation; the approach on the position: bind
        # the orientation first unless it is the approach.
        quaternion = self._orientation(orientation_binding, values, start, dmp)
        tau = max(float(movement.duration), shortest_tau(demo, self.parameters.speed))
        point = self.point(movement.goal["position"], values,
                           quaternion if quaternion is not None else start.quaternion,
                           carried, start, demo)
        bound_offset = behaviour.goal_offset(dmp, demo, start.position, point)
        if bound_offset is not None:
            offset = bound_offset
        position = point + offset
        if quaternion is None:     # approach: Pastor IV-B
            quaternion = self.approach(dmp, demo, start, position, tau)
        touched = behaviour.may_touch(args, values, movement)
        obstacles = [n for n in self.world.bodies if n not in touched and n != holding]
        follows_hand = orientation_binding.kind == "keyword" and \
            orientation_binding.value == "start"
        return BoundStep(index, action, tuple(args), variant.primitive, movement, dmp, demo,
                         tau, Goal(position, quaternion, gripper), start, offset, behaviour,
                         obstacles, carried, follows_hand,
                         target=behaviour.target(values, movement), approach=approach)

    def approach(self, dmp: CartesianDMP, demo: Demonstration, start: Goal, goal: np.ndarray,
                 tau: float) -> np.ndarray:
        """Hand orientation along the approach of the propagated movement (Pastor IV-B).

        The position DMP is rolled out from ``start`` to ``goal``; the velocities of the
        last tenth of the reach -- the samples before the fingers start to close -- are
        averaged into the approach direction.  The demonstration's own approach,
        averaged the same way, gave its final hand orientation; the new orientation is
        that one turned by the rotation taking the demonstrated approach to the new one
        (so an unchanged approach gives exactly the taught hand orientation, and the
        object sits in the hand as it was taught to).
        """
        dt = self.world.dt
        rollout = dmp.rollout(dt=dt, start_position=start.position,
                              start_quaternion=start.quaternion,
                              start_gripper=[start.gripper], goal_position=goal, tau=tau)
        fraction = reach_end(demo.gripper) / len(demo.t)
        end = max(2, int(round(fraction * len(rollout.t))))
        new = approach_direction(rollout.velocity[:end], window=max(1, end // 10))
        taught_end = max(2, reach_end(demo.gripper))
        velocity = np.gradient(demo.position[:taught_end], demo.t[:taught_end], axis=0)
        taught = approach_direction(velocity, window=max(1, taught_end // 10))
        turn = _rotation_between(taught, new)
        q = multiply(turn, demo.orientation[taught_end - 1])
        return q / np.linalg.norm(q)

    def _orientation(self, binding: Binding, values, start: Goal, dmp: CartesianDMP):
        if binding.kind == "keyword":
            if binding.value == "approach":
                return None
            if binding.value == "start":
                return start.quaternion.copy()
            return dmp.goal_quaternion.copy()
        if binding.kind == "value":
            return np.asarray(binding.value, dtype=float)
        return self.perception.pose(values[binding.variable]).orientation

    def _gripper(self, binding: Binding, values, current: float, demo: Demonstration) -> float:
        if binding.kind == "width":
            # The fingers measure more than the object's width when closed on it (their
            # pads): the taught final opening, shifted by how much wider this object is
            # than the kind the teacher grasped.
            body = self.world.bodies[values[binding.variable]]
            kind = read_kind(body.kind, self.world.layout.objects_dir)
            return float(demo.gripper[-1] + grip_width(body.shape, body.size)
                         - grip_width(kind.shape, kind.size))
        value = binding.value
        if binding.kind == "value" and isinstance(value, float):     # a width (m)
            return value
        return {"open": MAX_OPENING, "closed": 0.0}.get(str(value), current)  # a keyword


def _rotation_between(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The shortest rotation ``(w, x, y, z)`` taking unit vector ``a`` to ``b``."""
    axis = np.cross(a, b)
    sine, cosine = float(np.linalg.norm(axis)), float(np.dot(a, b))
    if sine < 1e-9:
        return np.array([1.0, 0.0, 0.0, 0.0]) if cosine > 0 else \
            from_axis_angle([0.0, 0.0, 1.0], np.pi)
    return from_axis_angle(axis / sine, float(np.arctan2(sine, cosine)))
