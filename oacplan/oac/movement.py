"""The ``movement`` section of a primitive: which DMP, how its goal binds, how long it takes.

The planner ignores it; execution reads it.  It is checked here for its structure and
for naming only the primitive's parameters, so a typo fails at load time with a line
number rather than in the middle of a run.  Format::

    movement:
      demo: ../demos/grasp.csv       # one demonstration, generalized by start, goal, tau
                                     #   (Pastor section II), or
      demos:                         # examples with query points, generalized by LWR
        - {file: ../demos/grasp_1.csv, query: [0.5, 0.0]}   # (Ude section 3), with
      query: pose(?obj).position     #   the query taken from the perceived world, or
      dmp: ../dmps/grasp.npz         # a learned DMP saved to a file (``oacplan learn``),
                                     #   optionally with the demo: it was learned from
                                     #   (with demos: the examples learned into a file,
                                     #   ``oacplan learn --all``)
      goal:
        position: pose(?obj).grasp_point   # pose(?x).ATTR | relative | [x, y, z]
        orientation: approach              # approach | demo | start |
                                           #   pose(?x).orientation | [w, x, y, z]
        gripper: width(?obj)               # width(?x) | open | closed | start | number (m)
      duration: 2.0                  # tau (s); binding runs it slower where the arm
                                     # could not follow (execution.binding.shortest_tau)

``dmp`` may go with ``demo``: then the DMP is the one learned from that demonstration
(``oacplan learn`` writes both), the demonstration stays for its provenance and for what
execution reads off the recording (where the fingers close, the displacement).  With
``demos`` it is the file the examples were learned into (``oacplan learn --all``,
:mod:`oacplan.oac.learned_examples`), read instead of learning them while they are
unchanged.

The examples' query points may have fewer coordinates than the world point of ``query``:
they are its leading ones (``[x, y]`` of ``pose(?obj).position`` for objects standing on
the table).

``relative`` is the start plus the demonstrated displacement; ``approach`` is the
orientation from the approach direction at the end of the movement (Pastor section
IV-B); ``demo`` the demonstrated final orientation; ``start`` keeps the current value.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from pathlib import Path

from oacplan.oac.keys.primitive import EXAMPLE, GOAL, KEYWORDS, MOVEMENT, POSE_ATTRIBUTES
from oacplan.oac.source import YNode, resolve
from oacplan.planning.schema import Mark

_CALL = re.compile(r"(?P<function>[a-z_]+)\((?P<variable>[^()]*)\)(\.(?P<attribute>\w+))?\Z")


@dataclass(frozen=True)
class Binding:
    """One goal component: ``kind`` is ``"pose"`` (``pose(?x).attribute``), ``"width"``
    (``width(?x)``), ``"keyword"`` (``value`` is the word) or ``"value"`` (numbers)."""

    kind: str
    variable: str | None = None
    attribute: str | None = None
    value: str | float | tuple[float, ...] | None = None
    mark: Mark = Mark()


@dataclass(frozen=True)
class Example:
    file: Path
    query: tuple[float, ...]
    mark: Mark = Mark()


@dataclass(frozen=True)
class Movement:
    """A primitive's movement; paths are absolute (resolved against the primitive file)."""

    goal: dict[str, Binding]
    duration: float
    demo: Path | None = None
    examples: tuple[Example, ...] = ()
    query: Binding | None = None
    dmp: Path | None = None
    mark: Mark = Mark()
    file_marks: dict[Path, Mark] = field(default_factory=dict, compare=False, repr=False)

    @property
    def variables(self) -> set[str]:
        bindings = [*self.goal.values(), *([self.query] if self.query else [])]
        return {b.variable for b in bindings if b.variable}

    def check_files(self) -> None:
        """Raise :class:`InputError` at the first referenced file that does not exist.

        Not done on load: planning needs no demonstration, and the demonstrations are
        recorded after the library is written.
        """
        for path in (self.demo, self.dmp, *(e.file for e in self.examples)):
            if path is not None and not path.is_file():
                raise self.file_marks[path].error(f"movement file {path}: not found",
                                                  "movement")


