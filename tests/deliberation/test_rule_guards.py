"""The rule guards on a plan-playing robot's legs (issue #18 item 6): whatever the running
action asks, the robot releases a ball it holds, stays inside the lines, keeps out of its own
penalty area unless it may defend, and does not walk into the opponent keeper in its area."""

import math

import pytest

from spqr.deliberation.soccer.actions import ApproachBall, ClearBall, GuardGoal
from spqr.deliberation.soccer.conditions import ball_dangerous, kickable
from spqr.deliberation.soccer.guards import HOLD_LIMIT, LINE_GUARD, MOUTH_GUARD, guard
from spqr.deliberation.soccer.world import SoccerWorld, in_hold_zone
from spqr.field import FIELD, Pose2D
from spqr.representations.coordination import Role, TeamBall
from spqr.representations.game import TeamColor
from spqr.representations.modeling import BallModel
from spqr.representations.motion import MotionInfo, MotionRequest, MotionType
from spqr.representations.percepts import SeenRobot
from spqr.sim.rules import Rules

DT = 1 / 30


def play(pose, ball, role, ask, seconds, robots=()):
    """Closed loop: each frame the action asks `ask(world)`, the guard has the last word and
    the robot moves as commanded (an ideal walk); the poses and commands of every frame."""
    w = SoccerWorld()
    w.team, w.number = TeamColor.RED, 2
    out = []
    for k in range(round(seconds / DT)):
        w.new_frame(pose, ball, MotionInfo(), k * DT, role)
        request = guard(ask(w), w, list(robots))
        pose = moved(pose, request)
        out.append((pose, request))
    return out


def moved(pose: Pose2D, request: MotionRequest) -> Pose2D:
    """Where an ideal walk puts the robot one frame on."""
    c, s = math.cos(pose.theta), math.sin(pose.theta)
    vx, vy = (request.vx, request.vy) if request.motion is MotionType.WALK else (0.0, 0.0)
    return Pose2D(pose.x + DT * (vx * c - vy * s), pose.y + DT * (vx * s + vy * c),
                  pose.theta + DT * request.omega)


def test_a_striker_that_cannot_kick_the_ball_at_its_chin_lets_go_within_the_holding_time():
    """The approach keeps nudging a ball it is not lined up to kick (turned 1 rad off the
    aim): before the 3 s rule, the guard steps back until the ball is clear."""
    ball = BallModel(1120.0, 0.0, 0.0, 0.0, 2.0)  # remembered, not seen: under the camera

    def nudge(w):
        return MotionRequest(MotionType.WALK, 20.0, 0.0, 0.0)

    frames = play(Pose2D(1000.0, 0.0, 0.0), ball, Role.STRIKER, nudge, 4.0)
    rules = Rules()

    def in_chin(pose):  # the referee's chin region
        lx, ly = pose.to_local(ball.x, ball.y)
        return rules.holding_x_min < lx < rules.holding_x_max and abs(ly) < rules.holding_half_width

    first_free = [in_chin(p) for p, _ in frames].index(False)
    assert first_free * DT + rules.holding_release < rules.holding_time - 0.3
    assert all(r.vx < 0 for _, r in frames[round(HOLD_LIMIT / DT) + 1:first_free])
    assert all(r.vx > 0 for _, r in frames[:round(HOLD_LIMIT / DT) - 1])  # the action first
    back = [in_hold_zone(*p.to_local(ball.x, ball.y)) for p, _ in frames].index(False)
    assert frames[back + 1][1].vx > 0  # clear of it: the action plays on


def test_a_kick_is_never_overridden():
    w = SoccerWorld()
    w.new_frame(Pose2D(0.0, 0.0, 0.0), BallModel(130.0, 0.0, 0.0, 0.0, 0.0), MotionInfo(), 0.0,
                Role.STRIKER)
    w.new_frame(Pose2D(0.0, 0.0, 0.0), BallModel(130.0, 0.0, 0.0, 0.0, 0.0), MotionInfo(), 2.5,
                Role.STRIKER)
    kick = MotionRequest(MotionType.KICK)
    assert guard(kick, w, []) is kick and w.holding_for() > HOLD_LIMIT


