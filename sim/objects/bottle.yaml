# yaml-language-server: $schema=../../oacplan/schemas/kind.schema.json
# A bottle: a taller container; `particles` small spheres inside it are its water.
shape: container
size: [0.065, 0.20]
wall: 0.004
segments: 12
graspable: true      # the gripper must be able to take it
mass: 0.30
friction: 1.0
colour: [0.2, 0.45, 0.85, 0.6]
particles: 40        # default number of water spheres when the bottle contains water