def read_movement(node: YNode, parameters: dict[str, YNode]) -> Movement:
    """Read a ``movement`` section; ``parameters`` are the primitive's (name -> node)."""
    entries = node.mapping(MOVEMENT.names, required=MOVEMENT.required)
    sources = [k for k in ("demo", "demos", "dmp") if k in entries]
    if len(sources) != 1 and sources not in (["demo", "dmp"], ["demos", "dmp"]):
        raise node.error("expected exactly one of demo, demos, dmp (or dmp with the demo or "
                         "demos it was learned from)"
                         + (f", got {', '.join(sources)}" if sources else ""))
    if ("query" in entries) != ("demos" in entries):
        raise node.error("'query' goes with 'demos' (the query point of the examples)")

    def variable(binding_node: YNode, text: str, offset: int) -> str:
        if text[1:] not in parameters or not text.startswith("?"):
            raise binding_node.error(f"'{text}' is not a parameter of the primitive "
                                     f"(parameters: {', '.join('?' + p for p in parameters)})",
                                     offset)
        return text

    def call(binding_node: YNode, functions: tuple[str, ...]) -> Binding | None:
        text = binding_node.scalar()
        if not isinstance(text, str):
            return None
        match = _CALL.match(text.strip())
        if match is None:
            return None
        function, attribute = match["function"], match["attribute"]
        if function not in functions:
            raise binding_node.error(f"unknown function '{function}' (expected "
                                     f"{' or '.join(f + '(?x)' for f in functions)})")
        var = variable(binding_node, match["variable"].strip(), match.start("variable"))
        if function == "pose":
            if attribute not in POSE_ATTRIBUTES:
                raise binding_node.error(f"expected pose(?x).ATTRIBUTE with ATTRIBUTE one of "
                                         f"{', '.join(POSE_ATTRIBUTES)}, got "
                                         f"{attribute or 'no attribute'}",
                                         match.start("attribute") if attribute else len(text))
        elif attribute:
            raise binding_node.error(f"{function}(?x) has no attributes",
                                     match.start("attribute"))
        return Binding(function, var, attribute, None, binding_node.mark)

    def binding(key: str, binding_node: YNode) -> Binding:
        text = binding_node.scalar()
        if isinstance(text, str) and text in KEYWORDS[key]:
            return Binding("keyword", value=text, mark=binding_node.mark)
        functions = {"position": ("pose",), "orientation": ("pose",),
                     "gripper": ("width",)}[key]
        result = call(binding_node, functions)
        if result is not None:
            if key == "orientation" and result.attribute != "orientation":
                raise binding_node.error("expected pose(?x).orientation for an orientation")
            if key == "position" and result.attribute == "orientation":
                raise binding_node.error("expected a point, got pose(?x).orientation")
            return result
        if not isinstance(text, str) and not binding_node.is_null():
            if key == "gripper":
                return Binding("value", value=binding_node.number(minimum=0.0),
                               mark=binding_node.mark)
            values = binding_node.numbers((3 if key == "position" else 4,))
            if key == "orientation" and abs(math.sqrt(sum(v * v for v in values)) - 1) > 1e-6:
                raise binding_node.error("expected a unit quaternion [w, x, y, z]")
            return Binding("value", value=values, mark=binding_node.mark)
        shapes = {"position": "pose(?x).ATTRIBUTE or [x, y, z]",
                  "orientation": "pose(?x).orientation or [w, x, y, z]",
                  "gripper": "width(?x) or a width in m"}
        raise binding_node.error(f"expected {' or '.join(KEYWORDS[key])} or {shapes[key]}, "
                                 f"got {binding_node.describe()}")

    goal_entries = entries["goal"].mapping(GOAL.names, required=GOAL.required)
    goal = {key: binding(key, value) for key, value in goal_entries.items()}
    duration = entries["duration"].number(positive=True)
    demo = resolve(entries["demo"], "demonstration") if "demo" in entries else None
    dmp = resolve(entries["dmp"], "DMP file") if "dmp" in entries else None
    examples, query = [], None
    if "demos" in entries:
        items = entries["demos"].sequence()
        if not items:
            raise entries["demos"].error("expected a list of at least one example")
        dimension = None
        for item in items:
            fields = item.mapping(EXAMPLE.names, required=EXAMPLE.required)
            point = fields["query"].numbers((1, 2, 3), "numbers (the query point)")
            if dimension is not None and len(point) != dimension:
                raise fields["query"].error(f"expected {dimension} numbers like the first "
                                            f"example, got {len(point)}")
            dimension = len(point)
            examples.append(Example(resolve(fields["file"], "demonstration"), point,
                                    fields["file"].mark))
        query = call(entries["query"], ("pose",))
        if query is None or query.attribute == "orientation":
            raise entries["query"].error("expected pose(?x).ATTRIBUTE, a point of the world "
                                         "to query the examples with")
    marks = {resolve(entries[key], "file"): entries[key].mark for key in ("demo", "dmp")
             if key in entries}
    marks.update({e.file: e.mark for e in examples})
    return Movement(goal, duration, demo, tuple(examples), query, dmp, node.mark, marks)
