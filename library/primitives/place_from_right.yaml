# yaml-language-server: $schema=../../oacplan/schemas/primitive.schema.json
# Place from the right: carry a bottle held from the right (grasp_from_right) to a clear
# place and set it down there, the hand still on the bottle's right; the gripper stays
# closed.  `release` follows, as after a place: it opens the fingers and backs the hand
# out along its approach, to the right.
name: place_from_right
description: Set a bottle held from the right down at a clear place, still holding it.
parameters: {obj: graspable, from: support, to: support}
pre:
  - (holding ?obj)
  - (held_from_right ?obj)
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
  # LWR over 24 demonstrations, each setting the bottle down at one point of
  # oacplan.world.teacher.BOTTLE_GRID and BOTTLE_OUTER (the query: the target's (x, y)),
  # lifted from the right at its home.
  bottle:
    parameters: {obj: bottle}
    movement:
      demos:
        - {file: ../demos/place_bottle_from_right_0.csv, query: [0.42, -0.3]}
        - {file: ../demos/place_bottle_from_right_1.csv, query: [0.42, -0.15]}
        - {file: ../demos/place_bottle_from_right_2.csv, query: [0.42, 0.0]}
        - {file: ../demos/place_bottle_from_right_3.csv, query: [0.42, 0.15]}
        - {file: ../demos/place_bottle_from_right_4.csv, query: [0.55, -0.3]}
        - {file: ../demos/place_bottle_from_right_5.csv, query: [0.55, -0.15]}
        - {file: ../demos/place_bottle_from_right_6.csv, query: [0.55, 0.0]}
        - {file: ../demos/place_bottle_from_right_7.csv, query: [0.55, 0.15]}
        - {file: ../demos/place_bottle_from_right_8.csv, query: [0.66, -0.3]}
        - {file: ../demos/place_bottle_from_right_9.csv, query: [0.66, -0.15]}
        - {file: ../demos/place_bottle_from_right_10.csv, query: [0.66, 0.0]}
        - {file: ../demos/place_bottle_from_right_11.csv, query: [0.33, -0.3]}
        - {file: ../demos/place_bottle_from_right_12.csv, query: [0.33, -0.15]}
        - {file: ../demos/place_bottle_from_right_13.csv, query: [0.33, 0.0]}
        - {file: ../demos/place_bottle_from_right_14.csv, query: [0.33, 0.15]}
        - {file: ../demos/place_bottle_from_right_15.csv, query: [0.33, 0.27]}
        - {file: ../demos/place_bottle_from_right_16.csv, query: [0.42, 0.27]}
        - {file: ../demos/place_bottle_from_right_17.csv, query: [0.55, 0.27]}
        - {file: ../demos/place_bottle_from_right_18.csv, query: [0.62, 0.2]}
        - {file: ../demos/place_bottle_from_right_19.csv, query: [0.7, -0.24]}
        - {file: ../demos/place_bottle_from_right_20.csv, query: [0.7, -0.12]}
        - {file: ../demos/place_bottle_from_right_21.csv, query: [0.7, 0.0]}
        - {file: ../demos/place_bottle_from_right_22.csv, query: [0.42, -0.42]}
        - {file: ../demos/place_bottle_from_right_23.csv, query: [0.55, -0.42]}
      query: pose(?to).position
      dmp: ../dmps/place_from_right_bottle.npz
      goal:
        position: pose(?to).top
        orientation: demo
        gripper: start
      duration: 2.5
