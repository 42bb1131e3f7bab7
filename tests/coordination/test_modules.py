"""The coordination modules in the robot stack: a team config with dynamic roles, played in
real (short, seeded) matches with the team network wired in."""

from collections import Counter

import pytest

from spqr.coordination import Channel, ChannelParams, CoordinationError, Rejection, Role, TeamNetwork
from spqr.coordination.match_wiring import NetworkedTeams
from spqr.experiments.match import Match, MatchConfig
from spqr.representations.coordination import OutgoingTeamMessage, RoleAssignment, TeamMessages
from spqr.representations.motion import MotionInfo, Posture
from spqr.robot.agent import build_manager


def test_the_coordinated_team_config_builds_its_module_graph():
    text = build_manager("coordinated").to_text()
    assert "role_assignment: requires" in text and "TeamMessages" in text
    assert "coordinated_behavior: requires" in text and "RoleAssignment" in text


def test_team_packets_serialise_for_replays():
    packets = TeamMessages([b"SQ\x01", b"\x00\xff"])
    assert TeamMessages.from_dict(packets.to_dict()) == packets
    assert OutgoingTeamMessage.from_dict(OutgoingTeamMessage(b"ab").to_dict()).data == b"ab"
    assignment = RoleAssignment(Role.STRIKER, [(2, Role.STRIKER)], [0.5] * 4, [2])
    assert RoleAssignment.from_dict(assignment.to_dict()) == assignment


def test_two_coordinated_teams_share_the_radio_and_keep_their_roles_apart():
    match = Match(MatchConfig(seed=4, half_duration=20.0, halves=1,
                              teams=("coordinated", "coordinated")))
    match.network.network = TeamNetwork(Channel(ChannelParams(loss=0.1, delay=0.05), seed=4))
    good, playing = Counter(), Counter()

    def on_frame(record):
        if record["game"]["phase"] != "playing":
            return
        for team, agents in (("red", match.agents[:4]), ("blue", match.agents[4:])):
            first = 4 if team == "blue" else 0
            # a penalized or fallen robot cannot play: it announces that it is unable and
            # rightly holds no role (robots fall since 3a0bc7a: at 2922434 blue 2 lay 3 s
            # here, which took blue's share counted with it to 83 %, 98 % without)
            active = [a for i, a in enumerate(agents)
                      if not record["robots"][first + i]["penalized"]
                      and a.blackboard[MotionInfo].posture is not Posture.FALLEN]
            roles = [a.blackboard[RoleAssignment].role for a in active]
            playing[team] += 1
            good[team] += len(set(roles)) == len(roles) and Role.NONE not in roles

    match.run(on_frame=on_frame)
    # seed 4 measured red / blue 100 / 99.5 % (no fall since the measured oracle, fba6fa4)
    assert all(good[t] / playing[t] > 0.95 for t in ("red", "blue"))
    role_module = next(m for m in match.agents[1].manager.modules if m.name == "role_assignment")
    assert role_module.coordinator.receiver.rejected[Rejection.FOREIGN_TEAM] > 100


def test_without_a_network_every_robot_plays_alone_without_failing():
    match = Match(MatchConfig(seed=2, half_duration=5.0, halves=1, teams=("coordinated", "baseline")))
    match.agents = [a.agent for a in match.agents]  # off the radio: no TeamMessages at all
    match.run()
    assert match.agents[2].blackboard[RoleAssignment].live == [3]


def test_agents_already_on_a_network_are_not_wrapped_twice():
    match = Match(MatchConfig(seed=2, half_duration=5.0, halves=1, teams=("coordinated", "baseline")))
    with pytest.raises(CoordinationError, match="already on a team network"):
        NetworkedTeams(TeamNetwork()).wrap(match.agents)


def test_the_team_ball_is_a_teammates_fresher_sighting_else_the_own():
    from spqr.coordination.coordinator import Coordinator
    from spqr.coordination.utility import Situation

    keeper, striker = Coordinator(0, 1), Coordinator(0, 2)
    _, packet = striker.step(1.0, Situation(0.0, 0.0, 0.0, 50.0, 800.0, -300.0, ball_age=0.0), [])
    assert striker.team_ball.player == 2 and striker.team_ball.age == 0.0
    keeper.step(1.02, Situation(-2500.0, 0.0, 0.0, 50.0, 0.0, 0.0, ball_age=9.0), [packet])
    ball = keeper.team_ball
    assert (ball.player, round(ball.x), round(ball.y)) == (2, 800, -300) and ball.age < 0.1
    keeper.step(1.05, Situation(-2500.0, 0.0, 0.0, 50.0, -2000.0, 10.0, ball_age=0.0), [])
    assert keeper.team_ball.player == 1 and keeper.team_ball.x == -2000.0


def test_with_the_team_ball_off_a_robot_keeps_to_its_own_ball():
    from spqr.coordination.config import CoordinationParams
    from spqr.coordination.coordinator import Coordinator
    from spqr.coordination.utility import Situation

    params = CoordinationParams(team_ball=False)
    keeper, striker = Coordinator(0, 1, params), Coordinator(0, 2, params)
    _, packet = striker.step(1.0, Situation(0.0, 0.0, 0.0, 50.0, 800.0, -300.0, ball_age=0.0), [])
    keeper.step(1.02, Situation(-2500.0, 0.0, 0.0, 50.0, 0.0, 0.0, ball_age=9.0), [packet])
    assert keeper.team_ball.player == 1 and keeper.team_ball.age == 9.0
    assert keeper.teammates.live(1.02)  # heard the striker all the same


def test_with_fixed_roles_a_field_player_keeps_its_numbers_role_near_the_ball():
    from team_helpers import seen

    from spqr.coordination.config import CoordinationParams
    from spqr.coordination.coordinator import Coordinator

    def roles(params: CoordinationParams) -> dict[int, Role]:
        team = {p: Coordinator(0, p, params) for p in (1, 2, 3, 4)}
        inbox: list[bytes] = []
        for frame in range(60):  # 2 s: past the consensus delay and the smoothing
            ball = (-1500.0, -500.0)  # at player 3's spot (the defender's), far from player 2
            sent = [team[p].step(frame / 30, seen(p, ball), inbox) for p in team]
            inbox = [packet for _, packet in sent if packet is not None]
        return {p: a.role for p, (a, _) in zip(team, sent, strict=True)}

    assert roles(CoordinationParams())[3] is Role.STRIKER
    assert roles(CoordinationParams(dynamic_roles=False)) == {
        1: Role.GOALKEEPER, 2: Role.STRIKER, 3: Role.DEFENDER, 4: Role.SUPPORTER}
