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
  - (clear ?to)
  - (reachable ?to)
add:
  - (at ?obj ?to)
delete:
  - (lifted_from ?obj ?from)
  - (clear ?to)
variants:
  cup:
    parameters: {obj: cup}
    movement:
      demo: ../demos/place_cup.csv
      dmp: ../dmps/place_cup.npz
      goal:
        position: pose(?to).top
        orientation: demo
        gripper: start
      duration: 2.0
  bottle:
    parameters: {obj: bottle}
    movement:
      demo: ../demos/place_bottle.csv
      dmp: ../dmps/place_bottle.npz
      goal:
        position: pose(?to).top
        orientation: demo
        gripper: start
      duration: 2.5
