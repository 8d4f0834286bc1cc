"""Where the hand holds an object to act on it, as the teacher taught (shared by the
demonstrations' recorder and the binding of every run): how high above a surface a
carried object is set down, and where a pourer is held over a cup.
"""

from __future__ import annotations

PLACE_GAP = 0.003       # m above the surface a carried object is set down
# The pour pose: the hand holds the pourer POUR_SHORT before the cup's axis along the
# pouring direction, POUR_HEIGHT above the table, where the stream from the taught tilt
# lands in a cup of the shipped kinds.
POUR_SHORT = 0.135      # m
POUR_HEIGHT = 0.20      # m
