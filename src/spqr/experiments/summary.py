"""What a tournament's rows say about its first config against its second: wins, draws and
losses, goal difference with its 95 % confidence interval, possession, localization error,
penalties."""

from __future__ import annotations

import math
import statistics
from dataclasses import asdict, dataclass
from typing import Any

from scipy import stats as scipy_stats

PLAY_MINUTES = 20.0  # the regulation match (2 x 10 min) that goals are also given per


@dataclass(frozen=True, slots=True)
class Interval:
    """A mean with the half-width of its 95 % confidence interval (Student's t; NaN for one
    sample)."""

    mean: float
    half_width: float
    n: int

    @classmethod
    def of(cls, samples: list[float]) -> Interval:
        n = len(samples)
        if n == 0:
            return cls(math.nan, math.nan, 0)
        mean = statistics.fmean(samples)
        if n == 1:
            return cls(mean, math.nan, 1)
        half = scipy_stats.t.ppf(0.975, n - 1) * statistics.stdev(samples) / math.sqrt(n)
        return cls(mean, float(half), n)

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> Interval:
        """Read back from `TournamentSummary.to_dict` (None: no value, NaN here)."""
        return cls(*(math.nan if data[k] is None else data[k] for k in ("mean", "half_width")),
                   data["n"])

    def scaled(self, factor: float) -> Interval:
        return Interval(self.mean * factor, self.half_width * factor, self.n)

    def text(self, digits: int = 2) -> str:
        if self.n == 0:
            return "-"
        sign = "+" if self.mean > 0 else ""
        width = "" if math.isnan(self.half_width) else f" ± {self.half_width:.{digits}f}"
        return f"{sign}{self.mean:.{digits}f}{width}"


@dataclass(frozen=True, slots=True)
class SideFigures:
    """One config's figures, per match (possession a share, error in mm, None: read truth)."""

    config: str
    goals: float
    possession: float | None
    loc_error_mm: float | None
    penalties: float
    penalized_s: float


@dataclass(frozen=True, slots=True)
class TournamentSummary:
    """From the first config's side: its wins, draws, losses and goal difference."""

    matches: int
    wins: int
    draws: int
    losses: int
    goal_difference: Interval          # per match
    goal_difference_20min: Interval    # per 20 minutes of play
    halves: int
    half_duration: float               # s of play
    first: SideFigures
    second: SideFigures

    @property
    def match_minutes(self) -> float:
        return self.halves * self.half_duration / 60.0

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready: a value that does not exist (the interval of one match, the mean of
        none) is None, not NaN, which strict JSON has no spelling for."""
        return no_nan(asdict(self) | {"match_minutes": self.match_minutes})


def no_nan(value: Any) -> Any:
    if isinstance(value, dict):
        return {k: no_nan(v) for k, v in value.items()}
    if isinstance(value, float) and math.isnan(value):
        return None
    return value


def own_side(row: dict[str, Any], first: bool) -> str:
    return row["first_side"] if first else ("blue" if row["first_side"] == "red" else "red")


def goal_differences(rows: list[dict[str, Any]]) -> list[int]:
    """First config's goals minus second's, match by match."""
    return [row["score"][own_side(row, True)] - row["score"][own_side(row, False)]
            for row in rows]


def summarize(rows: list[dict[str, Any]], first: str, second: str) -> TournamentSummary:
    """The rows of one tournament (one match length); an empty list gives NaN figures."""
    differences = goal_differences(rows)
    halves, half_duration = (rows[0]["halves"], rows[0]["half_duration"]) if rows else (0, math.nan)
    gd = Interval.of([float(d) for d in differences])
    return TournamentSummary(
        matches=len(rows), wins=sum(d > 0 for d in differences),
        draws=sum(d == 0 for d in differences), losses=sum(d < 0 for d in differences),
        goal_difference=gd,
        goal_difference_20min=gd.scaled(PLAY_MINUTES * 60.0 / (halves * half_duration)),
        halves=halves, half_duration=half_duration, first=side_figures(rows, first, True),
        second=side_figures(rows, second, False))


def side_figures(rows: list[dict[str, Any]], config: str, first: bool) -> SideFigures:
    def mean(key: str) -> float | None:
        values = [r[key][own_side(r, first)] for r in rows]
        values = [v for v in values if v is not None]
        return round(statistics.fmean(values), 4) if values else None

    goals = mean("score")
    return SideFigures(config, goals if goals is not None else math.nan, mean("possession"),
                       mean("loc_error_mm"), mean("penalties") or 0.0, mean("penalized_s") or 0.0)
