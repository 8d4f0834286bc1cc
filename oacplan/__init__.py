"""oacplan: plan and execute manipulation tasks from learned movement primitives.

Subpackages
-----------
dmp
    Dynamic movement primitives: learning, integration, coupling, generalization,
    sequencing. Arrays in, arrays out.
planning
    STRIPS planning over object-action complexes: grounding, search, heuristics, PDDL.
cli
    The ``oacplan`` command.
"""

__version__ = "0.1.0"
