# yaml-language-server: $schema=../oacplan/schemas/task.schema.json
# Pastor et al. 2009, Fig. 13, third row: an obstacle moved into the way after the
# movement started.  The red cup goes onto the green coaster; while it is carried, a
# large ball (14 cm) rolls 19 cm into the path of the carried cup.  The plan and the
# geometric check see the ball where it stood; the obstacle coupling (eq. 10) steers the
# hand and the cup around it where it is.  Without the coupling (--no-avoidance) the
# carried cup hits the ball.  Plan: grasp, place, release (3 steps).
name: moving_obstacle
description: Put the red cup on the green coaster while a ball rolls into the way.
scene: ../sim/scenes/table.yaml
library: ../library
objects:
  red_cup:       {type: cup, at: spot_e, colour: [0.85, 0.15, 0.15, 1.0]}
  green_coaster: {type: coaster, at: spot_b, colour: [0.15, 0.7, 0.2, 1.0]}
  blue_ball:     {type: ball, position: [0.64, -0.02], size: [0.14], mass: 0.0,
                  colour: [0.15, 0.25, 0.9, 1.0]}
goal:
  - (at red_cup green_coaster)
  - hand_empty
simulation:
  motions:
    # from movement onset: the grasp ends at about 3.6 s; the ball rolls while the cup
    # is lifted and carried, and stops beside the carried cup's way (0.45, 0.02)
    - {object: blue_ball, after: 3.6, move: [-0.19, 0.04], duration: 1.0}
