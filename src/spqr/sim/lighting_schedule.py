"""Lighting schedules: timed changes of the lighting model's parameters, for the challenge.

A schedule starts from base values of every parameter (the illuminant's and the camera
response's) and changes some of them at given times, each change a step (`ramp = 0`) or a
linear ramp over `ramp` s from the value the parameter had when the change started. Named
schedules live in `[schedule.NAME]` tables of a lighting TOML (`configs/lighting.toml`, or
any file a user passes as `FILE.toml:NAME`); `random` draws one from a seed within the ranges
of the file's `[random]` table: the challenge's "unknown" lighting.

    [schedule.dimming]
    description = "the lights fade to 25 % over two minutes"
    scenario = "constant"            # start from this scenario's light (optional)
    base = {flicker_hz = 2.0}        # and these values at t = 0 (optional)
    changes = [{at = 30.0, ramp = 120.0, intensity = 250.0}]
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields, replace
from pathlib import Path
from typing import Any

import numpy as np

from spqr.core.config import bind, load_toml
from spqr.core.errors import ConfigError
from spqr.sim.lighting import (
    E_REF,
    LIGHTING_CONFIG,
    SIDES,
    CameraResponse,
    Illuminant,
    Lighting,
    Spot,
    illuminance,
    load_lighting,
    pack_light,
)

LIGHT_PARAMETERS = ("intensity", "temperature", "gradient_x", "gradient_y", "dark_factor",
                    "dark_softness", "flicker_depth", "flicker_hz", "spot_scale")
"""The illuminant's schedulable parameters: lux, K, fraction per metre (x2), the dark side's
factor and softness (mm), flicker depth (fraction) and frequency (Hz), a factor on the spots."""
CAMERA_PARAMETERS = tuple(f.name for f in fields(CameraResponse) if f.name != "corner_tint")
PARAMETERS = LIGHT_PARAMETERS + CAMERA_PARAMETERS
POSITIVE = {"intensity", "temperature", "dark_softness", "gain", "gamma", "white_balance"}
LIGHT_DEFAULTS = {"intensity": E_REF, "temperature": 4300.0, "gradient_x": 0.0,
                  "gradient_y": 0.0, "dark_factor": 1.0, "dark_softness": 800.0,
                  "flicker_depth": 0.0, "flicker_hz": 2.0, "spot_scale": 1.0}
SCHEDULE_KEYS = ("description", "scenario", "base", "dark_side", "changes")
CHANGE_KEYS = ("at", "ramp")
RANDOM_PREFIX = "random"


@dataclass(frozen=True, slots=True)
class LightChange:
    """At `at` s, move each parameter to its target, stepwise or over `ramp` s."""

    at: float
    targets: tuple[tuple[str, float], ...]
    ramp: float = 0.0

    def share(self, t: float) -> float:
        """How far the change has gone at time t: 0 before `at`, 1 once done."""
        if t < self.at:
            return 0.0
        return 1.0 if self.ramp <= 0 else min(1.0, (t - self.at) / self.ramp)

    def describe(self, before: dict[str, float]) -> str:
        parts = [f"{p} {before[p]:.4g} → {v:.4g}" for p, v in self.targets]
        return ", ".join(parts) + (f" over {self.ramp:.0f} s" if self.ramp > 0 else "")


@dataclass(frozen=True)
class LightingSchedule:
    """A base light and camera, and the timed changes of their parameters."""

    name: str
    base: dict[str, float]
    changes: tuple[LightChange, ...] = ()
    dark_side: str = "left"
    spots: tuple[Spot, ...] = ()
    description: str = ""
    _starts: list[dict[str, float]] = field(default_factory=list, repr=False, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "changes", tuple(sorted(self.changes, key=lambda c: c.at)))
        for k, change in enumerate(self.changes):  # each change ramps from where it started
            self._starts.append(self._values(change.at, k))

    def _values(self, t: float, upto: int) -> dict[str, float]:
        values = dict(self.base)
        for change, start in zip(self.changes[:upto], self._starts, strict=False):
            share = change.share(t)
            if share == 0.0:
                break
            for p, target in change.targets:
                values[p] = start[p] + (target - start[p]) * share
        return values

    def values(self, t: float) -> dict[str, float]:
        """Every parameter's value at time t (s)."""
        return self._values(t, len(self.changes))

    def illuminant(self, t: float) -> Illuminant:
        """The light on the field at t: the scheduled values, with the flicker applied."""
        v = self.values(t)
        flicker = 1.0 + v["flicker_depth"] * math.sin(2 * math.pi * v["flicker_hz"] * t)
        scale = v["spot_scale"]
        return Illuminant(v["intensity"] * flicker, v["temperature"], v["gradient_x"],
                          v["gradient_y"], v["dark_factor"], SIDES[self.dark_side],
                          v["dark_softness"],
                          tuple(replace(s, lux=s.lux * scale) for s in self.spots))

    def camera(self, t: float, base: CameraResponse) -> CameraResponse:
        v = self.values(t)
        return replace(base, **{p: v[p] for p in CAMERA_PARAMETERS})

    def events(self) -> list[tuple[float, str]]:
        """(time, what changes) of every change: the marks on a replay's timeline."""
        return [(c.at, c.describe(start)) for c, start in zip(self.changes, self._starts,
                                                               strict=True)]

    def changes_light(self) -> bool:
        return bool(self.changes)


