# yaml-language-server: $schema=../../oacplan/schemas/primitive.schema.json
# Pour: move the held pourer over a cup, tilt it until the water runs, tilt it back
# (Pastor Fig. 8 and 12: one demonstration, generalized to each cup by its goal).  The
# pourer stays in the pouring posture, from which it can pour into the next cup or
# `retreat`.  The cup must be within pour reach of where the pourer was lifted from.
name: pour
description: Pour from a held pourer into an empty receptacle within reach.
parameters: {src: pourer, cup: receptacle, from: support, to: support}
pre:
  - (holding ?src)
  - (lifted_from ?src ?from)
  - (filled ?src)
  - (at ?cup ?to)
  - (not (filled ?cup))
  - (pour_reach ?from ?to)
  - (!= ?src ?cup)
add:
  - (filled ?cup)
  - (pouring ?src)
delete:
  - (held_from_right ?src)   # it pours, and ends, in the taught posture
behaviour: pour   # held at full tilt for its water (execution.behaviours.Pour)
movement:
  demo: ../demos/pour.csv
  dmp: ../dmps/pour.npz
  goal:
    position: pose(?cup).pour_point
    orientation: demo
    gripper: start
  duration: 5.3             # s, the taught pour (it holds at full tilt for its water: execution.pouring)
