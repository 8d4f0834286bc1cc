# yaml-language-server: $schema=../oacplan/schemas/task.schema.json
# Water serving when only one of three cups is within pour reach (0.32 m) of the
# bottle's home: cup2 (spot_d, 0.48 m) and cup3 (spot_c, 0.58 m) are too far.  Either the
# bottle moves to a spot in reach of all cups (spot_a) and comes back, or the far cups
# move closer; both take 12 steps, which is optimal.  The bottle's grasp and place are
# generalized over the spots it may stand at (library/primitives/grasp.yaml), its pour
# from the one taught at home (Pastor's goal and start generalization).
name: serve_far
description: Fill three cups, two of them out of pour reach of the bottle's home.
scene: ../sim/scenes/table.yaml
library: ../library
objects:
  bottle: {type: bottle, at: home, contains: water}
  cup1:   {type: cup, at: spot_f}
  cup2:   {type: cup, at: spot_d}
  cup3:   {type: cup, at: spot_c}
goal:
  - (filled cup1)
  - (filled cup2)
  - (filled cup3)
  - (at bottle home)
  - hand_empty
# As water_serving: a cup is filled with 15 % of the bottle's 40 particles.
simulation:
  fill_share: 0.15
