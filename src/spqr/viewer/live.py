"""Frames of a match as it runs (`spqr match --view`): `push` is the match's `on_frame`
callback; the server reads frames by index like a replay and streams news to the page as
server-sent events. Frames are kept (encoded, as in a replay) so the page can seek back."""

from __future__ import annotations

import json
import threading
from typing import Any

import spqr
from spqr.replay.format import FORMAT_VERSION, FRAME, HEADER
from spqr.viewer.frames import MAX_BATCH, event_marks


class LiveFrames:
    """A growing list of frames shared between the match thread and the server's threads."""

    def __init__(self, header: dict[str, Any], name: str = "live match") -> None:
        self.header = {"type": HEADER, "format": FORMAT_VERSION, "spqr": spqr.__version__} | header
        self.name = name
        self.summary: dict[str, Any] | None = None
        self.events: list[dict[str, Any]] = []
        self._lines: list[bytes] = []
        self._changed = threading.Condition()

    def push(self, record: dict[str, Any]) -> None:
        """Add one frame record (the match's `on_frame`)."""
        line = json.dumps({"type": FRAME} | record, separators=(",", ":")).encode()
        with self._changed:
            self.events.extend(event_marks(len(self._lines), record))
            self._lines.append(line)
            self._changed.notify_all()

    def finish(self, summary: dict[str, Any]) -> None:
        """The match is over: the page shows the final state and stops following."""
        with self._changed:
            self.summary = summary
            self._changed.notify_all()

    @property
    def finished(self) -> bool:
        return self.summary is not None

    def wait(self, seen: int, timeout: float) -> int:
        """Block until there are more than `seen` frames or the match ended (or `timeout` s)."""
        with self._changed:
            self._changed.wait_for(lambda: len(self._lines) > seen or self.finished, timeout)
            return len(self._lines)

    def count(self) -> int:
        return len(self._lines)

    def batch(self, start: int, count: int) -> bytes:
        with self._changed:
            lines = self._lines[max(0, start):max(0, start) + max(0, min(count, MAX_BATCH))]
        return b"[" + b",".join(lines) + b"]"

    def news(self, seen_events: int) -> dict[str, Any]:
        """What the page needs after a change: frame count, the newest frame, new events."""
        with self._changed:
            count = len(self._lines)
            latest = json.loads(self._lines[-1]) if count else None
            return {"frames": count, "latest": latest, "events": self.events[seen_events:],
                    "finished": self.finished, "summary": self.summary}

    def meta(self) -> dict[str, Any]:
        with self._changed:
            return {"kind": "replay", "name": self.name, "header": self.header,
                    "frames": len(self._lines), "summary": self.summary,
                    "events": list(self.events), "truncated": False, "problem": "",
                    "live": not self.finished}
