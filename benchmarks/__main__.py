"""Run every benchmark module in this folder (each exposes `main()`)."""

import importlib
import pkgutil
import sys
from pathlib import Path

SKIP = {"common", "__main__"}


def run_all(names: list[str]) -> int:
    here = Path(__file__).parent
    available = sorted(m.name for m in pkgutil.iter_modules([str(here)]) if m.name not in SKIP)
    for name in names or available:
        if name not in available:
            print(f"unknown benchmark {name!r}; available: {', '.join(available)}", file=sys.stderr)
            return 2
        importlib.import_module(f"benchmarks.{name}").main()
    return 0


if __name__ == "__main__":
    sys.exit(run_all(sys.argv[1:]))
