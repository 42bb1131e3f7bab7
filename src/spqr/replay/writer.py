"""Replay writer: one gzip member of JSON Lines, encoded frame by frame, deflated and flushed
to the operating system in batches.

A sync flush per frame cost ~150 µs (more than the simulation of the frame), so frames are
flushed every `flush_every` frames (`FLUSH_FRAMES`: one second of match). Their lines are
deflated together at the flush: deflate's output does not depend on how its input is cut
(the same bytes), and one call a second keeps its ~200 KB of tables out of the cache in the
other frames (~5-9 µs a baseline frame in the match). The loss window
on a crash is bounded: an exception in the match closes the writer and loses nothing; a
process killed outright (SIGKILL, power cut) loses at most the frames since the last flush,
`flush_every` - 1 of them, and `read_replay` reads back every frame before that. The bytes
depend only on the records (no time stamp or file name in the gzip header), so a seed's
replay is byte-for-byte the same on every run.
"""

from __future__ import annotations

import json
import zlib
from pathlib import Path
from types import TracebackType
from typing import Any, BinaryIO

import spqr
from spqr.replay.errors import ReplayError
from spqr.replay.format import FORMAT_VERSION, FRAME, HEADER, SUMMARY

FLUSH_FRAMES = 30
"""Frames between two flushes (30 cognition frames: 1 s of match), the most a kill loses."""
COMPRESS_LEVEL = 1  # deflate level: 1 costs ~30 % less time than 3 for ~10 % more bytes
GZIP_WBITS = 31  # zlib's gzip wrapper: header with mtime 0 and no file name, CRC trailer

_encode_chunks = json.encoder.c_make_encoder(  # what JSONEncoder.encode builds at every call
    None, json.JSONEncoder().default, json.encoder.encode_basestring_ascii, None, ":", ",",
    False, False, True)


def _encode(record: dict[str, Any]) -> str:
    """The record's JSON text, as `json.dumps(record, separators=(",", ":"))` writes it."""
    return "".join(_encode_chunks(record, 0))


def open_replay(path: Path) -> BinaryIO:
    """The replay file at `path`, created (with its folder) for writing."""
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        return open(path, "wb")  # noqa: SIM115 (the writer closes it)
    except OSError as err:
        raise ReplayError(f"{path}: cannot write replay: {err.strerror}") from None


class ReplayWriter:
    """Writes one replay file; use as a context manager (or call `close`)."""

    def __init__(self, path: str | Path, header: dict[str, Any],
                 flush_every: int = FLUSH_FRAMES, file: BinaryIO | None = None) -> None:
        """`file`: write there (opened by `open_replay`) instead of opening `path`."""
        if flush_every < 1:
            raise ReplayError(f"flush_every {flush_every}: expected at least 1 frame")
        self.path = Path(path)
        self._file = file if file is not None else open_replay(self.path)
        self._deflate = zlib.compressobj(COMPRESS_LEVEL, zlib.DEFLATED, GZIP_WBITS)
        self.flush_every = flush_every
        self.frames = 0
        self._unflushed = 0
        self._lines: list[bytes] = []  # encoded, not yet deflated
        self._line({"type": HEADER, "format": FORMAT_VERSION, "spqr": spqr.__version__} | header)
        self.flush()

    def _line(self, record: dict[str, Any]) -> None:
        self._lines.append((_encode(record) + "\n").encode("utf-8"))

    def _deflate_lines(self) -> None:
        if self._lines:
            data = self._deflate.compress(b"".join(self._lines))
            self._lines.clear()
            if data:
                self._file.write(data)

    def frame(self, record: dict[str, Any]) -> None:
        self._line({"type": FRAME} | record)
        self.frames += 1
        self._unflushed += 1
        if self._unflushed >= self.flush_every:
            self.flush()

    def summary(self, record: dict[str, Any]) -> None:
        self._line({"type": SUMMARY} | record)
        self.flush()

    def flush(self) -> None:
        """Everything written so far to the operating system, readable by `read_replay`."""
        self._deflate_lines()
        self._file.write(self._deflate.flush(zlib.Z_SYNC_FLUSH))
        self._file.flush()
        self._unflushed = 0

    def close(self) -> None:
        """End the gzip member (deflate end and CRC trailer); a second call does nothing."""
        if self._file.closed:
            return
        try:
            self._deflate_lines()
            self._file.write(self._deflate.flush(zlib.Z_FINISH))
        finally:
            self._file.close()

    def __enter__(self) -> ReplayWriter:
        return self

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        self.close()
