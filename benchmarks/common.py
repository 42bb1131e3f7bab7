"""Shared benchmark plumbing: same-run baselines, ratios, min/median/max, JSON results.

Every figure is printed beside its baseline measured in the same run (see BENCHMARKS.md).
"""

from __future__ import annotations

import json
import os
import platform
import statistics
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from pathlib import Path

from rich.console import Console
from rich.markup import escape
from rich.table import Table

import spqr

RESULTS_DIR = Path(__file__).parent / "results"


@dataclass(slots=True)
class Timing:
    """Seconds per call over repeated runs."""

    min: float
    median: float
    max: float

    @classmethod
    def of(cls, samples: list[float]) -> Timing:
        return cls(min(samples), statistics.median(samples), max(samples))


@dataclass(slots=True)
class Figure:
    """One measured figure beside its same-run baseline; ratio = value / baseline."""

    name: str
    value: float
    unit: str
    baseline_name: str
    baseline: float
    spread: dict[str, float] = field(default_factory=dict)
    target: str = ""

    @property
    def ratio(self) -> float:
        return self.value / self.baseline if self.baseline else float("nan")


def measure(fn: Callable[[], object], repeats: int = 7, warmup: int = 1, number: int = 1) -> Timing:
    """Time `fn` (after warm-up, e.g. numba compilation): seconds per call, `number` calls a sample."""
    for _ in range(warmup):
        fn()
    samples = []
    for _ in range(repeats):
        start = time.perf_counter()
        for _ in range(number):
            fn()
        samples.append((time.perf_counter() - start) / number)
    return Timing.of(samples)



def least_cpu(fn: Callable[[], object], repeats: int = 21) -> float:
    """Least CPU seconds of this process per call (after one warm-up call): on a shared
    machine the wall clock follows the load, the least CPU time the code."""
    fn()
    best = float("inf")
    for _ in range(repeats):
        start = time.process_time()
        fn()
        best = min(best, time.process_time() - start)
    return best

def machine() -> dict[str, object]:
    cpu = platform.processor()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return {"cores": os.cpu_count(), "cpu": cpu, "python": platform.python_version()}


def report(name: str, figures: list[Figure], seed: int | None = None, extra: dict | None = None) -> Path:
    """Print the table and write benchmarks/results/<name>.json."""
    table = Table(title=f"benchmark: {name}")
    for col in ("figure", "value", "baseline", "baseline value", "ratio", "target"):
        table.add_column(col)
    for f in figures:
        table.add_row(
            escape(f.name), f"{f.value:.4g} {f.unit}", escape(f.baseline_name), f"{f.baseline:.4g} {f.unit}",
            f"{f.ratio:.3g}", f.target,
        )
    Console(width=160).print(table)
    RESULTS_DIR.mkdir(parents=True, exist_ok=True)
    path = RESULTS_DIR / f"{name}.json"
    payload = {
        "benchmark": name,
        "spqr_version": spqr.__version__,
        "seed": seed,
        "machine": machine(),
        "figures": [asdict(f) | {"ratio": f.ratio} for f in figures],
        "extra": extra or {},
    }
    path.write_text(json.dumps(payload, indent=2))
    return path
