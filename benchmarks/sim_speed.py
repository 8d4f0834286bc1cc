"""Speed and accuracy of the simulated world (issue 5).

Measures, on this machine, headless:

1. Real-time factor (simulated s per wall s) of a scripted grasp-lift-pour -- grasp the
   bottle at spot_e, lift, carry it beside the cup at spot_a, tilt, hold -- without
   water and with water particles (target >= 10x and >= 4x), with the share poured.
2. Cost of one control tick, physics excluded: a Cartesian DMP step (oacplan.dmp) plus
   our resolved-rate IK tick (target < 0.2 ms), next to PyBullet's own
   ``calculateInverseKinematics`` (the peer), and the physics step alone.
3. Tracking error (mm, degrees) of the TCP along a minimum-jerk reach and a 110 degree
   pouring rotation: our controller next to PyBullet's IK driving the same PD targets;
   and ours along each shipped movement (the DMP learned from its demonstration).
4. Grasp slip: how far a cup and the full bottle move in the hand over a 3 s hold.
5. The shipped grasp generalized to a 4 x 4 grid of new cup positions, both kinds side
   by side: one demonstration with its goal moved (Pastor) and locally weighted
   regression over the 19 demonstrations of the workspace grid (Ude): success rate in the
   simulator (cup held and lifted) and distance of the hand from the grasp point when
   the fingers start to close (grasp and place: ``benchmarks/generalization_trials.py``).

Usage::

    python benchmarks/sim_speed.py [--particles 30] [--repeat 3]
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np
import pybullet

from oacplan.dmp import CartesianDMP
from oacplan.world import ObjectSpec, World
from oacplan.world.arm import HOME, TCP_LINK
from oacplan.world.frames import angle_between, from_axis_angle, multiply, to_pybullet
from oacplan.world.grasp import orientation_from_approach
from oacplan.world.particles import count_inside
from oacplan.world.perception import Perception
from oacplan.world.scripted import Script, Waypoint, grasp, pour_waypoints, run
from oacplan.world.teacher import read_csv
from oacplan.world.trials import Generalizers, grid_trials

DT = 1.0 / 240.0


def grasp_lift_pour(particles: int) -> tuple[float, float, int]:
    """Simulated seconds, wall seconds and particles in the cup of one grasp-lift-pour."""
    specs = [ObjectSpec("bottle", "bottle", "spot_e", particles=particles),
             ObjectSpec("cup", "cup", "spot_a")]
    with World(specs) as world:
        t0, wall = world.time, time.perf_counter()
        orientation = grasp(world, "bottle", [0, -1, 0])
        cup = Perception(world).pose("cup").position
        p, q = world.arm.tcp_pose()
        run(world, Script(p, q, 0.0, pour_waypoints(orientation, cup)))
        wall = time.perf_counter() - wall
        inside = count_inside(world.client, world.bodies["cup"], world.particles)
        return world.time - t0, wall, inside


class PyBulletIK:
    """The peer: PyBullet's damped-least-squares IK (null space to HOME) -> PD targets."""

    def __init__(self, world):
        arm = world.arm
        self.world, self.arm = world, arm
        self.lower = list(arm.lower) + [0.0, 0.0]
        self.upper = list(arm.upper) + [0.04, 0.04]
        self.ranges = [hi - lo for hi, lo in zip(self.upper, self.lower, strict=True)]
        self.rest = list(HOME) + [0.04, 0.04]

    def tick(self, position, orientation, opening, velocity=None, angular_velocity=None):
        q = pybullet.calculateInverseKinematics(
            self.arm.body, TCP_LINK, list(position), to_pybullet(orientation),
            lowerLimits=self.lower, upperLimits=self.upper, jointRanges=self.ranges,
            restPoses=self.rest, maxNumIterations=5, physicsClientId=self.world.client)
        self.arm.command(np.array(q[:7]), np.zeros(7), opening)


