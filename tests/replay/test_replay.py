"""Replays round-trip, and a crash mid-match leaves every complete frame readable."""

import gzip

import pytest

from spqr.replay import ReplayError, ReplayWriter, read_replay


def write(path, frames, summary=True):
    with ReplayWriter(path, {"seed": 7}) as w:
        for k in range(frames):
            w.frame({"frame": k, "truth": {"ball": [k, -k]}})
        if summary:
            w.summary({"score": {"red": 1, "blue": 0}})


def test_round_trip(tmp_path):
    path = tmp_path / "m.jsonl.gz"
    write(path, 50)
    r = read_replay(path)
    assert r.header["seed"] == 7 and r.header["format"] == 1
    assert [f["frame"] for f in r.frames] == list(range(50))
    assert r.frames[49]["truth"]["ball"] == [49, -49]
    assert r.summary["score"] == {"red": 1, "blue": 0} and not r.truncated


def test_frames_are_flushed_while_the_writer_is_open(tmp_path):
    path = tmp_path / "live.jsonl.gz"
    w = ReplayWriter(path, {"seed": 1})
    for k in range(10):
        w.frame({"frame": k})
    r = read_replay(path)  # the writer has not been closed: a crash now
    assert len(r.frames) == 10 and r.truncated
    w.close()


def test_truncated_file_reads_complete_frames_and_reports(tmp_path):
    path = tmp_path / "cut.jsonl.gz"
    write(path, 200)
    data = path.read_bytes()
    cut = tmp_path / "cut2.jsonl.gz"
    cut.write_bytes(data[: len(data) * 2 // 3])
    r = read_replay(cut)
    assert r.truncated and r.problem
    assert 0 < len(r.frames) < 200
    assert [f["frame"] for f in r.frames] == list(range(len(r.frames)))


def test_not_a_replay_is_a_clear_error(tmp_path):
    with pytest.raises(ReplayError, match="no such replay"):
        read_replay(tmp_path / "missing.jsonl.gz")
    plain = tmp_path / "plain.txt"
    plain.write_text("hello")
    with pytest.raises(ReplayError, match="not a gzip file"):
        read_replay(plain)
    wrong = tmp_path / "wrong.jsonl.gz"
    with gzip.open(wrong, "wt") as f:
        f.write('{"type": "frame"}\n')
    with pytest.raises(ReplayError, match="not a replay header"):
        read_replay(wrong)
