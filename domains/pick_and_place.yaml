# yaml-language-server: $schema=../oacplan/schemas/task.schema.json
# Pastor et al. 2009, Fig. 13: grasp a red cup and place it on a green coaster while a
# blue ball-like obstacle stands between them (avoided by the movement, not the plan).
# Plan: grasp, place, release (3 steps).
name: pick_and_place
description: Put the red cup on the green coaster, past the blue ball.
scene: ../sim/scenes/table.yaml
library: ../library
objects:
  red_cup:       {type: cup, at: spot_e, colour: [0.85, 0.15, 0.15, 1.0]}
  green_coaster: {type: coaster, at: spot_b, colour: [0.15, 0.7, 0.2, 1.0]}
  # Beside the way from the cup to the coaster, at no named spot.  Not on the straight
  # line between them: the side-grasping arm sweeps all of that strip (PyBullet closest
  # points over the grasp, place and release of randomized runs: 0 mm or less from
  # x = 0.40 to 0.48), and a ball there holds the forearm while the hand reaches for the
  # cup at spot_e -- the arm sticks, then snaps free and knocks the cup over.  Here it
  # is 4-6 cm from the arm's sweep, inside the avoidance's reach (10 cm).
  blue_ball:     {type: ball, position: [0.55, 0.04], size: [0.07], mass: 0.0,
                  colour: [0.15, 0.25, 0.9, 1.0]}
goal:
  - (at red_cup green_coaster)
  - hand_empty
# Pastor Fig. 13: the goal moves after the movement started -- the coaster slides 3 cm
# while the cup is carried (oacplan.execution.simulation); perception follows it.
simulation:
  motions:
    - {object: green_coaster, after: 2.5, move: [0.0, 0.03], duration: 1.5}
