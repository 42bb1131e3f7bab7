"""A replay opened for the viewer: decompressed once, its lines indexed by byte offset, frames
served as JSON slices without parsing them (only the header, the summary and the frames that
carry referee events are parsed). This is what lets a 20-minute replay open in well under 2 s
and seek at once: the browser asks for a few hundred frames at a time."""

from __future__ import annotations

import json
import re
import zlib
from pathlib import Path
from typing import Any, Protocol

from spqr.replay.format import FORMAT_VERSION, HEADER
from spqr.viewer.errors import ViewerError

MAX_BATCH = 1000            # frames per request: bounds the size of one response
_FRAME_PREFIX = b'{"type":"frame"'
_SUMMARY_PREFIX = b'{"type":"summary"'
_EVENTS_RE = re.compile(rb'"events":\[\{')


class FrameSource(Protocol):
    """What the server needs of a match: its description and frames by index."""

    def meta(self) -> dict[str, Any]: ...

    def count(self) -> int: ...

    def batch(self, start: int, count: int) -> bytes: ...


def event_marks(index: int, record: dict[str, Any]) -> list[dict[str, Any]]:
    """The referee events of one frame record, each tagged with the frame index (timeline)."""
    return [{"frame": index, **e} for e in record.get("events", ())]


def _decompress(path: Path) -> tuple[bytes, str]:
    """The whole text of a gzip file and, if it ends early, why (empty when complete)."""
    try:
        raw = path.read_bytes()
    except FileNotFoundError:
        raise ViewerError(f"{path}: no such replay") from None
    except OSError as err:
        raise ViewerError(f"{path}: cannot read replay: {err.strerror}") from None
    inflater = zlib.decompressobj(wbits=31)   # 31: gzip header and trailer
    try:
        text = inflater.decompress(raw) + inflater.flush()
    except zlib.error as err:
        if raw[:2] != b"\x1f\x8b":
            raise ViewerError(f"{path}: not a gzip file (a replay is gzip JSON Lines)") from None
        raise ViewerError(f"{path}: corrupt replay ({err})") from None
    return text, "" if inflater.eof else "the file ends early (cut off mid-write)"


def _line_offsets(text: bytes) -> list[int]:
    """Start offset of every line, plus the end of the last complete line."""
    offsets = [0]
    find = text.find
    pos = find(b"\n")
    while pos >= 0:
        offsets.append(pos + 1)
        pos = find(b"\n", pos + 1)
    return offsets


class ReplayFrames:
    """A replay file indexed for random access by frame number."""

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        self._text, problem = _decompress(self.path)
        offsets = _line_offsets(self._text)
        if len(offsets) < 2:
            raise ViewerError(f"{self.path}: empty or cut-off replay (no complete header line)")
        self.header = self._header(self._text[: offsets[1]])
        self.summary: dict[str, Any] | None = None
        self._starts = offsets[1:-1]      # frame lines: from line 2 to the last complete one
        last = self._text[offsets[-2]:offsets[-1]] if len(offsets) > 2 else b""
        if last.startswith(_SUMMARY_PREFIX):
            self.summary = json.loads(last)
            self._starts = self._starts[:-1]
        self._ends = [*self._starts[1:], offsets[-2] if self.summary else offsets[-1]]
        bad = next((i for i in (0, len(self._starts) - 1) if self._starts
                    and not self._text.startswith(_FRAME_PREFIX, self._starts[i])), None)
        if bad is not None:
            raise ViewerError(f"{self.path}: line {bad + 2} is not a replay frame")
        if not self._starts:
            raise ViewerError(f"{self.path}: the replay has no complete frame")
        self.problem = problem or ("" if self.summary else "no summary line: the match did not finish")
        self.events = self._events()

    def _header(self, line: bytes) -> dict[str, Any]:
        try:
            header = json.loads(line)
        except json.JSONDecodeError:
            raise ViewerError(f"{self.path}: line 1 is not JSON: not an spqr replay") from None
        if not isinstance(header, dict) or header.get("type") != HEADER:
            raise ViewerError(f"{self.path}: line 1 is not a replay header")
        if header.get("format") != FORMAT_VERSION:
            raise ViewerError(f"{self.path}: replay format {header.get('format')!r}, "
                              f"this viewer reads {FORMAT_VERSION}")
        return header

    def _events(self) -> list[dict[str, Any]]:
        """Referee events for the timeline: only lines with a non-empty `events` are parsed."""
        from bisect import bisect_right

        marks: list[dict[str, Any]] = []
        seen = -1
        for match in _EVENTS_RE.finditer(self._text, self._starts[0], self._ends[-1]):
            index = bisect_right(self._starts, match.start()) - 1
            if index != seen:
                seen = index
                marks.extend(event_marks(index, json.loads(self._line(index))))
        return marks

    def _line(self, index: int) -> bytes:
        return self._text[self._starts[index]:self._ends[index]].rstrip(b"\n")

    @property
    def truncated(self) -> bool:
        return bool(self.problem)

    def count(self) -> int:
        return len(self._starts)

    @property
    def text_bytes(self) -> int:
        """Memory held: the decompressed replay (about 1.8 kB a frame)."""
        return len(self._text)

    def frame(self, index: int) -> dict[str, Any]:
        """One frame, parsed (for Python callers and tests; the server sends raw slices)."""
        return json.loads(self._line(index))

    def batch(self, start: int, count: int) -> bytes:
        """Frames [start, start + count) as a JSON array, clipped to the replay."""
        start = max(0, start)
        stop = min(self.count(), start + max(0, min(count, MAX_BATCH)))
        return b"[" + b",".join(self._line(i) for i in range(start, stop)) + b"]"

    def meta(self) -> dict[str, Any]:
        return {"kind": "replay", "name": self.path.name, "header": self.header,
                "frames": self.count(), "summary": self.summary, "events": self.events,
                "truncated": self.truncated, "problem": self.problem, "live": False}
