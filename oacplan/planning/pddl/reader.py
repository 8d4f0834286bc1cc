"""Read PDDL domains and problems into :class:`Domain` and :class:`Problem`.

The fragment Fast Downward reads, without numeric planning and derived predicates:
STRIPS with ``:typing`` (``either`` types too), ``:negative-preconditions``,
``:equality``, ``:adl`` (``:disjunctive-preconditions``, ``:quantified-preconditions``,
``:conditional-effects``) and ``:action-costs`` (``(:functions (total-cost) ...)``,
``(increase (total-cost) ...)``, ``(:metric minimize (total-cost))``).  A requirement
that is used but not declared is accepted, as Fast Downward does;
:func:`undeclared_requirements` says which, for the caller to warn about.  Anything
else (an unsupported requirement, a parent type that is never declared, a numeric
condition) is an :class:`InputError` at the line and column where it is written.
"""

from __future__ import annotations

from pathlib import Path

from oacplan.errors import InputError
from oacplan.planning.pddl.conditions import (
    ConditionReader,
    atom,
    expect_list,
    expect_symbol,
    literal_fields,
    read_effects,
)
from oacplan.planning.pddl.lexer import SList, Symbol, parse
from oacplan.planning.pddl.requirements import SUPPORTED_REQUIREMENTS
from oacplan.planning.schema import (
    ROOT_TYPE,
    ActionSchema,
    Atom,
    Domain,
    Parameter,
    Predicate,
    Problem,
    either_type,
    validate,
)


def _header(node: SList, keyword: str) -> Symbol:
    """Check ``(define (KEYWORD NAME) ...)`` and return NAME."""
    if not node or node[0] != "define":
        raise node.mark.error("expected (define ...)", "define")
    if len(node) < 2:
        raise node.mark.error(f"expected ({keyword} NAME) after define", "define")
    head = expect_list(node[1], f"({keyword} NAME)", node)
    if len(head) != 2 or head[0] != keyword or not isinstance(head[1], Symbol):
        raise head.mark.error(f"expected ({keyword} NAME)", "define")
    return head[1]


def _sections(node: SList):
    for section in node[2:]:
        section = expect_list(section, "section such as (:predicates ...)", node)
        if not section or not isinstance(section[0], Symbol) or \
                not section[0].startswith(":"):
            raise section.mark.error("expected a section keyword such as :predicates",
                                     "define")
        yield section[0], section


def _type_name(node, what: str, domain: Domain | None) -> str:
    """A type after '-': a name, or ``(either t ...)`` (registered in ``domain``)."""
    if isinstance(node, SList):
        if not node or node[0] != "either" or len(node) < 2 or domain is None:
            raise node.mark.error("expected a type name or (either TYPE ...) after '-'",
                                  what)
        members = tuple(sorted({str(expect_symbol(t, "a type name", node))
                                for t in node[1:]}))
        for member in members:
            if member not in domain.types:
                raise node.mark.error(f"type '{member}' is not declared (declared: "
                                      f"{', '.join(sorted(domain.types))})", what)
        if len(members) == 1:
            return members[0]
        name = either_type(members)
        domain.either[name] = members
        return name
    if domain is not None and node not in domain.types:
        raise node.mark.error(f"type '{node}' is not declared "
                              f"(declared: {', '.join(sorted(domain.types))})", what)
    return node  # the Symbol, whose mark the :types section reports errors at


