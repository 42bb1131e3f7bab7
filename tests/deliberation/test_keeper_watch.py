"""The opponent keeper as a field player believes it (issue #18 item 6: the striker pushed
the keeper beside or behind it, out of view): seen on the way in, then believed where it
was seen; the rule guards keep the robot from walking into it, and the striker glances at
it."""

import math

from spqr.deliberation.soccer.guards import CLEARANCE, guard
from spqr.deliberation.soccer.keeper_watch import GLANCE_PERIOD, GLANCE_TIME, MEMORY, KeeperWatch
from spqr.deliberation.soccer.world import SoccerWorld
from spqr.field import Pose2D
from spqr.representations.coordination import Role
from spqr.representations.game import TeamColor
from spqr.representations.modeling import BallModel
from spqr.representations.motion import MotionInfo, MotionRequest, MotionType
from spqr.representations.percepts import SeenRobot
from spqr.skills.head import look_at

DT = 1 / 30
BALL = BallModel(2350.0, 0.0, 0.0, 0.0, 0.0)  # in the opponent's penalty area (team frame)


def keeper_at(pose: Pose2D, x: float, y: float) -> SeenRobot:
    """The blue keeper at (x, y) (team frame) as the robot at `pose` sees it."""
    lx, ly = pose.to_local(x, y)
    return SeenRobot(TeamColor.BLUE, math.hypot(lx, ly), math.atan2(ly, lx), lx, ly)


KEEPER = (2300.0, 150.0)  # beside the way to the ball


def walk_to_ball(seen_keeper: bool, seconds: float = 6.0) -> list[Pose2D]:
    """A striker walking straight at the ball at 250 mm/s; the keeper, standing beside its
    way, is in view only in the first frame (or never). The poses of every frame."""
    w = SoccerWorld()
    w.team, w.number = TeamColor.RED, 2
    pose, out = Pose2D(1500.0, 0.0, 0.0), []
    for k in range(round(seconds / DT)):
        w.new_frame(pose, BALL, MotionInfo(), k * DT, Role.STRIKER)
        w.see_robots([keeper_at(pose, *KEEPER)] if seen_keeper and k == 0 else [])
        lx, ly = pose.to_local(BALL.x, BALL.y)
        ask = MotionRequest(MotionType.WALK, 250.0 * lx / math.hypot(lx, ly),
                            250.0 * ly / math.hypot(lx, ly), 0.0)
        request = guard(ask, w, [])
        pose = Pose2D(pose.x + DT * request.vx, pose.y + DT * request.vy, 0.0)
        out.append(pose)
    return out


def test_a_keeper_seen_on_the_way_in_is_not_walked_into_once_out_of_view():
    """Believed where it was seen, the keeper stays beyond the clearance while the robot
    slides past it to the ball; the same walk without the sighting runs into it."""
    watched, blind = walk_to_ball(True), walk_to_ball(False)
    kx, ky = KEEPER
    assert CLEARANCE - 30.0 < min(math.hypot(p.x - kx, p.y - ky) for p in watched)
    assert math.hypot(watched[-1].x - BALL.x, watched[-1].y - BALL.y) < 200.0
    assert min(math.hypot(p.x - kx, p.y - ky) for p in blind) < 200.0


def test_a_sighting_older_than_the_memory_is_forgotten():
    w = KeeperWatch(2400.0, 250.0, 0.0)
    assert w.believed(MEMORY - 0.1) == (2400.0, 250.0) and w.believed(MEMORY + 0.1) is None


def test_an_opponent_outside_the_keeper_zone_is_not_the_keeper():
    w, pose = KeeperWatch(), Pose2D(0.0, 0.0, 0.0)
    w.see([keeper_at(pose, 1000.0, 0.0)], pose, TeamColor.RED, 1.0, BALL)
    w.see([SeenRobot(TeamColor.RED, 500.0, 0.0, 2400.0, 0.0)], pose, TeamColor.RED, 1.0, BALL)
    assert w.believed(1.0) is None
    w.see([keeper_at(pose, 2000.0, 0.0), keeper_at(pose, 2500.0, 100.0)], pose, TeamColor.RED, 1.0, BALL)
    assert (w.x, w.y) == (2500.0, 100.0)  # the one nearest its goal


def test_a_keeper_believed_on_the_ball_seen_there_is_forgotten():
    """On camera percepts a sighting can be 150-480 mm off (development seed 1801): one put
    on the ball held the striker off it. A robot cannot stand on the ball, so the ball seen
    there clears the belief, and the guard lets the striker walk to it."""
    w = SoccerWorld()
    w.team, w.number = TeamColor.RED, 2
    pose, ball = Pose2D(2000.0, 0.0, 0.0), BallModel(2250.0, 0.0, 0.0, 0.0, 1.0)  # seen 1 s ago
    w.new_frame(pose, ball, MotionInfo(), 0.0, Role.STRIKER)
    w.see_robots([keeper_at(pose, 2300.0, 30.0)])
    ask = MotionRequest(MotionType.WALK, 200.0, 0.0, 0.0)
    assert guard(ask, w, []).vx < 50.0
    w.new_frame(pose, BallModel(2250.0, 0.0, 0.0, 0.0, 0.0), MotionInfo(), 1 / 30, Role.STRIKER)
    w.see_robots([])
    assert w.opponent_keeper.believed(w.time) is None
    assert guard(MotionRequest(MotionType.WALK, 200.0, 0.0, 0.0), w, []).vx == 200.0


def test_the_striker_closing_in_glances_at_the_believed_keeper_then_back_at_the_ball():
    """Over a glance period the head turns to the keeper for the glance time, the rest of
    the time it is left to the ball; near the ball (the kick) or with a fresh sighting it
    stays on the ball."""
    w = KeeperWatch(2500.0, -400.0, 1.9)
    pose = Pose2D(1600.0, 0.0, 0.0)
    on_ball = look_at(*pose.to_local(BALL.x, BALL.y))

    def head(t, at=pose):
        request = MotionRequest(MotionType.WALK, head_tilt=on_ball[0], head_pan=on_ball[1],
                                head_nod=on_ball[2])
        r = w.glance(request, at, BALL, t)
        return r.head_tilt, r.head_pan, r.head_nod

    times = [3.0 + k * DT for k in range(round(GLANCE_PERIOD / DT))]
    glances = [t for t in times if head(t) != on_ball]
    assert abs(len(glances) * DT - GLANCE_TIME) < 2 * DT
    assert head(glances[0])[1] == look_at(*pose.to_local(2500.0, -400.0))[1] < on_ball[1] - 0.2
    assert head(glances[0], Pose2D(2050.0, 0.0, 0.0)) == on_ball   # 300 mm from the ball
    w.seen = glances[0] - 0.1
    assert head(glances[0]) == on_ball
