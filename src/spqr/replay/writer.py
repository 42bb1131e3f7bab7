"""Replay writer: every frame is written and flushed as the match runs (a crash loses at most
the frame being written)."""

from __future__ import annotations

import gzip
import json
from pathlib import Path
from types import TracebackType
from typing import Any

import spqr
from spqr.replay.errors import ReplayError
from spqr.replay.format import FORMAT_VERSION, FRAME, HEADER, SUMMARY


class ReplayWriter:
    """Writes one replay file; use as a context manager."""

    def __init__(self, path: str | Path, header: dict[str, Any]) -> None:
        self.path = Path(path)
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            self._file = gzip.open(self.path, "wt", encoding="utf-8", compresslevel=3)
        except OSError as err:
            raise ReplayError(f"{self.path}: cannot write replay: {err.strerror}") from None
        self.frames = 0
        self._write({"type": HEADER, "format": FORMAT_VERSION, "spqr": spqr.__version__} | header)

    def _write(self, record: dict[str, Any]) -> None:
        self._file.write(json.dumps(record, separators=(",", ":")))
        self._file.write("\n")
        self._file.flush()

    def frame(self, record: dict[str, Any]) -> None:
        self._write({"type": FRAME} | record)
        self.frames += 1

    def summary(self, record: dict[str, Any]) -> None:
        self._write({"type": SUMMARY} | record)

    def close(self) -> None:
        self._file.close()

    def __enter__(self) -> ReplayWriter:
        return self

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        self.close()