def _typed_list(items, what: str, parent: SList, variables: bool,
                domain: Domain | None) -> list[tuple[Symbol, str | None]]:
    """``a b - t c`` -> [(a, t), (b, t), (c, None)]; None means untyped.  With
    ``domain`` None (the :types section) types are not checked."""
    out: list[tuple[Symbol, str | None]] = []
    pending: list[Symbol] = []
    i = 0
    while i < len(items):
        item = expect_symbol(items[i], f"a name in the {what}", parent)
        if item == "-":
            if i + 1 >= len(items):
                raise item.mark.error(f"expected a type after '-' in the {what}", what)
            if not pending:
                raise item.mark.error(f"'-' with no names before it in the {what}", what)
            type_name = _type_name(items[i + 1], what, domain)
            out.extend((name, type_name) for name in pending)
            pending = []
            i += 2
            continue
        if variables != item.startswith("?"):
            expected = "a variable such as ?x" if variables else "a name (no '?')"
            raise item.mark.error(f"expected {expected}, found '{item}'", what)
        pending.append(item)
        i += 1
    out.extend((name, None) for name in pending)
    return out


def _parameter_reader(domain: Domain):
    def parameters(node, what: str, parent: SList) -> tuple[Parameter, ...]:
        node = expect_list(node, f"parameter list of {what}", parent)
        params = []
        seen = set()
        for name, type_name in _typed_list(node, f"parameters of {what}", node, True,
                                           domain):
            if name in seen:
                raise name.mark.error(f"parameter {name} is declared twice", what)
            seen.add(name)
            params.append(Parameter(str(name), str(type_name or ROOT_TYPE), name.mark))
        return tuple(params)
    return parameters


def _action(node: SList, domain: Domain) -> ActionSchema:
    if len(node) < 2 or not isinstance(node[1], Symbol):
        raise node.mark.error("expected (:action NAME :parameters (...) ...)", ":action")
    name = node[1]
    fields: dict[str, object] = {}
    i = 2
    while i < len(node):
        key = expect_symbol(node[i], "a keyword such as :parameters", node)
        if key not in (":parameters", ":precondition", ":effect"):
            raise key.mark.error(f"unknown action field '{key}' (expected :parameters, "
                                 ":precondition or :effect)", f"action {name}")
        if key in fields:
            raise key.mark.error(f"{key} is given twice", f"action {name}")
        if i + 1 >= len(node):
            raise key.mark.error(f"{key} has no value", f"action {name}")
        fields[key] = node[i + 1]
        i += 2
    parameters = _parameter_reader(domain)
    reader = ConditionReader(parameters)
    params = parameters(fields.get(":parameters", SList(node.mark)), f"action {name}", node)
    pre: list[Atom] = []
    neg: list[Atom] = []
    eq: list[tuple[str, str]] = []
    neq: list[tuple[str, str]] = []
    formula = None
    if ":precondition" in fields:
        condition = reader.formula(fields[":precondition"], f"precondition of {name}", node)
        literals = literal_fields(condition)
        if literals is None:
            formula = condition
        else:
            pre, neg, eq, neq = literals
    effects = read_effects(fields.get(":effect", SList(node.mark)), f"effect of {name}",
                           node, reader)
    # Without an increase an action costs 0 in a domain with costs (Fast Downward's
    # reading); in one without, 1 (it counts only under a metric anyway).
    cost = effects.cost if effects.has_cost else int("total-cost" not in domain.functions)
    return ActionSchema(str(name), params, tuple(pre), tuple(neg), tuple(eq), tuple(neq),
                        tuple(effects.add), tuple(effects.delete), cost,
                        name.mark, formula, tuple(effects.conditional), effects.cost_term)


def _requirements(section: SList) -> set[str]:
    found = set()
    for item in section[1:]:
        item = expect_symbol(item, "a requirement such as :strips", section)
        if item not in SUPPORTED_REQUIREMENTS:
            raise item.mark.error(f"requirement {item} is not supported (supported: "
                                  f"{' '.join(SUPPORTED_REQUIREMENTS)})", ":requirements")
        found.add(str(item))
    return found


