"""The viewer on a 20-minute replay: time to open it (index built, ready to serve) and to seek
(one chunk of 256 frames over HTTP, and from a seek call in Chromium to the frame drawn),
each beside reading the whole replay with `read_replay`, measured in the same run.
The replay is the heaviest kind: spqr against spqr, every robot recording its particles,
plan, marking and team messages. Run: python -m benchmarks viewer. SPQR_VIEWER_REPLAY=path
reuses a replay instead of playing a new 2 x 10 minute match (a few minutes)."""

from __future__ import annotations

import os
import random
import tempfile
import time
import urllib.request
from pathlib import Path

from benchmarks.common import Figure, measure, report
from spqr.experiments.match import Match, MatchConfig
from spqr.replay import read_replay
from spqr.viewer import ReplayFrames, ViewerServer
from spqr.viewer.browser import CHROMIUM, launch

SEED = 1
SEEKS = 40
CHUNK = 256          # frames the page asks for when it lands on an uncached part


def replay_file(folder: Path) -> Path:
    given = os.environ.get("SPQR_VIEWER_REPLAY")
    if given:
        return Path(given)
    path = folder / "full.jsonl.gz"
    Match(MatchConfig(seed=SEED, out=path, teams=("spqr", "spqr"))).run()   # 2 halves of 600 s
    return path


def http_seek(server: ViewerServer, targets: list[int]) -> float:
    """Median seconds to fetch the chunk around a random frame, as the page does."""
    base = f"http://127.0.0.1:{server.server_address[1]}"
    samples = []
    for k in targets:
        start = time.perf_counter()
        urllib.request.urlopen(f"{base}/api/frames?start={k - k % CHUNK}&count={CHUNK}").read()
        samples.append(time.perf_counter() - start)
    return sorted(samples)[len(samples) // 2]


def in_browser(server: ViewerServer, targets: list[int]) -> tuple[float, float] | None:
    """In Chromium: seconds from navigation to the first frame drawn (the page's share of
    opening), and the median from `viewer.seek(k)` to frame k drawn. None without Chromium."""
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        return None
    if not CHROMIUM.exists():
        return None
    with sync_playwright() as p:
        browser = launch(p)
        page = browser.new_page()
        start = time.perf_counter()
        page.goto(server.url)
        page.wait_for_function("document.body.dataset.frame === '0'", timeout=30_000)
        loaded = time.perf_counter() - start
        samples = [page.evaluate("""async (k) => { const t = performance.now();
            await viewer.seek(k); return (performance.now() - t) / 1000; }""", k) for k in targets]
        browser.close()
    return loaded, sorted(samples)[len(samples) // 2]


def main() -> None:
    with tempfile.TemporaryDirectory() as folder:
        path = replay_file(Path(folder))
        frames = ReplayFrames(path)
        whole = measure(lambda: read_replay(path), repeats=3, warmup=0)
        opened = measure(lambda: ReplayFrames(path), repeats=3, warmup=0)
        rng = random.Random(SEED)
        targets = [rng.randrange(frames.count()) for _ in range(SEEKS)]
        server = ViewerServer(match=frames)
        server.start()
        try:
            http = http_seek(server, targets)
            browser = in_browser(server, targets)
        finally:
            server.stop()
        figures = [
            Figure("open a 20-minute replay (index, ready to serve)", opened.median, "s",
                   "read_replay, whole file", whole.median,
                   {"min": opened.min, "max": opened.max}, target="< 2 s"),
            Figure("seek: one 256-frame chunk over HTTP", http, "s",
                   "read_replay, whole file", whole.median, target="instant (< 0.1 s)"),
        ]
        if browser is not None:
            loaded, drawn = browser
            figures += [
                Figure("open, page in Chromium: navigation to first frame drawn", loaded, "s",
                       "read_replay, whole file", whole.median, target="with the index < 2 s"),
                Figure("seek in Chromium: seek call to frame drawn", drawn, "s",
                       "read_replay, whole file", whole.median, target="instant (< 0.1 s)"),
            ]
        extra = {"frames": frames.count(), "replay_bytes": path.stat().st_size,
                 "decompressed_bytes": frames.text_bytes,
                 "browser": browser is not None}
        report("viewer", figures, seed=SEED, extra=extra)


if __name__ == "__main__":
    main()
