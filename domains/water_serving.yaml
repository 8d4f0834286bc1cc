# yaml-language-server: $schema=../oacplan/schemas/task.schema.json
# Pastor et al. 2009, Fig. 12: a bottle of water and three cups on the table.  Fill every
# cup and put the bottle back where it stood.  All three cups are within pour reach of
# the bottle's home, so the plan is grasp, pour three times, retreat, release (6 steps).
# The cups stand beside and beyond the bottle, not between it and the robot: the taught
# bottle grasp comes in along (1, -1, 0)/sqrt(2), and its wrist (panda_link7) would pass
# through a cup at spot_e (3.5 cm deep in the scripted teacher grasp); cup3 stands at
# spot_g instead, 0.18 m beyond home (the executed grasp keeps 69 mm FCL clearance to every cup).
name: water_serving
description: Fill three cups from a bottle and put the bottle back.
scene: ../sim/scenes/table.yaml
library: ../library
objects:
  bottle: {type: bottle, at: home, contains: water}
  cup1:   {type: cup, at: spot_a, colour: [0.85, 0.15, 0.15, 1.0]}
  cup2:   {type: cup, at: spot_f, colour: [0.15, 0.6, 0.2, 1.0]}
  cup3:   {type: cup, at: spot_g, colour: [0.9, 0.8, 0.1, 1.0]}
goal:
  - (filled cup1)
  - (filled cup2)
  - (filled cup3)
  - (at bottle home)
  - hand_empty
# One bottle for three cups: a cup is filled with 15 % of the water (6 of the bottle's 40
# particles); each pour holds the bottle tilted until 8 have left it
# (oacplan.execution.pouring), so three pours leave water for a top-up.
simulation:
  fill_share: 0.15
