"""The execution log: one JSON object per line, stable format `spqr-pnp-log` version 1.

Records (documented in docs/pnp.md, "Execution log"):

- `header`: written when a plan (or a sub-plan) starts: `plan` (path, `parent/child` for
  sub-plans), `name`, `places` and `transitions` (`[id, label]`), `marking`, `time`.
- `tick`: one per tick of that plan: `tick`, `time`, `marking` (place id → tokens, non-zero
  only), `fired` (transition ids in firing order), `events` (`[action, function]` calls made:
  start/end/interrupt/fail/resume), `guards` (atom → value as sampled this tick), `status`.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path
from typing import IO, TYPE_CHECKING

from .errors import LogError

if TYPE_CHECKING:
    from .executor import Executor

FORMAT, VERSION = "spqr-pnp-log", 1


class ExecutionLog:
    """Writes log records to a text stream, one JSON object per line."""

    def __init__(self, stream: IO[str]) -> None:
        self.stream = stream

    @classmethod
    def open(cls, path: str | Path) -> ExecutionLog:
        # line-buffered: a crash loses no finished record; closed by close()
        return cls(open(path, "w", encoding="utf-8", buffering=1))  # noqa: SIM115

    def close(self) -> None:
        self.stream.close()

    def write(self, record: dict) -> None:
        self.stream.write(json.dumps(record, separators=(",", ":")) + "\n")

    def header(self, executor: Executor) -> None:
        plan = executor.plan
        self.write({
            "type": "header", "format": FORMAT, "version": VERSION, "plan": executor.path,
            "name": plan.name, "time": executor.clock(),
            "places": [[p.id, p.label] for p in plan.net.places.values()],
            "transitions": [[t.id, t.label] for t in plan.net.transitions.values()],
            "marking": executor.marked(),
        })

    def tick(self, executor: Executor, fired: Sequence, guards: dict[str, bool]) -> None:
        self.write({
            "type": "tick", "plan": executor.path, "tick": executor.ticks,
            "time": executor.clock(), "marking": executor.marked(),
            "fired": [t.id for t in fired], "events": [list(e) for e in executor.take_events()],
            "guards": dict(guards), "status": executor.status.value,
        })


def read_log(path: str | Path) -> list[dict]:
    """All records of a log file; LogError (with the line) if it is not a spqr-pnp-log."""
    path = Path(path)
    try:
        lines = path.read_text(encoding="utf-8").splitlines()
    except OSError as err:
        raise LogError(f"cannot read: {err.strerror}", str(path)) from None
    records = []
    for number, line in enumerate(lines, 1):
        if not line.strip():
            continue
        try:
            record = json.loads(line)
        except json.JSONDecodeError as err:
            raise LogError(f"not JSON: {err.msg}", str(path), number) from None
        if not isinstance(record, dict) or record.get("type") not in ("header", "tick"):
            raise LogError("record without type header/tick", str(path), number)
        if record["type"] == "header" and (record.get("format") != FORMAT
                                           or record.get("version") != VERSION):
            raise LogError(f"not a {FORMAT} version {VERSION} log", str(path), number)
        records.append(record)
    if not records or records[0]["type"] != "header":
        raise LogError("log does not start with a header record", str(path), 1)
    return records
