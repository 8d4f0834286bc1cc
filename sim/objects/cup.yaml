# yaml-language-server: $schema=../../oacplan/schemas/kind.schema.json
# A cup: an open cylinder built from flat wall segments and a bottom (PyBullet collides a
# moving concave mesh as its convex hull, so a container must be a compound of convex
# pieces).  size: [outer diameter, height] (m).
shape: container
size: [0.055, 0.09]
wall: 0.004          # wall thickness (m)
# Bottom thickness (m): more than a falling particle travels in a physics step, less its
# radius, twice (poured from 0.2 m: 2 m/s / 240 Hz = 8 mm; 3.4 mm radius).  Thinner, it
# is tunnelled: 40 particles dropped into the cup from 0.2 m, 26 stay in it with a 4 mm
# bottom (7 under it, the cup lifted on them), 39 with this one.
bottom: 0.012
segments: 12         # wall segments round the circumference (<= 15: PyBullet's visual-array limit)
graspable: true      # the gripper must be able to take it
mass: 0.15           # kg
friction: 1.0
colour: [0.85, 0.15, 0.15, 1.0]