@dataclass(frozen=True)
class ScheduledLighting:
    """A schedule seen through the camera: what `CameraRenderer` draws with, like `Lighting`."""

    schedule: LightingSchedule
    camera: CameraResponse = field(default_factory=CameraResponse)  # the base response
    seed: int = 0

    def camera_at(self, t: float) -> CameraResponse:
        return self.schedule.camera(t, self.camera)

    def illuminant_at(self, t: float) -> Illuminant:
        return self.schedule.illuminant(t)

    def light_array(self, t: float, frame: int, blur: tuple[float, float] = (0.0, 0.0)
                    ) -> tuple[np.ndarray, np.ndarray]:
        return pack_light(self.illuminant_at(t), self.camera_at(t), self.seed, frame, blur)

    def level(self, t: float, x: float = 0.0, y: float = 0.0) -> float:
        """The light the camera gets from a white ground point (x, y) at t, relative to the
        nominal field: illuminance / E_REF times the camera gain (1 = as calibrated)."""
        lux = float(illuminance(np.asarray(x, float), np.asarray(y, float), self.illuminant_at(t)))
        return lux / E_REF * self.camera_at(t).gain

    def with_seed(self, seed: int) -> ScheduledLighting:
        return replace(self, seed=seed)


def split_spec(spec: str, default: Path = LIGHTING_CONFIG) -> tuple[Path, str]:
    """`NAME` (the project's configs/lighting.toml) or `FILE.toml:NAME` -> (file, name)."""
    head, sep, name = spec.rpartition(":")
    if sep and head.endswith(".toml"):
        return Path(head), name
    if spec.endswith(".toml"):
        raise ConfigError(f"--schedule {spec!r}: name the schedule too, as FILE.toml:NAME")
    return default, spec


def load_schedule(spec: str, seed: int = 0, default: Path = LIGHTING_CONFIG
                  ) -> ScheduledLighting:
    """The schedule `spec` names (`NAME`, `FILE.toml:NAME`; NAME `random` draws one from
    `seed`, `random:N` from N) with the file's camera response (the project's when the file
    has no [camera] table); `seed` also keys the sensor noise."""
    path, name = split_spec(spec, default)
    data = load_toml(path)
    camera = load_lighting("constant", default).camera
    if "camera" in data:
        camera = camera_response(data["camera"], f"{path}: camera")
    if name == RANDOM_PREFIX or name.startswith(RANDOM_PREFIX + ":"):
        draw = seed if name == RANDOM_PREFIX else parse_seed(name, path)
        schedule = random_schedule(data, draw, path, default)
    else:
        schedule = schedule_from_table(data, name, path)
    return ScheduledLighting(schedule, camera, seed)


