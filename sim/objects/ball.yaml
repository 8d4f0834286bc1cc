# yaml-language-server: $schema=../../oacplan/schemas/kind.schema.json
# The ball obstacle.  size: [diameter] (m).  mass 0: it stays where the task puts it.
shape: sphere
size: [0.07]
mass: 0.0
friction: 0.8
colour: [0.15, 0.25, 0.9, 1.0]