def tracking(controller_factory, movement: str) -> tuple[float, float, float, float]:
    """Mean and max position (mm) and orientation (deg) error along a movement."""
    with World() as world:
        controller = controller_factory(world)
        if movement == "reach":
            p0, q0 = world.arm.tcp_pose()
            script = Script(p0, q0, 0.08, [Waypoint(p0 + [0.1, 0.25, -0.12], q0, 0.08, 1.5),
                                           Waypoint(p0 + [0.1, -0.2, -0.2], q0, 0.08, 1.5)])
        else:
            side = orientation_from_approach([0, -1, 0])
            grip = np.array([0.37, 0.0, 0.2])
            run(world, Script(*world.arm.tcp_pose(), 0.0, [Waypoint(grip, side, 0.0, 2.5),
                                                           Waypoint(grip, side, 0.0, 0.5)]))
            tilted = multiply(from_axis_angle([0, 1, 0], np.radians(110)), side)
            script = Script(grip, side, 0.0, [Waypoint(grip, tilted, 0.0, 1.5),
                                              Waypoint(grip, side, 0.0, 1.5)])
        errors = []
        for k in range(int(round(script.duration / DT))):
            s = script(k * DT)
            controller.tick(s.position, s.orientation, s.opening, s.velocity,
                            s.angular_velocity)
            world.step()
            p, q = world.arm.tcp_pose()
            r = script((k + 1) * DT)
            errors.append((np.linalg.norm(p - r.position) * 1e3,
                           np.degrees(angle_between(q, r.orientation))))
        e = np.array(errors)
        return e[:, 0].mean(), e[:, 0].max(), e[:, 1].mean(), e[:, 1].max()


SHIPPED = ("grasp_cup", "grasp_bottle", "place_cup", "place_bottle", "release", "pour",
           "retreat")


def shipped_tracking(name: str) -> tuple[float, float, float, float]:
    """Tracking error along a shipped movement: its DMP's rollout, in an empty world."""
    demo = read_csv(Path(__file__).resolve().parents[1] / "library" / "demos" / f"{name}.csv")
    dmp = CartesianDMP.learn(demo.t, demo.position, demo.orientation, demo.gripper[:, None])
    r = dmp.rollout(dt=DT)
    with World() as world:
        run(world, Script(*world.arm.tcp_pose(), 0.08, [
            Waypoint(r.position[0], r.quaternion[0], float(r.gripper[0, 0]), 2.5),
            Waypoint(r.position[0], r.quaternion[0], float(r.gripper[0, 0]), 0.5)]))
        errors = []
        for k in range(len(r.t) - 1):
            world.controller.tick(r.position[k], r.quaternion[k], float(r.gripper[k, 0]),
                                  r.velocity[k], r.angular_velocity[k])
            world.step()
            p, q = world.arm.tcp_pose()
            errors.append((np.linalg.norm(p - r.position[k + 1]) * 1e3,
                           np.degrees(angle_between(q, r.quaternion[k + 1]))))
        e = np.array(errors)
        return e[:, 0].mean(), e[:, 0].max(), e[:, 1].mean(), e[:, 1].max()


def tick_costs(repeat: int) -> dict[str, float]:
    """Microseconds per call: DMP step, our IK tick, the peer's, physics with/without water."""
    costs = {}
    with World() as world:
        p0, q0 = world.arm.tcp_pose()
        script = Script(p0, q0, 0.08, [Waypoint(p0 + [0.1, 0.2, -0.15],
                                                multiply(from_axis_angle([0, 0, 1], 0.5), q0),
                                                0.02, 2.0)])
        t = np.arange(0.0, script.duration + DT / 2, DT)
        samples = [script(x) for x in t]
        dmp = CartesianDMP.learn(t, [s.position for s in samples],
                                 [s.orientation for s in samples],
                                 [[s.opening] for s in samples])
        n = len(t) - 1
        best = {}
        for _ in range(repeat):
            state = dmp.initial_state()
            start = time.perf_counter()
            for _ in range(n):
                state = dmp.step(state, DT)
            best["dmp"] = min(best.get("dmp", np.inf), (time.perf_counter() - start) / n)
            for name, controller in (("ik", world.controller), ("peer", PyBulletIK(world))):
                world.arm.reset(HOME)
                world.controller.reset()
                elapsed = 0.0
                for s in samples[1:]:
                    start = time.perf_counter()
                    controller.tick(s.position, s.orientation, s.opening, s.velocity,
                                    s.angular_velocity)
                    elapsed += time.perf_counter() - start
                    world.step()
                best[name] = min(best.get(name, np.inf), elapsed / n)
            start = time.perf_counter()
            world.step(n)
            best["physics arm"] = min(best.get("physics arm", np.inf),
                                      (time.perf_counter() - start) / n)
    with World([ObjectSpec("bottle", "bottle", "spot_e", particles=30)]) as world:
        for _ in range(repeat):
            start = time.perf_counter()
            world.step(240)
            best["physics water"] = min(best.get("physics water", np.inf),
                                        (time.perf_counter() - start) / 240)
    costs.update({k: v * 1e6 for k, v in best.items()})
    return costs


