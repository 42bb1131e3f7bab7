"""The lighting model: an illuminant over the field, the ERS-7 camera's response, scenarios.

Units. Illuminance is in "lux-like" units: the number a light meter on the carpet would show,
with `E_REF` = 1000 lux the nominal RoboCup 2005 field (a white line then renders near
Y = 200). Colour temperature in kelvin; gradients as a fraction of the intensity per metre.
The camera sees  gain * reflectance * shading * E(x, y) / E_REF * illuminant colour / white
balance * vignetting, then gamma, saturation in YUV and sensor noise (in YUV levels).

Scenarios are named, time-varying illuminants (`configs/lighting.toml`): constant, slow
dimming, sudden drop, flicker, one side dark, colour temperature shift.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from spqr.core.config import bind, load_toml
from spqr.core.errors import ConfigError

E_REF = 1000.0  # lux: the illuminance at which gain 1 maps reflectance 1 to full scale
LIGHTING_CONFIG = Path(__file__).resolve().parents[3] / "configs" / "lighting.toml"
KINDS = ("constant", "dimming", "drop", "flicker", "side_dark", "temperature_shift")
SIDES = {"left": (0.0, 1.0), "right": (0.0, -1.0), "skyblue": (1.0, 0.0), "yellow": (-1.0, 0.0)}

# entries of the per-frame light array the kernels read
(L_INTENSITY, L_R, L_G, L_B, L_GX, L_GY, L_DARK, L_NX, L_NY, L_INV_SOFT, L_GAIN, L_GAMMA, L_SAT,
 L_NOISE_Y, L_NOISE_UV, L_SEED, L_FRAME, L_BLUR_U, L_BLUR_V) = range(19)
LIGHT_COLUMNS = 19


def blackbody_rgb(temperature: float) -> np.ndarray:
    """Relative R, G, B of a black body at `temperature` K (Planck's law sampled at 600, 540
    and 450 nm, the peaks of a camera's colour filters), normalised to G = 1."""
    wavelengths = np.array([600e-9, 540e-9, 450e-9])
    c2 = 1.4388e-2  # m K, second radiation constant
    radiance = wavelengths ** -5 / np.expm1(c2 / (wavelengths * temperature))
    return radiance / radiance[1]


@functools.lru_cache(maxsize=256)
def _camera_colour(temperature: float, white_balance: float) -> tuple[float, float, float]:
    return tuple(blackbody_rgb(temperature) / blackbody_rgb(white_balance))


def camera_colour(temperature: float, white_balance: float) -> np.ndarray:
    """R, G, B gains the camera applies to light of `temperature` K, white-balanced for
    `white_balance` K (1, 1, 1 when they agree)."""
    return np.array(_camera_colour(float(temperature), float(white_balance)))


@dataclass(frozen=True, slots=True)
class Spot:
    """A spot light: extra `lux` at its centre, falling smoothly to 0 at `radius` mm."""

    x: float
    y: float
    radius: float
    lux: float


@dataclass(frozen=True, slots=True)
class Illuminant:
    """The light on the field at one instant.

    intensity: lux at the centre spot; temperature: K; gradient: fraction of intensity
    gained per metre along +x and +y; one side dark: beyond the line through the centre
    with normal `dark_normal`, the light falls to `dark_factor` over `dark_softness` mm.
    """

    intensity: float = E_REF
    temperature: float = 4300.0
    gradient_x: float = 0.0
    gradient_y: float = 0.0
    dark_factor: float = 1.0
    dark_normal: tuple[float, float] = (0.0, 1.0)
    dark_softness: float = 800.0
    spots: tuple[Spot, ...] = ()

    def at(self, x: float, y: float) -> float:
        """Illuminance (lux) at a ground point (mm); the kernels compute the same."""
        return float(illuminance(np.asarray(x, float), np.asarray(y, float), self))


def _smoothstep(s: np.ndarray) -> np.ndarray:
    s = np.clip(s, 0.0, 1.0)
    return s * s * (3.0 - 2.0 * s)


def illuminance(x: np.ndarray, y: np.ndarray, light: Illuminant) -> np.ndarray:
    """Lux at global points (mm), vectorised (the reference for the kernel's formula)."""
    ramp = np.maximum(0.05, 1.0 + (light.gradient_x * x + light.gradient_y * y) / 1000.0)
    nx, ny = light.dark_normal
    side = _smoothstep(0.5 + (nx * x + ny * y) / light.dark_softness)
    e = light.intensity * ramp * (1.0 - (1.0 - light.dark_factor) * side)
    for spot in light.spots:
        q = np.maximum(0.0, 1.0 - ((x - spot.x) ** 2 + (y - spot.y) ** 2) / spot.radius ** 2)
        e = e + spot.lux * q * q
    return e


@dataclass(frozen=True, slots=True)
class CameraResponse:
    """The ERS-7 camera: gain, gamma, saturation (1 = as is), fixed white balance (K, the
    AIBO's fluorescent preset), vignetting (fraction lost in the corners) and its corner tint
    (R, G, B gains at the corners), sensor noise (std in YUV levels), motion-blur exposure (s,
    0 = none)."""

    gain: float = 1.0
    gamma: float = 2.2
    saturation: float = 1.0
    white_balance: float = 4300.0
    vignetting: float = 0.35
    corner_tint: tuple[float, float, float] = (0.85, 0.95, 1.15)
    noise_y: float = 2.0
    noise_uv: float = 1.5
    exposure: float = 0.0


@dataclass(frozen=True)
class Scenario:
    """A named lighting scenario: a base illuminant and how it changes with time t (s).

    dimming: intensity -> end_intensity linearly over [start, start + duration];
    drop: intensity * drop_factor from `start` on (back up after `duration` if > 0);
    flicker: intensity * (1 + flicker_depth * sin(2 pi flicker_hz t));
    side_dark: the `dark_side` (left, right, yellow, skyblue) at dark_factor;
    temperature_shift: temperature -> end_temperature linearly over [start, start + duration].
    """

    name: str = "constant"
    kind: str = "constant"
    intensity: float = E_REF
    temperature: float = 4300.0
    gradient_x: float = 0.0
    gradient_y: float = 0.0
    end_intensity: float = 300.0
    end_temperature: float = 3000.0
    start: float = 0.0
    duration: float = 60.0
    drop_factor: float = 0.35
    flicker_hz: float = 2.0
    flicker_depth: float = 0.3
    dark_side: str = "left"
    dark_factor: float = 0.3
    dark_softness: float = 800.0
    spots: list = field(default_factory=list)  # rows [x, y, radius, lux]

    def check(self, where: str) -> None:
        if self.kind not in KINDS:
            raise ConfigError(f"{where}.kind: {self.kind!r} is not one of {', '.join(KINDS)}")
        if self.dark_side not in SIDES:
            raise ConfigError(f"{where}.dark_side: {self.dark_side!r} is not one of "
                              f"{', '.join(SIDES)}")
        for name in ("intensity", "temperature", "end_temperature", "dark_softness"):
            if not getattr(self, name) > 0:
                raise ConfigError(f"{where}.{name}: must be > 0, got {getattr(self, name)}")
        for row in self.spots:
            if len(row) != 4 or not row[2] > 0:
                raise ConfigError(f"{where}.spots: each spot is [x, y, radius > 0, lux], "
                                  f"got {row}")

    def _ramp(self, t: float) -> float:
        return min(1.0, max(0.0, (t - self.start) / self.duration)) if self.duration > 0 else 1.0

    def illuminant(self, t: float) -> Illuminant:
        """The illuminant at time t (s)."""
        intensity, temperature = self.intensity, self.temperature
        dark = 1.0
        if self.kind == "dimming":
            intensity += (self.end_intensity - intensity) * self._ramp(t)
        elif self.kind == "drop" and t >= self.start and not (
                self.duration > 0 and t >= self.start + self.duration):
            intensity *= self.drop_factor
        elif self.kind == "flicker":
            intensity *= 1.0 + self.flicker_depth * math.sin(2 * math.pi * self.flicker_hz * t)
        elif self.kind == "side_dark":
            dark = self.dark_factor
        elif self.kind == "temperature_shift":
            temperature += (self.end_temperature - temperature) * self._ramp(t)
        return Illuminant(intensity, temperature, self.gradient_x, self.gradient_y, dark,
                          SIDES[self.dark_side], self.dark_softness,
                          tuple(Spot(*map(float, s)) for s in self.spots))


@dataclass(frozen=True)
class Lighting:
    """A scenario seen through a camera response, with the seed of the sensor noise."""

    scenario: Scenario = field(default_factory=Scenario)
    camera: CameraResponse = field(default_factory=CameraResponse)
    seed: int = 0

    def camera_at(self, t: float) -> CameraResponse:
        """The camera response at time t (fixed here; a lighting schedule changes it)."""
        return self.camera

    def illuminant_at(self, t: float) -> Illuminant:
        return self.scenario.illuminant(t)

    def light_array(self, t: float, frame: int, blur: tuple[float, float] = (0.0, 0.0)
                    ) -> tuple[np.ndarray, np.ndarray]:
        """(light, spots) arrays of time t for the kernels; `frame` keys the noise pattern,
        `blur` is the image motion (px) during the exposure."""
        return pack_light(self.scenario.illuminant(t), self.camera, self.seed, frame, blur)

    def with_seed(self, seed: int) -> Lighting:
        return replace(self, seed=seed)


def pack_light(ill: Illuminant, cam: CameraResponse, seed: int, frame: int,
               blur: tuple[float, float] = (0.0, 0.0)) -> tuple[np.ndarray, np.ndarray]:
    """The (light, spots) arrays the kernels read for one illuminant and camera response."""
    colour = camera_colour(ill.temperature, cam.white_balance)
    a = np.zeros(LIGHT_COLUMNS)
    a[L_INTENSITY] = ill.intensity / E_REF
    a[L_R:L_B + 1] = colour
    a[L_GX], a[L_GY] = ill.gradient_x / 1000.0, ill.gradient_y / 1000.0
    a[L_DARK], (a[L_NX], a[L_NY]) = ill.dark_factor, ill.dark_normal
    a[L_INV_SOFT] = 1.0 / ill.dark_softness
    a[L_GAIN], a[L_GAMMA], a[L_SAT] = cam.gain, cam.gamma, cam.saturation
    a[L_NOISE_Y], a[L_NOISE_UV] = cam.noise_y, cam.noise_uv
    a[L_SEED] = seed % (2 ** 31)
    # spot rows: centre (mm), 1 / radius^2 (mm^-2), extra light relative to E_REF, radius
    spots = np.array([(s.x, s.y, 1.0 / s.radius ** 2, s.lux / E_REF, s.radius)
                      for s in ill.spots], dtype=float).reshape(-1, 5)
    return frame_light(a, frame, blur), spots


def frame_light(light: np.ndarray, frame: int, blur: tuple[float, float] = (0.0, 0.0)
                ) -> np.ndarray:
    """A copy of a light array for frame `frame` (its noise key) and image motion `blur` px:
    the robots of one frame share the rest."""
    out = light.copy()
    out[L_FRAME] = frame % (2 ** 31)
    out[L_BLUR_U], out[L_BLUR_V] = blur
    return out


def vignette_map(width: int, height: int, camera: CameraResponse) -> np.ndarray:
    """Per-pixel RGB gains (H x W x 3): darker and tinted towards the corners (r = 1 there)."""
    u = (np.arange(width) + 0.5 - width / 2) / (width / 2)
    v = (np.arange(height) + 0.5 - height / 2) / (height / 2)
    r2 = (u[None, :] ** 2 + v[:, None] ** 2) / 2.0
    tint = np.asarray(camera.corner_tint, dtype=float)
    return ((1.0 - camera.vignetting * r2)[..., None] * (1.0 + (tint - 1.0) * r2[..., None]))


def gamma_table(gamma: float, size: int = 16384) -> np.ndarray:
    """Gamma encoding of linear signals 0..1 as a table of `size` steps: 0..255 floats
    (a lookup instead of a pow per pixel and channel; steps below 0.1 level above 1 %)."""
    return 255.0 * np.linspace(0.0, 1.0, size) ** (1.0 / gamma)


def load_lighting(name: str = "constant", path: str | Path = LIGHTING_CONFIG, seed: int = 0
                  ) -> Lighting:
    """The scenario `name` of a lighting TOML ([camera] table, [scenario.NAME] tables)."""
    data = load_toml(path)
    scenarios = data.get("scenario", {})
    if name not in scenarios:
        raise ConfigError(f"{path}: no scenario {name!r} (known: {', '.join(sorted(scenarios))})")
    scenario = bind(Scenario, {"name": name} | scenarios[name], f"{path}: scenario.{name}")
    scenario.check(f"{path}: scenario.{name}")
    camera_table = dict(data.get("camera", {}))
    if "corner_tint" in camera_table:
        camera_table["corner_tint"] = tuple(float(c) for c in camera_table["corner_tint"])
    camera = bind(CameraResponse, camera_table, f"{path}: camera")
    return Lighting(scenario, camera, seed)


def scenario_names(path: str | Path = LIGHTING_CONFIG) -> list[str]:
    return sorted(load_toml(path).get("scenario", {}))


__all__ = [
    "E_REF", "CameraResponse", "Illuminant", "Lighting", "Scenario", "Spot", "blackbody_rgb",
    "gamma_table", "illuminance", "load_lighting", "pack_light", "scenario_names", "vignette_map",
]
