# yaml-language-server: $schema=../../oacplan/schemas/primitive.schema.json
# Grasp: reach for an object standing at a place, close the gripper on it and lift it
# clear (Pastor IV-D).  Grasp and lift are one primitive, as in Pastor's library
# (grasping, placing, releasing, pouring, retreating): a lift always follows a grasp, so
# as a primitive of its own it would only lengthen every plan by a step with no choice.
name: grasp
description: Take an object from where it stands; it ends held in the air.
parameters: {obj: graspable, from: support}
pre:
  - hand_empty
  - (at ?obj ?from)
  - (reachable ?from)
add:
  - (holding ?obj)
  - (lifted_from ?obj ?from)
  - (clear ?from)
delete:
  - hand_empty
  - (at ?obj ?from)
# A can is grasped differently from a pen (Pastor Fig. 4): one movement per object type.
behaviour: grasp   # the fingers close on ?obj (execution.behaviours.Grasp)
variants:
  # The cup grasp is generalized from 23 demonstrations over the arm's workspace by
  # locally weighted regression at the perceived cup position (Ude section 3); the query
  # points are the cups' (x, y) on the table (oacplan.world.teacher.GRID, CUP_OUTER).
  cup:
    parameters: {obj: cup}
    movement:
      demos:
        - {file: ../demos/grasp_cup_0.csv, query: [0.33, -0.31]}
        - {file: ../demos/grasp_cup_1.csv, query: [0.33, -0.155]}
        - {file: ../demos/grasp_cup_2.csv, query: [0.33, 0.0]}
        - {file: ../demos/grasp_cup_3.csv, query: [0.33, 0.14]}
        - {file: ../demos/grasp_cup_4.csv, query: [0.33, 0.27]}
        - {file: ../demos/grasp_cup_5.csv, query: [0.45, -0.31]}
        - {file: ../demos/grasp_cup_6.csv, query: [0.45, -0.155]}
        - {file: ../demos/grasp_cup_7.csv, query: [0.45, 0.0]}
        - {file: ../demos/grasp_cup_8.csv, query: [0.45, 0.14]}
        - {file: ../demos/grasp_cup_9.csv, query: [0.45, 0.27]}
        - {file: ../demos/grasp_cup_10.csv, query: [0.57, -0.31]}
        - {file: ../demos/grasp_cup_11.csv, query: [0.57, -0.155]}
        - {file: ../demos/grasp_cup_12.csv, query: [0.57, 0.0]}
        - {file: ../demos/grasp_cup_13.csv, query: [0.57, 0.14]}
        - {file: ../demos/grasp_cup_14.csv, query: [0.57, 0.27]}
        - {file: ../demos/grasp_cup_15.csv, query: [0.67, -0.24]}
        - {file: ../demos/grasp_cup_16.csv, query: [0.67, -0.12]}
        - {file: ../demos/grasp_cup_17.csv, query: [0.67, 0.0]}
        - {file: ../demos/grasp_cup_18.csv, query: [0.65, 0.15]}
        - {file: ../demos/grasp_cup_19.csv, query: [0.33, 0.4]}
        - {file: ../demos/grasp_cup_20.csv, query: [0.33, -0.42]}
        - {file: ../demos/grasp_cup_21.csv, query: [0.45, -0.42]}
        - {file: ../demos/grasp_cup_22.csv, query: [0.57, -0.42]}
      query: pose(?obj).position
      dmp: ../dmps/grasp_cup.npz
      goal:
        position: pose(?obj).grasp_point
        orientation: approach
        gripper: width(?obj)
      duration: 2.0
  # The bottle's grasp likewise, over 24 demonstrations wherever a cup may stand too
  # (oacplan.world.teacher.BOTTLE_GRID, BOTTLE_OUTER), all with its diagonal approach.
  bottle:
    parameters: {obj: bottle}
    movement:
      demos:
        - {file: ../demos/grasp_bottle_0.csv, query: [0.42, -0.3]}
        - {file: ../demos/grasp_bottle_1.csv, query: [0.42, -0.15]}
        - {file: ../demos/grasp_bottle_2.csv, query: [0.42, 0.0]}
        - {file: ../demos/grasp_bottle_3.csv, query: [0.42, 0.15]}
        - {file: ../demos/grasp_bottle_4.csv, query: [0.55, -0.3]}
        - {file: ../demos/grasp_bottle_5.csv, query: [0.55, -0.15]}
        - {file: ../demos/grasp_bottle_6.csv, query: [0.55, 0.0]}
        - {file: ../demos/grasp_bottle_7.csv, query: [0.55, 0.15]}
        - {file: ../demos/grasp_bottle_8.csv, query: [0.66, -0.3]}
        - {file: ../demos/grasp_bottle_9.csv, query: [0.66, -0.15]}
        - {file: ../demos/grasp_bottle_10.csv, query: [0.66, 0.0]}
        - {file: ../demos/grasp_bottle_11.csv, query: [0.33, -0.3]}
        - {file: ../demos/grasp_bottle_12.csv, query: [0.33, -0.15]}
        - {file: ../demos/grasp_bottle_13.csv, query: [0.33, 0.0]}
        - {file: ../demos/grasp_bottle_14.csv, query: [0.33, 0.15]}
        - {file: ../demos/grasp_bottle_15.csv, query: [0.33, 0.27]}
        - {file: ../demos/grasp_bottle_16.csv, query: [0.42, 0.27]}
        - {file: ../demos/grasp_bottle_17.csv, query: [0.55, 0.27]}
        - {file: ../demos/grasp_bottle_18.csv, query: [0.62, 0.2]}
        - {file: ../demos/grasp_bottle_19.csv, query: [0.7, -0.24]}
        - {file: ../demos/grasp_bottle_20.csv, query: [0.7, -0.12]}
        - {file: ../demos/grasp_bottle_21.csv, query: [0.7, 0.0]}
        - {file: ../demos/grasp_bottle_22.csv, query: [0.42, -0.42]}
        - {file: ../demos/grasp_bottle_23.csv, query: [0.55, -0.42]}
      query: pose(?obj).position
      dmp: ../dmps/grasp_bottle.npz
      goal:
        position: pose(?obj).grasp_point
        orientation: approach
        gripper: width(?obj)
      duration: 2.5
