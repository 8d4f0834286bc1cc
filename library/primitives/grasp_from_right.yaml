# yaml-language-server: $schema=../../oacplan/schemas/primitive.schema.json
# Grasp from the right: the bottle's side grasp taught coming in from the right, the
# mirror image of grasp.yaml's diagonal (oacplan.world.teacher.BOTTLE_FROM_RIGHT).  A
# cup standing to the bottle's near left is in the diagonal's way (the hand 0.2 m wide,
# link 7 behind it) and behind this one.  It costs more than the taught
# grasp, so the planner takes it where that one is ruled out (a predicted contact
# excludes a grounded action).  How the bottle is held decides what sets it down:
# held_from_right admits only place_from_right (the diagonal's place would turn the
# wrist a quarter turn on the way); the pour ends in its taught posture, whichever side
# the bottle was taken from, and the retreat sets it down from there.
name: grasp_from_right
description: Take a bottle from where it stands, from the right; it ends held in the air.
parameters: {obj: graspable, from: support}
pre:
  - hand_empty
  - (at ?obj ?from)
  - (reachable ?from)
add:
  - (holding ?obj)
  - (lifted_from ?obj ?from)
  - (held_from_right ?obj)
  - (clear ?from)
delete:
  - hand_empty
  - (at ?obj ?from)
cost: 2
behaviour: grasp   # the fingers close on ?obj (execution.behaviours.Grasp)
variants:
  # Generalized like the diagonal: LWR over 24 demonstrations at the points of
  # oacplan.world.teacher.BOTTLE_GRID and BOTTLE_OUTER.
  bottle:
    parameters: {obj: bottle}
    movement:
      demos:
        - {file: ../demos/grasp_bottle_from_right_0.csv, query: [0.42, -0.3]}
        - {file: ../demos/grasp_bottle_from_right_1.csv, query: [0.42, -0.15]}
        - {file: ../demos/grasp_bottle_from_right_2.csv, query: [0.42, 0.0]}
        - {file: ../demos/grasp_bottle_from_right_3.csv, query: [0.42, 0.15]}
        - {file: ../demos/grasp_bottle_from_right_4.csv, query: [0.55, -0.3]}
        - {file: ../demos/grasp_bottle_from_right_5.csv, query: [0.55, -0.15]}
        - {file: ../demos/grasp_bottle_from_right_6.csv, query: [0.55, 0.0]}
        - {file: ../demos/grasp_bottle_from_right_7.csv, query: [0.55, 0.15]}
        - {file: ../demos/grasp_bottle_from_right_8.csv, query: [0.66, -0.3]}
        - {file: ../demos/grasp_bottle_from_right_9.csv, query: [0.66, -0.15]}
        - {file: ../demos/grasp_bottle_from_right_10.csv, query: [0.66, 0.0]}
        - {file: ../demos/grasp_bottle_from_right_11.csv, query: [0.33, -0.3]}
        - {file: ../demos/grasp_bottle_from_right_12.csv, query: [0.33, -0.15]}
        - {file: ../demos/grasp_bottle_from_right_13.csv, query: [0.33, 0.0]}
        - {file: ../demos/grasp_bottle_from_right_14.csv, query: [0.33, 0.15]}
        - {file: ../demos/grasp_bottle_from_right_15.csv, query: [0.33, 0.27]}
        - {file: ../demos/grasp_bottle_from_right_16.csv, query: [0.42, 0.27]}
        - {file: ../demos/grasp_bottle_from_right_17.csv, query: [0.55, 0.27]}
        - {file: ../demos/grasp_bottle_from_right_18.csv, query: [0.62, 0.2]}
        - {file: ../demos/grasp_bottle_from_right_19.csv, query: [0.7, -0.24]}
        - {file: ../demos/grasp_bottle_from_right_20.csv, query: [0.7, -0.12]}
        - {file: ../demos/grasp_bottle_from_right_21.csv, query: [0.7, 0.0]}
        - {file: ../demos/grasp_bottle_from_right_22.csv, query: [0.42, -0.42]}
        - {file: ../demos/grasp_bottle_from_right_23.csv, query: [0.55, -0.42]}
      query: pose(?obj).position
      dmp: ../dmps/grasp_from_right_bottle.npz
      goal:
        position: pose(?obj).grasp_point
        orientation: approach
        gripper: width(?obj)
      duration: 2.5
