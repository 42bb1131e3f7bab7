"""The opponent keeper as a field player believes it: where it was last seen in its penalty
area. Touching the keeper in its area for 0.5 s is a penalty,
and the spqr striker drew most of its penalties that way (issue #18 item 6: 16 of 28 in six
matches), with the keeper beside it, out of the camera's view while the head tracked the
ball. So the striker glances at the keeper while it closes in on a ball in the area, and the
rule guards keep the robot from walking towards where the keeper is believed to be.

Close beside or behind the robot a keeper is out of the camera's view even when looked
at; it is seen on the way in and believed where it was seen: in two probes (development
seed 13) the striker, dithering at a ball stuck on the goal line by the keeper's post,
stepped back into a keeper that had stood still since it was last seen 4-8 s before.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from spqr.field import FIELD, ROBOT, Pose2D
from spqr.representations.game import TeamColor
from spqr.representations.modeling import BallModel
from spqr.representations.motion import MotionRequest
from spqr.representations.percepts import SeenRobot
from spqr.skills.head import look_at

ZONE_MARGIN = 250.0    # mm around the opponent's penalty area where an opponent is its keeper
MEMORY = 10.0          # s a sighting counts (then the keeper may be anywhere)
FRESH = 0.8            # s: an older sighting is refreshed by a glance
GLANCE_TIME, GLANCE_PERIOD = 0.3, 1.0   # s: the look at the keeper, and how often
GLANCE_RANGE = (350.0, 1600.0)  # mm from the ball: nearer, the eyes stay on the kick
GOAL = (FIELD.half_length, 0.0)  # the opponent goal centre (team frame)
GUARD_RADIUS = 400.0   # mm from its goal centre, on the line to the ball: where a keeper stands
ON_BALL = ROBOT.body_width / 2 + FIELD.ball_radius  # mm: a robot's centre is never nearer the ball


def in_keeper_zone(x: float, y: float, margin: float = ZONE_MARGIN) -> bool:
    """Inside the opponent's penalty area, or within `margin` of it (team frame)."""
    return (x > FIELD.half_length - FIELD.penalty_area_depth - margin
            and abs(y) < FIELD.penalty_area_width / 2 + margin)


@dataclass(slots=True)
class KeeperWatch:
    """The newest sighting of an opponent in the keeper zone (team frame, mm, s)."""

    x: float = 0.0
    y: float = 0.0
    seen: float = -1e9

    def see(self, robots: list[SeenRobot], pose: Pose2D, team: TeamColor | None,
            time: float, ball: BallModel) -> None:
        """Note the opponent seen in the keeper zone nearest the goal (the keeper, likely),
        and forget it when the ball is seen where it is believed: no robot stands on the
        ball, so that sighting was off (on camera percepts sightings are 150-480 mm off, and
        one on the ball held the striker off it for 8 s, development seed 1801)."""
        sightings = [pose.to_global(r.x, r.y) for r in robots if r.team is not team]
        sightings = [(x, y) for x, y in sightings if in_keeper_zone(x, y)]
        if sightings:
            self.x, self.y = min(sightings, key=lambda p: math.hypot(p[0] - GOAL[0], p[1]))
            self.seen = time
        if ball.age == 0.0 and math.hypot(ball.x - self.x, ball.y - self.y) < ON_BALL:
            self.seen = -1e9

    def believed(self, time: float) -> tuple[float, float] | None:
        """Where the keeper is believed now (team frame): where it was last seen, None when
        that is more than `MEMORY` s ago."""
        return (self.x, self.y) if time - self.seen <= MEMORY else None

    def glance(self, request: MotionRequest, pose: Pose2D, ball: BallModel, time: float
               ) -> MotionRequest:
        """The head turned to the keeper for `GLANCE_TIME` s of every `GLANCE_PERIOD` while
        the robot closes in on a ball in the keeper zone and its sighting is not fresh: to
        where it is believed, else to where a keeper guards against this ball."""
        if not ball.known or not in_keeper_zone(ball.x, ball.y) or time - self.seen < FRESH:
            return request
        near, far = GLANCE_RANGE
        if not near < math.hypot(ball.x - pose.x, ball.y - pose.y) < far:
            return request
        if time % GLANCE_PERIOD >= GLANCE_TIME:
            return request
        target = self.believed(time) or _guard_spot(ball)
        request.head_tilt, request.head_pan, request.head_nod = look_at(*pose.to_local(*target))
        return request


def _guard_spot(ball: BallModel) -> tuple[float, float]:
    """Where a keeper stands against this ball: on the line from its goal centre to it."""
    dx, dy = ball.x - GOAL[0], ball.y - GOAL[1]
    d = max(math.hypot(dx, dy), 1.0)
    r = min(GUARD_RADIUS, d)
    return GOAL[0] + r * dx / d, GOAL[1] + r * dy / d
