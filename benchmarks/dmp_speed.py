"""DMP learning and open-loop rollout speed, side by side with movement_primitives.

A 7-D joint DMP and a Cartesian DMP (position + quaternion), each learned from one
demonstration of 1000 samples at dt = 1 ms with 50 basis functions and rolled out at
dt = 1 ms with RK4 (the peer: its default Cython RK4 for positions and its Cython
quaternion step, which is explicit Euler), in the same process.  Times are the best of
repeated runs; errors are measured against the demonstration.  The last row times the
orientation part of our Cartesian rollout alone (the scalar RK4 loop), the floor of the
Cartesian figure.  The closed-loop rows time one control tick, ``step`` fed back its
own state (the peer: its ``step(last_y, last_yd)`` with its default integrators), for
the same DMPs over the same 999 ticks; the executor-like row adds what the executor
passes every tick (a goal position and a measured position, i.e. phase stopping), which
the peer's ``step`` has no arguments for (its figure there is its plain step).  The
sequencer rows time what the control loop calls once per 1/240 s tick:
:meth:`oacplan.dmp.Sequencer.step` on a chain of two of these Cartesian DMPs (with a
gripper DOF) with the executor's arguments, without and with an obstacle coupling term
(Pastor eq. 10), against the peer's plain step again.

BLAS threads are limited to one, as in ``generalize_speed.py`` (set the variables to
measure otherwise): the products here are at most 2,000 x 50 by 50 x 8, where a second
thread only adds hand-off cost; on this shared two-core machine it made the rollout's one
matrix product ten times slower.  Run logs do not depend on it (checked: the shipped
tasks' logs are the same with one thread).

    python benchmarks/dmp_speed.py
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import time  # noqa: E402

import numpy as np  # noqa: E402

from oacplan.dmp import DMP, CartesianDMP, ObstacleAvoidance, Sequencer  # noqa: E402
from oacplan.dmp import _quaternion as quat  # noqa: E402

N_SAMPLES, DT, N_BASIS = 1000, 0.001, 50


def best_time(function, repeats: int) -> float:
    """Shortest wall time (s) of ``repeats`` calls after one warm-up call: the machine is
    shared, and the minimum is the least disturbed by other processes (both sides are
    measured the same way)."""
    function()
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return min(times)


def closed_loop(dmp, steps: int, **kwargs):
    """``steps`` ticks of ``dmp.step`` from its initial state."""
    def run():
        state = dmp.initial_state()
        for _ in range(steps):
            state = dmp.step(state, DT, **kwargs)
    return run


def sequenced(dmp: CartesianDMP, steps: int, coupled: bool):
    """``steps`` ticks of a two-segment chain as the executor runs it: the goal re-bound
    and the measured position passed every tick (phase stopping), and, ``coupled``, an
    obstacle 3 cm beside the hand steering it (Pastor eq. 10)."""
    goal = dmp.linear.goal[:3]
    chain = Sequencer()
    for _ in range(2):
        chain.append(dmp, switch_phase=0.05, goal_position=goal,
                     goal_quaternion=dmp.goal_quaternion, goal_gripper=[0.02])
    beside = np.array([0.0, 0.03, 0.0])

    def run():
        state = chain.initial_state(start_gripper=[0.04])
        for k in range(steps):
            position = state.state.position
            coupling = [ObstacleAvoidance(position + beside, gamma=500.0, beta=1.0,
                                          falloff=0.02)] if coupled else None
            state = chain.step(state, DT, goal_position=goal + 1e-4 * np.sin(k / 50.0),
                               coupling=coupling, actual_position=position + 1e-3,
                               phase_stop_gain=1e3)
    return run


def peer_closed_loop(peer, steps: int):
    """``steps`` ticks of movement_primitives' ``step``, fed back its own output."""
    def run():
        peer.reset()
        y, yd = peer.start_y.copy(), peer.start_yd.copy()
        for _ in range(steps):
            y, yd = peer.step(y, yd)
    return run


def demonstrations():
    """A 7-D joint demo and a Cartesian demo: minimum jerk plus curved detours."""
    t = np.arange(N_SAMPLES) * DT
    s = t / t[-1]
    mj = 10 * s ** 3 - 15 * s ** 4 + 6 * s ** 5
    bump = np.sin(np.pi * mj)
    joint = np.stack([0.3 * i * mj + 0.2 * np.sin(i + 1.0) * bump for i in range(-3, 4)], 1)
    position = np.stack([0.4 + 0.2 * mj, 0.15 * bump, 0.3 - 0.1 * mj], 1)
    rotation = np.stack([0.6 * mj, 1.1 * mj, -0.5 * bump], 1)
    quaternion = quat.multiply(quat.exp_rotation(rotation), np.array([0.0, 1.0, 0.0, 0.0]))
    return t, joint, position, quaternion


def angle_between(q1: np.ndarray, q2: np.ndarray) -> np.ndarray:
    """Rotation angle (rad) between unit quaternions (..., 4)."""
    dot = np.clip(np.abs(np.sum(q1 * q2, axis=-1)), 0.0, 1.0)
    return 2.0 * np.arccos(dot)