def _types(section: SList) -> dict[str, str | None]:
    entries = _typed_list(section[1:], ":types", section, False, None)
    types: dict[str, str | None] = {ROOT_TYPE: None}
    for name, _ in entries:
        if name in types and name != ROOT_TYPE:
            raise name.mark.error(f"type '{name}' is declared twice", ":types")
        types[str(name)] = ROOT_TYPE
    types[ROOT_TYPE] = None
    for name, parent in entries:
        if parent is None:
            continue
        if parent not in types:
            # Fast Downward silently invents such a type; a typo should not pass.
            raise getattr(parent, "mark", name.mark).error(
                f"parent type '{parent}' of '{name}' is not declared in :types", ":types")
        if name == ROOT_TYPE:
            raise name.mark.error("type 'object' cannot have a parent", ":types")
        types[str(name)] = str(parent)
    for name, _ in entries:
        if name != ROOT_TYPE:
            seen = set()
            child: str | None = str(name)
            while child is not None:
                if child in seen:
                    raise name.mark.error(f"type '{name}' is in a cycle of parent types",
                                          ":types")
                seen.add(child)
                child = types[child]
    return types


def _objects(section: SList, what: str, domain: Domain, into: dict[str, str],
             marks: dict) -> None:
    for name, type_name in _typed_list(section[1:], what, section, False, domain):
        if name in into:
            raise name.mark.error(f"'{name}' is declared twice", what)
        into[str(name)] = str(type_name or ROOT_TYPE)
        marks[str(name)] = name.mark


def _signatures(section: SList, domain: Domain, what: str) -> dict[str, Predicate]:
    """``(:predicates (p ?x - t) ...)`` or ``(:functions (f ?x) - number ...)``."""
    out: dict[str, Predicate] = {}
    parameters = _parameter_reader(domain)
    items = list(section[1:])
    i = 0
    while i < len(items):
        item = expect_list(items[i], f"{what} entry (name ?x - type ...)", section)
        i += 1
        if what == ":functions" and i < len(items) and items[i] == "-":
            if i + 1 >= len(items) or items[i + 1] != "number":
                raise items[i].mark.error("expected '- number': only numeric functions "
                                          "are supported", what)
            i += 2
        if not item or not isinstance(item[0], Symbol):
            raise item.mark.error("expected (name ?x - type ...)", what)
        if item[0] in out:
            raise item.mark.error(f"'{item[0]}' is declared twice", what)
        rest = SList(item.mark)
        rest.extend(item[1:])
        out[str(item[0])] = Predicate(str(item[0]), parameters(rest, f"{item[0]}", item),
                                      item.mark)
    return out


def _read_text(path) -> tuple[str, str]:
    try:
        return Path(path).read_text(), str(path)
    except (OSError, UnicodeDecodeError) as error:
        raise InputError(f"cannot read the file: {error}", file=str(path)) from None


def parse_domain(text: str, file: str | None = None) -> Domain:
    """The :class:`Domain` written in PDDL ``text``; validated."""
    node = parse(text, file)
    name = _header(node, "domain")
    domain = Domain(str(name), mark=node.mark)
    constant_marks: dict = {}
    seen = set()
    for key, section in _sections(node):
        if key in seen and key != ":action":
            raise section.mark.error(f"section {key} is given twice", key)
        seen.add(key)
        if key == ":requirements":
            domain.requirements = frozenset(_requirements(section))
        elif key == ":types":
            domain.types = _types(section)
        elif key == ":constants":
            _objects(section, ":constants", domain, domain.constants, constant_marks)
        elif key == ":predicates":
            domain.predicates = _signatures(section, domain, ":predicates")
        elif key == ":functions":
            domain.functions = _signatures(section, domain, ":functions")
        elif key == ":action":
            action = _action(section, domain)
            if any(a.name == action.name for a in domain.actions):
                raise action.mark.error(f"action '{action.name}' is declared twice",
                                        ":action")
            domain.actions.append(action)
        else:
            raise key.mark.error(f"section {key} is not supported (expected :requirements,"
                                 " :types, :constants, :predicates, :functions or :action)",
                                 key)
    _check_costs(domain)
    validate(domain)
    return domain


