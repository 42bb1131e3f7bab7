"""Other robots: their red or blue team markings, placed roughly on the field.

Each marking blob is a robot's jersey, on its body between `mark_bottom` and `mark_top`
above the carpet (`spqr.sim.render_scene`: the body block, 95 to 165 mm). Seen from the
side the jersey is a band of known height; seen from behind or ahead only its top shows, a
thin strip whose height says nothing. So the robot is placed by its feet: below the jersey,
down the columns it spans, the body and legs end where the carpet begins, and that row meets
the ground at the nearest foot, about `foot_offset` short of the body centre. When the feet
are below the image, the ray through the jersey's centre meets the plane at its middle
height instead. Rough either way: good to a tenth of the distance.
"""

from __future__ import annotations

from dataclasses import dataclass

import numba
import numpy as np

from spqr.field import ROBOT
from spqr.field.model import Color
from spqr.perception.projection import Projection, polar
from spqr.perception.ranging import by_ground
from spqr.representations.camera import COLOR_CODE
from spqr.representations.game import TeamColor
from spqr.representations.perception import Blobs
from spqr.representations.percepts import SeenRobot

GREEN = COLOR_CODE[Color.GREEN]
TEAM_OF = {Color.RED: TeamColor.RED, Color.BLUE: TeamColor.BLUE}


@dataclass(frozen=True, slots=True)
class RobotParams:
    min_area: int = 12  # px
    mark_bottom: float = 95.0  # mm above the carpet
    mark_top: float = 165.0
    half_body: float = ROBOT.body_width / 2  # mm from the jersey to the body's axis
    foot_offset: float = 90.0  # mm from the nearest foot to the body centre (legs at +-65, +-50)
    angle_sigma: float = 0.03


@dataclass(slots=True)
class RobotSighting:
    robot: SeenRobot
    region: int


def foot_row(classes: np.ndarray, u0: int, u1: int, v0: int) -> int | None:
    """The lowest row (pixel edge) where the robot (anything but carpet: its body is white)
    going down from row v0 ends in columns u0..u1-1, or None at the bottom of the image."""
    h = classes.shape[0]
    if v0 >= h:
        return None
    lowest = _carpet_start(classes, u0, min(u1, classes.shape[1]), v0)
    return None if lowest >= h - v0 else v0 + lowest


@numba.njit(cache=True, nogil=True)
def _carpet_start(classes, u0, u1, v0):
    """The most rows below v0 that any column u0..u1-1 goes before its first carpet pixel
    (the rows to the image's bottom for a column without one)."""
    h = classes.shape[0]
    lowest = 0
    for u in range(u0, u1):
        first = h - v0
        for v in range(v0, h):
            if classes[v, u] == GREEN:
                first = v - v0
                break
        lowest = max(lowest, first)
    return lowest


def detect_robots(classes: np.ndarray, blobs: Blobs, projection: Projection,
                  params: RobotParams = RobotParams()) -> list[RobotSighting]:
    """Every team marking big enough, as a robot in the robot frame."""
    regions = blobs.regions
    out = []
    for color, team in TEAM_OF.items():
        for k in blobs.of_color(color):
            r = regions[k]
            if r["area"] < params.min_area:
                continue
            u = float(r["cu"])
            foot = foot_row(classes, int(r["u_min"]), int(r["u_max"]) + 1, int(r["v_max"]) + 1)
            if foot is not None:
                reach, offset = by_ground(projection, u, foot, 0.0, params.angle_sigma), params.foot_offset
            else:
                reach, offset = by_ground(projection, u, float(r["cv"]), 0.5 * (
                    params.mark_top + params.mark_bottom), params.angle_sigma), params.half_body
            if reach is None:
                continue
            x, y = (float(c) for c in projection.along_ray(u, float(r["cv"]),
                                                           reach.distance + offset))
            distance, bearing = polar(x, y)
            confidence = min(1.0, float(r["area"]) / 100.0) / (1.0 + reach.sigma / reach.distance)
            out.append(RobotSighting(SeenRobot(team, distance, bearing, x, y, confidence), int(k)))
    return out
