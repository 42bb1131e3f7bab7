"""Conversions between the simulator's global frame and each team's own frame (DESIGN.md §4).

The global frame has +x towards the skyblue goal; a team's frame has +x towards the goal it
attacks, so a team defending the +x goal sees the field rotated by pi.
"""

from __future__ import annotations

import math

from spqr.field import Pose2D, normalize_angle


def to_team(pose: Pose2D, defends_positive_x: bool) -> Pose2D:
    if not defends_positive_x:
        return pose
    return Pose2D(-pose.x, -pose.y, normalize_angle(pose.theta + math.pi))


def point_to_team(x: float, y: float, defends_positive_x: bool) -> tuple[float, float]:
    return (-x, -y) if defends_positive_x else (x, y)


# The rotation by pi is its own inverse.
to_global = to_team
point_to_global = point_to_team
