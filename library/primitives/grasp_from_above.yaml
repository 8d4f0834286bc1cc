# yaml-language-server: $schema=../../oacplan/schemas/primitive.schema.json
# Grasp from above: the hand comes straight down onto a cup and closes on its upper wall
# (oacplan.world.grasp.FROM_ABOVE_DEPTH), then lifts it.  The side grasp (grasp.yaml)
# brings the wrist in at the cup's height, behind the hand: a ball, box or cup standing
# 10-15 cm beside it is in the way of links 6 and 7 from every side the arm reaches.
# From above, hand and wrist stay over what stands beside (cups, balls and boxes are
# lower than the palm).  It costs more than the side grasp, so the planner takes it
# where the side grasp is ruled out (a predicted contact excludes a grounded action).
# How the cup is held decides what sets it down afterwards: held_from_above.
name: grasp_from_above
description: Take a cup from where it stands, from above; it ends held in the air.
parameters: {obj: graspable, from: support}
pre:
  - hand_empty
  - (at ?obj ?from)
  - (reachable ?from)
add:
  - (holding ?obj)
  - (lifted_from ?obj ?from)
  - (held_from_above ?obj)
  - (clear ?from)
delete:
  - hand_empty
  - (at ?obj ?from)
cost: 2
behaviour: grasp   # the fingers close on ?obj (execution.behaviours.Grasp)
variants:
  # Generalized like the side grasp: LWR over 23 demonstrations at the points of
  # oacplan.world.teacher.GRID and CUP_OUTER, the hand pointing down, the fingers
  # closing along world y (turned about the vertical as any grasp's approach).
  cup:
    parameters: {obj: cup}
    movement:
      demos:
        - {file: ../demos/grasp_cup_from_above_0.csv, query: [0.33, -0.31]}
        - {file: ../demos/grasp_cup_from_above_1.csv, query: [0.33, -0.155]}
        - {file: ../demos/grasp_cup_from_above_2.csv, query: [0.33, 0.0]}
        - {file: ../demos/grasp_cup_from_above_3.csv, query: [0.33, 0.14]}
        - {file: ../demos/grasp_cup_from_above_4.csv, query: [0.33, 0.27]}
        - {file: ../demos/grasp_cup_from_above_5.csv, query: [0.45, -0.31]}
        - {file: ../demos/grasp_cup_from_above_6.csv, query: [0.45, -0.155]}
        - {file: ../demos/grasp_cup_from_above_7.csv, query: [0.45, 0.0]}
        - {file: ../demos/grasp_cup_from_above_8.csv, query: [0.45, 0.14]}
        - {file: ../demos/grasp_cup_from_above_9.csv, query: [0.45, 0.27]}
        - {file: ../demos/grasp_cup_from_above_10.csv, query: [0.57, -0.31]}
        - {file: ../demos/grasp_cup_from_above_11.csv, query: [0.57, -0.155]}
        - {file: ../demos/grasp_cup_from_above_12.csv, query: [0.57, 0.0]}
        - {file: ../demos/grasp_cup_from_above_13.csv, query: [0.57, 0.14]}
        - {file: ../demos/grasp_cup_from_above_14.csv, query: [0.57, 0.27]}
        - {file: ../demos/grasp_cup_from_above_15.csv, query: [0.67, -0.24]}
        - {file: ../demos/grasp_cup_from_above_16.csv, query: [0.67, -0.12]}
        - {file: ../demos/grasp_cup_from_above_17.csv, query: [0.67, 0.0]}
        - {file: ../demos/grasp_cup_from_above_18.csv, query: [0.65, 0.15]}
        - {file: ../demos/grasp_cup_from_above_19.csv, query: [0.33, 0.4]}
        - {file: ../demos/grasp_cup_from_above_20.csv, query: [0.33, -0.42]}
        - {file: ../demos/grasp_cup_from_above_21.csv, query: [0.45, -0.42]}
        - {file: ../demos/grasp_cup_from_above_22.csv, query: [0.57, -0.42]}
      query: pose(?obj).position
      dmp: ../dmps/grasp_from_above_cup.npz
      goal:
        position: pose(?obj).grasp_point_from_above
        orientation: demo
        gripper: width(?obj)
      duration: 2.0
