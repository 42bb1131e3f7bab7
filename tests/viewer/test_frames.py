"""The replay index and the plan debugger's data: what the pages are served, checked against
the library readers on real files."""

import gzip
import json

import pytest

from spqr.replay import read_replay
from spqr.viewer import ReplayFrames, ViewerError
from spqr.viewer.plan import plan_debug


def test_every_frame_is_served_as_the_replay_reader_reads_it(replay_path):
    whole = read_replay(replay_path)
    frames = ReplayFrames(replay_path)
    assert frames.count() == len(whole.frames) and not frames.truncated
    assert frames.summary == whole.summary and frames.header == whole.header
    for i in (0, 1, len(whole.frames) // 2, len(whole.frames) - 1):
        assert frames.frame(i) == whole.frames[i]
    assert json.loads(frames.batch(10, 3)) == whole.frames[10:13]


def test_a_batch_is_clipped_to_the_replay(replay_path):
    frames = ReplayFrames(replay_path)
    assert json.loads(frames.batch(frames.count() - 2, 50)) == [frames.frame(frames.count() - 2),
                                                                frames.frame(frames.count() - 1)]
    assert json.loads(frames.batch(frames.count() + 5, 10)) == []
    assert len(json.loads(frames.batch(0, 10**6))) == min(frames.count(), 1000)


def test_timeline_events_are_every_referee_event_with_its_frame(replay_path):
    whole = read_replay(replay_path)
    expected = [{"frame": i, **e} for i, f in enumerate(whole.frames) for e in f["events"]]
    assert ReplayFrames(replay_path).events == expected
    assert {"phase"} <= {e["kind"] for e in expected}


def test_a_replay_cut_off_mid_write_opens_with_its_complete_frames(replay_path, tmp_path):
    raw = replay_path.read_bytes()
    cut = tmp_path / "cut.jsonl.gz"
    cut.write_bytes(raw[: len(raw) // 2])
    frames = ReplayFrames(cut)
    assert frames.truncated and "ends early" in frames.problem
    whole = read_replay(replay_path)
    assert 0 < frames.count() < len(whole.frames)
    assert frames.frame(frames.count() - 1) == whole.frames[frames.count() - 1]


@pytest.mark.parametrize("content, message", [
    (b"not gzip at all", "not a gzip file"),
    (gzip.compress(b'{"type":"frame"}\n', mtime=0), "not a replay header"),
    (gzip.compress(b'{"type":"header","format":99}\n', mtime=0), "replay format 99"),
    (gzip.compress(b'{"type":"header","format":1}\n', mtime=0), "no complete frame"),
    (gzip.compress(b"", mtime=0), "empty or cut-off"),
], ids=["not-gzip", "not-a-header", "format-99", "no-frame", "empty"])
def test_unusable_files_are_refused_with_the_reason(tmp_path, content, message):
    path = tmp_path / "bad.jsonl.gz"
    path.write_bytes(content)
    with pytest.raises(ViewerError, match=message):
        ReplayFrames(path)


def test_a_missing_replay_is_named(tmp_path):
    with pytest.raises(ViewerError, match="no such replay"):
        ReplayFrames(tmp_path / "nope.jsonl.gz")


def test_plan_data_has_every_node_placed_and_every_tick(interrupt_log, pnp_data):
    data = plan_debug(interrupt_log, [pnp_data / "interrupt.pnml"])
    (plan,) = data["plans"]
    net = plan["net"]
    assert {p["id"] for p in net["places"]} == {"p1", "p2", "p3", "p4", "p5"}
    assert all(len(n["at"]) == 2 for n in net["places"] + net["transitions"])
    assert plan["frames"][0]["marking"] == {"p1": 1} and plan["frames"][-1]["status"] == "goal"
    guards = {t["id"]: (t["guard"], t["kind"]) for t in net["transitions"]}
    assert guards["t3"] == ("obstacle", "interrupt")
    assert guards["t2"] == ("gotopose_6_2_0.finished", "end")     # the implicit guard


def test_interrupts_and_loops_are_marked_for_jumping(interrupt_log, pnp_data):
    (plan,) = plan_debug(interrupt_log, [pnp_data / "interrupt.pnml"])["plans"]
    assert plan["marks"]["interrupt"] == [4]
    assert plan["marks"]["loop"] == [6, 7]       # back at init, then at gotopose again


def test_a_stall_is_a_tick_where_nothing_runs_and_nothing_fires(tmp_path, pnp_data, plan_runner):
    log = plan_runner(pnp_data / "sensing.pnml", {"conditions": {"ball_seen": False},
                                               "actions": {"look": {"ticks": 1}}},
                   tmp_path / "sensing.jsonl")
    (plan,) = plan_debug(log, [pnp_data / "sensing.pnml"])["plans"]
    frames = plan["frames"]
    for i in plan["marks"]["stall"]:
        assert not frames[i]["fired"]


def test_nets_without_positions_get_the_automatic_layout(tmp_path, pnp_data, plan_runner):
    from dataclasses import replace

    from spqr.deliberation.pnp import dump, load

    net = load(pnp_data / "sequence.pnml")
    net.places = {k: replace(p, position=None) for k, p in net.places.items()}
    net.transitions = {k: replace(t, position=None) for k, t in net.transitions.items()}
    dump(net, tmp_path / "plain.pnml")
    log = plan_runner(tmp_path / "plain.pnml", {}, tmp_path / "plain.jsonl")
    (plan,) = plan_debug(log, [tmp_path / "plain.pnml"])["plans"]
    nodes = plan["net"]["places"] + plan["net"]["transitions"]
    assert len({tuple(n["at"]) for n in nodes}) == len(nodes)    # every node somewhere else


def test_a_log_of_another_plan_is_refused_naming_both(interrupt_log, pnp_data):
    with pytest.raises(ViewerError, match=r"does not match .*sequence.pnml.*other labels"):
        plan_debug(interrupt_log, [pnp_data / "sequence.pnml"])


def test_a_plan_log_needs_its_pnml_and_must_be_a_log(interrupt_log, replay_path, pnp_data):
    with pytest.raises(ViewerError, match="--plan"):
        plan_debug(interrupt_log, [])
    with pytest.raises(ViewerError, match="not a plan log"):
        plan_debug(replay_path, [pnp_data / "interrupt.pnml"])


def test_a_plan_with_a_sub_plan_gives_one_page_per_plan_path(subplan_log):
    log, plans = subplan_log
    data = plan_debug(log, plans)
    assert [p["plan"] for p in data["plans"]] == ["striker", "striker/fetch"]
    assert data["plans"][1]["frames"][-1]["status"] == "goal"
    only_main = plan_debug(log, plans[:1])
    assert only_main["without_pnml"] == ["striker/fetch"]


def test_a_truncated_replay_is_served_with_a_warning(replay_path, tmp_path):
    from spqr.viewer.app import open_viewer

    raw = replay_path.read_bytes()
    cut = tmp_path / "cut.jsonl.gz"
    cut.write_bytes(raw[: len(raw) // 3])
    said: list[str] = []
    server = open_viewer(cut, [], 0, said.append)
    try:
        assert said and said[0].startswith(f"warning: {cut} is truncated")
        assert server.match.meta()["truncated"]
    finally:
        server.server_close()