def main() -> None:
    from movement_primitives.dmp import DMP as PeerDMP
    from movement_primitives.dmp import CartesianDMP as PeerCartesianDMP

    t, joint, position, quaternion = demonstrations()
    tau = float(t[-1])
    steps = N_SAMPLES - 1
    rows = []

    # 7-D joint DMP
    ours = DMP.learn(t, joint, n_basis=N_BASIS)
    peer = PeerDMP(n_dims=7, execution_time=tau, dt=DT, n_weights_per_dim=N_BASIS)
    peer.imitate(t, joint)
    learn_ours = best_time(lambda: DMP.learn(t, joint, n_basis=N_BASIS), 20)
    learn_peer = best_time(lambda: peer.imitate(t, joint), 5)
    roll_ours = best_time(lambda: ours.rollout(dt=DT), 20)
    roll_peer = best_time(lambda: peer.open_loop(), 5)
    traj = ours.rollout(dt=DT)
    _, peer_y = peer.open_loop()
    step_ours = best_time(closed_loop(ours, steps), 10)
    step_peer = best_time(peer_closed_loop(peer, steps), 5)
    rows += [("joint 7-D learn (ms)", learn_ours * 1e3, learn_peer * 1e3),
             ("joint 7-D rollout (us/step)", roll_ours / steps * 1e6, roll_peer / steps * 1e6),
             ("joint 7-D closed-loop step (us/step)", step_ours / steps * 1e6,
              step_peer / steps * 1e6),
             ("joint 7-D end-point error (rad)", np.abs(traj.y[-1] - joint[-1]).max(),
              np.abs(peer_y[-1] - joint[-1]).max()),
             ("joint 7-D max reproduction error (rad)",
              np.abs(traj.y[:N_SAMPLES] - joint).max(), np.abs(peer_y[:N_SAMPLES] - joint).max())]

    # Cartesian DMP
    pose = np.hstack((position, quaternion))
    ours_c = CartesianDMP.learn(t, position, quaternion, n_basis=N_BASIS)
    peer_c = PeerCartesianDMP(execution_time=tau, dt=DT, n_weights_per_dim=N_BASIS)
    peer_c.imitate(t, pose)
    learn_ours = best_time(lambda: CartesianDMP.learn(t, position, quaternion,
                                                        n_basis=N_BASIS), 20)
    learn_peer = best_time(lambda: peer_c.imitate(t, pose), 3)
    roll_ours = best_time(lambda: ours_c.rollout(dt=DT), 20)
    roll_peer = best_time(lambda: peer_c.open_loop(), 3)
    ctraj = ours_c.rollout(dt=DT)
    _, peer_pose = peer_c.open_loop()
    peer_q = peer_pose[:, 3:] / np.linalg.norm(peer_pose[:, 3:], axis=1, keepdims=True)
    step_ours = best_time(closed_loop(ours_c, steps), 10)
    step_executor = best_time(closed_loop(ours_c, steps, goal_position=position[-1],
                                          actual_position=position[0]), 10)
    step_peer = best_time(peer_closed_loop(peer_c, steps), 5)
    gripper = CartesianDMP.learn(t, position, quaternion, np.linspace(0.04, 0.02, N_SAMPLES),
                                 n_basis=N_BASIS)
    tick_free = best_time(sequenced(gripper, steps, False), 5)
    tick_coupled = best_time(sequenced(gripper, steps, True), 5)
    rows += [("Cartesian learn (ms)", learn_ours * 1e3, learn_peer * 1e3),
             ("Cartesian rollout (us/step)", roll_ours / steps * 1e6, roll_peer / steps * 1e6),
             ("Cartesian closed-loop step (us/step)", step_ours / steps * 1e6,
              step_peer / steps * 1e6),
             ("Cartesian step + goal + measured pos. (us/step)",
              step_executor / steps * 1e6, step_peer / steps * 1e6),
             ("Sequencer.step, Cartesian, executor's arguments (us/tick)",
              tick_free / steps * 1e6, step_peer / steps * 1e6),
             ("Sequencer.step, as above + obstacle coupling (us/tick)",
              tick_coupled / steps * 1e6, step_peer / steps * 1e6),
             ("Cartesian end-point position error (m)",
              np.abs(ctraj.position[-1] - position[-1]).max(),
              np.abs(peer_pose[-1, :3] - position[-1]).max()),
             ("Cartesian end-point orientation error (rad)",
              float(angle_between(ctraj.quaternion[-1], quaternion[-1])),
              float(angle_between(peer_q[-1], quaternion[-1]))),
             ("Cartesian max orientation reproduction error (rad)",
              float(angle_between(ctraj.quaternion[:N_SAMPLES], quaternion).max()),
              float(angle_between(peer_q[:N_SAMPLES], quaternion).max()))]

    # The orientation loop alone: what the Cartesian rollout costs at least.
    from oacplan.dmp import _orientation
    drive = np.zeros((steps, 3)).tolist()
    loop = best_time(lambda: _orientation.rollout("rk4", (0.3, -0.2, 0.5, 0.0, 0.0, 0.0), DT,
                                                  -156.25, -25.0, drive, drive, drive), 20)
    rows.append(("Cartesian rollout, orientation loop alone (us/step)", loop / steps * 1e6,
                 roll_peer / steps * 1e6))

    print(f"{N_SAMPLES} samples, dt = {DT * 1e3:g} ms, {N_BASIS} basis functions, RK4, "
          f"BLAS threads {os.environ['OPENBLAS_NUM_THREADS']}")
    print(f"{'measure':<50} {'oacplan':>12} {'movement_primitives':>20} {'ratio':>8}")
    for name, value_ours, value_peer in rows:
        ratio = value_peer / value_ours if value_ours > 0 else float("inf")
        print(f"{name:<50} {value_ours:>12.4g} {value_peer:>20.4g} {ratio:>7.1f}x")
    print("ratio = movement_primitives / oacplan (> 1: oacplan faster or more accurate)")


if __name__ == "__main__":
    main()