def match_lighting(spec: str, seed: int = 0, default: Path = LIGHTING_CONFIG
                   ) -> Lighting | ScheduledLighting:
    """A match's light (`--lighting`): a scenario of configs/lighting.toml if `spec` names
    one (a scenario before a schedule of the same name: `constant` is both), else a schedule
    (`NAME`, `FILE.toml:NAME`, `random`, as `load_schedule`)."""
    data = load_toml(default)
    scenarios, schedules = data.get("scenario", {}), data.get("schedule", {})
    if spec in scenarios:
        return load_lighting(spec, default, seed)
    path, name = split_spec(spec, default)
    if path == default and name not in schedules and not name.startswith(RANDOM_PREFIX):
        raise ConfigError(f"--lighting {spec!r}: no scenario or schedule of that name in "
                          f"{default} (scenarios: {', '.join(sorted(scenarios))}; schedules: "
                          f"{', '.join(sorted(schedules))}, random)")
    return load_schedule(spec, seed, default)


def parse_seed(name: str, path: Path) -> int:
    text = name.partition(":")[2]
    try:
        return int(text)
    except ValueError:
        raise ConfigError(f"{path}: schedule {name!r}: expected random or random:SEED") from None


def camera_response(table: dict[str, Any], where: str) -> CameraResponse:
    table = dict(table)
    if "corner_tint" in table:
        table["corner_tint"] = tuple(float(c) for c in table["corner_tint"])
    return bind(CameraResponse, table, where)


def schedule_names(path: str | Path = LIGHTING_CONFIG) -> list[str]:
    return sorted(load_toml(path).get("schedule", {}))


def schedule_from_table(data: dict[str, Any], name: str, path: Path) -> LightingSchedule:
    """The `[schedule.NAME]` table of a lighting TOML, checked field by field."""
    tables = data.get("schedule", {})
    if name not in tables:
        known = ", ".join(sorted(tables)) or "none"
        raise ConfigError(f"{path}: no schedule {name!r} (known: {known}, or random)")
    where = f"{path}: schedule.{name}"
    table = tables[name]
    if not isinstance(table, dict):
        raise ConfigError(f"{where}: expected a table")
    for key in table:
        if key not in SCHEDULE_KEYS:
            raise ConfigError(f"{where}: unknown key {key!r} (known: {', '.join(SCHEDULE_KEYS)})")
    base, spots, side = base_light(data, table.get("scenario"), path, where)
    base |= parameter_values(table.get("base", {}), f"{where}.base")
    side = table.get("dark_side", side)
    if side not in SIDES:
        raise ConfigError(f"{where}.dark_side: {side!r} is not one of {', '.join(SIDES)}")
    changes = table.get("changes", [])
    if not isinstance(changes, list):
        raise ConfigError(f"{where}.changes: expected a list of {{at = s, PARAMETER = value}}")
    description = table.get("description", "")
    if not isinstance(description, str):
        raise ConfigError(f"{where}.description: expected a string")
    return LightingSchedule(name, base, tuple(light_change(c, f"{where}.changes[{k}]")
                                              for k, c in enumerate(changes)),
                            side, spots, description)


def base_light(data: dict[str, Any], scenario: Any, path: Path, where: str
               ) -> tuple[dict[str, float], tuple[Spot, ...], str]:
    """Base values, spots and dark side: the defaults, or a scenario of the file at t = 0,
    and the file's camera response."""
    camera = data.get("camera", {})
    base = dict(LIGHT_DEFAULTS)
    base |= {p: float(getattr(camera_response(camera, f"{path}: camera"), p))
             for p in CAMERA_PARAMETERS}
    if scenario is None:
        return base, (), "left"
    if not isinstance(scenario, str):
        raise ConfigError(f"{where}.scenario: expected a scenario name")
    lighting: Lighting = load_lighting(scenario, path)
    ill = lighting.scenario.illuminant(0.0)
    base |= {"intensity": ill.intensity, "temperature": ill.temperature,
             "gradient_x": ill.gradient_x, "gradient_y": ill.gradient_y,
             "dark_factor": ill.dark_factor, "dark_softness": ill.dark_softness}
    if lighting.scenario.kind == "flicker":
        base |= {"flicker_depth": lighting.scenario.flicker_depth,
                 "flicker_hz": lighting.scenario.flicker_hz}
    return base, ill.spots, lighting.scenario.dark_side


