"""What `spqr view` and `spqr match --view` do, kept out of the CLI module: open the input,
start the server, print its URL, serve until Ctrl-C."""

from __future__ import annotations

import contextlib
import webbrowser
from collections.abc import Callable
from pathlib import Path
from typing import Any

from spqr.deliberation.soccer.library import PLANS_DIR
from spqr.viewer.errors import ViewerError
from spqr.viewer.frames import ReplayFrames
from spqr.viewer.live import LiveFrames
from spqr.viewer.plan import plan_debug
from spqr.viewer.server import ViewerServer

Say = Callable[[str], None]
_PLAN_LOG = b'{"type":"header","format":"spqr-pnp-log"'


def _starts_with(path: Path, prefix: bytes) -> bool:
    try:
        with path.open("rb") as f:
            return f.read(len(prefix)) == prefix
    except OSError:
        return False


def open_viewer(path: Path, plans: list[Path], port: int, say: Say) -> ViewerServer:
    """A server for a replay, or for a plan log: on the PNML files given, else on the team's
    plans (`deliberation/plans/`, what a match's plan logs were written by)."""
    if plans:
        return ViewerServer(plan=plan_debug(path, plans), port=port)
    if _starts_with(path, _PLAN_LOG):
        debug = plan_debug(path, sorted(PLANS_DIR.glob("*.pnml")))
        if not debug["plans"]:
            raise ViewerError(f"{path}: its plans ({', '.join(debug['without_pnml'])}) are not the "
                              "team's: give their nets with --plan FILE.pnml")
        return ViewerServer(plan=debug, port=port)
    frames = ReplayFrames(path)
    if frames.truncated:
        say(f"warning: {path} is truncated ({frames.problem}); showing its "
            f"{frames.count()} complete frames")
    return ViewerServer(match=frames, port=port)


def serve(server: ViewerServer, open_browser: bool, say: Say) -> None:
    """Print the URL and serve until interrupted."""
    say(f"viewer at {server.url}  (Ctrl-C to stop)")
    if open_browser:
        webbrowser.open(server.url)
    try:
        with contextlib.suppress(KeyboardInterrupt):  # Ctrl-C is how the user stops it
            server.serve_forever()
    finally:
        server.server_close()


def live_match(game: Any, port: int, open_browser: bool, say: Say,
               run: Callable[[Callable[[dict[str, Any]], None]], Any]) -> Any:
    """Play a match while serving it live; keep serving after the end until Ctrl-C.
    `run(on_frame)` plays the match and returns its result (the CLI keeps its progress bar)."""
    feed = LiveFrames(game.header(), name=f"live: seed {game.config.seed}")
    server = ViewerServer(match=feed, port=port)
    server.start()
    say(f"live viewer at {server.url}")
    if open_browser:
        webbrowser.open(server.url)
    try:
        result = run(feed.push)
    except BaseException:
        server.stop()
        raise
    feed.finish({"type": "summary", "score": result.score, "stats": result.stats.rows(),
                 "frames": result.frames})
    return result, server


def hold(server: ViewerServer, say: Say) -> None:
    """After a live match: keep the page up (seek, replay) until Ctrl-C."""
    say(f"match over; the viewer stays at {server.url} (Ctrl-C to stop)")
    try:
        with contextlib.suppress(KeyboardInterrupt):
            server.closing.wait()
    finally:
        server.stop()
