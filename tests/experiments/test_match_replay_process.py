"""A match whose replay a second process writes records exactly what it records itself."""

from spqr.experiments.match import Match, MatchConfig
from spqr.replay import read_replay


def play(tmp_path, replay_process):
    out = tmp_path / f"process-{replay_process}.jsonl.gz"
    Match(MatchConfig(seed=5, half_duration=1.0, halves=1, teams=("spqr", "baseline"),
                      out=out, replay_process=replay_process)).run()
    return read_replay(out)


def test_the_replay_process_writes_the_frames_the_match_writes(tmp_path):
    inline, process = play(tmp_path, False), play(tmp_path, True)
    assert not process.truncated and len(process.frames) == len(inline.frames) > 100
    assert process.frames == inline.frames and process.summary == inline.summary
    assert any("particles" in r for f in process.frames for r in f["robots"])
    assert process.header["config"] == inline.header["config"] | {
        "replay_process": True, "out": str(process.path)}
