"""Object-action complexes in YAML: the motion library and task files, loaded into the
lifted planning task of :mod:`oacplan.planning.schema`.

>>> from oacplan.oac import load_task
>>> task = load_task("domains/water_serving.yaml")        # doctest: +SKIP
>>> task.domain, task.problem                               # doctest: +SKIP

Every problem in a user's file raises one :class:`oacplan.errors.InputError` naming the
file, line, column, field and what was expected.
"""

from oacplan.oac.library import Geometry, Library, load_library
from oacplan.oac.movement import Binding, Example, Movement
from oacplan.oac.objects import TaskObject
from oacplan.oac.primitive import Primitive, Variant
from oacplan.oac.scene import Location, Scene
from oacplan.oac.task import Task, load_task

__all__ = ["Binding", "Example", "Geometry", "Library", "Location", "Movement", "Primitive",
           "Scene", "Task", "TaskObject", "Variant", "load_library", "load_task"]
