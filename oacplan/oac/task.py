"""A task file: scene, library, objects, initial facts and goal, loaded into the lifted task.

Format (``domains/*.yaml``; paths relative to the file)::

    name: water_serving                  # optional, default: the file name
    description: ...                     # optional
    scene: ../sim/scenes/table.yaml      # its `locations` are the named places
    library: ../library                  # folder with library.yaml, or the file
    objects: {...}                       # see oacplan.oac.objects
    derive: true                         # optional: initial facts from the scene
    parking: 3                           # optional: free places derived for setting
                                         #   objects aside (oacplan.oac.parking)
    init: [(filled cup3)]                # optional: more initial facts
    goal: [(filled cup1), (at bottle home), hand_empty]
    simulation: {...}                    # optional, for the execution layer, unchecked

With ``derive: false`` the initial facts are exactly ``init`` (plus the role facts,
which belong to the typing).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field, replace
from pathlib import Path

from oacplan.oac.derive import derive_facts, role_facts
from oacplan.oac.facts import Condition, parse_condition
from oacplan.oac.keys.task import TASK
from oacplan.oac.library import LOCATION_TYPE, Library, load_library
from oacplan.oac.objects import TaskObject, check_placements, read_objects
from oacplan.oac.parking import parking_places
from oacplan.oac.primitive import Variant
from oacplan.oac.scene import Scene, read_scene
from oacplan.oac.source import YNode, read_yaml, resolve
from oacplan.oac.vocabulary import Vocabulary
from oacplan.planning.schema import Atom, Domain, Problem, is_variable, validate

KEYS = TASK.names


@dataclass
class Task:
    """A loaded task.

    Attributes
    ----------
    domain, problem : Domain, Problem
        The lifted planning task (:mod:`oacplan.planning.schema`), validated.
    objects : dict
        Object name -> :class:`TaskObject` (type, kind, place, position, properties).
    library : Library
        Primitives with their movements; :meth:`variant` maps a plan's schema name back.
    simulation : dict
        The task's ``simulation`` section as plain data (empty when absent).
    """

    name: str
    file: Path
    scene: Scene
    library: Library
    objects: dict[str, TaskObject]
    domain: Domain
    problem: Problem
    description: str = ""
    simulation: dict = field(default_factory=dict)

    def variant(self, schema_name: str) -> Variant:
        """The primitive variant a plan step names (``grasp_cup`` -> grasp, variant cup)."""
        return self.library.variants[schema_name]


def load_task(path: str | Path) -> Task:
    """Load a task file and its scene and library into a validated :class:`Task`.

    Raises
    ------
    InputError
        At the first problem, with file, line, column, field and what was expected.
    """
    path = Path(path).resolve()
    root = read_yaml(path, None, "task file")
    entries = root.mapping(KEYS, required=TASK.required)
    if "name" in entries:
        name = entries["name"].name("a task name")
    else:
        name = re.sub(r"[^A-Za-z0-9_-]", "_", path.stem)
        name = name if name[:1].isalpha() else "task_" + name
    description = entries["description"].string() if "description" in entries else ""
    scene = read_scene(resolve(entries["scene"], "scene file"), entries["scene"])
    library = load_library(resolve(entries["library"], "library"), entries["library"])
    vocabulary = library.vocabulary
    place_role = vocabulary.signatures["at"][1] if "at" in vocabulary.signatures else None
    objects, fields, own_places = read_objects(entries["objects"], scene, vocabulary,
                                               place_role, _movable(library))
    count = (entries["parking"].integer(minimum=0) if "parking" in entries
             else TASK.default("parking"))
    parking = parking_places(replace(scene, locations={**scene.locations, **own_places}),
                             [obj.position for obj in objects.values()],
                             library.geometry.arm_reach, count)
    for place in parking:
        if place in objects:
            raise fields[place]["type"].key.error(f"object name '{place}' is the name of a "
                                                   "parking place: choose another")
    if own_places or parking:
        scene = replace(scene, locations=dict(sorted({**scene.locations, **own_places,
                                                      **parking}.items())))
    check_placements(objects, fields, scene, entries["objects"])
    derive = entries["derive"].boolean() if "derive" in entries else TASK.default("derive")

    typed = {name_: LOCATION_TYPE for name_ in scene.locations}
    typed.update({name_: obj.type for name_, obj in objects.items()})
    typed = dict(sorted(typed.items()))

    init: set[Atom] = set()
    facts = derive_facts(vocabulary, library.geometry, scene, objects) if derive \
        else role_facts(vocabulary, scene, objects)
    for atom, source in facts.items():
        _check_derived(atom, source, vocabulary, typed, fields, entries["objects"])
        init.add(atom)
    if "init" in entries and not entries["init"].is_null():
        for item in entries["init"].sequence():
            condition = parse_condition(item, False, False, "an initial fact")
            _check_ground(condition, vocabulary, typed)
            init.add(condition.atom)

    goal: list[Atom] = []
    negative_goal: list[Atom] = []
    goal_items = [] if entries["goal"].is_null() else entries["goal"].sequence()
    if not goal_items:
        raise entries["goal"].error("expected a list of at least one goal fact")
    seen: set[tuple[str, tuple[str, ...], bool]] = set()
    for item in goal_items:
        condition = parse_condition(item, True, False, "a goal fact")
        _check_ground(condition, vocabulary, typed)
        key = (condition.predicate, condition.args, condition.positive)
        if key in seen:
            raise item.error(f"goal fact {condition} is listed twice")
        seen.add(key)
        (goal if condition.positive else negative_goal).append(condition.atom)
    for atom in goal:
        if any(atom == other for other in negative_goal):
            raise atom.mark.error(f"the goal asks for {atom} and its negation", "goal")

    domain = library.domain()
    problem = Problem(name, domain.name, typed, init, goal, negative_goal)
    validate(domain, problem)
    simulation = entries["simulation"].plain() if "simulation" in entries else {}
    if not isinstance(simulation, dict):
        raise entries["simulation"].error(f"expected a mapping, got "
                                          f"{entries['simulation'].describe()}")
    return Task(name, path, scene, library, objects, domain, problem, description, simulation)


def _movable(library: Library):
    """Whether an object of a type can be taken from where it stands: some primitive
    deletes ``(at ?x ?place)`` for a parameter ``?x`` of a type it fits."""
    taken = set()
    for variant in library.variants.values():
        schema = variant.schema
        types = {p.name: p.type for p in schema.parameters}
        taken |= {types[a.args[0]] for a in schema.delete
                  if a.predicate == "at" and a.args and a.args[0] in types}
    return lambda type_: any(library.vocabulary.is_subtype(type_, t) for t in taken)


def _check_ground(condition: Condition, vocabulary: Vocabulary, typed: dict[str, str]) -> None:
    """A written initial or goal fact: known predicate, right arity, declared objects
    of fitting types (roles included)."""
    predicate = vocabulary.predicates.get(condition.predicate)
    if predicate is None:
        raise condition.error_at(0, f"unknown predicate '{condition.predicate}' (declared: "
                                    f"{', '.join(vocabulary.predicates)})")
    if len(condition.args) != predicate.arity:
        raise condition.error_at(0, f"{condition} has {len(condition.args)} argument(s), "
                                    f"predicate '{predicate.name}' takes {predicate.arity}")
    pairs = zip(condition.args, vocabulary.signatures[predicate.name], strict=True)
    for index, (arg, wanted) in enumerate(pairs, start=1):
        if is_variable(arg):
            raise condition.error_at(index, f"expected an object name, got the variable {arg}")
        if arg not in typed:
            names = list(typed)
            shown = ", ".join(names[:15]) + (", ..." if len(names) > 15 else "")
            raise condition.error_at(index, f"'{arg}' is not a declared object or location "
                                            f"(declared: {shown})")
        if not vocabulary.fits(typed[arg], wanted):
            raise condition.error_at(index, f"'{arg}' is a {typed[arg]}, predicate "
                                            f"'{predicate.name}' expects a {wanted} there")


def _check_derived(atom: Atom, source: str, vocabulary: Vocabulary, typed: dict[str, str],
                   fields: dict[str, dict[str, YNode]], objects_node: YNode) -> None:
    """A derived fact about an object whose type the predicate does not take is the
    object's fault (a ball that ``contains`` water): report it at the object."""
    for arg, wanted in zip(atom.args, vocabulary.signatures[atom.predicate], strict=True):
        if not vocabulary.fits(typed[arg], wanted):
            culprit = source or arg
            node = fields.get(culprit, {})
            where = {"filled": "contains", "at": "at"}.get(atom.predicate, "type")
            where_node = node.get(where) or node.get("position") or node.get("type") \
                or objects_node
            raise where_node.error(f"{atom} follows from this, but '{arg}' is a "
                                   f"{typed[arg]} and predicate '{atom.predicate}' expects "
                                   f"a {wanted} there")
