"""A replay written by a second process is the one the match would have written itself, and
a crash of either process is bounded as docs/replay.md says."""

import signal
import subprocess
import sys
import time
from enum import Enum

import numpy as np
import pytest

from spqr.replay import ReplayError, ReplayWriter, read_replay
from spqr.replay.background import BackgroundReplayWriter
from spqr.replay.writer import FLUSH_FRAMES


class Kind(str, Enum):
    KICK = "kick"


def records(n):
    """Frames with what match records hold: ints, rounded floats, None, nested lists and
    dicts, non-ASCII text, and values that are not plain Python (a numpy float, a str enum)."""
    return [{"frame": k, "time": round(k / 30.0, 3), "truth": {"ball": [k * 1.5, -k, None]},
             "robots": [{"motion": Kind.KICK, "walk": [k, 0, 0.25], "penalized": k % 2 == 0}],
             "events": [{"detail": "striker → supporter"}], "g": np.float64(k / 7.0)}
            for k in range(n)]


def write(writer, path, n, **kwargs):
    with writer(path, {"seed": 7, "teams": ["red", "blue"]}, **kwargs) as w:
        for record in records(n):
            w.frame(record)
        w.summary({"score": {"red": 1, "blue": 0}, "frames": n})


def test_same_records_same_bytes_as_the_match_writing_them(tmp_path):
    write(ReplayWriter, tmp_path / "inline.jsonl.gz", 95, flush_every=7)
    write(BackgroundReplayWriter, tmp_path / "process.jsonl.gz", 95, flush_every=7)
    inline = (tmp_path / "inline.jsonl.gz").read_bytes()
    assert (tmp_path / "process.jsonl.gz").read_bytes() == inline
    r = read_replay(tmp_path / "process.jsonl.gz")
    assert len(r.frames) == 95 and r.summary["frames"] == 95 and not r.truncated
    assert r.frames[9]["robots"][0]["motion"] == "kick" and r.frames[14]["g"] == 2.0


def test_flush_waits_until_the_file_holds_every_frame(tmp_path):
    path = tmp_path / "live.jsonl.gz"
    w = BackgroundReplayWriter(path, {"seed": 1}, flush_every=1000)
    for record in records(12):
        w.frame(record)
    w.flush()
    r = read_replay(path)
    assert [f["frame"] for f in r.frames] == list(range(12)) and r.truncated
    w.summary({"frames": 12})
    w.close()
    assert read_replay(path).summary == {"type": "summary", "frames": 12}


def test_a_killed_match_loses_at_most_its_unsent_batch(tmp_path):
    """SIGKILL the match's process: the writer process reads the pipe to its end and ends the
    file; every frame of the batches handed over (all but the last 200 % FLUSH_FRAMES) reads
    back, without a summary (truncated)."""
    path = tmp_path / "killed.jsonl.gz"
    script = f"""
from spqr.replay.background import BackgroundReplayWriter
from spqr.replay.writer import FLUSH_FRAMES
w = BackgroundReplayWriter({str(path)!r}, {{"seed": 3}})
for k in range(200):
    w.frame({{"frame": k, "pad": "x" * 300}})
print(w._process.pid, flush=True)
import time
time.sleep(60)
"""
    match = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True)
    try:
        writer_pid = int(match.stdout.readline())
    finally:
        match.send_signal(signal.SIGKILL)
        match.wait(timeout=30)
    deadline = time.monotonic() + 30
    while time.monotonic() < deadline and _alive(writer_pid):
        time.sleep(0.05)
    r = read_replay(path)
    assert [f["frame"] for f in r.frames] == list(range(200 - 200 % FLUSH_FRAMES))
    assert r.truncated and r.summary is None and "did not finish" in r.problem


def _alive(pid):
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().split(")")[-1].split()[0] != "Z"
    except FileNotFoundError:
        return False


def test_a_dead_writer_process_is_a_clear_error(tmp_path):
    w = BackgroundReplayWriter(tmp_path / "m.jsonl.gz", {"seed": 1})
    w._process.kill()
    w._process.wait()
    with pytest.raises(ReplayError, match="replay writer process failed"):
        for record in records(100):
            w.frame(record)


def test_an_unwritable_path_fails_in_the_match_process(tmp_path):
    (tmp_path / "taken").write_text("a file, not a folder")
    with pytest.raises(ReplayError, match="cannot write replay"):
        BackgroundReplayWriter(tmp_path / "taken" / "m.jsonl.gz", {"seed": 1})
