"""Run benchmark modules of this folder: all of them, or the named ones with their arguments.

`python -m benchmarks` runs every module, `python -m benchmarks pnp coordination` those two,
and `python -m benchmarks team_speed 0.5 oracle` one with its arguments, which the module
reads as when run alone (`python -m benchmarks.team_speed 0.5 oracle`).
"""

import importlib
import pkgutil
import runpy
import sys
from pathlib import Path

SKIP = {"common", "__main__"}


def available() -> list[str]:
    here = Path(__file__).parent
    return sorted(m.name for m in pkgutil.iter_modules([str(here)]) if m.name not in SKIP)


def runs(argv: list[str], names: list[str]) -> list[tuple[str, list[str]]]:
    """Every benchmark, the named ones, or one named benchmark with its arguments.

    Arguments go to the first name whenever any later word is not a benchmark's name, so
    `team_speed 0.5 oracle` is `team_speed` with `0.5 oracle` (`oracle` is also a benchmark).
    """
    if not argv:
        return [(name, []) for name in names]
    if argv[0] not in names:
        raise ValueError(f"unknown benchmark {argv[0]!r}; available: {', '.join(names)}")
    if all(word in names for word in argv):
        return [(name, []) for name in argv]
    return [(argv[0], argv[1:])]


def run_all(argv: list[str]) -> int:
    names = available()
    try:
        planned = runs(argv, names)
    except ValueError as error:
        print(error, file=sys.stderr)
        return 2
    for name, arguments in planned:
        if not arguments:
            importlib.import_module(f"benchmarks.{name}").main()
            continue
        # The module's own `__main__` block reads its arguments, as when run alone.
        sys.argv = [f"benchmarks/{name}.py", *arguments]
        runpy.run_module(f"benchmarks.{name}", run_name="__main__", alter_sys=True)
    return 0


if __name__ == "__main__":
    sys.exit(run_all(sys.argv[1:]))
