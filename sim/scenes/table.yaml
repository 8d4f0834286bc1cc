# yaml-language-server: $schema=../../oacplan/schemas/scene.schema.json
# The shared workbench: a Franka Panda mounted at the origin of the world frame, which is
# the robot base frame (x forward, y left, z up), on a table whose top surface is z = 0.
#
# `locations` is the contract between the world and the planner: each named spot is a
# place an object can stand on the table; `position` is its centre on the table surface
# (m, base frame) and `radius` how far an object's centre may be from it and still be
# "at" it.  Task files put objects at these spots (or at explicit poses), and an object
# standing within a spot's radius is `at` that spot in the initial facts.
objects: ../objects             # the object kinds (KIND.yaml), relative to this file
table:
  size: [1.2, 1.4, 0.05]        # x, y, thickness (m)
  center: [0.35, 0.0]           # x, y of the table top's centre
robot:
  base_radius: 0.12             # m: the Panda's base; nothing stands closer to its axis
locations:
  home:    {position: [0.55, -0.30, 0.0], radius: 0.04}
  spot_a:  {position: [0.50,  0.00, 0.0], radius: 0.04}
  spot_b:  {position: [0.50,  0.15, 0.0], radius: 0.04}
  # the bottle grasp at spot_a sweeps its hand (0.2 m wide) 0.11 m either side of the
  # line x + y = 0.5 behind it: spot_c keeps 0.16 m from it (0.40, 0.25 was knocked)
  spot_c:  {position: [0.45,  0.27, 0.0], radius: 0.04}
  # not further out: beyond x + y / 2 = 0.727 m the side grasp's elbow meets the table
  spot_d:  {position: [0.63,  0.17, 0.0], radius: 0.04}
  spot_e:  {position: [0.35, -0.15, 0.0], radius: 0.04}
  spot_f:  {position: [0.65, -0.05, 0.0], radius: 0.04}
  # beyond the bottle's home (0.18 m), off the wrist's way to it: water_serving's third cup
  spot_g:  {position: [0.70, -0.20, 0.0], radius: 0.04}
