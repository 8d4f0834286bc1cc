"""Read PDDL domains and problems into :class:`Domain` and :class:`Problem`.

The fragment: STRIPS with ``:typing``, ``:negative-preconditions`` and ``:equality``.
Pre-conditions and goals are conjunctions of atoms, negated atoms and (in)equalities;
effects are conjunctions of atoms and negated atoms.  Anything else (``or``,
``forall``, conditional effects, ``either`` types, numeric fluents, an unsupported
requirement, a parent type that is never declared) is an :class:`InputError` at the
line and column where it is written.
"""

from __future__ import annotations

from pathlib import Path

from oacplan.errors import InputError
from oacplan.planning.pddl.lexer import SList, Symbol, parse
from oacplan.planning.schema import (ROOT_TYPE, ActionSchema, Atom, Domain, Parameter,
                                     Predicate, Problem, validate)

SUPPORTED_REQUIREMENTS = (":strips", ":typing", ":negative-preconditions", ":equality")


def _expect_list(node, what: str, parent: SList) -> SList:
    if not isinstance(node, SList):
        mark = node.mark if isinstance(node, Symbol) else parent.mark
        raise mark.error(f"expected a parenthesised {what}, found '{node}'", what)
    return node


def _expect_symbol(node, what: str, parent: SList) -> Symbol:
    if not isinstance(node, Symbol):
        mark = node.mark if isinstance(node, SList) else parent.mark
        raise mark.error(f"expected {what}, found a list", what)
    return node


def _header(node: SList, keyword: str) -> Symbol:
    """Check ``(define (KEYWORD NAME) ...)`` and return NAME."""
    if not node or node[0] != "define":
        raise node.mark.error("expected (define ...)", "define")
    if len(node) < 2:
        raise node.mark.error(f"expected ({keyword} NAME) after define", "define")
    head = _expect_list(node[1], f"({keyword} NAME)", node)
    if len(head) != 2 or head[0] != keyword or not isinstance(head[1], Symbol):
        raise head.mark.error(f"expected ({keyword} NAME)", "define")
    return head[1]


def _sections(node: SList):
    for section in node[2:]:
        section = _expect_list(section, "section such as (:predicates ...)", node)
        if not section or not isinstance(section[0], Symbol) or \
                not section[0].startswith(":"):
            raise section.mark.error("expected a section keyword such as :predicates",
                                     "define")
        yield section[0], section


def _typed_list(items, what: str, parent: SList, variables: bool,
                types: dict[str, str | None] | None) -> list[tuple[Symbol, Symbol | None]]:
    """``a b - t c`` -> [(a, t), (b, t), (c, None)]; None means untyped."""
    out: list[tuple[Symbol, Symbol | None]] = []
    pending: list[Symbol] = []
    i = 0
    while i < len(items):
        item = _expect_symbol(items[i], f"a name in the {what}", parent)
        if item == "-":
            if i + 1 >= len(items):
                raise item.mark.error(f"expected a type after '-' in the {what}", what)
            type_name = items[i + 1]
            if isinstance(type_name, SList):
                if type_name and type_name[0] == "either":
                    raise type_name.mark.error("'either' types are not supported", what)
                raise type_name.mark.error("expected a type name after '-'", what)
            if not pending:
                raise item.mark.error(f"'-' with no names before it in the {what}", what)
            if types is not None and type_name not in types:
                raise type_name.mark.error(f"type '{type_name}' is not declared "
                                           f"(declared: {', '.join(sorted(types))})", what)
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


def _parameters(node, what: str, parent: SList,
                types: dict[str, str | None]) -> tuple[Parameter, ...]:
    node = _expect_list(node, f"parameter list of {what}", parent)
    params = []
    seen = set()
    for name, type_name in _typed_list(node, f"parameters of {what}", node, True, types):
        if name in seen:
            raise name.mark.error(f"parameter {name} is declared twice", what)
        seen.add(name)
        params.append(Parameter(str(name), str(type_name or ROOT_TYPE), name.mark))
    return tuple(params)


