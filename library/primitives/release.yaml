# yaml-language-server: $schema=../../oacplan/schemas/primitive.schema.json
# Release: open the gripper around an object that stands at a place and move the hand
# up and away.  It needs the object standing (at): nothing is dropped from the air.
name: release
description: Let go of an object that stands at a place.
parameters: {obj: graspable, place: support}
pre:
  - (holding ?obj)
  - (at ?obj ?place)
add:
  - hand_empty
delete:
  - (holding ?obj)
  - (held_from_above ?obj)
  - (held_from_right ?obj)
behaviour: release   # the fingers open (execution.behaviours.Release)
movement:
  demo: ../demos/release.csv
  dmp: ../dmps/release.npz
  goal:
    position: relative
    orientation: start
    gripper: open
  duration: 1.0
