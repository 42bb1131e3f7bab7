"""After a goal the referee puts the ball on the centre spot (a kick-off; in the lighting
challenge play goes on from there): the striker no longer plays the ball it saw go in, but
walks towards the spot, until it sees the ball again or the spot's report expires."""

from spqr.core import Blackboard
from spqr.deliberation.soccer.actions import TurnSearch
from spqr.deliberation.soccer.module import PlanBehavior
from spqr.deliberation.soccer.world import PLACED_MEMORY, SoccerWorld
from spqr.field import FIELD, Pose2D
from spqr.representations.coordination import Role, RoleAssignment, TeamBall
from spqr.representations.deliberation import PlanLogDirectory
from spqr.representations.game import GamePhase, GameState, PlayerInfo, TeamColor, TeamInfo
from spqr.representations.modeling import BallModel, FrameInfo, PlayerIdentity, RobotPose
from spqr.representations.motion import MotionInfo, MotionRequest, MotionType
from spqr.representations.percepts import LandmarkPercept, RobotPercept

DT = 1 / 30
IN_GOAL = (FIELD.half_length + 100.0, 0.0)  # where the striker last saw the ball
POSE = Pose2D(2300.0, 0.0, 0.0)              # before the goal, facing it


def test_the_ball_seen_going_in_is_stale_and_the_spot_is_reported_until_seen():
    w = SoccerWorld()
    w.team, w.number = TeamColor.RED, 2
    w.new_frame(POSE, BallModel(*IN_GOAL, 0.0, 0.0, 0.0), MotionInfo(), 10.0, Role.STRIKER)
    assert w.ball.known
    w.ball_placed(10.0 + DT)
    for k in range(1, 90):  # 3 s: the ball model still carries the ball in the goal
        w.new_frame(POSE, BallModel(*IN_GOAL, 0.0, 0.0, k * DT), MotionInfo(), 10.0 + k * DT,
                    Role.STRIKER)
        assert not w.ball.known
        assert (w.reported_ball().x, w.reported_ball().y) == (0.0, 0.0)
    request = TurnSearch(w).walk()
    assert request.motion is MotionType.WALK and abs(request.omega) > 1.0  # turning to it
    w.new_frame(POSE, BallModel(30.0, -20.0, 0.0, 0.0, 0.0), MotionInfo(), 13.0, Role.STRIKER)
    assert w.ball.known and w.reported_ball() is None  # seen: the spot has done its job


def test_the_spot_is_reported_only_for_a_while():
    w = SoccerWorld()
    w.ball_placed(0.0)
    for time in (PLACED_MEMORY - 1.0, PLACED_MEMORY + 1.0):  # last seen 1 s before the goal
        w.new_frame(POSE, BallModel(*IN_GOAL, 0.0, 0.0, time + 1.0), MotionInfo(), time,
                    Role.STRIKER)
        assert not w.ball.known
        assert (w.reported_ball() is not None) == (time < PLACED_MEMORY)


def frame(module: PlanBehavior, bb: Blackboard, time: float, score: int) -> MotionRequest:
    bb[GameState] = GameState(GamePhase.PLAYING, teams=[
        TeamInfo(TeamColor.RED, score, False, [PlayerInfo(), PlayerInfo()]),
        TeamInfo(TeamColor.BLUE, 0, True, [PlayerInfo(), PlayerInfo()])])
    bb[FrameInfo] = FrameInfo(round(time / DT), time)
    bb[BallModel] = BallModel(*IN_GOAL, 0.0, 0.0, max(0.0, time - 1.0))  # last seen at 1 s
    module.update(bb)
    return bb[MotionRequest]


def test_the_plan_module_takes_a_goal_in_the_game_state_for_the_ball_on_the_spot():
    """The striker's plan, fed a game state whose score goes up, walks towards the centre
    spot (behind it) instead of the ball it saw in the goal."""
    bb = Blackboard()
    bb[PlayerIdentity] = PlayerIdentity(TeamColor.RED, 2)
    bb[RobotPose] = RobotPose(POSE.x, POSE.y, POSE.theta)
    bb[MotionInfo] = MotionInfo()
    bb[RoleAssignment] = RoleAssignment(Role.STRIKER)
    bb[TeamBall] = TeamBall()
    bb[PlanLogDirectory] = PlanLogDirectory()
    bb[RobotPercept] = RobotPercept()
    bb[LandmarkPercept] = LandmarkPercept()
    module = PlanBehavior()
    for k in range(30):
        frame(module, bb, 1.0 + k * DT, 0)
    assert module.world.ball.known
    turns = [frame(module, bb, 2.0 + k * DT, 1).omega for k in range(60)]
    assert not module.world.ball.known and module.world.reported_ball() is not None
    assert max(abs(t) for t in turns) > 1.0  # turning round towards the spot
