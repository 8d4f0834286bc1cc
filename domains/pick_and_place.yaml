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
  # On the way from the cup to the coaster, under the carried cup's path; at no named
  # spot (spot_a is 7.6 cm away).  Not nearer the cup: the hand's taught side grasp of a
  # cup at spot_e comes within 0.1 mm of (0.425, 0.0) (FCL, scripted teacher grasp).
  blue_ball:     {type: ball, position: [0.47, 0.07], size: [0.07], mass: 0.0,
                  colour: [0.15, 0.25, 0.9, 1.0]}
goal:
  - (at red_cup green_coaster)
  - hand_empty
# Pastor Fig. 13: the goal moves after the movement started -- the coaster slides 3 cm
# while the cup is carried (oacplan.execution.simulation); perception follows it.
simulation:
  motions:
    - {object: green_coaster, after: 2.5, move: [0.0, 0.03], duration: 1.5}
