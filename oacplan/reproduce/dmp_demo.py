"""DMPs learned from analytic demonstrations and generalized (``oacplan demo``).

Learns a joint DMP from a minimum-jerk movement and a curved 3-D path, and a Cartesian
DMP (position, rotating orientation, gripper) from one demonstration; generalizes them
to a new goal, a new start, a slower tau, a goal changed mid-movement and a point
obstacle, and measures each against its analytic truth.
"""

from __future__ import annotations

import numpy as np

from oacplan.dmp import DMP, CartesianDMP, ObstacleAvoidance
from oacplan.dmp import _quaternion as quat
from oacplan.reproduce._minimum_jerk import minimum_jerk

DT = 0.002


def positions(t: np.ndarray, start: np.ndarray, goal: np.ndarray) -> np.ndarray:
    """Minimum-jerk positions (T, D) from ``start`` at ``t[0] = 0`` to ``goal`` at ``t[-1]``."""
    return minimum_jerk(start, goal, t[-1], t)[0]


def curved_path(t: np.ndarray) -> np.ndarray:
    """A 3-D path that bends sideways and up between rest at both ends (T, 3)."""
    line = positions(t, np.array([0.3, -0.3, 0.2]), np.array([0.6, 0.25, 0.2]))
    bump = np.sin(np.pi * positions(t, np.zeros(1), np.ones(1)))
    return line + bump * np.array([0.08, -0.05, 0.15])


def showcase(plt) -> tuple[list[tuple[str, float, str]], dict]:
    """The measured rows (name, value, unit) and the figures (file name -> matplotlib
    figure, drawn with ``plt``)."""
    rows: list[tuple[str, float, str]] = []
    figures = {}
    t = np.linspace(0.0, 1.0, 501)

    # 1. Joint DMP: analytic minimum jerk (7 joints) and a curved 3-D path.
    start7, goal7 = np.linspace(-0.5, 0.5, 7), np.linspace(0.8, -0.4, 7)
    joints = positions(t, start7, goal7)
    mj = DMP.learn(t, joints)
    rows.append(("minimum jerk, 7 joints: max reproduction error", _max_error(
        mj.rollout(dt=DT).y, joints[::int(round(DT / (t[1] - t[0])))]), "rad"))
    path = curved_path(t)
    dmp = DMP.learn(t, path)
    reproduced = dmp.rollout(dt=DT)
    rows.append(("curved 3-D path: max reproduction error",
                 _max_error(reproduced.y, path[::int(round(DT / (t[1] - t[0])))]), "m"))
    new_goal = dmp.goal + np.array([0.1, 0.1, 0.15])
    new_start = dmp.start + np.array([0.0, -0.1, 0.1])
    variants = {
        "demonstration": (path, dict()),
        "reproduction": (reproduced.y, dict()),
        "new goal": (dmp.rollout(dt=DT, goal=new_goal, duration=2.0).y, dict(goal=new_goal)),
        "new start": (dmp.rollout(dt=DT, start=new_start, duration=2.0).y, dict()),
        "tau x 1.5": (dmp.rollout(dt=DT, tau=1.5, duration=3.0).y, dict()),
    }
    for name in ("new goal", "new start", "tau x 1.5"):
        y, kwargs = variants[name]
        rows.append((f"curved 3-D path, {name}: goal error after 2 tau",
                     float(np.linalg.norm(y[-1] - kwargs.get("goal", dmp.goal))), "m"))
    figures["joint_dmp.png"] = _path_figure(plt, {k: v[0] for k, v in variants.items()},
                                            "Joint DMP (Pastor eq. 6): curved 3-D path")

    # 2. Goal changed mid-movement (goal filtering), and 3. a point obstacle.
    state, states = dmp.initial_state(), []
    switch = dmp.goal + np.array([-0.15, 0.1, -0.1])
    for n in range(int(2.0 / DT)):
        state = dmp.step(state, DT, goal=switch if n == int(0.4 / DT) else None)
        states.append(state)
    changed = np.array([s.y for s in states])
    acceleration = np.array([s.ydd for s in states])
    rows.append(("goal changed at 0.4 s: goal error after 2 s",
                 float(np.linalg.norm(changed[-1] - switch)), "m"))
    jumps = np.abs(np.diff(acceleration, axis=0)).max(axis=1)
    at = int(0.4 / DT)
    rows.append(("goal changed at 0.4 s: acceleration change per tick at the switch",
                 float(jumps[at - 2:at + 3].max()), "m/s^2"))
    rows.append(("  (unfiltered it would be K |dg| / tau^2 =)", float(
        dmp.stiffness * np.abs(switch - dmp.goal).max() / dmp.tau ** 2), "m/s^2"))
    figures["goal_change.png"] = _goal_change_figure(plt, path, changed, acceleration, switch)
    obstacle = path[250] + np.array([0.0, 0.01, -0.01])
    avoided = dmp.rollout(dt=DT, coupling=[ObstacleAvoidance(obstacle)], duration=1.5).y
    rows.append(("obstacle: closest approach without coupling", float(
        np.linalg.norm(reproduced.y - obstacle, axis=1).min()), "m"))
    rows.append(("obstacle: closest approach with Pastor eq. 10", float(
        np.linalg.norm(avoided - obstacle, axis=1).min()), "m"))
    figures["obstacle.png"] = _path_figure(
        plt, {"reproduction": reproduced.y, "with obstacle term": avoided},
        "Obstacle coupling (Pastor eq. 10)", obstacle)

    # 4. Cartesian DMP: position, a 120 degree turn, gripper closing.
    s = positions(t, np.zeros(1), np.ones(1))
    turn = s * np.array([0.0, 0.0, 2.0 * np.pi / 3]) + np.sin(np.pi * s) * [0.3, 0.0, 0.0]
    q = quat.multiply(quat.exp_rotation(turn), np.array([0.0, 1.0, 0.0, 0.0]))
    gripper = 0.08 - 0.06 * s
    cdmp = CartesianDMP.learn(t, path, q, gripper)
    ctraj = cdmp.rollout(dt=DT)
    step = int(round(DT / (t[1] - t[0])))
    rows.append(("Cartesian: max position reproduction error",
                 _max_error(ctraj.position, path[::step]), "m"))
    rows.append(("Cartesian: max orientation reproduction error",
                 float(np.degrees(_angle(ctraj.quaternion, q[::step]).max())), "deg"))
    goal_q = quat.multiply(quat.exp_rotation(np.array([0.0, 0.6, 0.0])), q[-1])
    moved = cdmp.rollout(dt=DT, goal_position=new_goal, goal_quaternion=goal_q, duration=2.0)
    rows.append(("Cartesian, new pose goal: orientation error after 2 tau",
                 float(np.degrees(_angle(moved.quaternion[-1], goal_q))), "deg"))
    rows.append(("Cartesian: largest | |q| - 1 |", float(np.abs(
        np.linalg.norm(moved.quaternion, axis=1) - 1.0).max()), ""))
    figures["cartesian_dmp.png"] = _quaternion_figure(plt, t, q, ctraj, moved)

    return rows, figures


