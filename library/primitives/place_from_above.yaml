# yaml-language-server: $schema=../../oacplan/schemas/primitive.schema.json
# Place from above: carry a cup held from above (grasp_from_above) to a clear place and
# set it down there straight from above; the gripper stays closed.  `release` follows, as
# after a place: it opens the fingers and backs the hand out along its approach (up).
name: place_from_above
description: Set a cup held from above down at a clear place, still holding it.
parameters: {obj: graspable, from: support, to: support}
pre:
  - (holding ?obj)
  - (held_from_above ?obj)
  - (lifted_from ?obj ?from)
  - (clear ?to)
  - (reachable ?to)
add:
  - (at ?obj ?to)
delete:
  - (lifted_from ?obj ?from)
  - (clear ?to)
behaviour: place   # sets the held object down (execution.behaviours.Place)
variants:
  # LWR over 23 demonstrations, each setting the cup down from above at one point of
  # oacplan.world.teacher.GRID and CUP_OUTER (the query: the target's (x, y)), lifted
  # from above at (0.50, 0.00).
  cup:
    parameters: {obj: cup}
    movement:
      demos:
        - {file: ../demos/place_cup_from_above_0.csv, query: [0.33, -0.31]}
        - {file: ../demos/place_cup_from_above_1.csv, query: [0.33, -0.155]}
        - {file: ../demos/place_cup_from_above_2.csv, query: [0.33, 0.0]}
        - {file: ../demos/place_cup_from_above_3.csv, query: [0.33, 0.14]}
        - {file: ../demos/place_cup_from_above_4.csv, query: [0.33, 0.27]}
        - {file: ../demos/place_cup_from_above_5.csv, query: [0.45, -0.31]}
        - {file: ../demos/place_cup_from_above_6.csv, query: [0.45, -0.155]}
        - {file: ../demos/place_cup_from_above_7.csv, query: [0.45, 0.0]}
        - {file: ../demos/place_cup_from_above_8.csv, query: [0.45, 0.14]}
        - {file: ../demos/place_cup_from_above_9.csv, query: [0.45, 0.27]}
        - {file: ../demos/place_cup_from_above_10.csv, query: [0.57, -0.31]}
        - {file: ../demos/place_cup_from_above_11.csv, query: [0.57, -0.155]}
        - {file: ../demos/place_cup_from_above_12.csv, query: [0.57, 0.0]}
        - {file: ../demos/place_cup_from_above_13.csv, query: [0.57, 0.14]}
        - {file: ../demos/place_cup_from_above_14.csv, query: [0.57, 0.27]}
        - {file: ../demos/place_cup_from_above_15.csv, query: [0.67, -0.24]}
        - {file: ../demos/place_cup_from_above_16.csv, query: [0.67, -0.12]}
        - {file: ../demos/place_cup_from_above_17.csv, query: [0.67, 0.0]}
        - {file: ../demos/place_cup_from_above_18.csv, query: [0.65, 0.15]}
        - {file: ../demos/place_cup_from_above_19.csv, query: [0.33, 0.4]}
        - {file: ../demos/place_cup_from_above_20.csv, query: [0.33, -0.42]}
        - {file: ../demos/place_cup_from_above_21.csv, query: [0.45, -0.42]}
        - {file: ../demos/place_cup_from_above_22.csv, query: [0.57, -0.42]}
      query: pose(?to).position
      dmp: ../dmps/place_from_above_cup.npz
      goal:
        position: pose(?to).top
        orientation: demo
        gripper: start
      duration: 2.0
