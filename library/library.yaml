# yaml-language-server: $schema=../oacplan/schemas/library.schema.json
# The motion library of the tabletop tasks (Pastor et al. 2009, section III and IV-D):
# what objects are, what they can serve as, the facts the primitives talk about, the
# geometric rules that derive static facts from the scene, and the primitives.
name: tabletop
description: Grasp, place, release, pour and retreat for cups, bottles and coasters.

# What an object IS: a tree (STRIPS typing), child: parent, rooted at `object`.
types:
  location: object      # a named spot of the scene (sim/scenes/*.yaml `locations`)
  thing: object         # a physical object on the table
  graspable: thing      # the gripper can take it
  cup: graspable
  bottle: graspable
  coaster: thing        # a flat disc things are put on; not moved by these primitives
  ball: thing           # the obstacle: never grasped, avoided by the movement

# What an object can SERVE AS: roles cut across the tree (a coaster and a table spot are
# both places to stand on; a bottle is graspable and a pourer).  Each role is a static
# predicate (ROLE ?x); a parameter typed by a role gets the role's common ancestor type
# plus the pre-condition (ROLE ?x).
roles:
  support: [location, coaster]     # a place a thing can stand at
  pourer: [bottle]                 # can pour what it contains
  receptacle: [cup]                # can be poured into

predicates:
  hand_empty: {}                            # the gripper holds nothing
  holding: {obj: graspable}                 # the gripper is closed on obj
  at: {obj: thing, place: support}          # obj stands at place (held or not)
  clear: {place: support}                   # nothing stands at place
  lifted_from: {obj: graspable, place: support}   # obj is held in the air, taken from place
  held_from_above: {obj: graspable}          # obj was grasped from above (and is set down so)
  held_from_right: {obj: graspable}          # obj was grasped from the right (and is set down so)
  pouring: {obj: graspable}                 # obj is held in the pouring posture over a cup
  filled: {obj: graspable}                  # obj contains water
  reachable: {place: support}               # the arm can grasp at / place on place
  pour_reach: {from: support, to: support}  # a pourer lifted from `from` pours into `to`

# Facts the plan keeps track of and the world is not asked about (how the hand got where
# it is); after each step every other fact a primitive changes is checked in the world.
bookkeeping: [lifted_from, pouring, held_from_above, held_from_right]

# Thresholds of the rules that derive static facts from the scene (oacplan.oac.derive):
geometry:
  # m, horizontal distance from the robot's base at which the hand grasps on and sets
  # down onto the table: nearer, the arm folds into itself; farther (the Panda reaches
  # 0.855 m), the hand cannot get down to the table top
  arm_reach: [0.30, 0.75]
  pour_reach: 0.32          # m, between the centres of the places (the pouring demos' range)

primitives: primitives