def _max_error(a: np.ndarray, b: np.ndarray) -> float:
    n = min(a.shape[0], b.shape[0])
    return float(np.abs(a[:n] - b[:n]).max())


def _angle(q1: np.ndarray, q2: np.ndarray) -> np.ndarray:
    """Rotation angle between unit quaternions, accurate near zero."""
    n = min(q1.shape[0], q2.shape[0]) if q1.ndim == 2 else None
    q1, q2 = (q1[:n], q2[:n]) if n else (q1, q2)
    sign = np.where(np.sum(q1 * q2, axis=-1) < 0.0, -1.0, 1.0)[..., None]
    return 4.0 * np.arctan2(np.linalg.norm(q1 - sign * q2, axis=-1),
                            np.linalg.norm(q1 + sign * q2, axis=-1))


def _path_figure(plt, paths: dict, title: str, obstacle: np.ndarray | None = None):
    figure, axes = plt.subplots(1, 2, figsize=(10, 4.2))
    for name, y in paths.items():
        style = "k-" if name == "demonstration" else "--" if name == "reproduction" else "-"
        for axis, (i, j) in zip(axes, [(0, 1), (0, 2)], strict=True):
            axis.plot(y[:, i], y[:, j], style, label=name, lw=2 if style == "k-" else 1.3)
    for axis, label in zip(axes, ["y (m)", "z (m)"], strict=True):
        axis.set_xlabel("x (m)")
        axis.set_ylabel(label)
        axis.set_aspect("equal", adjustable="datalim")
        if obstacle is not None:
            axis.plot(obstacle[0], obstacle[1 if label.startswith("y") else 2], "ro",
                      label="obstacle")
    axes[0].legend(fontsize=8)
    figure.suptitle(title)
    figure.tight_layout()
    return figure


def _goal_change_figure(plt, path, changed, acceleration, switch):
    figure, axes = plt.subplots(1, 2, figsize=(10, 4.2))
    axes[0].plot(path[:, 0], path[:, 1], "k-", label="demonstration")
    axes[0].plot(changed[:, 0], changed[:, 1], label="goal changed at 0.4 s")
    axes[0].plot(switch[0], switch[1], "g*", ms=12, label="new goal")
    axes[0].set_xlabel("x (m)")
    axes[0].set_ylabel("y (m)")
    axes[0].legend(fontsize=8)
    time = np.arange(1, acceleration.shape[0] + 1) * DT
    for i, name in enumerate("xyz"):
        axes[1].plot(time, acceleration[:, i], label=f"{name}''")
    axes[1].axvline(0.4, color="grey", ls=":")
    axes[1].set_xlabel("t (s)")
    axes[1].set_ylabel("acceleration (m/s^2)")
    axes[1].legend(fontsize=8)
    figure.suptitle("Goal change mid-movement: filtered goal, no acceleration jump")
    figure.tight_layout()
    return figure


def _quaternion_figure(plt, t, q, ctraj, moved):
    figure, axes = plt.subplots(1, 2, figsize=(10, 4.2))
    for i, name in enumerate("wxyz"):
        line, = axes[0].plot(t, q[:, i], lw=2, label=f"demo {name}")
        axes[0].plot(ctraj.t, ctraj.quaternion[:, i], "--", color=line.get_color())
        axes[1].plot(moved.t, moved.quaternion[:, i], color=line.get_color(), label=name)
    axes[0].set_title("reproduction (dashed)")
    axes[1].set_title("new position and orientation goal")
    for axis in axes:
        axis.set_xlabel("t (s)")
        axis.legend(fontsize=8)
    figure.suptitle("Cartesian DMP: unit quaternion via log/exp maps")
    figure.tight_layout()
    return figure
