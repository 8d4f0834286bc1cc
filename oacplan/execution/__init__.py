"""Execution: plan steps bound to DMPs and run on the simulated arm as one sequenced
movement, with obstacle avoidance, moving goals, monitoring and replanning.

Modules
-------
binding       plan step -> DMP instance (start, goal from perception, orientation, tau)
approaches    other ways to a step's goal: the movement turned, or uncoupled
chains        a plan run as chains, each bound, its geometry checked, then executed
feasibility   a chain's geometry predicted on a kinematic twin before it runs
lookahead     whether what a chain sets down spoils the next chain's first grasp
exclusions    ground actions ruled out (while an obstacle stands), told to the planner
executor      the control loop: one sequenced movement, collision checks, effect checks
correction    a grasp steered off its grasp point brought back onto it before it closes
avoidance     Pastor eq. 10 with FCL nearest points on the arm and the obstacles
arm_geometry  the Panda's links (and what it holds) in python-fcl
monitor       OAC effects checked in the world; the state to replan from
simulation    the task's ``simulation`` section: fill share, scripted object motion
perturb       injected faults: push the arm, move or knock over an object
runner        plan, bind, run, replan; :func:`run_task`
runlog        the JSON Lines run log
video         offscreen camera -> GIF / MP4
show          the log as a table and plots
"""

from __future__ import annotations

__all__ = ["RunOptions", "RunResult", "run_task"]


def __getattr__(name: str):
    # The runner (and with it the simulator) is imported when first used, so reading a
    # log (oacplan show) does not start PyBullet.
    if name in __all__:
        from oacplan.execution import runner
        return getattr(runner, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
