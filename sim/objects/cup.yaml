# A cup: an open cylinder built from flat wall segments and a bottom (PyBullet collides a
# moving concave mesh as its convex hull, so a container must be a compound of convex
# pieces).  size: [outer diameter, height] (m).
shape: container
size: [0.055, 0.09]
wall: 0.004          # wall and bottom thickness (m)
segments: 12         # wall segments round the circumference (<= 15: PyBullet's visual-array limit)
graspable: true      # the gripper must be able to take it
mass: 0.15           # kg
friction: 1.0
colour: [0.85, 0.15, 0.15, 1.0]
