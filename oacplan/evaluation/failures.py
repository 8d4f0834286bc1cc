"""Failure classes: why a run failed, read from its log records.

A run fails at its first failed step (a check of the step's effects, a collision, a
time-out), replans, and may fail again; it ends with ``done``.  Each failure becomes an
event with a class (:data:`CLASSES`); the run's class is that of its first event, the
cause a researcher counts (what followed is often a consequence: a replan from a
knocked-over cup finds no plan).  The classes that only the evaluation itself sees --
the task refused as input, an exception, a lost worker -- are in :data:`CLASSES` too.

Whether a held object was dropped or an object knocked over is read from the state the
run replanned from (the ``replan`` record's initial facts): an object the task places
that is then neither ``at`` a place nor held lies on its side (an object standing
upright anywhere gets a place of its own before a replan, :mod:`oacplan.execution.places`).
"""

from __future__ import annotations

from dataclasses import dataclass

# class -> what it counts (the legend of the report)
CLASSES = {
    "no plan": "the planner found no plan for the task as written",
    "rejected": "oacplan run refused the task as bad input",
    "collision": "the arm or what it held touched another object (FCL)",
    "arm did not follow": "a step timed out: the phase stopped, the arm lagged its movement",
    "grasp missed": "a grasp closed on nothing; the object still stands",
    "knocked over": "an object fell over (or off the table) during a step",
    "dropped": "a held object left the hand before it was set down",
    "place missed": "an object was set down, still held, but not at its place",
    "pour short": "a pour left too little water in the cup",
    "release failed": "the hand did not let go of the object",
    "goal undone": "every step checked out, but the goal did not hold at the end",
    "predicted blocked": "the geometric check predicted a contact on the way the planner "
                         "found last (the geometric replans ran out)",
    "check failed": "a step's effects did not hold (no more specific class)",
    "exception": "the run raised an error (a bug)",
    "worker lost": "the worker process died, twice (crash, kill, lost node)",
}


@dataclass(frozen=True)
class Event:
    """One failure of a run: its class and a short account."""

    kind: str
    detail: str

    def __str__(self) -> str:
        return f"{self.kind}: {self.detail}" if self.detail else self.kind


def _facts(texts: list[str]) -> set[tuple[str, ...]]:
    return {tuple(t.strip("()").split()) for t in texts}


def _lying(movable: list[str], state: set[tuple[str, ...]]) -> list[str]:
    return [o for o in movable if not any(f[0] in ("at", "holding") and f[1:2] == (o,)
                                          for f in state)]


def _check_event(check: dict, step: dict, movable: list[str],
                 state: set[tuple[str, ...]] | None) -> Event:
    """The class of a failed check of ``step`` (its ``step_start`` record); ``state`` is
    the state replanned from, when the run replanned."""
    behaviour, args = step["behaviour"], step["arguments"]
    what = f"step {check['step'] + 1} ({' '.join([step['action'], *args])})"
    wrong = [("" if f["expected"] else "not ") + f["fact"] for f in check["facts"]
             if f["expected"] != f["observed"]]
    detail = f"{what}: expected {', '.join(wrong)}"
    if state is not None:
        carried = args[0] if behaviour in ("place", "pour") else None
        if carried is not None and ("holding", carried) not in state and not any(
                f[0] == "at" and f[1] == carried and f[2] == args[-1] for f in state):
            return Event("dropped", detail)
        lying = _lying(movable, state)
        if lying:
            return Event("knocked over", f"{detail}; {', '.join(lying)} lying")
    observed = {f["fact"]: f["observed"] for f in check["facts"]}
    if behaviour == "grasp" and not observed.get(f"(holding {args[0]})", True):
        if state is None and not observed.get(f"(at {args[0]} {args[1]})", True):
            return Event("knocked over", detail + f"; {args[0]} left its place")
        return Event("grasp missed", detail)
    kinds = {"pour": "pour short", "release": "release failed", "place": "place missed"}
    return Event(kinds.get(behaviour, "check failed"), detail)


def _unchecked_kind(why: str) -> str:
    """The class of a failure that no check, collision or time-out stands for, from its
    reason (:func:`oacplan.execution.chains.run_plan` words a predicted block)."""
    if "goal does not hold" in why:
        return "goal undone"
    if ": predicted to " in why and why.endswith(": not run"):
        return "predicted blocked"
    return "check failed"


def failure_events(records: list[dict], movable: list[str]) -> list[Event]:
    """Every failure of a run, in order, from its log ``records``; ``movable`` names
    the objects the task places (cups, bottles), to tell what lies on its side."""
    events: list[Event] = []
    steps: dict[int, dict] = {}
    pending: Event | dict | None = None     # the segment's first failure (a check: its record)

    def settle(state: set[tuple[str, ...]] | None, why: str) -> None:
        nonlocal pending
        if pending is None:
            events.append(Event(_unchecked_kind(why), why))
        elif isinstance(pending, dict):
            events.append(_check_event(pending, steps[pending["step"]], movable, state))
        else:
            events.append(pending)
        pending = None

    for r in records:
        kind = r["record"]
        if kind == "plan":
            steps = {}
        elif kind == "step_start":
            steps[r["step"]] = r
        elif pending is not None:
            pass                                     # only the first evidence counts
        elif kind == "collision":
            s = steps[r["step"]]
            pending = Event("collision", f"step {r['step'] + 1} ({s['action']}): the "
                                         f"{r['part']} hit {r['obstacle']}")
        elif kind == "step_end" and r["outcome"] == "timeout":
            pending = Event("arm did not follow", f"step {r['step'] + 1} ({r['action']})")
        elif kind == "check" and not r["ok"]:
            pending = r
        if kind == "replan":
            settle(_facts(r["init"]), r["reason"])
        elif kind == "done" and not r["success"]:
            reason = r["reason"]
            if reason.startswith("no plan"):
                events.append(Event("no plan", reason[len("no plan: "):]))
            else:                                    # the last failure, not replanned
                settle(None, reason.split(": ", 1)[1] if reason.startswith("gave up")
                       else reason)
    return events
