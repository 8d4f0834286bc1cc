# yaml-language-server: $schema=../../oacplan/schemas/kind.schema.json
# A box.  size: [x, y, z] (m).
shape: box
size: [0.05, 0.05, 0.05]
graspable: true      # the gripper must be able to take it
mass: 0.1
friction: 1.0
colour: [0.9, 0.75, 0.2, 1.0]
