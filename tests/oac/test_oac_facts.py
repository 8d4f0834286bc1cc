"""The fact syntax: what each form parses to, and where malformed ones are reported."""

from __future__ import annotations

import pytest
import yaml

from oac_helpers import BASE_TASK
from oacplan.errors import InputError
from oacplan.oac import load_task
from oacplan.oac.facts import parse_condition
from oacplan.oac.source import YNode


def parse(text: str, negation=True, equality=True):
    node = YNode(yaml.compose(f"fact: {text}", Loader=yaml.SafeLoader), "f.yaml", "")
    return parse_condition(node.mapping()["fact"], negation, equality, "a fact")


@pytest.mark.parametrize("text, predicate, args, positive", [
    ("hand_empty", "hand_empty", (), True),
    ("(hand_empty)", "hand_empty", (), True),
    ("(at ?obj ?place)", "at", ("?obj", "?place"), True),
    ("(not (filled ?cup))", "filled", ("?cup",), False),
    ("(= ?a ?b)", "=", ("?a", "?b"), True),
    ("(!= ?a ?b)", "=", ("?a", "?b"), False),
    ("(not (= ?a ?b))", "=", ("?a", "?b"), False),
    ("'( at   cup1  spot-a )'", "at", ("cup1", "spot-a"), True),
])
def test_forms(text, predicate, args, positive):
    condition = parse(text)
    assert (condition.predicate, condition.args, condition.positive) == \
        (predicate, args, positive)


@pytest.mark.parametrize("text, column, fragment", [
    ("(at ?obj", 15, "a ')' is missing"),
    ("(at ?obj))", 16, "unexpected ')'"),
    ("(not (not (at a b)))", 8, "(not FACT) around a positive fact"),
    ("(at (x) y)", 11, "nested '('"),
    ("(= ?a)", 8, "expected two terms"),
    ("(at ?o$ b)", 11, "got '?o$'"),
    ("(?at a)", 8, "expected a predicate name"),
    ("[at, a]", 7, "expected a fact like"),
])
def test_malformed_facts_point_at_the_token(text, column, fragment):
    with pytest.raises(InputError) as info:
        parse(text)
    message = str(info.value)
    assert message.startswith(f"f.yaml:1:{column}: fact: "), message
    assert fragment in message


def test_negation_and_equality_only_where_allowed():
    with pytest.raises(InputError, match="1:8: fact: \\(not ...\\) is not allowed"):
        parse("(not (at a b))", negation=False)
    with pytest.raises(InputError, match="1:8: fact: \\(= ...\\) and \\(!= ...\\) are not"):
        parse("(!= a b)", equality=False)


def test_negative_goal(workspace):
    text = BASE_TASK.replace("- (at bottle home)", "- (not (at cup1 spot_a))")
    task = load_task(workspace.write("task.yaml", text))
    assert [str(a) for a in task.problem.negative_goal] == ["(at cup1 spot_a)"]
    assert [str(a) for a in task.problem.goal] == ["(filled cup1)"]