def _atom(node, what: str, parent: SList) -> Atom:
    node = _expect_list(node, f"atom in {what}", parent)
    if not node:
        raise node.mark.error("expected an atom (predicate args...), found ()", what)
    head = _expect_symbol(node[0], f"a predicate name in {what}", node)
    if head in ("and", "or", "not", "=", "forall", "exists", "when", "imply"):
        raise node.mark.error(f"'{head}' is not allowed here, expected an atom", what)
    args = tuple(str(_expect_symbol(a, f"an argument of ({head} ...)", node))
                 for a in node[1:])
    return Atom(str(head), args, node.mark)


def _conjunction(node, what: str, parent: SList, allow_equality: bool):
    """Yield (positive, item) for each conjunct; item is an Atom or ('=', a, b)."""
    node = _expect_list(node, what, parent)
    if not node:
        return
    head = node[0]
    if head == "and":
        for part in node[1:]:
            yield from _conjunction(part, what, node, allow_equality)
        return
    if head == "not":
        if len(node) != 2:
            raise node.mark.error("expected (not ATOM)", what)
        inner = _expect_list(node[1], f"negated atom in {what}", node)
        for positive, item in _conjunction(inner, what, node, allow_equality):
            if not positive or (inner and inner[0] == "and"):
                raise inner.mark.error("only an atom or (= a b) may be negated", what)
            yield False, item
        return
    if head == "=":
        if not allow_equality:
            raise node.mark.error(f"(= ...) is not allowed in {what}", what)
        if len(node) != 3:
            raise node.mark.error("expected (= a b) with two terms", what)
        a = _expect_symbol(node[1], "a term", node)
        b = _expect_symbol(node[2], "a term", node)
        yield True, ("=", str(a), str(b), node.mark)
        return
    if head in ("or", "forall", "exists", "imply", "when", "increase"):
        raise node.mark.error(f"'{head}' is not supported: only STRIPS conjunctions of "
                              "(negated) atoms", what)
    yield True, _atom(node, what, parent)


def _action(node: SList, types: dict[str, str | None]) -> ActionSchema:
    if len(node) < 2 or not isinstance(node[1], Symbol):
        raise node.mark.error("expected (:action NAME :parameters (...) ...)", ":action")
    name = node[1]
    fields = {}
    i = 2
    while i < len(node):
        key = _expect_symbol(node[i], "a keyword such as :parameters", node)
        if key not in (":parameters", ":precondition", ":effect"):
            raise key.mark.error(f"unknown action field '{key}' (expected :parameters, "
                                 ":precondition or :effect)", f"action {name}")
        if key in fields:
            raise key.mark.error(f"{key} is given twice", f"action {name}")
        if i + 1 >= len(node):
            raise key.mark.error(f"{key} has no value", f"action {name}")
        fields[key] = node[i + 1]
        i += 2
    params = _parameters(fields.get(":parameters", SList(node.mark)), f"action {name}",
                         node, types)
    pre, neg, eq, neq = [], [], [], []
    if ":precondition" in fields:
        for positive, item in _conjunction(fields[":precondition"],
                                           f"precondition of {name}", node, True):
            if isinstance(item, tuple):
                (eq if positive else neq).append((item[1], item[2]))
            else:
                (pre if positive else neg).append(item)
    add, delete = [], []
    if ":effect" in fields:
        for positive, item in _conjunction(fields[":effect"], f"effect of {name}", node,
                                           False):
            (add if positive else delete).append(item)
    return ActionSchema(str(name), params, tuple(pre), tuple(neg), tuple(eq), tuple(neq),
                        tuple(add), tuple(delete), mark=name.mark)


def _requirements(section: SList) -> set[str]:
    found = set()
    for item in section[1:]:
        item = _expect_symbol(item, "a requirement such as :strips", section)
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
            raise parent.mark.error(f"parent type '{parent}' of '{name}' is not declared "
                                    f"in :types", ":types")
        if name == ROOT_TYPE:
            raise name.mark.error("type 'object' cannot have a parent", ":types")
        types[str(name)] = str(parent)
    for name, _ in entries:
        if name != ROOT_TYPE:
            seen = set()
            child = str(name)
            while child is not None:
                if child in seen:
                    raise name.mark.error(f"type '{name}' is in a cycle of parent types",
                                          ":types")
                seen.add(child)
                child = types[child]
    return types


