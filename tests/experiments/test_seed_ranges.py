"""Held-out seeds (issue 17 item 4): the seed ranges are disjoint, tournaments and ablations
default to theirs, and no test, benchmark or module names a seed of it, so that a tournament's
figure is never measured on seeds something was tested or tuned on."""

import re
from pathlib import Path

from spqr.experiments import seeds
from spqr.experiments.seeds import TOURNAMENT_SEEDS, tournament_seeds

ROOT = Path(__file__).resolve().parents[2]
NUMBER = re.compile(r"(?<![\w.])\d[\d_]*(?![\w.])")
RANGES = ("DEVELOPMENT_SEEDS", "CHALLENGE_SEEDS", "TOURNAMENT_SEEDS", "MODEL_SEEDS",
          "PROBE_SEEDS")


def test_the_ranges_are_disjoint_and_cover_the_seeds_in_order():
    ranges = [getattr(seeds, name) for name in RANGES]
    assert ranges[0].start == 0 and ranges[-1].stop == 200_000
    assert all(a.stop == b.start for a, b in zip(ranges, ranges[1:], strict=False))


def test_tournaments_default_to_the_first_tournament_seeds():
    assert tournament_seeds(3, None) == list(TOURNAMENT_SEEDS[:3])
    assert tournament_seeds(None, range(5, 7)) == [5, 6]


def test_no_test_benchmark_or_module_names_a_tournament_seed():
    files = [p for folder in ("tests", "benchmarks", "src") for p in (ROOT / folder).rglob("*.py")
             if p.name != "seeds.py"]
    assert len(files) > 100
    found = [f"{p.relative_to(ROOT)}: {n}" for p in files
             for n in NUMBER.findall(p.read_text()) if int(n.replace("_", "")) in TOURNAMENT_SEEDS]
    assert not found, "tournament seeds are held out; use development seeds: " + ", ".join(found)