def test_the_keeper_chasing_a_ball_past_its_goal_line_stops_inside_the_field():
    ball = BallModel(-FIELD.half_length - 300.0, 500.0, 0.0, 0.0, 0.0)  # believed out

    def chase(w):
        lx, ly = w.pose.to_local(ball.x, ball.y)
        return MotionRequest(MotionType.WALK, 200.0, 0.5 * ly, 0.0)

    frames = play(Pose2D(-2300.0, 300.0, math.pi), ball, Role.GOALKEEPER, chase, 8.0)
    assert min(p.x for p, _ in frames) >= -FIELD.half_length + LINE_GUARD - 10.0
    assert frames[-1][0].y > 400.0  # still free to move along the line


def test_a_ball_on_the_goal_line_in_the_opponent_mouth_stays_within_reach():
    """Before the mouth only `MOUTH_GUARD` holds the striker back (leaving the field needs all
    four paws beyond the line), so it can push a ball resting on the line in; beside the
    mouth with the ball away from the line the line guard stops it as before."""

    def push(w):
        return MotionRequest(MotionType.WALK, 200.0, 0.0, 0.0)

    start = Pose2D(FIELD.half_length - 400.0, 300.0, 0.0)
    in_mouth = play(start, BallModel(FIELD.half_length - 50.0, 330.0, 0.0, 0.0, 0.0),
                    Role.STRIKER, push, 4.0)
    beside = play(start, BallModel(FIELD.half_length - 400.0, 600.0, 0.0, 0.0, 0.0),
                  Role.STRIKER, push, 4.0)
    reach = max(p.x for p, _ in in_mouth)
    assert FIELD.half_length - MOUTH_GUARD - 10.0 < reach <= FIELD.half_length - MOUTH_GUARD + 10.0
    assert max(p.x for p, _ in beside) <= FIELD.half_length - LINE_GUARD + 10.0


def test_a_ball_by_the_opponent_goal_line_beside_the_mouth_stays_within_reach():
    """A ball 50 mm inside the opponent goal line, 200 mm beside the post: the striker may
    walk to `MOUTH_GUARD` of the line to play it (the wide guard held it 200 mm off, short of
    any kick, for most of a 3 minute run); at its own goal line the wide guard holds."""

    def push(w):
        return MotionRequest(MotionType.WALK, 200.0, 0.0, 0.0)

    y = FIELD.goal_width / 2 + 200.0
    attack = play(Pose2D(FIELD.half_length - 400.0, y - 30.0, 0.0),
                  BallModel(FIELD.half_length - 50.0, y, 0.0, 0.0, 0.0), Role.STRIKER, push, 4.0)
    reach = max(p.x for p, _ in attack)
    assert FIELD.half_length - MOUTH_GUARD - 10.0 < reach <= FIELD.half_length - MOUTH_GUARD + 10.0
    own = play(Pose2D(-FIELD.half_length + 400.0, y - 30.0, math.pi),
               BallModel(-FIELD.half_length + 50.0, y, 0.0, 0.0, 0.0), Role.STRIKER, push, 4.0)
    assert min(p.x for p, _ in own) >= -FIELD.half_length + LINE_GUARD - 10.0


def believed(ball: BallModel) -> BallModel:
    w = SoccerWorld()
    w.new_frame(Pose2D(0.0, 0.0, 0.0), ball, MotionInfo(), 0.0, Role.STRIKER)
    return w.ball


def test_a_ball_believed_beyond_a_line_is_played_at_the_edge_of_play():
    """Just beyond a line the ball is taken where it is still in play (the whole ball beyond
    the line is out); one resting on the goal line keeps its place, so a kick aimed at it
    meets it."""
    edge = FIELD.line_width / 2 + FIELD.ball_radius
    out = believed(BallModel(FIELD.half_length + 150.0, -703.0, 0.0, 0.0, 2.6))
    assert (out.x, out.y) == (FIELD.half_length + edge, -703.0) and out.known
    side = believed(BallModel(1000.0, -FIELD.half_width - 120.0, 0.0, 0.0, 0.0))
    assert (side.x, side.y) == (1000.0, -FIELD.half_width - edge)
    on_line = believed(BallModel(FIELD.half_length + 40.0, -42.0, 0.0, 0.0, 0.0))
    assert (on_line.x, on_line.y) == (FIELD.half_length + 40.0, -42.0)


