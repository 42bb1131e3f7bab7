"""Noise, range and miss-rate parameters of the oracle percepts, with defaults and TOML loading.

Defaults are hand-set to what 2005 four-legged teams reported for ERS-7 colour-blob
perception: bearings good to a degree or two, distances from object size or ground-plane
projection good to roughly 5-15 % of the distance, detection falling off with distance.
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields, replace
from pathlib import Path
from typing import Any

from spqr.core.config import bind, load_toml
from spqr.core.errors import ConfigError


@dataclass(frozen=True)
class PerceptNoise:
    """Noise and detection model of one kind of object.

    distance' = distance * exp(distance_ratio * N(0,1)): relative error, never negative;
    bearing' = bearing + bearing_sigma * N(0,1) (rad); miss probability grows linearly from
    miss_near at 0 mm to miss_far at max_range (mm), beyond which nothing is seen.
    """

    max_range: float = 4000.0
    distance_ratio: float = 0.10
    bearing_sigma: float = 0.02
    miss_near: float = 0.02
    miss_far: float = 0.5


@dataclass(frozen=True)
class OracleConfig:
    """Everything the oracle is tuned by: per-kind noise, partial visibility, obstacles.

    A partly visible object (fraction f of its sample points in the image and unoccluded) is
    detected with probability (1 - miss) * f ** partial_power. Other robots occlude as boxes
    of robot_length x robot_width x robot_height (mm, FIELD.md body numbers).
    """

    ball: PerceptNoise = field(default_factory=lambda: PerceptNoise(
        3500.0, 0.08, 0.02, 0.02, 0.4))
    beacon: PerceptNoise = field(default_factory=lambda: PerceptNoise(
        6000.0, 0.10, 0.02, 0.02, 0.5))
    goal: PerceptNoise = field(default_factory=lambda: PerceptNoise(
        6500.0, 0.12, 0.025, 0.03, 0.5))
    line: PerceptNoise = field(default_factory=lambda: PerceptNoise(
        2500.0, 0.05, 0.02, 0.05, 0.6))
    robot: PerceptNoise = field(default_factory=lambda: PerceptNoise(
        2500.0, 0.15, 0.04, 0.05, 0.6))
    partial_power: float = 0.5  # half an object in view is still found 71 % as often
    ball_false_positive_rate: float = 0.0  # per frame, only when no real ball is seen
    min_line_length: float = 100.0  # shorter visible pieces of line are not reported (mm)
    near_clip: float = 10.0  # nothing closer than this to the lens (mm, along the optical axis)
    robot_length: float = 240.0
    robot_width: float = 134.4
    robot_height: float = 250.0

    @classmethod
    def exact(cls) -> OracleConfig:
        """No noise, no misses, no ghosts: percepts are the visible truth (for tests)."""
        base = cls()
        quiet = {k: replace(getattr(base, k), distance_ratio=0.0, bearing_sigma=0.0,
                            miss_near=0.0, miss_far=0.0) for k in KINDS}
        return replace(base, partial_power=0.0, ball_false_positive_rate=0.0, **quiet)

    @classmethod
    def from_table(cls, table: dict[str, Any], where: str) -> OracleConfig:
        """Build from a TOML table; sub-tables [ball], [beacon], ... override single fields."""
        base = cls()
        flat = {k: v for k, v in table.items() if k not in KINDS}
        for key, value in flat.items():
            if isinstance(value, dict):
                raise ConfigError(f"{where}: unknown table [{key}] (known: {', '.join(KINDS)})")
        scalars = bind(cls, flat, where)
        kinds = {}
        for kind in KINDS:
            sub = table.get(kind, {})
            if not isinstance(sub, dict):
                raise ConfigError(f"{where}.{kind}: expected a table, got {sub!r}")
            merged = {f.name: getattr(getattr(base, kind), f.name)
                      for f in fields(PerceptNoise)} | sub
            kinds[kind] = bind(PerceptNoise, merged, f"{where}.{kind}")
        return replace(scalars, **kinds)

    @classmethod
    def load(cls, path: str | Path, section: str = "oracle") -> OracleConfig:
        """Read the [oracle] table of a TOML file (defaults for everything it leaves out)."""
        data = load_toml(path)
        table = data.get(section, {})
        if not isinstance(table, dict):
            raise ConfigError(f"{path}: [{section}] must be a table")
        return cls.from_table(table, f"{path} [{section}]")


KINDS = ("ball", "beacon", "goal", "line", "robot")

