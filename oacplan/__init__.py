"""oacplan: plan and execute manipulation tasks from learned movement primitives.

Subpackages
-----------
dmp
    Dynamic movement primitives: learning, integration, coupling, generalization,
    sequencing. Arrays in, arrays out.
planning
    STRIPS planning over object-action complexes: grounding, search, heuristics, PDDL.
oac
    The motion library and task files (YAML, demonstrations): object-action complexes
    loaded into the planning task, and their movements as DMPs.
world
    The simulated workbench (PyBullet, python-fcl): the Panda, objects, water, perception,
    fact checks, the demonstrations' teacher.
execution
    Plan steps bound to DMPs and run on the simulated arm, monitored and replanned.
reproduce
    The papers' experiments, measured beside their figures.
cli
    The ``oacplan`` command.
"""

__version__ = "0.1.0"