def test_a_ball_seen_beyond_the_carpet_is_not_known_until_seen_again():
    """No ball in play is seen beyond the carpet: a false ball (the striker chased one into
    leaving the field). It stays unknown while the filter carries it on, until the ball is
    seen again; a ball last seen inside and predicted rolling out is played at the edge."""
    w = SoccerWorld()
    frames = [BallModel(3738.0, -703.0, 0.0, 0.0, 0.0), BallModel(3738.0, -703.0, 0.0, 0.0, 0.5),
              BallModel(1200.0, 300.0, 0.0, 0.0, 0.0)]
    known = []
    for k, ball in enumerate(frames):
        w.new_frame(Pose2D(0.0, 0.0, 0.0), ball, MotionInfo(), k * DT, Role.STRIKER)
        known.append(w.ball.known)
    assert known == [False, False, True]
    rolled_out = BallModel(-700.0, -FIELD.carpet_width / 2 - 700.0, 0.0, -900.0, 1.2)
    w.new_frame(Pose2D(0.0, 0.0, 0.0), rolled_out, MotionInfo(), 1.0, Role.STRIKER)
    assert w.ball.known and w.ball.y == -FIELD.half_width - FIELD.line_width / 2 - FIELD.ball_radius


def test_a_defender_inside_its_own_penalty_area_walks_out_and_the_striker_may_stay():
    inside = Pose2D(-FIELD.half_length + 300.0, 0.0, 0.0)
    stay = MotionRequest(MotionType.STAND)
    frames = play(inside, BallModel(-2000.0, 0.0, 0.0, 0.0, 0.0), Role.DEFENDER,
                  lambda w: MotionRequest(MotionType.STAND), 6.0)
    front = -FIELD.half_length + FIELD.penalty_area_depth
    assert frames[-1][0].x > front
    striker = play(inside, BallModel(-2000.0, 0.0, 0.0, 0.0, 0.0), Role.STRIKER,
                   lambda w: stay, 1.0)
    assert striker[-1][0] == inside


def test_no_walking_into_the_opponent_keeper_in_its_area():
    keeper = SeenRobot(TeamColor.BLUE, 250.0, 0.0, 250.0, 0.0)
    in_area = Pose2D(FIELD.half_length - 400.0, 0.0, 0.0)
    w = SoccerWorld()
    w.team = TeamColor.RED
    w.new_frame(in_area, BallModel(FIELD.half_length - 200.0, 0.0, 0.0, 0.0, 5.0), MotionInfo(),
                0.0, Role.STRIKER)
    assert guard(MotionRequest(MotionType.WALK, 200.0, 50.0), w, [keeper]).vx == 0.0
    w.new_frame(Pose2D(0.0, 0.0, 0.0), w.ball, MotionInfo(), 0.1, Role.STRIKER)
    assert guard(MotionRequest(MotionType.WALK, 200.0, 50.0), w, [keeper]).vx == 200.0


def test_the_striker_keeps_out_of_its_own_area_when_two_teammates_are_in_it():
    """The keeper and a fallen teammate in the area (their messages' poses): the striker
    coming in would be the third robot, so it walks out; beside the keeper alone it stays."""
    inside = Pose2D(-FIELD.half_length + 300.0, -300.0, 0.0)
    ball = BallModel(-2000.0, 0.0, 0.0, 0.0, 0.0)
    keeper, fallen = (1, -FIELD.half_length + 100.0, 0.0, False), (3, -2300.0, 400.0, True)

    def stand(w):
        w.teammates = mates
        return MotionRequest(MotionType.STAND)

    mates = [keeper, fallen]
    front = -FIELD.half_length + FIELD.penalty_area_depth
    assert play(inside, ball, Role.STRIKER, stand, 6.0)[-1][0].x > front
    mates = [keeper]
    assert play(inside, ball, Role.STRIKER, stand, 1.0)[-1][0] == inside


