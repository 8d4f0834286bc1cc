# yaml-language-server: $schema=../../oacplan/schemas/kind.schema.json
# One water particle: a small, light sphere.  size: [diameter] (m).  friction 0.4: at 0.1
# (ice marbles) the layer on the bottle's bottom slid out as one gush as soon as the
# bottle passed level (9-20 of 40 particles per pour, whatever the hold); at 0.4 the
# water runs out as a stream a closed-loop pour can stop (6-10 per pour, measured over
# water_serving's pours at seeds 0-3).
shape: sphere
size: [0.007]
mass: 0.002
friction: 0.4
colour: [0.3, 0.6, 1.0, 1.0]
