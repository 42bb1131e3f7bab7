"""`python -m benchmarks ...`: which benchmarks run, and with which of the words as arguments."""

import subprocess
import sys
from pathlib import Path

import pytest
from benchmarks.__main__ import available, runs

ROOT = Path(__file__).resolve().parents[2]


def test_no_words_run_every_benchmark_without_arguments() -> None:
    names = available()
    assert {"team_speed", "oracle", "localization"} <= set(names)
    assert runs([], names) == [(name, []) for name in names]


def test_names_alone_run_those_benchmarks() -> None:
    assert runs(["pnp", "coordination"], available()) == [("pnp", []), ("coordination", [])]


def test_other_words_are_the_first_benchmarks_arguments() -> None:
    names = available()
    # `oracle` is a benchmark too: beside a number it is team_speed's percept source.
    assert runs(["team_speed", "0.5", "oracle"], names) == [("team_speed", ["0.5", "oracle"])]
    assert runs(["sight_speed", "2"], names) == [("sight_speed", ["2"])]


def test_an_unknown_benchmark_is_named_in_the_error() -> None:
    with pytest.raises(ValueError, match="unknown benchmark '0.5'"):
        runs(["0.5", "team_speed"], available())
    done = subprocess.run([sys.executable, "-m", "benchmarks", "no_such_bench"], cwd=ROOT,
                          capture_output=True, text=True, timeout=60)
    assert done.returncode == 2
    assert "unknown benchmark 'no_such_bench'" in done.stderr and "team_speed" in done.stderr
