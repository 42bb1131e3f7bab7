"""Motion-model, kick and ball parameters of the simulator, with defaults and TOML loading.

The dataclass defaults are hand-set from the 2005 literature (FIELD.md: ERS-7 forward walks
of 300-450 mm/s, power kicks of ~2 m/s); `SimParams.calibrated()`, what matches use,
replaces the walk, the kicks and the blocks with the values measured in MuJoCo
(`configs/motion_calibration.toml`, written by `spqr gait calibrate`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields, replace
from pathlib import Path
from typing import Any

from spqr.core.config import CONFIG_DIR, bind, load_toml
from spqr.core.errors import ConfigError

CALIBRATION = CONFIG_DIR / "motion_calibration.toml"  # written by `spqr gait calibrate`


@dataclass(frozen=True, slots=True)
class GaitLimits:
    """Speed (mm/s, rad/s) and acceleration (mm/s^2, rad/s^2) limits of one walk."""

    max_forward: float = 350.0
    max_backward: float = 200.0
    max_sideways: float = 220.0
    max_turn: float = 2.6
    acceleration: float = 900.0
    turn_acceleration: float = 8.0
    odometry_noise: float = 0.08  # relative std of the reported displacement


@dataclass(frozen=True, slots=True)
class KickModel:
    """A kick: timing, the ball window in the robot frame (mm) and the ball's exit velocity."""

    duration: float = 0.6
    contact_time: float = 0.25
    x_min: float = 110.0  # the ball fits between the front legs up to ~110 mm from the centre
    x_max: float = 200.0
    y_min: float = -60.0
    y_max: float = 60.0
    speed: float = 2200.0
    speed_std: float = 250.0
    direction: float = 0.0
    direction_std: float = 0.12


def _kicks() -> dict[str, KickModel]:
    """Hand-set kicks: centred, and the one-paw kicks with the window's half on their side."""
    return {
        "forward": KickModel(),
        "forward_left": KickModel(y_min=0.0),
        "forward_right": KickModel(y_max=0.0),
        "short": KickModel(duration=0.4, contact_time=0.18, speed=900.0, speed_std=90.0,
                           direction_std=0.05),
        "side_left": KickModel(duration=0.5, contact_time=0.22, y_min=-40.0, y_max=80.0,
                               speed=1300.0, speed_std=200.0, direction=math.pi / 2,
                               direction_std=0.25),
        "side_right": KickModel(duration=0.5, contact_time=0.22, y_min=-80.0, y_max=40.0,
                                speed=1300.0, speed_std=200.0, direction=-math.pi / 2,
                                direction_std=0.25),
    }


@dataclass(frozen=True, slots=True)
class BodyModel:
    """The footprint as a capsule: axis along the heading (half-length), radius (mm)."""

    half_length: float = 53.0  # (240 body length - 134.4 width) / 2
    radius: float = 67.2  # half the 134.4 mm body width
    block_half_width: float = 190.0  # lateral half-extent in a goalkeeper block
    block_duration: float = 1.5
    getup_duration: float = 3.0


@dataclass(frozen=True, slots=True)
class BallModel:
    """Rolling deceleration on carpet (mm/s^2) and restitution against robots and goals."""

    deceleration: float = 450.0
    robot_restitution: float = 0.35
    goal_restitution: float = 0.5
    max_speed: float = 4000.0


@dataclass(frozen=True, slots=True)
class SimParams:
    gaits: dict[str, GaitLimits] = field(default_factory=lambda: {
        "normal": GaitLimits(),
        "goalkeeper": GaitLimits(max_forward=240.0, max_backward=170.0, max_sideways=200.0,
                                 max_turn=2.0, acceleration=700.0, odometry_noise=0.06),
    })
    kicks: dict[str, KickModel] = field(default_factory=_kicks)
    body: BodyModel = field(default_factory=BodyModel)
    ball: BallModel = field(default_factory=BallModel)

    @classmethod
    def calibrated(cls) -> SimParams:
        """The hand-set model with the walk, the kicks and the blocks measured in MuJoCo
        (`configs/motion_calibration.toml`: gaits, each kick's window, timing, ball speed
        and direction with their spreads, the centre block); ball rolling stays hand-set.
        Without the file, the hand-set model."""
        params = cls()
        if not CALIBRATION.exists():
            return params
        return params.merged(load_toml(CALIBRATION), str(CALIBRATION))

    @classmethod
    def load(cls, path: str | Path | None) -> SimParams:
        """The calibrated model overridden by a TOML file with [gaits.NAME], [kicks.NAME],
        [body], [ball]."""
        params = cls.calibrated()
        if path is None:
            return params
        return params.merged(load_toml(path), str(path))

    def merged(self, data: dict[str, Any], source: str) -> SimParams:
        known = {f.name for f in fields(self)}
        for key in data:
            if key not in known:
                raise ConfigError(f"{source}: unknown section [{key}] (known: {', '.join(sorted(known))})")
        gaits = dict(self.gaits)
        for name, table in data.get("gaits", {}).items():
            gaits[name] = bind(GaitLimits, _merge(gaits.get(name, GaitLimits()), table),
                               f"{source}: [gaits.{name}]")
        kicks = dict(self.kicks)
        for name, table in data.get("kicks", {}).items():
            kicks[name] = bind(KickModel, _merge(kicks.get(name, KickModel()), table),
                               f"{source}: [kicks.{name}]")
        body = bind(BodyModel, _merge(self.body, data.get("body", {})), f"{source}: [body]")
        ball = bind(BallModel, _merge(self.ball, data.get("ball", {})), f"{source}: [ball]")
        return replace(self, gaits=gaits, kicks=kicks, body=body, ball=ball)


def _merge(base: Any, table: dict[str, Any]) -> dict[str, Any]:
    """The base dataclass's values with the table's keys on top (unknown keys kept for bind)."""
    return {f.name: getattr(base, f.name) for f in fields(base)} | table
