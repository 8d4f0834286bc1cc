"""The causal links of a plan as a networkx graph, for inspection (not for search).

Node 0 is the initial state, node ``k`` the plan's step ``k``, the last node the goal.
An edge ``i -> k`` labelled ``fact`` says step ``k`` relies on ``fact`` and step ``i`` is
the last one before ``k`` that added it (0: it held initially); edges into the goal
node name the step that last achieved each goal fact.
"""

from __future__ import annotations

from oacplan.planning.fact import fact_text
from oacplan.planning.schema import Domain, Problem


def causal_graph(domain: Domain, problem: Problem, plan):
    """A ``networkx.MultiDiGraph`` of the causal links of ``plan`` (a planner.Plan)."""
    import networkx as nx  # only here: nothing on the planning path imports it

    graph = nx.MultiDiGraph(domain=domain.name, problem=problem.name)
    graph.add_node(0, label="init")
    producer = {(a.predicate, *a.args): 0 for a in problem.init}
    for k, step in enumerate(plan.steps, 1):
        graph.add_node(k, label=str(step))
        for condition in step.conditions:
            if condition in producer:
                graph.add_edge(producer[condition], k, fact=fact_text(condition))
        for fact in step.deletes:
            producer.pop(fact, None)
        for fact in step.adds:
            producer[fact] = k
    goal = len(plan.steps) + 1
    graph.add_node(goal, label="goal")
    for atom in problem.goal:
        graph.add_edge(producer.get((atom.predicate, *atom.args), 0), goal, fact=str(atom))
    return graph


def write_graphml(graph, path) -> None:
    import networkx as nx

    nx.write_graphml(graph, path)
