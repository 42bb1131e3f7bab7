"""Every representation serialises to plain JSON data and back."""

import json
import math

from hypothesis import given
from hypothesis import strategies as st

from spqr.representations.game import GamePhase, GameState, Penalty, PlayerInfo, TeamColor, TeamInfo
from spqr.representations.modeling import BallModel, RobotPose
from spqr.representations.motion import KickType, MotionRequest, MotionType

finite = st.floats(allow_nan=False, allow_infinity=False, width=32)


@given(st.sampled_from(list(MotionType)), finite, finite, finite, st.sampled_from(list(KickType)))
def test_motion_request_round_trips_through_json(motion, vx, vy, omega, kick):
    request = MotionRequest(motion, vx, vy, omega, kick=kick)
    assert MotionRequest.from_dict(json.loads(json.dumps(request.to_dict()))) == request


def test_nested_game_state_round_trips():
    state = GameState(GamePhase.PLAYING, False, 123.5, TeamColor.BLUE, [
        TeamInfo(TeamColor.RED, 2, True, [PlayerInfo(Penalty.BALL_HOLDING, 12.0), PlayerInfo()]),
        TeamInfo(TeamColor.BLUE, 1, False, []),
    ], "goal")
    again = GameState.from_dict(json.loads(json.dumps(state.to_dict())))
    assert again == state and again.teams[0].players[0].penalty is Penalty.BALL_HOLDING


def test_unseen_ball_model_is_valid_json():
    text = json.dumps(BallModel().to_dict(), allow_nan=False)
    assert not BallModel.from_dict(json.loads(text)).known
    assert math.isfinite(RobotPose().deviation)


def test_game_state_tells_who_is_penalized_and_nothing_of_unlisted_players():
    red = TeamInfo(color=TeamColor.RED, players=[PlayerInfo(), PlayerInfo(Penalty.BALL_HOLDING)])
    game = GameState(teams=[red])
    assert game.penalized(TeamColor.RED, 2) and not game.penalized(TeamColor.RED, 1)
    assert not game.penalized(TeamColor.RED, 4) and not game.penalized(TeamColor.BLUE, 2)
