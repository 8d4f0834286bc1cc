# One water particle: a small, light, slippery sphere.  size: [diameter] (m).
shape: sphere
size: [0.007]
mass: 0.002
friction: 0.1
colour: [0.3, 0.6, 1.0, 1.0]
