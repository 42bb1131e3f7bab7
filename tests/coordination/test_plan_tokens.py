"""PNP plan synchronisation riding in team messages: a two-robot plan over the team network."""

from pathlib import Path

import pytest
from team_helpers import FPS, seen

from spqr.coordination import (
    Channel,
    ChannelParams,
    Coordinator,
    PlanToken,
    PlanTokens,
    TeamNetwork,
    TokenKind,
)
from spqr.coordination.message import TeamMessage
from spqr.deliberation.pnp import Action, Registry, Status, load
from spqr.deliberation.pnp.multirobot import Team

PLAN = Path(__file__).resolve().parents[1] / "data" / "pnp" / "multirobot.pnml"
NAMES = {"robot_0": 2, "robot_1": 3}


class TeamLink:
    """The PNP `Transport` of a whole team: each robot's tokens go out in its coordinator's
    team messages; `advance` is one cognition frame of every robot."""

    def __init__(self, network) -> None:
        self.boxes = {r: PlanTokens(r, NAMES) for r in NAMES}
        self.coordinators = {r: Coordinator(0, n, plan=self.boxes[r]) for r, n in NAMES.items()}
        self.network, self.inbox, self.frame = network, {r: [] for r in NAMES}, 0

    def send(self, sender, receiver, message):
        self.boxes[sender].send(sender, receiver, message)

    def receive(self, receiver):
        return self.boxes[receiver].receive(receiver)

    def advance(self):
        now = self.frame / FPS
        out = {r: c.step(now, seen(NAMES[r]), self.inbox[r])[1] for r, c in self.coordinators.items()}
        self.inbox = self.network.deliver(now, out)
        self.frame += 1


def registries():
    out = {}
    for robot in NAMES:
        registry = Registry()
        for name in ("pathLeft", "pathRight", "home"):
            class Quick(Action):
                def step(self):
                    self.finished = True
            registry.action(name, Quick)
        out[robot] = registry
    return out


@pytest.mark.parametrize("loss", [0.0, 0.3])
def test_a_two_robot_plan_reaches_its_goal_over_team_messages(loss):
    link = TeamLink(TeamNetwork(Channel(ChannelParams(loss=loss, delay=0.05), seed=3)))
    team = Team(load(PLAN), link, registries())
    assert team.run(600) == {r: Status.GOAL for r in NAMES}
    assert all(c.receiver.accepted > 0 for c in link.coordinators.values())


def test_tokens_that_do_not_fit_wait_for_the_next_message():
    box = PlanTokens("robot_0", NAMES)
    for seq in range(30):
        box.send("robot_0", "robot_1", {"type": "fire", "from": "robot_0", "seq": seq,
                                        "transition": "t10"})
    first = box.take()
    assert 0 < len(first) < 30 and sum(t.size for t in first) <= 78
    assert box.take()[0].seq == len(first)


def test_beats_to_several_peers_go_out_once_and_reach_everyone():
    box = PlanTokens("robot_0", NAMES)
    box.send("robot_0", "robot_1", {"type": "beat", "from": "robot_0"})
    box.send("robot_0", "robot_1", {"type": "beat", "from": "robot_0"})
    assert box.take() == (PlanToken(TokenKind.BEAT),)
    other = PlanTokens("robot_1", NAMES)
    other.hear(TeamMessage(0, 2, 1, 0.0, tokens=(PlanToken(TokenKind.BEAT),
                                                 PlanToken(TokenKind.ACK, 4, 9))))
    assert other.receive("robot_1") == [{"type": "beat", "from": "robot_0"}]
