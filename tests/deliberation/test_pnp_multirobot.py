"""Multi-robot plans: splitting per robot, synchronisation by messages, loss and timeouts."""

import pytest

from spqr.deliberation.pnp import Action, PlanError, Registry, Status, load
from spqr.deliberation.pnp.multirobot import Team, owners, split
from spqr.deliberation.pnp.transport import InProcessChannel
from spqr.deliberation.pnp.verify import verify

ROBOTS = ["robot_0", "robot_1"]


def recording_registries(durations):
    """Per robot: actions that take durations[name] steps; returns registries and a journal."""
    journal = []
    registries = {}
    for robot in ROBOTS:
        registry = Registry()
        for name in ("pathLeft", "pathRight", "home"):
            class Timed(Action):
                label, owner = name, robot

                def start(self):
                    self.n = 0
                    journal.append((self.owner, self.label, "start"))

                def step(self):
                    self.n += 1
                    self.finished = self.n >= durations.get(self.label, 1)

                def end(self):
                    journal.append((self.owner, self.label, "end"))
            registry.action(name, Timed)
        registries[robot] = registry
    return registries, journal


def test_split_gives_each_robot_its_actions_and_sync_guards_for_the_rest(data):
    plans = split(load(data / "multirobot.pnml"))
    assert sorted(plans) == ROBOTS
    r0 = plans["robot_0"]
    assert [a for a in r0.actions()] == ["robot_0#pathLeft", "robot_0#home"]
    assert r0.transitions["t4"].label == "[sync_t4]"          # robot_1#pathRight.start
    assert r0.transitions["t6"].label == "Sync"               # the leader owns sync points
    assert plans["robot_1"].transitions["t6"].label == "[sync_t6]"


def test_each_robot_plan_is_itself_a_verified_plan(data):
    for plan in split(load(data / "multirobot.pnml")).values():
        assert verify(plan).ok


def test_team_reaches_the_goal_and_robots_run_only_their_actions(data):
    registries, journal = recording_registries({})
    team = Team(load(data / "multirobot.pnml"), InProcessChannel(), registries)
    assert team.run(100) == {r: Status.GOAL for r in ROBOTS}
    assert {(o, a) for o, a, _ in journal} == {("robot_0", "pathLeft"), ("robot_0", "home"),
                                               ("robot_1", "pathRight"), ("robot_1", "home")}


def test_the_sync_point_waits_for_the_slower_robot(data):
    registries, journal = recording_registries({"pathLeft": 6})
    Team(load(data / "multirobot.pnml"), InProcessChannel(), registries).run(100)
    home = journal.index(("robot_1", "home", "start"))
    assert home > journal.index(("robot_0", "pathLeft", "end"))


@pytest.mark.parametrize("loss,seed", [(0.3, 1), (0.5, 7)])
def test_lost_messages_are_retransmitted_and_the_outcome_is_unchanged(data, loss, seed):
    registries, journal = recording_registries({"pathLeft": 3})
    channel = InProcessChannel(loss=loss, seed=seed)
    team = Team(load(data / "multirobot.pnml"), channel, registries)
    assert team.run(400) == {r: Status.GOAL for r in ROBOTS}
    assert channel.dropped > 0
    assert sorted(journal) == sorted(set(journal))            # nothing ran twice
    assert all(a.executor.marked() == {"p14": 1} for a in team.agents.values())


def test_duplicate_deliveries_do_not_fire_twice(data):
    registries, journal = recording_registries({})
    team = Team(load(data / "multirobot.pnml"), InProcessChannel(delay=4), registries, retry=1)
    assert team.run(200) == {r: Status.GOAL for r in ROBOTS}
    assert all(max(a.pending.values(), default=0) <= 0 for a in team.agents.values())


def test_a_silent_peer_is_reported_lost_after_the_timeout_and_sync_never_passes(data):
    registries, journal = recording_registries({"pathRight": 50})
    channel = InProcessChannel()
    team = Team(load(data / "multirobot.pnml"), channel, registries, timeout=10)
    for _ in range(3):
        team.tick()
    channel.down.add("robot_1")
    statuses = team.run(60)
    r0 = team.agents["robot_0"]
    assert statuses["robot_0"] is Status.RUNNING and r0.executor.external("lost_robot_1")
    assert ("robot_0", "home", "start") not in journal       # the sync point did not pass


