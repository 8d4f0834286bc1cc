# yaml-language-server: $schema=../oacplan/schemas/task.schema.json
# Two cups on two coasters, to be swapped.  Neither can go first onto a coaster that is
# taken, so one cup must wait on a free spot: grasp, place on a spot, release; move the
# other; bring the first (9 steps, optimal).  The plan chooses which cup waits and where.
name: swap_coasters
description: Swap the red and the blue cup between the green and the yellow coaster.
scene: ../sim/scenes/table.yaml
library: ../library
objects:
  red_cup:        {type: cup, at: green_coaster, colour: [0.85, 0.15, 0.15, 1.0]}
  blue_cup:       {type: cup, at: yellow_coaster, colour: [0.15, 0.25, 0.9, 1.0]}
  green_coaster:  {type: coaster, at: spot_a, colour: [0.15, 0.7, 0.2, 1.0]}
  yellow_coaster: {type: coaster, at: spot_d, colour: [0.9, 0.8, 0.1, 1.0]}
goal:
  - (at red_cup yellow_coaster)
  - (at blue_cup green_coaster)
  - hand_empty
