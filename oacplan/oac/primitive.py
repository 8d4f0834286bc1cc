"""A primitive file: an object-action complex (typed parameters, pre-conditions, effects)
and its movement, possibly in variants per object type.

Format (one file per primitive in ``library/primitives/``)::

    name: grasp
    parameters: {obj: graspable, from: support}     # name: type or role
    pre:    [hand_empty, (at ?obj ?from), (reachable ?from)]
    add:    [(holding ?obj), (lifted_from ?obj ?from), (clear ?from)]
    delete: [hand_empty, (at ?obj ?from)]
    cost: 1                                         # optional, default 1
    behaviour: grasp                                # how it runs: grasp, place, release,
                                                    # pour or move (the default)
    movement: {...}                                 # see oacplan.oac.movement
    variants:                                       # optional
      cup:    {parameters: {obj: cup}, movement: {...}}
      bottle: {parameters: {obj: bottle}, movement: {...}}

A variant narrows parameter types and brings its own movement (Pastor Fig. 4, right: a
can is grasped differently from a pen); the conditions and effects are the primitive's,
since the action is the same.  Each variant is one schema for the planner, named
``PRIMITIVE_VARIANT`` (``grasp_cup``), so the types pick the variant and the plan names it.

``behaviour`` names the kind of step execution runs it as (:mod:`oacplan.execution.behaviours`:
what the hand does beyond following the movement -- close on an object, set one down,
let go, pour); the planner ignores it, and a run checks it before it starts.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from oacplan.oac.facts import Condition, parse_condition
from oacplan.oac.keys.primitive import PRIMITIVE, VARIANT
from oacplan.oac.movement import Movement, read_movement
from oacplan.oac.source import YNode, read_yaml
from oacplan.oac.vocabulary import Vocabulary, parameter_name
from oacplan.planning.schema import ActionSchema, Atom, Mark, Parameter, is_variable

KEYS = PRIMITIVE.names
DEFAULT_BEHAVIOUR: str = PRIMITIVE.default("behaviour")


@dataclass(frozen=True)
class Variant:
    """One schema of a primitive: its name for the planner, its parameter types (as
    written: types or roles) and its movement."""

    primitive: str
    name: str | None            # None for a primitive without variants
    parameters: dict[str, str]
    movement: Movement
    schema: ActionSchema
    behaviour: str = DEFAULT_BEHAVIOUR
    behaviour_mark: Mark = Mark()

    @property
    def schema_name(self) -> str:
        return self.schema.name


@dataclass(frozen=True)
class Primitive:
    name: str
    file: Path
    parameters: dict[str, str]
    pre: tuple[Condition, ...]
    add: tuple[Condition, ...]
    delete: tuple[Condition, ...]
    cost: int
    variants: tuple[Variant, ...]
    description: str = ""
    mark: Mark = Mark()


def read_primitive(path: Path, vocabulary: Vocabulary, named_by: YNode | None = None
                   ) -> Primitive:
    """Read and check one primitive file against the library's vocabulary."""
    root = read_yaml(path, named_by, "primitive file")
    entries = root.mapping(KEYS, required=PRIMITIVE.required)
    name = entries["name"].name("a primitive name")
    description = entries["description"].string() if "description" in entries else ""
    parameter_nodes = {} if entries["parameters"].is_null() else entries["parameters"].mapping()
    parameters = {}
    for var, type_node in parameter_nodes.items():
        parameter_name(type_node.key)
        parameters[var] = vocabulary.check_type(type_node)

    def conditions(key: str, negation: bool, equality: bool, what: str) -> tuple[Condition, ...]:
        if key not in entries or entries[key].is_null():
            return ()
        return tuple(parse_condition(item, negation, equality, what)
                     for item in entries[key].sequence())

    pre = conditions("pre", True, True, "a pre-condition")
    add = conditions("add", False, False, "an add effect")
    delete = conditions("delete", False, False, "a delete effect")
    cost = entries["cost"].integer(minimum=0) if "cost" in entries else PRIMITIVE.default("cost")
    behaviour = entries["behaviour"].name("a behaviour (grasp, place, release, pour, move)") \
        if "behaviour" in entries else DEFAULT_BEHAVIOUR
    behaviour_mark = (entries["behaviour"] if "behaviour" in entries else root).mark
    for condition in (*pre, *add, *delete):
        for index, arg in enumerate(condition.args, start=1):
            if not is_variable(arg):
                raise condition.error_at(index, f"expected a variable ?name, got '{arg}' "
                                                "(a primitive names no objects)")
            if arg[1:] not in parameters:
                named = ", ".join("?" + p for p in parameters) or "none"
                raise condition.error_at(index, f"{arg} is not bound: it is not a parameter "
                                                f"(parameters: {named})")

    default = read_movement(entries["movement"], parameter_nodes) \
        if "movement" in entries else None
    variant_specs: list[tuple[str | None, dict[str, str], Movement, YNode]] = []
    if "variants" in entries:
        variants_node = entries["variants"]
        for variant, spec in variants_node.mapping().items():
            spec.key.name("a variant name")
            fields = spec.mapping(VARIANT.names)
            narrowed = dict(parameters)
            if "parameters" in fields:
                for var, type_node in fields["parameters"].mapping(tuple(parameters)).items():
                    narrowed[var] = _narrow(vocabulary, type_node, parameters[var])
            if "movement" in fields:
                movement = read_movement(fields["movement"], parameter_nodes)
            elif default is not None:
                movement = default
            else:
                raise spec.error("missing key 'movement' (the primitive has no default "
                                 "movement)")
            variant_specs.append((variant, narrowed, movement, spec))
        if not variant_specs:
            raise variants_node.error("expected at least one variant")
    elif default is None:
        raise root.error("missing key 'movement'")
    else:
        variant_specs.append((None, parameters, default, root))

    used = {arg[1:] for c in (*pre, *add, *delete) for arg in c.args}
    used |= {v[1:] for _, _, movement, _ in variant_specs for v in movement.variables}
    for var, type_node in parameter_nodes.items():
        if var not in used:
            raise type_node.key.error(f"parameter ?{var} is used in no condition, effect or "
                                      "movement")
    variants = tuple(
        Variant(name, variant, narrowed, movement,
                _schema(name if variant is None else f"{name}_{variant}", narrowed,
                        parameter_nodes, pre, add, delete, cost, vocabulary, spec),
                behaviour, behaviour_mark)
        for variant, narrowed, movement, spec in variant_specs)
    return Primitive(name, path, parameters, pre, add, delete, cost, variants, description,
                     entries["name"].mark)


