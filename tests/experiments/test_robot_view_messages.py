"""A robot's replay record of the team packets of its frame: what it sent, its teammates'
packets decoded in the global frame, the other team's half of the medium left out, and the
packets that do not decode counted, whichever team byte they carry."""

from spqr.coordination.message import TAG_BYTES, TeamMessage, encode
from spqr.core import Blackboard
from spqr.experiments.robot_view import message_view
from spqr.representations.coordination import OutgoingTeamMessage, Role, TeamMessages
from spqr.representations.game import TeamColor
from spqr.representations.modeling import PlayerIdentity

KEY = b"view-key"


def packet(team: int, player: int, seq: int, ball_x: float, time: float = 4.0) -> bytes:
    return encode(TeamMessage(team, player, seq, time, ball_x=ball_x, ball_y=-200.0,
                              ball_age=0.5, utilities=(1, 2, 3, 4), role=Role.DEFENDER), KEY)


def test_teammates_are_heard_the_other_team_is_not_and_broken_packets_are_counted():
    bb = Blackboard()
    bb[PlayerIdentity] = PlayerIdentity(TeamColor.BLUE, 3)
    blue, red = TeamColor.BLUE.code, TeamColor.RED.code
    mine, mate, other = packet(blue, 3, 7, 900.0), packet(blue, 2, 5, 1000.0), packet(red, 2, 9, 50.0)
    broken_mate = mate[:TAG_BYTES + 10]                  # a teammate's, truncated
    broken_other = bytes([0, 0, 0, 0, red]) + b"\x01" * 30  # the other team's byte, no message
    bb[OutgoingTeamMessage] = OutgoingTeamMessage(mine)
    bb[TeamMessages] = TeamMessages([other, mate, broken_mate, broken_other, b"SQ"])
    view = message_view(bb, 4.02, -1.0)  # blue's frame is the global one turned
    assert view["sent"] == {"player": 3, "seq": 7, "role": "defender", "ball": [-900, 200],
                            "age": 20}
    assert view["heard"] == [{"player": 2, "seq": 5, "role": "defender", "ball": [-1000, 200],
                              "age": 20}]
    assert view["bad"] == 3
