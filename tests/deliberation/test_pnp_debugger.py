"""Replaying a log: stepping forward/back, jumping, and what a frame shows (no TTY needed)."""

import pytest

from spqr.deliberation.pnp import ExecutionLog, Executor, LogError, load, read_log
from spqr.deliberation.pnp.debugger import Replay, render_text
from spqr.deliberation.pnp.library import PlanLibrary
from spqr.deliberation.pnp.script import ConditionScript


@pytest.fixture
def records(data, tmp_path):
    script = ConditionScript.from_dict({"conditions": {"ball_seen": [False, False, True]},
                                        "actions": {"look": {"ticks": 3}}})
    path = tmp_path / "run.jsonl"
    log = ExecutionLog.open(path)
    ex = Executor(load(data / "sensing.pnml"), script.registry(), script.value,
                  clock=script.clock(), log=log)
    while ex.tick().value == "running":
        script.now = ex.ticks + 1
    log.close()
    return read_log(path)


def test_frames_start_at_the_initial_marking_and_follow_the_ticks(records):
    replay = Replay(records)
    assert replay.frame.marking == {"p1": 1} and replay.frame.tick == 0
    assert [f.tick for f in replay.frames] == list(range(len(replay.frames)))
    assert replay.frames[-1].status == "goal"


def test_forward_back_and_goto_stay_in_range(records):
    replay = Replay(records)
    assert replay.back().index == 0
    assert replay.forward().fired == ["t1"]
    assert replay.forward(99).index == len(replay.frames) - 1
    assert replay.goto(2).tick == 2 and replay.back().tick == 1


def test_next_firing_skips_ticks_where_nothing_happened(records):
    replay = Replay(records)
    replay.forward()                      # look started
    frame = replay.next_firing()
    assert frame.fired and frame.guards.get("ball_seen") is not None


def test_keys_drive_the_replay_like_the_terminal_does(records):
    replay = Replay(records)
    assert replay.command("n") and replay.position == 1
    assert replay.command("p") and replay.position == 0
    assert replay.command("g3") and replay.frame.tick == 3
    assert not replay.command("q")


def test_a_frame_shows_marking_fired_labels_and_sampled_guards(records):
    replay = Replay(records)
    replay.goto(2)
    text = render_text(replay)
    assert "tick 2" in text and "look.exec" in text and "ball_seen" in text
    replay.forward(99)
    assert "[goal]" in render_text(replay)


def test_plan_file_must_match_the_log(records, data):
    assert Replay(records, net=load(data / "sensing.pnml")).places["p2"] == "look.exec"
    with pytest.raises(LogError, match="not in plan"):
        Replay(records, net=load(data / "weighted.pnml"))


def test_subplan_frames_are_replayed_by_path(data, tmp_path):
    path = tmp_path / "sub.jsonl"
    log = ExecutionLog.open(path)
    library = PlanLibrary([load(data / "approach_ball.pnml")])
    Executor(load(data / "attack.pnml"), ConditionScript().registry(), library=library,
             log=log).run(30)
    log.close()
    replay = Replay(read_log(path), "attack/approach")
    assert replay.frames[-1].status == "goal" and "turn.exec" in replay.places.values()
    with pytest.raises(LogError, match="no plan 'nope'"):
        Replay(read_log(path), "nope")