def _objects(section: SList, what: str, types, into: dict[str, str], marks: dict) -> None:
    for name, type_name in _typed_list(section[1:], what, section, False, types):
        if name in into:
            raise name.mark.error(f"'{name}' is declared twice", what)
        into[str(name)] = str(type_name or ROOT_TYPE)
        marks[str(name)] = name.mark


def _read_text(path) -> tuple[str, str]:
    try:
        return Path(path).read_text(), str(path)
    except (OSError, UnicodeDecodeError) as error:
        raise InputError(f"cannot read the file: {error}", file=str(path)) from None


def parse_domain(text: str, file: str | None = None) -> Domain:
    """The :class:`Domain` written in PDDL ``text``; validated."""
    node = parse(text, file)
    name = _header(node, "domain")
    domain = Domain(str(name))
    requirements: set[str] = set()
    constant_marks: dict = {}
    seen = set()
    for key, section in _sections(node):
        if key in seen and key != ":action":
            raise section.mark.error(f"section {key} is given twice", key)
        seen.add(key)
        if key == ":requirements":
            requirements = _requirements(section)
        elif key == ":types":
            domain.types = _types(section)
        elif key == ":constants":
            _objects(section, ":constants", domain.types, domain.constants, constant_marks)
        elif key == ":predicates":
            for item in section[1:]:
                item = _expect_list(item, "predicate (name ?x - type ...)", section)
                if not item or not isinstance(item[0], Symbol):
                    raise item.mark.error("expected (name ?x - type ...)", ":predicates")
                if item[0] in domain.predicates:
                    raise item.mark.error(f"predicate '{item[0]}' is declared twice",
                                          ":predicates")
                params = _parameters(_rest(item), f"predicate {item[0]}", item,
                                     domain.types)
                domain.predicates[str(item[0])] = Predicate(str(item[0]), params,
                                                            item.mark)
        elif key == ":action":
            action = _action(section, domain.types)
            if any(a.name == action.name for a in domain.actions):
                raise action.mark.error(f"action '{action.name}' is declared twice",
                                        ":action")
            domain.actions.append(action)
        else:
            raise key.mark.error(f"section {key} is not supported (expected :requirements,"
                                 " :types, :constants, :predicates or :action)", key)
    _check_requirements(domain, requirements, node)
    validate(domain)
    return domain


def _rest(item: SList) -> SList:
    rest = SList(item.mark)
    rest.extend(item[1:])
    return rest


def _check_requirements(domain: Domain, requirements: set[str], node: SList) -> None:
    """A domain that declares requirements must declare what it uses."""
    if not requirements:
        return
    uses = {":typing": len(domain.types) > 1,
            ":negative-preconditions": any(a.negative_precondition
                                           for a in domain.actions),
            ":equality": any(a.equalities or a.inequalities for a in domain.actions)}
    for requirement, used in uses.items():
        if used and requirement not in requirements:
            raise node.mark.error(f"the domain uses {requirement} but does not declare it "
                                  "in :requirements", ":requirements")


def parse_problem(text: str, domain: Domain, file: str | None = None) -> Problem:
    """The :class:`Problem` written in PDDL ``text`` for ``domain``; validated."""
    node = parse(text, file)
    name = _header(node, "problem")
    problem = Problem(str(name), domain.name)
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
            _objects(section, ":objects", domain.types, problem.objects, marks)
            for obj in problem.objects:
                if obj in domain.constants:
                    raise marks[obj].error(f"'{obj}' is already a constant of the domain",
                                           ":objects")
        elif key == ":init":
            for item in section[1:]:
                atom = _atom(item, ":init", section)
                problem.init.add(atom)
        elif key == ":goal":
            if len(section) != 2:
                raise section.mark.error("expected (:goal CONDITION)", ":goal")
            has_goal = True
            for positive, item in _conjunction(section[1], "goal", section, False):
                (problem.goal if positive else problem.negative_goal).append(item)
        else:
            raise key.mark.error(f"section {key} is not supported (expected :domain, "
                                 ":objects, :init or :goal)", key)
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
