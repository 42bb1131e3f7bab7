"""Noise, range, miss, persistence and confusion parameters of the oracle percepts, with
defaults and TOML loading.

The defaults are the honest oracle (issue #12): errors as 2005 four-legged teams reported for
ERS-7 colour-blob perception (bearings good to a degree or two, distances from object size or
ground-plane projection good to roughly 5-15 %, detection falling off with distance), errors
that persist over ~0.3 s instead of being new every frame, misses that come in bursts, and
the confusions a colour-table vision makes (docs/oracle.md gives the source of each rate).
`OracleConfig.ideal()` (`configs/oracle_ideal.toml`) is the older, kinder oracle: independent
errors, independent misses, no confusions.
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields, replace
from pathlib import Path
from typing import Any

from spqr.core.config import CONFIG_DIR, bind, load_toml
from spqr.core.errors import ConfigError


@dataclass(frozen=True)
class PerceptNoise:
    """Noise and detection model of one kind of object.

    distance' = distance * exp(distance_ratio * e_d): relative error, never negative;
    bearing' = bearing + bearing_sigma * e_b (rad), where e_d, e_b are N(0, 1) processes per
    observer and object, AR(1) with time constant correlation_time (s; 0: new each frame).
    Miss probability grows linearly from miss_near at 0 mm to miss_far at max_range (mm),
    beyond which nothing is seen; on top, a two-state Markov process per observer and object
    spends burst_fraction of the time in a bad state (everything missed), in bursts of
    burst_length s on average (0: no bursts). A share outlier_share of the distance draws
    and, independently, of the bearing draws come from the tail instead: sigma
    outlier_distance_ratio and outlier_bearing_sigma (a misfitted blob, a merged region).
    """

    max_range: float = 4000.0
    distance_ratio: float = 0.10
    bearing_sigma: float = 0.02
    miss_near: float = 0.02
    miss_far: float = 0.5
    correlation_time: float = 0.3
    burst_fraction: float = 0.1
    burst_length: float = 0.3
    outlier_share: float = 0.0
    outlier_distance_ratio: float = 0.0
    outlier_bearing_sigma: float = 0.0

    def check(self, where: str) -> None:
        for name in ("burst_fraction", "outlier_share"):
            if not 0.0 <= getattr(self, name) < 1.0:
                raise ConfigError(f"{where}.{name}: must be in [0, 1), got "
                                  f"{getattr(self, name)}")
        for name in ("correlation_time", "burst_length", "distance_ratio", "bearing_sigma",
                     "outlier_distance_ratio", "outlier_bearing_sigma"):
            if getattr(self, name) < 0.0:
                raise ConfigError(f"{where}.{name}: must be >= 0, got {getattr(self, name)}")
        if self.burst_fraction > 0.0 and self.burst_length <= 0.0:
            raise ConfigError(f"{where}.burst_length: must be > 0 when burst_fraction > 0")


def _calibration() -> dict[str, Any]:
    """The [oracle] table of the measured calibration (empty when the file is absent)."""
    if not CALIBRATION.exists():
        return {}
    table = load_toml(CALIBRATION).get("oracle", {})
    return table if isinstance(table, dict) else {}


CALIBRATION = CONFIG_DIR / "oracle_calibration.toml"  # written by `spqr oracle calibrate`
CALIBRATED = _calibration()


def _measured(kind: str, **structural: float) -> PerceptNoise:
    """A kind's defaults: its structural numbers, then what the calibration measured."""
    return PerceptNoise(**(structural | CALIBRATED.get(kind, {})))