def test_the_keeper_kicks_a_ball_resting_by_its_goal_line_beside_the_mouth_out():
    """Camera tournament seed 110 067 (spqr blue): the ball came to rest 48 mm beyond the own
    goal line's middle, 600 mm beside the goal centre, behind the keeper; the keeper cleared
    only balls in front of it and from the field every aim's spot behind the ball lay off
    the field, so nobody played it for 220 s and field players walked into the area (six
    illegal-defender penalties). The keeper goes for it and, within `MOUTH_GUARD` of its
    line, lines up a kick out over the line beside the post."""
    ball = BallModel(-FIELD.half_length - 48.0, 600.0, 0.0, 0.0, 0.0)  # team frame, seen
    start = Pose2D(-2542.0, 283.0, 0.2)
    w = SoccerWorld()
    w.new_frame(start, ball, MotionInfo(), 0.0, Role.GOALKEEPER)
    assert ball_dangerous(w)
    frames = play(start, ball, Role.GOALKEEPER, lambda w: ClearBall(w).walk(), 10.0)
    ready = []
    for k, (pose, _) in enumerate(frames):
        w.new_frame(pose, ball, MotionInfo(), k * DT, Role.GOALKEEPER)
        if kickable(w):
            ready.append(w.aim())
    assert ready, "the keeper never has the ball in a kick window, lined up"
    assert min(p.x for p, _ in frames) >= -FIELD.half_length + MOUTH_GUARD - 10.0
    for aim in ready:  # out over the goal line, beside the post
        crossing_y = ball.y + math.tan(aim) * (ball.x + FIELD.half_length)
        assert math.cos(aim) < 0.0 and abs(crossing_y) > FIELD.goal_width / 2 + 100.0


CAMERA = (1.5, 185.0)  # rad off the heading, mm: the keeper sees a ball within and beyond


def keeper_clears_a_reported_ball(start: Pose2D, bx: float, by: float, seconds: float = 15.0):
    """The goalkeeper plan's legs in a closed loop, a still ball that a teammate reports all
    along: `GuardGoal` until `ball_dangerous`, then `ClearBall`. The keeper's own ball is the
    true one, aged since it last lay in view (within `CAMERA`); the guard has the last word.
    The poses until the ball is in a kick window, lined up, and the heading then (None if
    never)."""
    reported = TeamBall(bx, by, 0.0, player=2)
    pose, seen_at = start, -1e9
    w = SoccerWorld()
    w.team, w.number = TeamColor.RED, 1
    poses = [pose]
    for k in range(round(seconds / DT)):
        lx, ly = pose.to_local(bx, by)
        if abs(math.atan2(ly, lx)) < CAMERA[0] and math.hypot(lx, ly) > CAMERA[1]:
            seen_at = k * DT
        w.new_frame(pose, BallModel(bx, by, 0.0, 0.0, k * DT - seen_at), MotionInfo(), k * DT,
                    Role.GOALKEEPER, reported)
        clearing = ball_dangerous(w)
        if clearing and kickable(w):
            return poses, pose.theta
        pose = moved(pose, guard((ClearBall(w) if clearing else GuardGoal(w)).walk(), w, []))
        poses.append(pose)
    return poses, None


