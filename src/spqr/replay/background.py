"""A replay written by a second process, on the other core: the match hands each frame
record over a pipe as pickle bytes (binary floats, no text, no compression: a third of the
cost) and the writer process turns it into the same JSON line, deflates and writes it with
`ReplayWriter`, so the file is byte-for-byte the one the match would have written itself.
Frames go over in batches of `flush_every` (on a busy machine, waking the writer for each
frame cost more than encoding it), each batch one pickle: the keys every frame repeats go
over once a batch, not once a frame.

Loss window: the match killed outright loses the frames of its unsent batch, at most
`flush_every` - 1 as with `ReplayWriter` (the writer process reads the pipe to its end,
then ends the file, without a summary line: truncated); the
writer process killed makes the match's next frame raise `ReplayError`. Ctrl-C in a terminal
reaches the match only (the writer runs in its own session), which closes the replay.
"""

from __future__ import annotations

import contextlib
import fcntl
import io
import os
import pickle
import struct
import subprocess
import sys
from pathlib import Path
from types import TracebackType
from typing import Any, BinaryIO

from spqr.replay.errors import ReplayError
from spqr.replay.writer import FLUSH_FRAMES, ReplayWriter, open_replay

HEADER, FRAMES, SUMMARY, FLUSH, CLOSE = b"H", b"B", b"S", b"L", b"C"
"""Message kinds on the pipe: the header, a list of frames and the summary records
(`plain_pickle`), flush (acknowledged), close."""


PLAIN = (str, int, float)


class _PlainPickler(pickle.Pickler):
    """Pickles JSON data as JSON sees it: a str, int or float subclass (a str enum, a numpy
    float) as the plain value json would write, anything else json cannot write refused."""

    def reducer_override(self, obj: Any) -> Any:
        if any(obj is plain for plain in PLAIN):  # the reductions below name these types
            return NotImplemented
        for plain in PLAIN:  # bool, the exact types and containers never get here
            if isinstance(obj, plain):
                return plain, (plain.__str__(obj) if plain is str else plain(obj),)
        raise TypeError(f"Object of type {type(obj).__name__} is not JSON serializable")


def plain_pickle(record: dict[str, Any] | list[dict[str, Any]]) -> bytes:
    out = io.BytesIO()
    _PlainPickler(out, pickle.HIGHEST_PROTOCOL).dump(record)
    return out.getvalue()


HEAD = struct.Struct("<cI")  # kind, payload bytes
ACK = b"k"


class BackgroundReplayWriter:
    """`ReplayWriter`'s interface, the writing done by a child process."""

    def __init__(self, path: str | Path, header: dict[str, Any],
                 flush_every: int = FLUSH_FRAMES) -> None:
        if flush_every < 1:
            raise ReplayError(f"flush_every {flush_every}: expected at least 1 frame")
        self.path = Path(path)
        self.flush_every = flush_every
        self.frames = 0
        file = open_replay(self.path)  # a bad path fails here, in the match's process
        try:
            self._process = subprocess.Popen(
                [sys.executable, "-m", "spqr.replay.background", str(file.fileno()),
                 str(flush_every), str(self.path)],
                stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                pass_fds=(file.fileno(),), bufsize=0, start_new_session=True)
        except OSError as err:
            raise ReplayError(f"{self.path}: cannot start the replay writer: {err}") from None
        finally:
            file.close()
        self._pipe = self._process.stdin.fileno()
        _widen(self._pipe)
        self._closed = False
        self._batch = bytearray()  # messages not yet handed over (a wake-up per frame costs)
        self._frames: list[dict[str, Any]] = []  # not yet pickled (records are never changed)
        self._send(HEADER, plain_pickle(header))

    def frame(self, record: dict[str, Any]) -> None:
        self._frames.append(record)
        self.frames += 1
        if len(self._frames) >= self.flush_every:
            self._send_batch()

    def summary(self, record: dict[str, Any]) -> None:
        self._send(SUMMARY, plain_pickle(record))

    def flush(self) -> None:
        """Every frame so far written to the file (waits for the writer)."""
        self._send(FLUSH, b"")
        if self._process.stdout.read(1) != ACK:
            self._failed()

    def close(self) -> None:
        """The file finished by the writer process; a second call does nothing."""
        if self._closed:
            return
        self._closed = True
        try:
            self._send(CLOSE, b"")
        finally:
            self._process.stdin.close()
            self._process.wait()
        if self._process.returncode != 0:
            self._failed()

    def _send(self, kind: bytes, payload: bytes) -> None:
        self._pack_frames()
        self._batch += HEAD.pack(kind, len(payload))
        self._batch += payload
        self._send_batch()

    def _pack_frames(self) -> None:
        if self._frames:
            payload = plain_pickle(self._frames)
            self._frames = []
            self._batch += HEAD.pack(FRAMES, len(payload))
            self._batch += payload

    def _send_batch(self) -> None:
        self._pack_frames()
        data, self._batch = memoryview(self._batch), bytearray()
        try:
            while data:
                data = data[os.write(self._pipe, data):]
        except OSError:
            self._failed()

    def _failed(self) -> None:
        self._process.kill()
        self._process.wait()
        error = self._process.stderr.read().decode("utf-8", "replace").strip()
        last = error.splitlines()[-1] if error else f"exit status {self._process.returncode}"
        raise ReplayError(f"{self.path}: the replay writer process failed: {last}")

    def __enter__(self) -> BackgroundReplayWriter:
        return self

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        self.close()


PIPE_BYTES = 1 << 20
"""The pipe's buffer (Linux allows 1 MiB unprivileged): a few hundred frames, so the match
goes on while the writer process starts (~0.3-0.5 s: importing numpy) instead of waiting."""


def _widen(pipe: int) -> None:
    with contextlib.suppress(AttributeError, OSError):  # not Linux, or a lower limit: default
        fcntl.fcntl(pipe, fcntl.F_SETPIPE_SZ, PIPE_BYTES)


def _read(source: BinaryIO, n: int) -> bytes:
    data = source.read(n) if n else b""
    return data if data is not None else b""


def serve(source: BinaryIO, acks: BinaryIO, file: BinaryIO, flush_every: int, path: str) -> None:
    """The writer process's loop: messages from `source` into the replay `file` until close,
    or until the pipe ends (the match is gone: the file is ended without a summary)."""
    head = _read(source, HEAD.size)
    kind, size = HEAD.unpack(head)
    writer = ReplayWriter(path, pickle.loads(_read(source, size)), flush_every, file=file)
    try:
        while len(head := _read(source, HEAD.size)) == HEAD.size:
            kind, size = HEAD.unpack(head)
            payload = _read(source, size)
            if len(payload) < size or kind == CLOSE:
                break
            if kind == FRAMES:
                for record in pickle.loads(payload):
                    writer.frame(record)
            elif kind == SUMMARY:
                writer.summary(pickle.loads(payload))
            elif kind == FLUSH:
                writer.flush()
                acks.write(ACK)
                acks.flush()
    finally:
        writer.close()


def main(argv: list[str]) -> None:
    fd, flush_every, path = int(argv[0]), int(argv[1]), argv[2]
    serve(sys.stdin.buffer, sys.stdout.buffer, os.fdopen(fd, "wb"), flush_every, path)


if __name__ == "__main__":
    main(sys.argv[1:])