def _check_costs(domain: Domain) -> None:
    for action in domain.actions:
        term = action.cost_term
        if term is None:
            continue
        declared = domain.functions.get(term.predicate)
        if declared is None or declared.arity != len(term.args):
            raise term.mark.error(f"{term} is not a declared function of {len(term.args)} "
                                  "arguments", f"action {action.name}")
        names = {p.name for p in action.parameters}
        for arg in term.args:
            if arg.startswith("?") and arg not in names:
                raise term.mark.error(f"{term} uses {arg}, which is not a parameter",
                                      f"action {action.name}")


def _init(section: SList, problem: Problem) -> None:
    for item in section[1:]:
        item = expect_list(item, "fact in :init", section)
        if item and item[0] == "=":
            if len(item) != 3 or not isinstance(item[1], SList) or \
                    not isinstance(item[2], Symbol):
                raise item.mark.error("expected (= (function args ...) NUMBER)", ":init")
            term = atom(item[1], ":init", item)
            try:
                value = int(float(item[2]))
            except ValueError:
                raise item[2].mark.error(f"expected a number, found '{item[2]}'",
                                         ":init") from None
            if value != float(item[2]) or value < 0:
                raise item[2].mark.error("expected a non-negative whole number as a cost, "
                                         f"found {item[2]}", ":init")
            key = (term.predicate, *term.args)
            problem.functions[key] = value
        else:
            problem.init.add(atom(item, ":init", section))


def _metric(section: SList) -> bool:
    if len(section) != 3 or section[1] != "minimize" or not isinstance(section[2], SList) \
            or list(section[2]) != ["total-cost"]:
        raise section.mark.error("expected (:metric minimize (total-cost))", ":metric")
    return True


def parse_problem(text: str, domain: Domain, file: str | None = None) -> Problem:
    """The :class:`Problem` written in PDDL ``text`` for ``domain``; validated."""
    node = parse(text, file)
    name = _header(node, "problem")
    problem = Problem(str(name), domain.name, minimize_cost=False)
    marks: dict = {}
    seen = set()
    has_goal = False
    for key, section in _sections(node):
        if key in seen:
            raise section.mark.error(f"section {key} is given twice", key)
        seen.add(key)
        if key == ":domain":
            if len(section) != 2 or section[1] != domain.name:
                raise section.mark.error(f"expected (:domain {domain.name})", ":domain")
        elif key == ":requirements":
            _requirements(section)
        elif key == ":objects":
            _objects(section, ":objects", domain, problem.objects, marks)
            for obj in problem.objects:
                if obj in domain.constants:
                    raise marks[obj].error(f"'{obj}' is already a constant of the domain",
                                           ":objects")
        elif key == ":init":
            _init(section, problem)
        elif key == ":goal":
            if len(section) != 2:
                raise section.mark.error("expected (:goal CONDITION)", ":goal")
            has_goal = True
            goal = ConditionReader(_parameter_reader(domain)).formula(section[1], "goal",
                                                                       section)
            literals = literal_fields(goal)
            if literals is None or literals[2] or literals[3]:
                problem.goal_formula = goal
            else:
                problem.goal, problem.negative_goal = literals[0], literals[1]
        elif key == ":metric":
            problem.minimize_cost = _metric(section)
        else:
            raise key.mark.error(f"section {key} is not supported (expected :domain, "
                                 ":objects, :init, :goal or :metric)", key)
    if not has_goal:
        raise node.mark.error("the problem has no (:goal ...)", ":goal")
    validate(domain, problem)
    return problem


def read_domain(path) -> Domain:
    text, file = _read_text(path)
    return parse_domain(text, file)


def read_problem(path, domain: Domain) -> Problem:
    text, file = _read_text(path)
    return parse_problem(text, domain, file)


def read(domain_path, problem_path) -> tuple[Domain, Problem]:
    """Both files of a PDDL task."""
    domain = read_domain(domain_path)
    return domain, read_problem(problem_path, domain)