@pytest.mark.parametrize("start, ball, guard_line", [
    # development seed 3 (spqr_pass v baseline, oracle, with the player number's READY spot):
    # the ball rested 326 mm inside the line, 224 mm behind and right of the keeper, 35 s
    ((-2330.0, -23.0, 0.53), (-2374.0, -243.0), LINE_GUARD),
    ((-FIELD.half_length + 350.0, 0.0, 0.0), (-FIELD.half_length + 120.0, 60.0), MOUTH_GUARD),
])
def test_the_keeper_goes_to_a_teammates_ball_behind_it_and_kicks_it_away_from_its_goal(
        start, ball, guard_line):
    """Development seed 3 stalled for 35 s: the keeper, facing the field, never saw the ball
    behind it and stood (`GuardGoal` ignored the teammates' fresh ball); from the field no
    spot behind the ball on `kick_aim` was within the line guard's reach; walking to the
    guard spot of that ball or turning to it where it stood put the ball under its chin,
    where the camera cannot see it, and drew ball-holding penalties. Now the keeper walks to
    the spot behind the reported ball, sees it, and lines up a kick away from the goal's
    middle into the field, from a spot inside the guard of its line, never holding the ball."""
    bx, by = ball
    poses, heading = keeper_clears_a_reported_ball(Pose2D(*start), bx, by)
    assert heading is not None, "the keeper never has the ball in a kick window, lined up"
    assert min(p.x for p in poses) >= -FIELD.half_length + guard_line - 10.0
    assert math.cos(heading) > 0.2 and math.sin(heading) * by > 0.5 * abs(by)
    rules = Rules()
    held, longest = 0.0, 0.0
    for p in poses:   # the referee's chin region
        lx, ly = p.to_local(bx, by)
        chin = rules.holding_x_min < lx < rules.holding_x_max and abs(ly) < rules.holding_half_width
        held = held + DT if chin else 0.0
        longest = max(longest, held)
    assert longest < rules.holding_time - 1.0


def test_the_striker_makes_way_for_the_keeper_at_a_ball_by_the_own_goal_line():
    """Development seed 3: the striker stood between the ball and the own goal line, the
    keeper beside the ball; each one's walk towards the other within `CLEARANCE` was taken
    out, and neither played it. With a live keeper the striker leaves a ball near the own
    line in the penalty area to it (it may not defend there) and walks out of the area; with
    none, or the ball farther out, it stays."""
    inside, near_line = Pose2D(-2510.0, -300.0, 1.0), BallModel(-2374.0, -243.0, 0.0, 0.0, 0.0)

    def stand(w):
        w.teammates, w.keeper = [(1, -2330.0, -23.0, False)], keeper
        return MotionRequest(MotionType.STAND)

    keeper = 1
    front = -FIELD.half_length + FIELD.penalty_area_depth
    assert play(inside, near_line, Role.STRIKER, stand, 6.0)[-1][0].x > front
    assert play(inside, BallModel(-2000.0, -243.0, 0.0, 0.0, 0.0), Role.STRIKER, stand,
                1.0)[-1][0] == inside
    keeper = None
    assert play(inside, near_line, Role.STRIKER, stand, 1.0)[-1][0] == inside


@pytest.mark.parametrize("side", [1.0, -1.0])
def test_a_ball_resting_by_a_side_line_is_played_along_it(side):
    """Development seed 3 (`test_soccer_team`'s match, the keeper with its own start lag): the
    ball rested 9 mm inside a side line, the striker stood 350 mm behind it at the line guard
    for 35 s: every aim into the field (the goal, the centre) had its spot behind the ball
    beyond the guard. Now it lines up a kick along the line towards the opponent goal from
    within `MOUTH_GUARD` of the line, never beyond it."""
    ball = BallModel(-435.0, side * 1791.0, 0.0, 0.0, 0.0)  # seen all along
    start = Pose2D(-804.0, side * 1609.0, side * -0.46)
    frames = play(start, ball, Role.STRIKER, lambda w: ApproachBall(w).walk(), 10.0)
    w = SoccerWorld()
    ready = []
    for k, (pose, _) in enumerate(frames):
        w.new_frame(pose, ball, MotionInfo(), k * DT, Role.STRIKER)
        if kickable(w):
            ready.append(pose.theta)
    assert ready, "the striker never has the ball in a kick window, lined up"
    assert max(abs(p.y) for p, _ in frames) <= FIELD.half_width - MOUTH_GUARD + 10.0
    assert all(abs(math.remainder(theta, math.tau)) < 0.3 for theta in ready)
