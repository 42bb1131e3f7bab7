"""Teammates do not fight over the ball (issue #18 item 6: in a probe, teammates pushing each
other from the side caused 7 of the spqr team's 8 falls): a defender or supporter whose zone
holds the ball leaves it to a teammate seen nearer it, for a while after losing sight of it;
no field player walks into a teammate, seen or where its messages put it, and the striker
not into the keeper or a fallen one; a ball lost close
ahead is stepped back from before the robot turns to a teammate's ball."""

import math

from spqr.deliberation.soccer.actions import TurnSearch
from spqr.deliberation.soccer.conditions import ball_in_zone
from spqr.deliberation.soccer.guards import CLEARANCE, guard
from spqr.deliberation.soccer.world import TEAMMATE_MEMORY, SoccerWorld
from spqr.field import Pose2D
from spqr.representations.coordination import Role, TeamBall
from spqr.representations.game import TeamColor
from spqr.representations.modeling import BallModel
from spqr.representations.motion import MotionInfo, MotionRequest, MotionType
from spqr.representations.percepts import SeenRobot

BALL = BallModel(-1000.0, 0.0, 0.0, 0.0, 0.0)   # seen now, in the own half
POSE = Pose2D(-1800.0, 0.0, 0.0)                 # the defender, 800 mm behind it


def seen(x: float, y: float, team: TeamColor = TeamColor.RED) -> SeenRobot:
    return SeenRobot(team, math.hypot(x, y), math.atan2(y, x), x, y)


def defender(time: float, robots: list[SeenRobot], w: SoccerWorld | None = None) -> SoccerWorld:
    w = w or SoccerWorld()
    w.team, w.number = TeamColor.RED, 3
    w.new_frame(POSE, BALL, MotionInfo(), time, Role.DEFENDER)
    w.see_robots(robots)
    return w


def test_a_defender_leaves_the_ball_in_its_zone_to_a_teammate_seen_nearer_it():
    assert ball_in_zone(defender(0.0, []))
    assert not ball_in_zone(defender(0.0, [seen(650.0, 100.0)]))       # 180 mm from the ball
    assert ball_in_zone(defender(0.0, [seen(650.0, 100.0, TeamColor.BLUE)]))  # an opponent
    assert ball_in_zone(defender(0.0, [seen(-200.0, 0.0)]))      # a teammate farther from it


def test_a_teammate_seen_at_the_ball_counts_for_a_while_after_it_is_out_of_view():
    w = defender(0.0, [seen(650.0, 100.0)])
    assert not ball_in_zone(defender(TEAMMATE_MEMORY - 0.1, [], w))
    assert ball_in_zone(defender(TEAMMATE_MEMORY + 0.1, [], w))


def test_a_field_player_does_not_walk_towards_a_teammate_close_by_it_slides_past():
    """The walk keeps its component past the teammate; a walk away from it is left alone."""
    w = defender(0.0, [])
    ahead = [seen(250.0, 50.0)]
    vx, vy = walk(guard(MotionRequest(MotionType.WALK, 200.0, 0.0), w, ahead))
    assert vx * 250.0 + vy * 50.0 < 1e-6 and math.hypot(vx, vy) > 30.0
    assert walk(guard(MotionRequest(MotionType.WALK, -100.0, 0.0), w, ahead)) == (-100.0, 0.0)
    opponent = [seen(250.0, 50.0, TeamColor.BLUE)]  # outside its penalty area: play on
    assert walk(guard(MotionRequest(MotionType.WALK, 200.0, 50.0), w, opponent)) == (200.0, 50.0)


def test_a_teammate_out_of_view_is_avoided_where_its_messages_put_it():
    """A fallen teammate beside the robot, not seen: side-stepping onto it stops, walking
    on does not; one farther than the clearance does not count."""
    w = defender(0.0, [])
    w.teammates = [(2, POSE.x, POSE.y + 200.0, True)]   # 200 mm to the left
    assert walk(guard(MotionRequest(MotionType.WALK, 150.0, 100.0), w, [])) == (150.0, 0.0)
    w.teammates = [(2, POSE.x, POSE.y + CLEARANCE + 50.0, True)]
    assert walk(guard(MotionRequest(MotionType.WALK, 150.0, 100.0), w, [])) == (150.0, 100.0)


def test_the_striker_makes_way_only_for_the_keeper_and_a_fallen_teammate():
    """It plays the ball wherever it is, the others make way for it; pressing a fallen
    teammate keeps it down (a penalty), pushing the keeper topples it."""
    w = defender(0.0, [])
    w.role, w.keeper = Role.STRIKER, 1
    standing = (3, POSE.x + 250.0, POSE.y, False)
    w.teammates = [standing]
    assert walk(guard(MotionRequest(MotionType.WALK, 200.0, 0.0), w, [])) == (200.0, 0.0)
    for mate in ((3, POSE.x + 250.0, POSE.y, True), (1, POSE.x + 250.0, POSE.y, False)):
        w.teammates = [mate]
        assert walk(guard(MotionRequest(MotionType.WALK, 200.0, 0.0), w, [])) == (0.0, 0.0)


def walk(request: MotionRequest) -> tuple[float, float]:
    return request.vx, request.vy


def test_the_own_ball_lost_close_ahead_is_stepped_back_from_before_a_teammates_ball():
    """Turning to a teammate's ball with the own one at the chin carries it there past the
    3 s of ball holding: the robot first steps back until it can see its own."""
    lost = BallModel(-1520.0, 0.0, 0.0, 0.0, 4.5)  # believed 280 mm ahead, unseen 4.5 s
    w = SoccerWorld()
    w.team, w.number = TeamColor.RED, 2
    w.new_frame(POSE, lost, MotionInfo(), 10.0, Role.STRIKER,
                TeamBall(1500.0, 800.0, 0.2, 4))
    assert w.teammates_ball() is not None
    request = TurnSearch(w).walk()
    assert request.motion is MotionType.WALK and request.vx < 0.0 and request.omega == 0.0
    w.new_frame(POSE, BallModel(-1100.0, 0.0, 0.0, 0.0, 4.5), MotionInfo(), 10.0, Role.STRIKER,
                TeamBall(1500.0, 800.0, 0.2, 4))  # 700 mm ahead: in view, go for the report
    assert TurnSearch(w).walk().vx >= 0.0

