"""The JSON Lines execution log: header, one record per tick, guards as sampled, sub-plans."""

import json

import pytest

from spqr.deliberation.pnp import (
    ExecutionLog,
    Executor,
    Instant,
    LogError,
    Registry,
    load,
    read_log,
)
from spqr.deliberation.pnp.library import PlanLibrary


def run_logged(data, tmp_path, plan, conditions=None, library=None):
    path = tmp_path / "run.jsonl"
    log = ExecutionLog.open(path)
    ticks = iter(range(1000))
    ex = Executor(load(data / f"{plan}.pnml"), Registry(default=Instant), conditions,
                  library=library, clock=lambda: next(ticks) * 0.1, log=log)
    ex.run(20)
    log.close()
    return path, read_log(path)


def test_header_names_the_plan_its_places_and_initial_marking(data, tmp_path):
    _, records = run_logged(data, tmp_path, "sensing", {"ball_seen": True})
    header = records[0]
    assert header["format"] == "spqr-pnp-log" and header["version"] == 1
    assert header["plan"] == "sensing" and header["marking"] == {"p1": 1}
    assert ["p2", "look.exec"] in header["places"]
    assert ["t2", "look.end [ball_seen]"] in header["transitions"]


def test_each_tick_records_marking_firings_events_and_sampled_guards(data, tmp_path):
    _, records = run_logged(data, tmp_path, "sensing", {"ball_seen": True})
    ticks = [r for r in records if r["type"] == "tick"]
    assert [t["tick"] for t in ticks] == list(range(1, len(ticks) + 1))
    assert ticks[0]["fired"] == ["t1"] and ticks[0]["events"] == [["look", "start"]]
    assert ticks[1]["guards"] == {"ball_seen": True}   # explicit guards replace finished
    assert ticks[1]["fired"] == ["t2"] and ticks[1]["marking"] == {"p3": 1}
    assert ticks[-1]["status"] == "goal" and ticks[-1]["marking"] == {"p7": 1}


def test_every_line_is_one_json_object(data, tmp_path):
    path, _ = run_logged(data, tmp_path, "sequence")
    for line in path.read_text().splitlines():
        assert isinstance(json.loads(line), dict)


def test_subplan_records_carry_their_path(data, tmp_path):
    library = PlanLibrary([load(data / "approach_ball.pnml")])
    _, records = run_logged(data, tmp_path, "attack", library=library)
    assert {r["plan"] for r in records} == {"attack", "attack/approach"}
    assert [r["plan"] for r in records if r["type"] == "header"] == ["attack", "attack/approach"]


def test_a_file_that_is_not_a_log_is_rejected_with_its_line(tmp_path):
    bad = tmp_path / "bad.jsonl"
    bad.write_text('{"type": "header", "format": "other", "version": 1}\n')
    with pytest.raises(LogError, match="line 1: not a spqr-pnp-log"):
        read_log(bad)
    bad.write_text('{"type":"header","format":"spqr-pnp-log","version":1}\nnot json\n')
    with pytest.raises(LogError, match="line 2: not JSON"):
        read_log(bad)


def test_record_fields_are_exactly_the_documented_ones(data, tmp_path):
    """The format is stable: a change here is a change of docs/pnp.md and of the version."""
    _, records = run_logged(data, tmp_path, "sequence")
    header, tick = records[0], records[1]
    assert set(header) == {"type", "format", "version", "plan", "name", "time", "places",
                           "transitions", "marking"}
    assert set(tick) == {"type", "plan", "tick", "time", "marking", "fired", "events", "guards",
                         "status"}


def test_the_same_run_writes_the_same_log(data, tmp_path):
    logs = []
    for name in ("a", "b"):
        (tmp_path / name).mkdir()
        logs.append(run_logged(data, tmp_path / name, "sensing", {"ball_seen": False})[0])
    assert logs[0].read_bytes() == logs[1].read_bytes()