@dataclass(frozen=True)
class OracleConfig:
    """Everything the oracle is tuned by: per-kind noise, partial visibility, obstacles.

    A partly visible object (fraction f of its sample points in the image and unoccluded) is
    detected with probability (1 - miss) * f ** partial_power. Other robots occlude as boxes
    of robot_length x robot_width x robot_height (mm, FIELD.md body numbers).
    """

    ball: PerceptNoise = field(default_factory=lambda: _measured("ball", max_range=3500.0))
    beacon: PerceptNoise = field(default_factory=lambda: _measured("beacon", max_range=6000.0))
    goal: PerceptNoise = field(default_factory=lambda: _measured("goal", max_range=6500.0))
    line: PerceptNoise = field(default_factory=lambda: _measured("line", max_range=2500.0))
    robot: PerceptNoise = field(default_factory=lambda: _measured("robot", max_range=2500.0))
    # 0 in the calibration: its measured misses already include the partly visible objects
    partial_power: float = CALIBRATED.get("partial_power", 0.5)
    # per frame, only when no real ball is seen
    ball_false_positive_rate: float = CALIBRATED.get("ball_false_positive_rate", 0.005)
    # confusions, per frame and per object seen (docs/oracle.md): a red jersey taken for the
    # ball (when no real ball is seen), a white robot body taken for a line, a beacon taken
    # for a post of the goal of its colour
    red_as_ball: float = CALIBRATED.get("red_as_ball", 0.03)
    robot_as_line: float = CALIBRATED.get("robot_as_line", 0.05)
    beacon_as_goal: float = CALIBRATED.get("beacon_as_goal", 0.02)
    frame_period: float = 1.0 / 30.0  # s between calls when the caller gives no time
    min_line_length: float = 100.0  # shorter visible pieces of line are not reported (mm)
    near_clip: float = 10.0  # nothing closer than this to the lens (mm, along the optical axis)
    robot_length: float = 240.0
    robot_width: float = 134.4
    robot_height: float = 250.0

    @property
    def persistent(self) -> bool:
        """Whether errors persist or misses come in bursts (the oracle then keeps state)."""
        return any(getattr(self, k).correlation_time > 0 or getattr(self, k).burst_fraction > 0
                   for k in KINDS)

    @property
    def outliers(self) -> bool:
        return any(getattr(self, k).outlier_share > 0 for k in KINDS)

    @property
    def confused(self) -> bool:
        return any(getattr(self, name) > 0 for name in CONFUSIONS)

    @classmethod
    def exact(cls) -> OracleConfig:
        """No noise, no misses, no ghosts: percepts are the visible truth (for tests)."""
        base = cls()
        quiet = {k: replace(getattr(base, k), distance_ratio=0.0, bearing_sigma=0.0,
                            miss_near=0.0, miss_far=0.0, correlation_time=0.0,
                            burst_fraction=0.0, outlier_share=0.0, outlier_distance_ratio=0.0,
                            outlier_bearing_sigma=0.0) for k in KINDS}
        return replace(base, partial_power=0.0, ball_false_positive_rate=0.0,
                       **dict.fromkeys(CONFUSIONS, 0.0), **quiet)

    @classmethod
    def ideal(cls) -> OracleConfig:
        """The kind oracle of before issue #12 (`configs/oracle_ideal.toml`): independent
        errors and misses each frame, no confusions; for comparison only."""
        return cls.load(IDEAL)

    @classmethod
    def from_table(cls, table: dict[str, Any], where: str,
                   base: OracleConfig | None = None) -> OracleConfig:
        """Build from a TOML table on top of `base` (default: the defaults); sub-tables
        [ball], [beacon], ... override single fields."""
        base = base or cls()
        flat = {k: v for k, v in table.items() if k not in KINDS}
        for key, value in flat.items():
            if isinstance(value, dict):
                raise ConfigError(f"{where}: unknown table [{key}] (known: {', '.join(KINDS)})")
        scalars = bind(cls, {f.name: getattr(base, f.name) for f in fields(cls)
                             if f.name not in KINDS} | flat, where)
        for name in (*CONFUSIONS, "ball_false_positive_rate"):
            if not 0.0 <= getattr(scalars, name) <= 1.0:
                raise ConfigError(f"{where}.{name}: a probability in [0, 1], got "
                                  f"{getattr(scalars, name)}")
        kinds = {}
        for kind in KINDS:
            sub = table.get(kind, {})
            if not isinstance(sub, dict):
                raise ConfigError(f"{where}.{kind}: expected a table, got {sub!r}")
            merged = {f.name: getattr(getattr(base, kind), f.name)
                      for f in fields(PerceptNoise)} | sub
            kinds[kind] = bind(PerceptNoise, merged, f"{where}.{kind}")
            kinds[kind].check(f"{where}.{kind}")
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
CONFUSIONS = ("red_as_ball", "robot_as_line", "beacon_as_goal")
IDEAL = Path(__file__).resolve().parents[3] / "configs" / "oracle_ideal.toml"

