# yaml-language-server: $schema=../oacplan/schemas/task.schema.json
# The coaster is taken: a blue cup stands on it.  The red cup can go on the coaster only
# after the blue cup has been moved to some clear spot, so the plan must order the two
# moves and choose where the blue cup goes (optimal: 6 steps).
name: clear_coaster
description: Clear the green coaster of the blue cup, then put the red cup on it.
scene: ../sim/scenes/table.yaml
library: ../library
objects:
  red_cup:       {type: cup, at: spot_e, colour: [0.85, 0.15, 0.15, 1.0]}
  blue_cup:      {type: cup, at: green_coaster, colour: [0.15, 0.25, 0.9, 1.0]}
  green_coaster: {type: coaster, at: spot_b, colour: [0.15, 0.7, 0.2, 1.0]}
  # Beside the way from the cups to the coaster, as in pick_and_place (and for the
  # same reason not on the straight line: the side-grasping arm sweeps that strip).
  blue_ball:     {type: ball, position: [0.55, 0.04], size: [0.07], mass: 0.0,
                  colour: [0.15, 0.25, 0.9, 1.0]}
goal:
  - (at red_cup green_coaster)
  - hand_empty
