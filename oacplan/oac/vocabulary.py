"""The library's words: the type tree, the roles that cut across it, and the predicates.

STRIPS typing is a tree: every type has one parent.  What an object *is* (a cup, a
bottle) fits a tree; what it can *serve as* does not: a bottle is graspable and a pourer,
a coaster and a table spot are both places to put things on, and a richer library would
let a cup pour too.  So the library declares

* ``types``: the tree, child -> parent, rooted at ``object``;
* ``roles``: name -> the types whose objects play it (Pastor Fig. 4, left: an object is
  defined by the actions it affords).

A role compiles to a static predicate ``(ROLE ?x)`` holding for every object whose type
is, or descends from, one of the role's types.  A parameter typed by a role gets the
lowest common ancestor of the role's types as its STRIPS type plus the pre-condition
``(ROLE ?x)``; grounding drops the instances it excludes, so the planner sees ordinary
typed STRIPS, and the PDDL export stays plain ``:typing``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from oacplan.oac.source import YNode
from oacplan.planning.schema import NOWHERE, ROOT_TYPE, Parameter, Predicate


@dataclass
class Vocabulary:
    """Types (child -> parent), roles (role -> member types) and predicates by name."""

    types: dict[str, str | None] = field(default_factory=lambda: {ROOT_TYPE: None})
    roles: dict[str, tuple[str, ...]] = field(default_factory=dict)
    predicates: dict[str, Predicate] = field(default_factory=dict)
    # Predicate -> its parameters' types or roles as written (roles compile away in
    # ``predicates``; the scene rules need them to know which objects are places).
    signatures: dict[str, tuple[str, ...]] = field(default_factory=dict)

    def ancestors(self, type_name: str) -> list[str]:
        """``type_name`` and its ancestors up to ``object``."""
        chain: list[str] = []
        name: str | None = type_name
        while name is not None:
            chain.append(name)
            name = self.types[name]
        return chain

    def is_subtype(self, child: str, ancestor: str) -> bool:
        return ancestor in self.ancestors(child)

    def role_type(self, role: str) -> str:
        """The lowest common ancestor of the role's member types."""
        members = self.roles[role]
        common = self.ancestors(members[0])
        for member in members[1:]:
            chain = set(self.ancestors(member))
            common = [t for t in common if t in chain]
        return common[0]

    def plays(self, type_name: str, role: str) -> bool:
        """Whether objects of ``type_name`` play ``role``."""
        return any(self.is_subtype(type_name, member) for member in self.roles[role])

    def strips_type(self, type_or_role: str) -> str:
        return self.role_type(type_or_role) if type_or_role in self.roles else type_or_role

    def fits(self, type_name: str, type_or_role: str) -> bool:
        """Whether an object of ``type_name`` may stand where ``type_or_role`` is asked."""
        if type_or_role in self.roles:
            return self.plays(type_name, type_or_role)
        return self.is_subtype(type_name, type_or_role)

    def known(self) -> str:
        return ", ".join([*self.types, *self.roles])

    def check_type(self, node: YNode, roles: bool = True) -> str:
        """Read a type (or, when ``roles``, a role) name from ``node``."""
        name = node.name("a type name")
        if name in self.types or (roles and name in self.roles):
            return name
        raise node.error(f"type '{name}' is not declared (declared: "
                         f"{self.known() if roles else ', '.join(self.types)})")


def read_vocabulary(types: YNode | None, roles: YNode | None,
                    predicates: YNode) -> Vocabulary:
    """Read the ``types``, ``roles`` and ``predicates`` sections of a library file."""
    vocabulary = Vocabulary()
    if types is not None:
        entries = types.mapping()
        for name, parent_node in entries.items():
            if name == ROOT_TYPE:
                raise parent_node.key.error(f"'{ROOT_TYPE}' is the root type and has no "
                                            "parent")
            parent_node.key.name("a type name")
        for name, parent_node in entries.items():
            parent = parent_node.name("a parent type name")
            if parent != ROOT_TYPE and parent not in entries:
                raise parent_node.error(f"parent type '{parent}' is not declared (declared: "
                                        f"{', '.join([ROOT_TYPE, *entries])})")
            vocabulary.types[name] = parent
        for name, parent_node in entries.items():
            seen = [name]
            ancestor = vocabulary.types[name]
            while ancestor is not None:
                if ancestor in seen:
                    raise parent_node.error("the parent types form a cycle: "
                                            + " > ".join([*seen, ancestor]))
                seen.append(ancestor)
                ancestor = vocabulary.types[ancestor]
    if roles is not None:
        for name, members_node in roles.mapping().items():
            members_node.key.name("a role name")
            if name in vocabulary.types:
                raise members_node.key.error(f"role '{name}' has the name of a type")
            items = members_node.sequence()
            if not items:
                raise members_node.error("expected a list of at least one type")
            members = []
            for item in items:
                member = vocabulary.check_type(item, roles=False)
                if member in members:
                    raise item.error(f"type '{member}' is listed twice")
                members.append(member)
            vocabulary.roles[name] = tuple(members)
    for name, params_node in predicates.mapping().items():
        params_node.key.name("a predicate name")
        if name in vocabulary.roles:
            raise params_node.key.error(f"predicate '{name}' has the name of a role, which "
                                        "is already a predicate (ROLE ?x)")
        parameters, signature = [], []
        if not params_node.is_null():
            for var, type_node in params_node.mapping().items():
                parameter_name(type_node.key)
                declared = vocabulary.check_type(type_node)
                signature.append(declared)
                parameters.append(Parameter("?" + var, vocabulary.strips_type(declared),
                                            type_node.mark))
        vocabulary.predicates[name] = Predicate(name, tuple(parameters), params_node.key.mark)
        vocabulary.signatures[name] = tuple(signature)
    for role in sorted(vocabulary.roles):
        vocabulary.predicates[role] = Predicate(
            role, (Parameter("?x", vocabulary.role_type(role)),), roles.mark if roles else NOWHERE)
        vocabulary.signatures[role] = (role,)
    return vocabulary


def parameter_name(key: YNode) -> str:
    name = key.scalar()
    if isinstance(name, str) and name.startswith("?"):
        raise key.error(f"write parameter names without '?': {name[1:]}")
    return key.name("a parameter name")