def parameter_values(table: Any, where: str) -> dict[str, float]:
    """Parameter = number entries, each known and in its range."""
    if not isinstance(table, dict):
        raise ConfigError(f"{where}: expected a table of parameter = value")
    values = {}
    for key, value in table.items():
        if key not in PARAMETERS:
            raise ConfigError(f"{where}.{key}: not a lighting parameter (known: "
                              f"{', '.join(PARAMETERS)})")
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise ConfigError(f"{where}.{key}: expected a number, got {value!r}")
        if key in POSITIVE and not value > 0 or value < 0 and key not in (
                "gradient_x", "gradient_y"):
            raise ConfigError(f"{where}.{key}: out of range, got {value}")
        values[key] = float(value)
    return values


def light_change(table: Any, where: str) -> LightChange:
    if not isinstance(table, dict):
        raise ConfigError(f"{where}: expected {{at = s, PARAMETER = value, ...}}")
    at, ramp = table.get("at"), table.get("ramp", 0.0)
    for key, value in (("at", at), ("ramp", ramp)):
        if isinstance(value, bool) or not isinstance(value, int | float) or value < 0:
            raise ConfigError(f"{where}.{key}: expected a time >= 0 s, got {value!r}")
    targets = parameter_values({k: v for k, v in table.items() if k not in CHANGE_KEYS}, where)
    if not targets:
        raise ConfigError(f"{where}: changes no parameter (e.g. intensity = 250.0)")
    return LightChange(float(at), tuple(targets.items()), float(ramp))


@dataclass(frozen=True, slots=True)
class RandomRanges:
    """The `[random]` table: how many changes, when, how long their ramps, the share of
    sudden ones, and each drawn parameter's [low, high]."""

    changes: list = field(default_factory=lambda: [2, 5])
    window: list = field(default_factory=lambda: [10.0, 170.0])
    ramp: list = field(default_factory=lambda: [5.0, 40.0])
    sudden: float = 0.5
    parameters: dict = field(default_factory=dict)


def random_schedule(data: dict[str, Any], seed: int, path: Path, default: Path
                    ) -> LightingSchedule:
    """A schedule drawn from `seed`: its changes at uniform times of the window, each moving
    one or two parameters to uniform values of their ranges, suddenly or over a ramp."""
    where = f"{path}: random"
    table = data.get("random") or load_toml(default).get("random", {})
    ranges = bind(RandomRanges, dict(table), where)
    params = {}
    for key, pair in ranges.parameters.items():
        if (not isinstance(pair, list) or len(pair) != 2
                or not all(isinstance(v, int | float) for v in pair) or pair[0] > pair[1]):
            raise ConfigError(f"{where}.parameters.{key}: expected [low, high], got {pair!r}")
        low = parameter_values({key: pair[0]}, f"{where}.parameters")[key]
        params[key] = (low, parameter_values({key: pair[1]}, f"{where}.parameters")[key])
    if not params:
        raise ConfigError(f"{where}.parameters: no parameter to draw")
    rng = np.random.default_rng(seed)
    lo, hi = (int(n) for n in ranges.changes)
    names = sorted(params)
    changes = []
    for _ in range(int(rng.integers(lo, hi + 1))):
        chosen = rng.choice(len(names), size=min(len(names), int(rng.integers(1, 3))),
                            replace=False)
        targets = tuple((names[k], float(rng.uniform(*params[names[k]]))) for k in sorted(chosen))
        ramp = 0.0 if rng.random() < ranges.sudden else float(rng.uniform(*ranges.ramp))
        changes.append(LightChange(round(float(rng.uniform(*ranges.window)), 2), targets,
                                   round(ramp, 2)))
    own = "constant" in data.get("scenario", {})  # else the project's constant light
    base, spots, _ = base_light(data if own else load_toml(default), "constant",
                                path if own else default, where)
    side = list(SIDES)[int(rng.integers(len(SIDES)))]
    return LightingSchedule(f"{RANDOM_PREFIX}:{seed}", base, tuple(changes), side, spots,
                            f"drawn from seed {seed}")


__all__ = ["CAMERA_PARAMETERS", "LIGHT_PARAMETERS", "LightChange", "LightingSchedule",
           "ScheduledLighting", "load_schedule", "schedule_names", "split_spec"]
