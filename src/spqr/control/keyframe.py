"""Keyframe motions: kicks and blocks as timed joint postures with smooth interpolation.

A keyframe names only the joints it moves (others hold their previous angle), so a motion
reads like its choreography. Trajectories start from whatever posture the robot is in and
go through the servo rate limiter like every other joint command.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from spqr.control.errors import ControlError
from spqr.control.joint import FRAME, RateLimiter, clip, index


@dataclass(frozen=True, slots=True)
class Keyframe:
    """Reach `joints` (rad, by name) `duration` seconds after the previous keyframe."""

    duration: float
    joints: dict[str, float]

    def __post_init__(self) -> None:
        if self.duration <= 0.0:
            raise ControlError(f"keyframe duration must be > 0, got {self.duration}")
        for name in self.joints:
            index(name)


@dataclass(frozen=True, slots=True)
class KeyframeMotion:
    """A named sequence of keyframes; `smooth` uses cosine easing between postures."""

    name: str
    frames: tuple[Keyframe, ...]
    smooth: bool = True

    @property
    def duration(self) -> float:
        return sum(f.duration for f in self.frames)

    def postures(self, start: np.ndarray) -> list[np.ndarray]:
        """The full 20-joint posture at the end of each keyframe, starting from `start`."""
        out, current = [], np.asarray(start, dtype=float).copy()
        for f in self.frames:
            current = current.copy()
            for name, angle in f.joints.items():
                current[index(name)] = angle
            out.append(clip(current))
        return out

    def trajectory(self, start: np.ndarray, dt: float = FRAME) -> np.ndarray:
        """(T, 20) commanded frames, interpolated then rate limited like the servos."""
        targets = []
        previous = np.asarray(start, dtype=float)
        for f, posture in zip(self.frames, self.postures(start), strict=True):
            n = max(1, round(f.duration / dt))
            u = np.arange(1, n + 1) / n
            if self.smooth:
                u = 0.5 - 0.5 * np.cos(np.pi * u)
            targets.append(previous + u[:, None] * (posture - previous))
            previous = posture
        limiter = RateLimiter(start, dt)
        return np.array([limiter(t) for t in np.concatenate(targets)])

    def mirrored(self, name: str) -> KeyframeMotion:
        """Left-right mirror image: swaps left/right legs and ears, negates pans."""
        return KeyframeMotion(name, tuple(Keyframe(f.duration, _mirror(f.joints))
                                          for f in self.frames), self.smooth)


def _mirror(joints: dict[str, float]) -> dict[str, float]:
    swap = {"l": "r", "r": "l"}
    out = {}
    for name, angle in joints.items():
        if name[:1] in swap and name[1:2] in "fh" and name[2:3] == "_":
            out[swap[name[0]] + name[1:]] = angle
        elif name.startswith("ear_"):
            out["ear_right" if name == "ear_left" else "ear_left"] = angle
        elif name in ("head_pan", "tail_pan"):
            out[name] = -angle
        else:
            out[name] = angle
    return out