def _narrow(vocabulary: Vocabulary, node: YNode, base: str) -> str:
    """A variant's type for a parameter declared as ``base``: it must lie inside it."""
    narrowed = vocabulary.check_type(node)
    strips = vocabulary.strips_type(narrowed)
    members = vocabulary.roles.get(narrowed, (narrowed,))
    if not all(vocabulary.fits(m, base) for m in members) or \
            not vocabulary.is_subtype(strips, vocabulary.strips_type(base)):
        raise node.error(f"a variant may only narrow a parameter's type: '{narrowed}' is not "
                         f"a kind of '{base}'")
    return narrowed


def _schema(schema_name: str, parameters: dict[str, str], nodes: dict[str, YNode],
            pre: tuple[Condition, ...], add: tuple[Condition, ...],
            delete: tuple[Condition, ...], cost: int, vocabulary: Vocabulary,
            where: YNode) -> ActionSchema:
    """The STRIPS schema: role-typed parameters become their role's common ancestor type
    plus the static pre-condition ``(ROLE ?x)``."""
    types = {"?" + var: vocabulary.strips_type(t) for var, t in parameters.items()}
    params = tuple(Parameter(var, types[var], nodes[var[1:]].mark) for var in types)
    positive = [Atom(t, ("?" + var,), nodes[var].mark)
                for var, t in parameters.items() if t in vocabulary.roles]
    negative: list[Atom] = []
    equalities: list[tuple[str, str]] = []
    inequalities: list[tuple[str, str]] = []
    for condition in pre:
        if condition.is_equality:
            first, second = condition.args          # parse_condition takes two terms
            (equalities if condition.positive else inequalities).append((first, second))
            continue
        _check_atom(condition, types, vocabulary, schema_name, effect=False)
        (positive if condition.positive else negative).append(condition.atom)
    for condition in add:
        _check_atom(condition, types, vocabulary, schema_name, effect=True)
    for condition in delete:
        _check_atom(condition, types, vocabulary, schema_name, effect=False)
    return ActionSchema(schema_name, params, tuple(positive), tuple(negative),
                        tuple(equalities), tuple(inequalities),
                        tuple(c.atom for c in add), tuple(c.atom for c in delete),
                        cost, where.mark)


def _check_atom(condition: Condition, types: dict[str, str], vocabulary: Vocabulary,
                schema_name: str, effect: bool) -> None:
    predicate = vocabulary.predicates.get(condition.predicate)
    if predicate is None:
        raise condition.error_at(0, f"unknown predicate '{condition.predicate}' (declared: "
                                    f"{', '.join(vocabulary.predicates)})")
    if len(condition.args) != predicate.arity:
        expected = " ".join(("(" + predicate.name,
                             *(f"?{p.name[1:]}" for p in predicate.parameters))) + ")"
        raise condition.error_at(0, f"{condition} has {len(condition.args)} argument(s), "
                                    f"expected {predicate.arity}: {expected}")
    pairs = zip(condition.args, predicate.parameters, strict=True)
    for index, (arg, param) in enumerate(pairs, start=1):
        arg_type = types[arg]
        fits = vocabulary.is_subtype(arg_type, param.type) or (
            not effect and vocabulary.is_subtype(param.type, arg_type))
        if not fits:
            raise condition.error_at(index, f"in {schema_name}: {arg} is a {arg_type}, "
                                            f"predicate '{predicate.name}' expects a "
                                            f"{param.type} there")
