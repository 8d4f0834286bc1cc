# yaml-language-server: $schema=../../oacplan/schemas/kind.schema.json
# A coaster: a flat disc a cup can be put on.  size: [diameter, thickness] (m).
shape: cylinder
size: [0.09, 0.006]
mass: 0.05
friction: 1.0
colour: [0.15, 0.7, 0.2, 1.0]
