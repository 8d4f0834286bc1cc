"""The key registry: every key of every user file, with its type, unit, default, allowed
values and an example.

The loaders take the keys they accept from here (``node.mapping(OBJECT.names,
required=OBJECT.required)``), the reference ``docs/reference.md`` and the JSON Schemas in
``oacplan/schemas/`` are generated from it (``python -m oacplan.oac.keys.generate``), and
the tests check that the three agree with what the loaders do.

>>> from oacplan.oac.keys import FORMATS
>>> FORMATS["task"].root.names[:4]
('name', 'description', 'scene', 'library')
"""

from oacplan.oac.keys import library, primitive, scene, task
from oacplan.oac.keys.registry import NO_DEFAULT, Format, Key, Rule, Section

#: format name (``oacplan schema NAME``) -> its format, in the order the reference lists them.
FORMATS: dict[str, Format] = {f.name: f for f in (task.FORMAT, scene.SCENE_FORMAT,
                                                  scene.KIND_FORMAT, library.FORMAT,
                                                  primitive.FORMAT)}

#: section id -> section, for every mapping of every format.
SECTIONS: dict[str, Section] = {s.id: s for f in FORMATS.values() for s in f.sections}

__all__ = ["FORMATS", "NO_DEFAULT", "SECTIONS", "Format", "Key", "Rule", "Section"]
