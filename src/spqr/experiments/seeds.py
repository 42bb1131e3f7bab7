"""Which match seeds are for what, so that no figure is measured on the seeds it was tuned on.

Development seeds (tests, docs, examples, tuning and the benchmarks' development figures) are
below `HELD_OUT_START`. The held-out seeds above are split by who measures on them, so that
no two kinds of figure share seeds: tournaments and ablations default to `TOURNAMENT_SEEDS`,
which nothing else names (tests/experiments/test_seed_ranges.py checks the tests, benchmarks
and sources). A match is a pure function of its seed and configs, so a held-out seed played
once while tuning is no longer held out: tune on development seeds only.
docs/experiments.md keeps the list.
"""

from __future__ import annotations

from spqr.experiments.errors import TournamentError

HELD_OUT_START = 100_000
DEVELOPMENT_SEEDS = range(0, HELD_OUT_START)  # tests, docs, tuning, development benchmarks
CHALLENGE_SEEDS = range(100_000, 110_000)     # benchmarks/lighting_challenge.py
TOURNAMENT_SEEDS = range(110_000, 150_000)    # spqr tournament, spqr ablate (the default)
MODEL_SEEDS = range(150_000, 170_000)         # benchmarks/ball_model.py, localization.py
PROBE_SEEDS = range(170_000, 200_000)         # one-off measurements quoted in docs


def parse_seeds(text: str) -> range:
    """`A..B` (both included) or a single seed `A`."""
    first, sep, last = text.partition("..")
    try:
        start, stop = int(first), int(last if sep else first)
    except ValueError:
        raise TournamentError(f"--seeds {text!r}: expected A..B (e.g. 120000..120039) "
                              "or one seed") from None
    if start < 0 or stop < start:
        raise TournamentError(f"--seeds {text!r}: expected 0 <= A <= B")
    return range(start, stop + 1)


def tournament_seeds(matches: int | None, seeds: range | None) -> list[int]:
    """The seeds of `matches` matches: the first of `seeds` (default: the tournaments' held-out
    range)."""
    pool = seeds if seeds is not None else TOURNAMENT_SEEDS
    n = len(pool) if matches is None else matches
    if n < 1:
        raise TournamentError(f"--matches {n}: expected at least 1")
    if n > len(pool):
        raise TournamentError(f"--matches {n}: --seeds {pool.start}..{pool.stop - 1} holds only "
                              f"{len(pool)} seeds")
    return list(pool[:n])
