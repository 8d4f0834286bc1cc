"""The lifted task: typed predicates, action schemas, objects, initial facts and goal.

This is the hub of the planning package.  Both front ends produce it: the YAML of the
object-action complexes (``oacplan.oac``) and the PDDL reader (``oacplan.planning.pddl``);
grounding turns it into the compact STRIPS task the search runs on, and the PDDL writer
prints it.  Nothing here knows about DMPs, YAML or PyBullet.

Terms are strings: a variable starts with ``?``, anything else names an object or a
constant.  Every element may carry a :class:`Mark` (where it was written) so that
:func:`validate` can point at the file, line and column; marks take no part in equality.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from oacplan.errors import InputError

if TYPE_CHECKING:
    from oacplan.planning.formula import Formula

ROOT_TYPE = "object"


@dataclass(frozen=True)
class Mark:
    """Where an element was written: file and 1-based line and column."""

    file: str | None = None
    line: int | None = None
    column: int | None = None

    def error(self, message: str, field: str | None = None) -> InputError:
        return InputError(message, file=self.file, line=self.line, column=self.column,
                          field=field)


NOWHERE = Mark()


def is_variable(term: str) -> bool:
    return term.startswith("?")


@dataclass(frozen=True)
class Atom:
    """``(predicate arg ...)``; ground when no argument is a variable."""

    predicate: str
    args: tuple[str, ...] = ()
    mark: Mark = field(default=NOWHERE, compare=False, hash=False, repr=False)

    def __str__(self) -> str:
        return "(" + " ".join((self.predicate, *self.args)) + ")"

    def substitute(self, binding: dict[str, str]) -> Atom:
        return Atom(self.predicate, tuple(binding.get(a, a) for a in self.args), self.mark)


@dataclass(frozen=True)
class Parameter:
    """A typed variable of a predicate or an action schema, e.g. ``?obj - graspable``."""

    name: str
    type: str = ROOT_TYPE
    mark: Mark = field(default=NOWHERE, compare=False, hash=False, repr=False)


@dataclass(frozen=True)
class Predicate:
    name: str
    parameters: tuple[Parameter, ...] = ()
    mark: Mark = field(default=NOWHERE, compare=False, hash=False, repr=False)

    @property
    def arity(self) -> int:
        return len(self.parameters)


@dataclass(frozen=True)
class ConditionalEffect:
    """``(forall (parameters) (when condition effect))`` inside an action's effect: for
    every binding of ``parameters`` whose ``condition`` holds in the state the action is
    applied in, ``delete`` and ``add`` take effect.  ``condition`` None is true."""

    parameters: tuple[Parameter, ...] = ()
    condition: Formula | None = None
    add: tuple[Atom, ...] = ()
    delete: tuple[Atom, ...] = ()


@dataclass(frozen=True)
class ActionSchema:
    """An operator schema: STRIPS with negative pre-conditions and (in)equality, and the
    ADL parts (a general pre-condition, conditional effects) and action costs.

    Semantics of one ground action (stated once, used everywhere): it is applicable in a
    state ``s`` when every ``precondition`` atom is in ``s``, no ``negative_precondition``
    atom is, each ``equalities`` pair names the same object, each ``inequalities``
    pair names different ones and ``formula`` (if any) holds.  The successor is
    ``(s - D) | A``: delete first, then add, so an atom both deleted and added holds
    afterwards; ``A`` is ``add`` and the ``add`` of every conditional effect whose
    condition holds in ``s`` (likewise ``D``).  Its cost is ``cost`` plus the value of
    ``cost_term`` (a function of the problem, ``(increase (total-cost) (f ?x))``) when
    the problem minimizes cost, 1 otherwise (:meth:`Problem.cost_of`).
    ``shown`` parameters are printed in a plan; those after them were compiled from
    an existential pre-condition (as Fast Downward's translator does).
    """

    name: str
    parameters: tuple[Parameter, ...] = ()
    precondition: tuple[Atom, ...] = ()
    negative_precondition: tuple[Atom, ...] = ()
    equalities: tuple[tuple[str, str], ...] = ()
    inequalities: tuple[tuple[str, str], ...] = ()
    add: tuple[Atom, ...] = ()
    delete: tuple[Atom, ...] = ()
    cost: int = 1
    mark: Mark = field(default=NOWHERE, compare=False, hash=False, repr=False)
    formula: Formula | None = None
    effects: tuple[ConditionalEffect, ...] = ()
    cost_term: Atom | None = None
    shown: int | None = None

    @property
    def is_strips(self) -> bool:
        """Whether the schema is a plain conjunction of literals with plain effects."""
        return self.formula is None and not self.effects

    def display_args(self, args: tuple[str, ...]) -> tuple[str, ...]:
        """The arguments a plan prints: the first :attr:`shown` of them."""
        return args if self.shown is None else args[:self.shown]


def either_type(members: tuple[str, ...]) -> str:
    """The name of the type ``(either a b ...)``, the union of its member types."""
    return "(either " + " ".join(members) + ")"


@dataclass
class Domain:
    """Types (child -> parent, the root ``object`` has parent ``None``), union types
    (``(either a b)`` -> its members), predicates, functions (``(:functions ...)``,
    numeric: only action costs read them), constants (name -> type) and action
    schemas.  ``requirements`` are those declared (None: no ``:requirements`` section);
    ``mark`` is where the domain is written."""

    name: str
    types: dict[str, str | None] = field(default_factory=lambda: {ROOT_TYPE: None})
    predicates: dict[str, Predicate] = field(default_factory=dict)
    constants: dict[str, str] = field(default_factory=dict)
    actions: list[ActionSchema] = field(default_factory=list)
    either: dict[str, tuple[str, ...]] = field(default_factory=dict)
    functions: dict[str, Predicate] = field(default_factory=dict)
    requirements: frozenset[str] | None = field(default=None, compare=False)
    mark: Mark = field(default=NOWHERE, compare=False, repr=False)

    def is_type(self, name: str) -> bool:
        return name in self.types or name in self.either

    def is_subtype(self, child: str, ancestor: str) -> bool:
        if child in self.either:
            return all(self.is_subtype(c, ancestor) for c in self.either[child])
        if ancestor in self.either:
            return any(self.is_subtype(child, a) for a in self.either[ancestor])
        seen = set()
        node: str | None = child
        while node is not None and node not in seen:
            if node == ancestor:
                return True
            seen.add(node)
            node = self.types.get(node)
        return False


@dataclass
class Problem:
    """Objects (name -> type), ground initial atoms and goal (positive and negative).

    ``goal_formula`` is an ADL goal conjoined with the literal goals; ``functions`` the
    initial values of numeric functions (``(= (road-length a b) 7)``), and
    ``minimize_cost`` whether action costs count (PDDL: a ``(:metric minimize
    (total-cost))``; without one every action costs 1, as in Fast Downward).
    """

    name: str
    domain_name: str
    objects: dict[str, str] = field(default_factory=dict)
    init: set[Atom] = field(default_factory=set)
    goal: list[Atom] = field(default_factory=list)
    negative_goal: list[Atom] = field(default_factory=list)
    goal_formula: Formula | None = None
    functions: dict[tuple[str, ...], int] = field(default_factory=dict)
    minimize_cost: bool = True

    def cost_of(self, schema: ActionSchema, binding: dict[str, str]) -> int:
        """The cost of ``schema`` with its parameters bound (see :class:`ActionSchema`).

        Raises
        ------
        InputError
            The cost function has no value for these arguments.
        """
        if not self.minimize_cost:
            return 1
        if schema.cost_term is None:
            return schema.cost
        term = schema.cost_term.substitute(binding)
        key = (term.predicate, *term.args)
        if key not in self.functions:
            raise term.mark.error(f"the cost {term} of ({schema.name} ...) has no value in "
                                  ":init", f"action {schema.name}")
        return schema.cost + self.functions[key]


def validate(domain: Domain, problem: Problem | None = None) -> None:
    """Raise :class:`InputError` at the first thing that does not fit together.

    Checks: every type's parent is declared and the hierarchy has no cycle; predicate,
    parameter, constant and object types are declared; every atom names a declared
    predicate with the right arity; every variable of an action is one of its parameters;
    every constant argument is a declared constant (or, in the problem, object) of a
    fitting type; the goal is not empty.
    """
    for child, parent in domain.types.items():
        if parent is not None and parent not in domain.types:
            raise NOWHERE.error(f"type '{child}' has parent '{parent}', which is not declared",
                                "types")
        if not domain.is_subtype(child, ROOT_TYPE) and child != ROOT_TYPE:
            raise NOWHERE.error(f"type '{child}' is in a cycle of parent types", "types")

    for union, members in domain.either.items():
        for member in members:
            if member not in domain.types:
                raise NOWHERE.error(f"type '{member}' of {union} is not declared", "types")

    def check_type(type_name: str, mark: Mark, what: str) -> None:
        if not domain.is_type(type_name):
            raise mark.error(f"type '{type_name}' is not declared "
                             f"(declared: {', '.join(sorted(domain.types))})", what)

    for predicate in domain.predicates.values():
        for p in predicate.parameters:
            check_type(p.type, p.mark or predicate.mark, f"predicate {predicate.name}")
    for name, type_name in domain.constants.items():
        check_type(type_name, NOWHERE, f"constant {name}")

    def check_atom(atom: Atom, what: str, variables: dict[str, str] | None,
                   objects: dict[str, str]) -> None:
        predicate = domain.predicates.get(atom.predicate)
        if predicate is None:
            raise atom.mark.error(f"unknown predicate '{atom.predicate}' in {atom} "
                                  f"(declared: {', '.join(sorted(domain.predicates))})", what)
        if len(atom.args) != predicate.arity:
            raise atom.mark.error(f"{atom} has {len(atom.args)} arguments, predicate "
                                  f"'{predicate.name}' takes {predicate.arity}", what)
        for arg, param in zip(atom.args, predicate.parameters, strict=True):
            if is_variable(arg):
                if variables is None:
                    raise atom.mark.error(f"{atom} has variable {arg} where an object was "
                                          "expected", what)
                if arg not in variables:
                    raise atom.mark.error(f"{atom} uses {arg}, which is not a parameter "
                                          f"(parameters: {', '.join(variables) or 'none'})",
                                          what)
                arg_type = variables[arg]
            else:
                if arg not in objects:
                    raise atom.mark.error(f"{atom} names '{arg}', which is not a declared "
                                          "object or constant", what)
                arg_type = objects[arg]
            if not (domain.is_subtype(arg_type, param.type) or
                    (is_variable(arg) and domain.is_subtype(param.type, arg_type))):
                raise atom.mark.error(f"{atom}: '{arg}' is a {arg_type}, predicate "
                                      f"'{predicate.name}' expects a {param.type} there", what)

    for action in domain.actions:
        variables: dict[str, str] = {}
        for p in action.parameters:
            check_type(p.type, p.mark or action.mark, f"{action.name}.parameters")
            if p.name in variables:
                raise (p.mark or action.mark).error(f"parameter {p.name} is declared twice",
                                                    f"{action.name}.parameters")
            variables[p.name] = p.type
        for part in ("precondition", "negative_precondition", "add", "delete"):
            for atom in getattr(action, part):
                check_atom(atom, f"{action.name}.{part}", variables, domain.constants)
        for a, b in (*action.equalities, *action.inequalities):
            for term in (a, b):
                if term not in variables and term not in domain.constants:
                    raise action.mark.error(f"(= {a} {b}) names '{term}', which is neither a "
                                            "parameter nor a constant", action.name)
        if action.formula is not None:
            _check_formula(action.formula, f"{action.name}.precondition", variables,
                           domain.constants, check_atom, check_type)
        for effect in action.effects:
            inner = dict(variables)
            for p in effect.parameters:
                check_type(p.type, p.mark or action.mark, f"{action.name}.effect")
                inner[p.name] = p.type
            if effect.condition is not None:
                _check_formula(effect.condition, f"{action.name}.effect", inner,
                               domain.constants, check_atom, check_type)
            for atom in (*effect.add, *effect.delete):
                check_atom(atom, f"{action.name}.effect", inner, domain.constants)

    if problem is None:
        return
    objects = dict(domain.constants)
    for name, type_name in problem.objects.items():
        check_type(type_name, NOWHERE, f"objects.{name}")
        objects[name] = type_name
    for atom in problem.init:
        check_atom(atom, "init", None, objects)
    for atom in (*problem.goal, *problem.negative_goal):
        check_atom(atom, "goal", None, objects)
    if problem.goal_formula is not None:
        _check_formula(problem.goal_formula, "goal", {}, objects, check_atom, check_type)


def _check_formula(formula: Formula, what: str, variables: dict[str, str],
                   objects: dict[str, str], check_atom, check_type) -> None:
    """Check every atom of an ADL formula, with its quantified variables in scope."""
    from oacplan.planning import formula as f

    if isinstance(formula, Atom):
        check_atom(formula, what, variables, objects)
    elif isinstance(formula, f.Equals):
        for term in (formula.left, formula.right):
            if term not in variables and term not in objects:
                raise NOWHERE.error(f"(= {formula.left} {formula.right}) names '{term}', "
                                    "which is neither a variable nor an object", what)
    elif isinstance(formula, f.Not):
        _check_formula(formula.part, what, variables, objects, check_atom, check_type)
    elif isinstance(formula, (f.And, f.Or)):
        for part in formula.parts:
            _check_formula(part, what, variables, objects, check_atom, check_type)
    elif isinstance(formula, f.Imply):
        for part in (formula.condition, formula.consequence):
            _check_formula(part, what, variables, objects, check_atom, check_type)
    else:
        inner = dict(variables)
        for p in formula.parameters:
            check_type(p.type, p.mark, what)
            inner[p.name] = p.type
        _check_formula(formula.body, what, inner, objects, check_atom, check_type)
