"""The rule parameters the referee judges by: 2005 four-legged league values, loadable from TOML.

Times in seconds, lengths in mm. Every number a rule book states (or that we had to choose
where it is silent) is here, so a tournament can be run under other rules from a config file.
"""

from __future__ import annotations

from dataclasses import dataclass, fields
from pathlib import Path

from spqr.core.config import bind, load_toml
from spqr.core.errors import ConfigError


@dataclass(frozen=True, slots=True)
class Rules:
    """Durations of the game states and the thresholds of each penalty."""

    half_duration: float = 600.0  # two halves of 10 minutes (FIELD.md)
    halves: int = 2
    initial_time: float = 1.0  # INITIAL before the first READY of each half
    ready_time: float = 30.0  # READY: time the robots have to walk to kick-off positions
    ready_ends_when_placed: bool = True  # ...or less, once all stand legally placed
    ready_min_time: float = 2.0  # READY lasts at least this long
    set_time: float = 3.0  # SET: placement done, robots stand until the whistle
    first_kickoff: str = "red"  # team colour with the first kick-off; alternates each half
    penalty_time: float = 30.0  # a penalised robot stays out this long
    holding_time: float = 3.0  # ball holding: longer than this in the chin region
    holding_x_min: float = 40.0  # chin region in the robot frame (ball centre, mm)
    holding_x_max: float = 185.0
    holding_half_width: float = 60.0
    holding_release: float = 0.25  # ball out of the region this long ends a hold
    max_in_penalty_area: int = 2  # illegal defender: the third robot (goalkeeper counts)
    goalkeeper_push_time: float = 0.5  # pushing the keeper in its own penalty area
    player_push_time: float = 3.0  # pushing any opponent for longer than this
    push_release: float = 0.5  # no pushing for this long ends a push
    leaving_margin: float = 0.0  # all four paws this far beyond a line: leaving the field
    fallen_time: float = 5.0  # fallen for longer than this: removed (request for pick-up)
    return_from_halfway: float = 300.0  # penalty return: this far into the own half
    return_spacing: float = 300.0  # next return spot further back when one is taken
    placement_clearance: float = 20.0  # free space required around a placed robot

    def __post_init__(self) -> None:
        if self.first_kickoff not in ("red", "blue"):
            raise ConfigError(f"rules.first_kickoff: expected 'red' or 'blue', got "
                              f"{self.first_kickoff!r}")
        if self.halves < 1 or self.max_in_penalty_area < 1:
            raise ConfigError("rules.halves and rules.max_in_penalty_area: must be >= 1")
        for f in fields(self):
            value = getattr(self, f.name)
            if isinstance(value, float) and value < 0 and f.name != "leaving_margin":
                raise ConfigError(f"rules.{f.name}: must be >= 0, got {value}")
        for name in ("half_duration", "ready_time", "penalty_time", "holding_time"):
            if getattr(self, name) <= 0:
                raise ConfigError(f"rules.{name}: must be > 0, got {getattr(self, name)}")

    @classmethod
    def load(cls, path: str | Path, section: str = "rules") -> Rules:
        """Rules from the `[rules]` table of a TOML file (missing keys keep the defaults)."""
        data = load_toml(path)
        return bind(cls, data.get(section, {}), f"{path}: [{section}]")
