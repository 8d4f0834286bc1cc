# yaml-language-server: $schema=../../oacplan/schemas/primitive.schema.json
# Place: carry a held object (upright, as lifted by grasp) to a clear place and set it
# down there; the gripper stays closed.  Releasing is a primitive of its own, as in
# Pastor's pick-and-place (grasping, placing, releasing): it also ends the water serving
# after `retreat`, so one release serves both.
name: place
description: Set a held object down at a clear place, still holding it.
parameters: {obj: graspable, from: support, to: support}
pre:
  - (holding ?obj)
  - (lifted_from ?obj ?from)
  - (not (pouring ?obj))      # from the pouring posture only `retreat` comes back
  - (not (held_from_above ?obj))   # held from above, `place_from_above` sets it down
  - (not (held_from_right ?obj))   # held from the right, `place_from_right` sets it down
  - (clear ?to)
  - (reachable ?to)
add:
  - (at ?obj ?to)
delete:
  - (lifted_from ?obj ?from)
  - (clear ?to)
behaviour: place   # sets the held object down (execution.behaviours.Place)
variants:
  # The cup place is generalized like the cup grasp: LWR over 23 demonstrations, each
  # setting the cup down at one point of oacplan.world.teacher.GRID (the query: the
  # target's (x, y)).  One demonstration moved to a far goal (Pastor section II) sets
  # the cup down still sliding sideways: it tipped at `home` (swap_coasters).
  cup:
    parameters: {obj: cup}
    movement:
      demos:
        - {file: ../demos/place_cup_0.csv, query: [0.33, -0.31]}
        - {file: ../demos/place_cup_1.csv, query: [0.33, -0.155]}
        - {file: ../demos/place_cup_2.csv, query: [0.33, 0.0]}
        - {file: ../demos/place_cup_3.csv, query: [0.33, 0.14]}
        - {file: ../demos/place_cup_4.csv, query: [0.33, 0.27]}
        - {file: ../demos/place_cup_5.csv, query: [0.45, -0.31]}
        - {file: ../demos/place_cup_6.csv, query: [0.45, -0.155]}
        - {file: ../demos/place_cup_7.csv, query: [0.45, 0.0]}
        - {file: ../demos/place_cup_8.csv, query: [0.45, 0.14]}
        - {file: ../demos/place_cup_9.csv, query: [0.45, 0.27]}
        - {file: ../demos/place_cup_10.csv, query: [0.57, -0.31]}
        - {file: ../demos/place_cup_11.csv, query: [0.57, -0.155]}
        - {file: ../demos/place_cup_12.csv, query: [0.57, 0.0]}
        - {file: ../demos/place_cup_13.csv, query: [0.57, 0.14]}
        - {file: ../demos/place_cup_14.csv, query: [0.57, 0.27]}
        - {file: ../demos/place_cup_15.csv, query: [0.67, -0.24]}
        - {file: ../demos/place_cup_16.csv, query: [0.67, -0.12]}
        - {file: ../demos/place_cup_17.csv, query: [0.67, 0.0]}
        - {file: ../demos/place_cup_18.csv, query: [0.65, 0.15]}
        - {file: ../demos/place_cup_19.csv, query: [0.33, 0.4]}
        - {file: ../demos/place_cup_20.csv, query: [0.33, -0.42]}
        - {file: ../demos/place_cup_21.csv, query: [0.45, -0.42]}
        - {file: ../demos/place_cup_22.csv, query: [0.57, -0.42]}
      query: pose(?to).position
      dmp: ../dmps/place_cup.npz
      goal:
        position: pose(?to).top
        orientation: demo
        gripper: start
      duration: 2.0
  # The bottle's place likewise, over 24 demonstrations wherever a cup may stand too
  # (oacplan.world.teacher.BOTTLE_GRID, BOTTLE_OUTER), all with its diagonal approach.
  bottle:
    parameters: {obj: bottle}
    movement:
      demos:
        - {file: ../demos/place_bottle_0.csv, query: [0.42, -0.3]}
        - {file: ../demos/place_bottle_1.csv, query: [0.42, -0.15]}
        - {file: ../demos/place_bottle_2.csv, query: [0.42, 0.0]}
        - {file: ../demos/place_bottle_3.csv, query: [0.42, 0.15]}
        - {file: ../demos/place_bottle_4.csv, query: [0.55, -0.3]}
        - {file: ../demos/place_bottle_5.csv, query: [0.55, -0.15]}
        - {file: ../demos/place_bottle_6.csv, query: [0.55, 0.0]}
        - {file: ../demos/place_bottle_7.csv, query: [0.55, 0.15]}
        - {file: ../demos/place_bottle_8.csv, query: [0.66, -0.3]}
        - {file: ../demos/place_bottle_9.csv, query: [0.66, -0.15]}
        - {file: ../demos/place_bottle_10.csv, query: [0.66, 0.0]}
        - {file: ../demos/place_bottle_11.csv, query: [0.33, -0.3]}
        - {file: ../demos/place_bottle_12.csv, query: [0.33, -0.15]}
        - {file: ../demos/place_bottle_13.csv, query: [0.33, 0.0]}
        - {file: ../demos/place_bottle_14.csv, query: [0.33, 0.15]}
        - {file: ../demos/place_bottle_15.csv, query: [0.33, 0.27]}
        - {file: ../demos/place_bottle_16.csv, query: [0.42, 0.27]}
        - {file: ../demos/place_bottle_17.csv, query: [0.55, 0.27]}
        - {file: ../demos/place_bottle_18.csv, query: [0.62, 0.2]}
        - {file: ../demos/place_bottle_19.csv, query: [0.7, -0.24]}
        - {file: ../demos/place_bottle_20.csv, query: [0.7, -0.12]}
        - {file: ../demos/place_bottle_21.csv, query: [0.7, 0.0]}
        - {file: ../demos/place_bottle_22.csv, query: [0.42, -0.42]}
        - {file: ../demos/place_bottle_23.csv, query: [0.55, -0.42]}
      query: pose(?to).position
      dmp: ../dmps/place_bottle.npz
      goal:
        position: pose(?to).top
        orientation: demo
        gripper: start
      duration: 2.5
