"""The viewer's HTTP server: standard library, threaded, bound to 127.0.0.1. It serves the
static pages shipped in `spqr/viewer/static/` (nothing outside that folder), a match's frames
on demand (`/api/match`, `/api/frames?start=&count=`), news of a live match as server-sent
events (`/api/live`) and the plan debugger's data (`/api/plan`)."""

from __future__ import annotations

import errno
import json
import sys
import threading
from http import HTTPStatus
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path
from typing import Any
from urllib.parse import parse_qs, unquote, urlsplit

from spqr.viewer.errors import ViewerError
from spqr.viewer.frames import FrameSource
from spqr.viewer.live import LiveFrames

STATIC = Path(__file__).parent / "static"
TYPES = {".html": "text/html; charset=utf-8", ".js": "text/javascript; charset=utf-8",
         ".css": "text/css; charset=utf-8", ".png": "image/png", ".svg": "image/svg+xml"}
HOST = "127.0.0.1"
LOCAL_NAMES = ("127.0.0.1", "localhost")
LIVE_POLL = 0.5       # seconds an SSE stream waits for news before checking for shutdown
LIVE_PERIOD = 0.05    # at most 20 news messages a second: the page draws the newest frame


def static_file(url_path: str) -> Path | None:
    """The shipped file a URL path names, or None if it names anything else (`..`, absolute
    paths, encoded separators, symlinks out of the folder, directories)."""
    rel = unquote(url_path).lstrip("/") or "index.html"
    if "\\" in rel or "\0" in rel or any(part in ("", ".", "..") for part in rel.split("/")):
        return None
    path = (STATIC / rel).resolve()
    root = STATIC.resolve()
    if root not in path.parents or not path.is_file():
        return None
    return path


class ViewerServer(ThreadingHTTPServer):
    """Serves one match (a replay or a live one) and/or one plan debug session."""

    daemon_threads = True

    def __init__(self, match: FrameSource | None = None, plan: dict[str, Any] | None = None,
                 port: int = 0) -> None:
        self.match, self.plan = match, plan
        self.closing = threading.Event()
        try:
            super().__init__((HOST, port), Handler)
        except OSError as err:
            if err.errno == errno.EADDRINUSE:
                raise ViewerError(f"port {port} is in use on {HOST}: choose another with --port "
                                  "(0 picks a free one)") from None
            raise ViewerError(f"cannot listen on {HOST}:{port}: {err.strerror}") from None

    def handle_error(self, request: Any, client_address: Any) -> None:
        """A browser that closes its connection (a tab shut, a reload mid-request) is not an
        error: the base class would print a traceback into the user's terminal. Anything
        else is still reported."""
        if isinstance(sys.exc_info()[1], ConnectionError):
            return
        super().handle_error(request, client_address)

    @property
    def url(self) -> str:
        page = "plan.html" if self.plan and not self.match else "index.html"
        return f"http://{HOST}:{self.server_address[1]}/{page}"

    def start(self) -> threading.Thread:
        """Serve in a background thread (tests, live mode); `stop` ends it."""
        thread = threading.Thread(target=self.serve_forever, name="spqr-viewer", daemon=True)
        thread.start()
        return thread

    def stop(self) -> None:
        self.closing.set()
        self.shutdown()
        self.server_close()


class Handler(BaseHTTPRequestHandler):
    server: ViewerServer
    protocol_version = "HTTP/1.1"

    def log_message(self, format: str, *args: Any) -> None:  # noqa: A002 - the base's name
        """Quiet: the terminal shows the URL, not every request."""

    def do_GET(self) -> None:  # noqa: N802 - the base's name
        if not self._local_host():
            self._send(HTTPStatus.FORBIDDEN, b"forbidden host\n", "text/plain; charset=utf-8")
            return
        url = urlsplit(self.path)
        query = {k: v[-1] for k, v in parse_qs(url.query).items()}
        routes = {"/api/match": self._match, "/api/frames": self._frames,
                  "/api/live": self._live, "/api/plan": self._plan}
        route = routes.get(url.path)
        if route is not None:
            route(query)
            return
        path = static_file(url.path)
        if path is None:
            self._send(HTTPStatus.NOT_FOUND, b"not found\n", "text/plain; charset=utf-8")
            return
        self._send(HTTPStatus.OK, path.read_bytes(), TYPES.get(path.suffix, "application/octet-stream"))

    def _local_host(self) -> bool:
        """Only pages addressed to this machine: a web page whose name was made to point
        at 127.0.0.1 (DNS rebinding) sends its own host name and gets nothing."""
        port = self.server.server_address[1]
        return self.headers.get("Host", "") in {f"{name}:{port}" for name in LOCAL_NAMES}

    def _send(self, status: HTTPStatus, body: bytes, kind: str) -> None:
        self.send_response(status)
        self.send_header("Content-Type", kind)
        self.send_header("Content-Length", str(len(body)))
        self.send_header("Cache-Control", "no-store")
        self.end_headers()
        self.wfile.write(body)

    def _json(self, value: Any, status: HTTPStatus = HTTPStatus.OK) -> None:
        self._send(status, json.dumps(value, separators=(",", ":")).encode(), "application/json")

    def _missing(self, what: str) -> None:
        self._json({"error": f"this viewer has no {what}"}, HTTPStatus.NOT_FOUND)

    def _match(self, _query: dict[str, str]) -> None:
        if self.server.match is None:
            return self._missing("match")
        self._json(self.server.match.meta())

    def _frames(self, query: dict[str, str]) -> None:
        if self.server.match is None:
            return self._missing("match")
        try:
            start, count = int(query.get("start", "0")), int(query.get("count", "1"))
        except ValueError:
            return self._json({"error": "start and count are integers"}, HTTPStatus.BAD_REQUEST)
        self._send(HTTPStatus.OK, self.server.match.batch(start, count), "application/json")

    def _plan(self, _query: dict[str, str]) -> None:
        if self.server.plan is None:
            return self._missing("plan log")
        self._json(self.server.plan)

    def _live(self, _query: dict[str, str]) -> None:
        """Server-sent events: a `news` message whenever frames arrive, until the match ends."""
        feed = self.server.match
        if not isinstance(feed, LiveFrames):
            return self._missing("live match")
        self.send_response(HTTPStatus.OK)
        self.send_header("Content-Type", "text/event-stream")
        self.send_header("Cache-Control", "no-store")
        self.send_header("Connection", "close")
        self.end_headers()
        self.close_connection = True
        seen, events = -1, 0
        try:
            while not self.server.closing.is_set():
                count = feed.wait(seen, LIVE_POLL)
                if count == seen and not feed.finished:
                    self.wfile.write(b": idle\n\n")    # a comment: detects closed pages
                    self.wfile.flush()
                    continue
                news = feed.news(events)
                seen, events = news["frames"], events + len(news["events"])
                self.wfile.write(b"event: news\ndata: " + json.dumps(news).encode() + b"\n\n")
                self.wfile.flush()
                if news["finished"]:
                    return
                self.server.closing.wait(LIVE_PERIOD)
        except (BrokenPipeError, ConnectionResetError):
            return
