"""The field as localization sees it: landmarks and lines in one team's frame, as arrays.

The field model is in the global frame (+x towards the skyblue goal); a team that defends the
goal at +x plays in the frame turned by pi (DESIGN.md §4), so every landmark is mirrored.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

import numpy as np

from spqr.field import FIELD, Color, Field
from spqr.representations.percepts import PostSide


@dataclass(frozen=True)
class FieldMap:
    """Landmark positions and field lines in a team frame.

    `lines` rows are (nx, ny, c, ax, ay, bx, by): the Hesse form n.p = c (|n| = 1) and the
    segment's end points; `posts` maps (goal colour, side) to a position.
    """

    beacons: dict[str, tuple[float, float]]
    posts: dict[tuple[Color, PostSide], tuple[float, float]]
    goals: dict[Color, tuple[float, float]]
    lines: np.ndarray
    half_length: float
    half_width: float
    carpet_x: float
    carpet_y: float

    def post_candidates(self, goal: Color, side: PostSide) -> list[tuple[float, float]]:
        """Where a post percept may be: one post when its side is known, both otherwise."""
        if side is PostSide.UNKNOWN:
            return [self.posts[(goal, PostSide.LEFT)], self.posts[(goal, PostSide.RIGHT)]]
        return [self.posts[(goal, side)]]


@cache
def field_map(flipped: bool, field: Field = FIELD) -> FieldMap:
    """The map of a team that defends the goal at +x (`flipped`) or at -x."""
    s = -1.0 if flipped else 1.0
    beacons = {b.name: (s * b.x, s * b.y) for b in field.beacons}
    posts, goals = {}, {}
    for color, goal in field.goals.items():
        left, right = goal.posts
        posts[(color, PostSide.LEFT)] = (s * left[0], s * left[1])
        posts[(color, PostSide.RIGHT)] = (s * right[0], s * right[1])
        goals[color] = (s * goal.line_x, 0.0)
    rows = []
    for line in field.lines:
        g = line.segment
        ax, ay, bx, by = s * g.x1, s * g.y1, s * g.x2, s * g.y2
        length = float(np.hypot(bx - ax, by - ay))
        nx, ny = -(by - ay) / length, (bx - ax) / length
        rows.append((nx, ny, nx * ax + ny * ay, ax, ay, bx, by))
    return FieldMap(beacons, posts, goals, np.array(rows), field.half_length, field.half_width,
                    field.carpet_length / 2, field.carpet_width / 2)
