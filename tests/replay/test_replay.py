"""Replays round-trip, and a crash mid-match leaves every complete frame readable."""

import gzip
import json
import zlib

import pytest

import spqr
from spqr.replay import ReplayError, ReplayWriter, read_replay
from spqr.replay.format import FORMAT_VERSION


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


def test_frames_reach_the_file_in_batches_while_the_writer_is_open(tmp_path):
    """An open writer (a crash now) has flushed every whole batch of `flush_every` frames."""
    path = tmp_path / "live.jsonl.gz"
    w = ReplayWriter(path, {"seed": 1}, flush_every=4)
    for k in range(10):
        w.frame({"frame": k})
    r = read_replay(path)
    assert [f["frame"] for f in r.frames] == list(range(8)) and r.truncated
    w.flush()
    assert len(read_replay(path).frames) == 10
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


def test_a_cut_anywhere_reads_back_a_prefix_of_the_frames(tmp_path):
    """Every cut of a flushed replay reads the frames before it, more the later it falls."""
    path = tmp_path / "m.jsonl.gz"
    with ReplayWriter(path, {"seed": 7}, flush_every=1) as w:
        header_bytes = path.stat().st_size  # the header is flushed at once
        for k in range(40):
            w.frame({"frame": k, "truth": {"ball": [k, -k]}})
    data = path.read_bytes()
    cut = tmp_path / "cut.jsonl.gz"
    counts = []
    for end in range(header_bytes, len(data), 7):
        cut.write_bytes(data[:end])
        r = read_replay(cut)
        assert r.truncated and [f["frame"] for f in r.frames] == list(range(len(r.frames)))
        counts.append(len(r.frames))
    assert counts == sorted(counts) and counts[-1] >= 39


def test_a_killed_match_leaves_a_replay_that_reads_back(tmp_path):
    """SIGKILL a process in the middle of writing a replay: every frame up to its last
    flush (at most FLUSH_FRAMES - 1 lost) reads back, and the reader says it was cut off."""
    import signal
    import subprocess
    import sys

    from spqr.replay.writer import FLUSH_FRAMES

    path = tmp_path / "killed.jsonl.gz"
    script = f"""
import sys
from spqr.replay import ReplayWriter
w = ReplayWriter({str(path)!r}, {{"seed": 3}})
k = 0
while True:
    w.frame({{"frame": k, "truth": {{"ball": [k, -k]}}, "pad": "x" * 300}})
    k += 1
    if k % {FLUSH_FRAMES} == 5:
        print(k, flush=True)
"""
    child = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True)
    try:
        written = [int(child.stdout.readline()) for _ in range(3)][-1]
    finally:
        child.send_signal(signal.SIGKILL)
        child.wait(timeout=30)
    r = read_replay(path)
    assert r.truncated and r.summary is None and "ends" in r.problem
    assert [f["frame"] for f in r.frames] == list(range(len(r.frames)))
    assert len(r.frames) >= written - FLUSH_FRAMES
    assert r.frames[-1]["pad"] == "x" * 300


def test_same_records_same_bytes(tmp_path):
    """No time stamp nor file name in the gzip header: a seed's replay is byte-for-byte the same."""
    write(tmp_path / "a.jsonl.gz", 30)
    write(tmp_path / "b.jsonl.gz", 30)
    assert (tmp_path / "a.jsonl.gz").read_bytes() == (tmp_path / "b.jsonl.gz").read_bytes()


def test_the_bytes_of_each_line_encoded_and_deflated_alone(tmp_path):
    """Lines deflated together at each flush give the bytes of json.dumps text deflated line
    by line and sync-flushed as often (the replay's bytes did not change with the batching)."""
    frames = [{"frame": k, "x": k / 7, "name": "é" if k % 5 else None, "on": k % 2 == 0}
              for k in range(1, 24)]
    path = tmp_path / "m.jsonl.gz"
    with ReplayWriter(path, {"seed": 7}, flush_every=4) as writer:
        for frame in frames:
            writer.frame(frame)
    header = {"type": "header", "format": FORMAT_VERSION, "spqr": spqr.__version__, "seed": 7}
    deflate = zlib.compressobj(1, zlib.DEFLATED, 31)
    expected = bytearray()
    for k, record in enumerate([header] + [{"type": "frame"} | f for f in frames]):
        expected += deflate.compress((json.dumps(record, separators=(",", ":")) + "\n").encode())
        if k % 4 == 0:
            expected += deflate.flush(zlib.Z_SYNC_FLUSH)
    expected += deflate.flush(zlib.Z_FINISH)
    assert path.read_bytes() == bytes(expected)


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
