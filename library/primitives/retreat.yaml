# yaml-language-server: $schema=../../oacplan/schemas/primitive.schema.json
# Retreat: bring the pourer back from the pouring posture and set it down upright where
# it was lifted from ("retreating bottle" in Pastor's water serving: grasping, pouring,
# retreating, releasing).  The gripper stays closed; `release` follows.
name: retreat
description: Bring a pourer back from pouring to the place it was lifted from.
parameters: {src: pourer, from: support}
pre:
  - (holding ?src)
  - (pouring ?src)
  - (lifted_from ?src ?from)
  - (clear ?from)
add:
  - (at ?src ?from)
delete:
  - (pouring ?src)
  - (lifted_from ?src ?from)
  - (clear ?from)
behaviour: place   # sets the held object down (execution.behaviours.Place)
movement:
  demo: ../demos/retreat.csv
  dmp: ../dmps/retreat.npz
  goal:
    position: pose(?from).top
    orientation: demo
    gripper: start
  duration: 2.5