def test_plans_that_cannot_be_split_are_refused(data):
    net = load(data / "multirobot.pnml")
    net.relabel("t3", "robot_0#pathLeft.end robot_1#pathRight.end")
    with pytest.raises(PlanError, match="transition t3: calls actions of several robots"):
        owners(net)
    net = load(data / "multirobot.pnml")
    net.add_transition("tx", "robot_1#pathRight.start")
    net.add_arc("p2", "tx")
    with pytest.raises(PlanError, match="place p2: transitions of robots robot_0, robot_1 compete"):
        owners(net)
    with pytest.raises(PlanError, match="need a robot prefix"):
        split(load(data / "sequence.pnml"))


def test_a_peer_that_comes_back_catches_up_and_the_plan_completes(data):
    registries, journal = recording_registries({"pathRight": 5})
    channel = InProcessChannel()
    team = Team(load(data / "multirobot.pnml"), channel, registries, timeout=10)
    channel.down.add("robot_1")
    team.run(30)
    assert team.agents["robot_1"].lost == {"robot_0"}
    channel.down.clear()
    assert team.run(100) == {r: Status.GOAL for r in ROBOTS}
    assert not team.agents["robot_1"].lost


def test_each_robot_can_log_its_replica(data, tmp_path):
    from spqr.deliberation.pnp import ExecutionLog, read_log
    from spqr.deliberation.pnp.debugger import Replay

    registries, _ = recording_registries({})
    logs = {r: ExecutionLog.open(tmp_path / f"{r}.jsonl") for r in ROBOTS}
    Team(load(data / "multirobot.pnml"), InProcessChannel(), registries, logs=logs).run(100)
    for log in logs.values():
        log.close()
    replay = Replay(read_log(tmp_path / "robot_1.jsonl"))
    assert replay.path == "multirobot@robot_1" and replay.frames[-1].status == "goal"
    fired = [t for f in replay.frames for t in f.fired]
    assert "t4" in fired and "t1" in fired       # its own start and the leader's fork


def test_two_robots_synchronise_over_real_udp_sockets(data):
    import time

    from spqr.deliberation.pnp.multirobot import RobotAgent
    from spqr.deliberation.pnp.transport import UdpTransport

    net = load(data / "multirobot.pnml")
    owner, plans = owners(net), split(net)
    ends = {r: UdpTransport(r, {}) for r in ROBOTS}
    for r, end in ends.items():
        end.peers = {p: ends[p].address for p in ROBOTS if p != r}
    registries, journal = recording_registries({"pathLeft": 3})
    agents = [RobotAgent(r, plans[r], owner, [p for p in ROBOTS if p != r], ends[r],
                         registries[r]) for r in ROBOTS]
    try:
        for _ in range(3000):            # ends as soon as both are done, ~20 rounds
            statuses = [a.tick() for a in agents]
            if all(s is Status.GOAL for s in statuses) and all(a.synchronised for a in agents):
                break
            time.sleep(0.001)            # let datagrams arrive; no timing is asserted
    finally:
        for end in ends.values():
            end.close()
    assert statuses == [Status.GOAL, Status.GOAL]
    home = journal.index(("robot_1", "home", "start"))
    assert home > journal.index(("robot_0", "pathLeft", "end"))


def test_garbage_datagrams_are_ignored():
    import socket

    from spqr.deliberation.pnp.transport import UdpTransport

    end = UdpTransport("robot_0", {})
    try:
        with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
            s.sendto(b"not json", end.address)
            s.sendto(b'{"type": "beat", "from": "robot_1"}', end.address)
            s.sendto(b"[1, 2]", end.address)
        import time
        got = []
        for _ in range(2000):
            got += end.receive("robot_0")
            if got:
                break
            time.sleep(0.001)
        assert got == [{"type": "beat", "from": "robot_1"}]
    finally:
        end.close()
