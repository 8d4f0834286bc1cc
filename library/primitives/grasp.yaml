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
variants:
  cup:
    parameters: {obj: cup}
    movement:
      demo: ../demos/grasp_cup.csv
      goal:
        position: pose(?obj).grasp_point
        orientation: approach
        gripper: width(?obj)
      duration: 2.0
  bottle:
    parameters: {obj: bottle}
    movement:
      demo: ../demos/grasp_bottle.csv
      goal:
        position: pose(?obj).grasp_point
        orientation: approach
        gripper: width(?obj)
      duration: 2.5
