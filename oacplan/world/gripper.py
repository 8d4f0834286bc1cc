"""The Panda's gripper as the rest of oacplan sees it: how far its fingers open."""

MAX_OPENING = 0.08           # m, both fingers fully open (Franka Hand: 80 mm stroke)
