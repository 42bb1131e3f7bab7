"""Live mode: a real match streams its frames to the page as it runs (server-sent events),
in-process with the page in Chromium, and through `spqr match --view`."""

import json
import os
import signal
import subprocess
import sys
import threading
import time
import urllib.request
from pathlib import Path

import pytest

from spqr.experiments.match import Match, MatchConfig
from spqr.viewer import LiveFrames, ViewerServer

ORANGE = (255, 140, 0)


@pytest.fixture
def live(tmp_path):
    """A match held after its first frame until `release` is set, served live."""
    game = Match(MatchConfig(seed=4, half_duration=4, halves=1, out=tmp_path / "live.jsonl.gz"))
    feed = LiveFrames(game.header())
    server = ViewerServer(match=feed)
    server.start()
    release = threading.Event()

    def on_frame(record):
        feed.push(record)
        if record["frame"] == 0:
            release.wait(60)

    def play():
        result = game.run(on_frame=on_frame)
        feed.finish({"type": "summary", "score": result.score, "frames": result.frames})

    thread = threading.Thread(target=play, daemon=True)
    thread.start()
    yield server, feed, release
    release.set()
    thread.join(60)
    server.stop()


def test_the_page_follows_the_match_as_it_runs_and_can_seek_back(open_page, live):
    server, feed, release = live
    page = open_page(server.url)
    page.wait_for_function("document.body.dataset.liveFrames === '1' && document.body.dataset.frame === '0'")
    assert page.locator("#status").text_content() == "live"
    release.set()
    page.wait_for_function("document.body.dataset.liveFinished === 'true'")
    total = feed.count()
    assert page.evaluate("document.body.dataset.liveFrames") == str(total)
    page.wait_for_function(f"document.body.dataset.frame === '{total - 1}'")   # following
    assert page.locator("#status").text_content() == "final"
    ball = json.loads(feed.batch(total - 1, 1))[0]["truth"]["ball"]
    color = page.evaluate("""([x, y]) => { const [u, v] = viewer.toPixel(x, y);
        return Array.from(document.getElementById('field').getContext('2d')
            .getImageData(Math.floor(u), Math.floor(v), 1, 1).data.slice(0, 3)); }""", ball[:2])
    assert all(abs(a - b) <= 12 for a, b in zip(color, ORANGE, strict=True))
    page.keyboard.press("Home")
    page.wait_for_function("document.body.dataset.frame === '0'")


def test_spqr_match_view_serves_the_match_live_and_stays_up_after_it(tmp_path):
    spqr = Path(sys.executable).parent / "spqr"
    env = {**os.environ, "COLUMNS": "200"}
    proc = subprocess.Popen([str(spqr), "match", "--seed", "2", "--duration", "2", "--halves", "1",
                             "--view", "--port", "0", "--json", "--out", str(tmp_path / "m.jsonl.gz")],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    try:
        line = proc.stderr.readline()              # stdout is kept for the JSON summary
        assert "live viewer at http://127.0.0.1:" in line, line
        base = line.split("at ", 1)[1].split()[0].rsplit("/", 1)[0]
        deadline = time.monotonic() + 120
        while True:
            meta = json.load(urllib.request.urlopen(f"{base}/api/match", timeout=10))
            if not meta["live"] or time.monotonic() > deadline:
                break
            time.sleep(0.2)
        assert not meta["live"] and meta["summary"]["frames"] == meta["frames"] > 0
        frames = json.load(urllib.request.urlopen(f"{base}/api/frames?start=0&count=2", timeout=10))
        assert [f["frame"] for f in frames] == [0, 1]
    finally:
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=30)
    assert proc.returncode == 0, err
    assert json.loads(out)["frames"] == meta["frames"]
    assert "the viewer stays at" in err