def slip(kind: str, spot: str, particles: int) -> float:
    """Millimetres the object moves relative to the TCP over a 3 s hold after lifting."""
    with World([ObjectSpec("obj", kind, spot, particles=particles)]) as world:
        grasp(world, "obj", [0, -1, 0])
        seen = Perception(world)
        before = seen.pose("obj").position - world.arm.tcp_pose()[0]
        p, q = world.arm.tcp_pose()
        run(world, Script(p, q, 0.0, [Waypoint(p, q, 0.0, 3.0)]))
        after = seen.pose("obj").position - world.arm.tcp_pose()[0]
        return float(np.linalg.norm(after - before) * 1e3)


def grasp_grid() -> dict[str, tuple[int, int, float, float]]:
    """Per kind: successes, trials, mean and max miss of the grasp point (mm)."""
    demos = Path(__file__).resolve().parents[1] / "library" / "demos"
    grid = [(x, y) for x in np.linspace(0.36, 0.60, 4) for y in np.linspace(-0.28, 0.12, 4)]
    results = {}
    for kind, outcomes in grid_trials(Generalizers(demos), "grasp_cup", grid).items():
        miss = [o.error_mm for o in outcomes]
        results[kind] = (sum(o.success for o in outcomes), len(outcomes), float(np.mean(miss)),
                         float(np.max(miss)))
    return results


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--particles", type=int, default=30)
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()

    print(f"1. grasp-lift-pour, real-time factor (best of {args.repeat})")
    print(f"   {'water':>8} {'sim s':>7} {'wall s':>7} {'RTF':>6} {'target':>7} {'in cup':>8}")
    for particles, target in ((0, 10.0), (args.particles, 4.0)):
        runs = [grasp_lift_pour(particles) for _ in range(args.repeat)]
        sim, wall, inside = min(runs, key=lambda r: r[1])
        share = f"{inside}/{particles}" if particles else "-"
        print(f"   {particles:>8} {sim:7.2f} {wall:7.2f} {sim / wall:6.1f} {target:6.0f}x "
              f"{share:>8}")

    print(f"\n2. cost of one tick (us, best of {args.repeat})")
    c = tick_costs(args.repeat)
    ours = c["dmp"] + c["ik"]
    print(f"   DMP step (oacplan.dmp CartesianDMP.step)        {c['dmp']:7.1f}")
    print(f"   IK tick, ours (state + Jacobian + DLS + command) {c['ik']:7.1f}")
    print(f"   IK tick, peer (calculateInverseKinematics)       {c['peer']:7.1f}"
          f"   ours/peer {c['ik'] / c['peer']:.2f}")
    print(f"   control tick, physics excluded (DMP + IK)        {ours:7.1f}   target < 200")
    print(f"   physics step, arm only                           {c['physics arm']:7.1f}")
    print(f"   physics step, 30 particles in the bottle         {c['physics water']:7.1f}")

    print("\n3. tracking error of the TCP: mean / max")
    print(f"   {'movement':<22} {'ours mm':>15} {'ours deg':>15} {'peer mm':>15} {'peer deg':>15}")
    for movement, label in (("reach", "min-jerk reach 2x1.5s"), ("pour", "pour tilt 110deg 1.5s")):
        a = tracking(lambda w: w.controller, movement)
        b = tracking(PyBulletIK, movement)
        print(f"   {label:<22} {a[0]:7.2f} /{a[1]:6.2f} {a[2]:7.3f} /{a[3]:6.3f} "
              f"{b[0]:7.2f} /{b[1]:6.2f} {b[2]:7.3f} /{b[3]:6.3f}")
    print("   shipped movements (DMP learned from library/demos, rollout tracked, ours):")
    for name in SHIPPED:
        a = shipped_tracking(name)
        print(f"   {name:<22} {a[0]:7.2f} /{a[1]:6.2f} {a[2]:7.3f} /{a[3]:6.3f}")

    print("\n4. grasp slip over a 3 s hold after lifting 15 cm (friction only)")
    for kind, spot, particles in (("cup", "spot_a", 0), ("bottle", "spot_e", args.particles)):
        print(f"   {kind:<8} {slip(kind, spot, particles):6.2f} mm")

    print("\n5. grasp generalized to a 4 x 4 grid of new cup positions")
    print(f"   {'kind':<34} {'success':>8} {'hand to grasp point mm mean / max':>34}")
    labels = {"pastor": "one demo, goal moved (Pastor)", "ude": "LWR over 19 demos (Ude)"}
    for kind, (wins, n, mean, worst) in grasp_grid().items():
        print(f"   {labels[kind]:<34} {wins:>3}/{n:<4} {mean:15.1f} / {worst:5.1f}")


if __name__ == "__main__":
    main()
