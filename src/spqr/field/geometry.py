"""Small planar geometry shared by the field model and the simulator (mm, rad)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


def normalize_angle(angle: float) -> float:
    """Angle wrapped to (-pi, pi] (DESIGN.md §4)."""
    wrapped = math.fmod(angle + math.pi, 2.0 * math.pi)
    if wrapped <= 0.0:
        wrapped += 2.0 * math.pi
    return wrapped - math.pi


def normalized_angles(angles: np.ndarray) -> np.ndarray:
    """`normalize_angle` of every element, by the same float operations (so the same bits)."""
    wrapped = np.fmod(angles + math.pi, 2.0 * math.pi)
    return np.where(wrapped <= 0.0, wrapped + 2.0 * math.pi, wrapped) - math.pi


@dataclass(frozen=True, slots=True)
class Point:
    x: float
    y: float


@dataclass(frozen=True, slots=True)
class Pose2D:
    """A pose on the field: position in mm, heading theta in rad counter-clockwise from +x."""

    x: float = 0.0
    y: float = 0.0
    theta: float = 0.0

    def to_global(self, x: float, y: float) -> tuple[float, float]:
        """A point given in this pose's frame, expressed in the frame the pose lives in."""
        c, s = math.cos(self.theta), math.sin(self.theta)
        return self.x + c * x - s * y, self.y + s * x + c * y

    def to_local(self, x: float, y: float) -> tuple[float, float]:
        """A point of the outer frame, expressed in this pose's frame."""
        dx, dy = x - self.x, y - self.y
        c, s = math.cos(self.theta), math.sin(self.theta)
        return c * dx + s * dy, -s * dx + c * dy


@dataclass(frozen=True, slots=True)
class Segment:
    """A straight line segment from (x1, y1) to (x2, y2)."""

    x1: float
    y1: float
    x2: float
    y2: float

    @property
    def length(self) -> float:
        return math.hypot(self.x2 - self.x1, self.y2 - self.y1)

    def closest_point(self, x: float, y: float) -> tuple[float, float]:
        dx, dy = self.x2 - self.x1, self.y2 - self.y1
        norm = dx * dx + dy * dy
        t = 0.0 if norm == 0.0 else ((x - self.x1) * dx + (y - self.y1) * dy) / norm
        t = min(1.0, max(0.0, t))
        return self.x1 + t * dx, self.y1 + t * dy

    def distance_to(self, x: float, y: float) -> float:
        cx, cy = self.closest_point(x, y)
        return math.hypot(x - cx, y - cy)


@dataclass(frozen=True, slots=True)
class Rect:
    """An axis-aligned rectangle [x_min, x_max] x [y_min, y_max]."""

    x_min: float
    x_max: float
    y_min: float
    y_max: float

    def contains(self, x: float, y: float, margin: float = 0.0) -> bool:
        """Inside, allowing `margin` mm beyond the border (negative margin shrinks it)."""
        return (
            self.x_min - margin <= x <= self.x_max + margin
            and self.y_min - margin <= y <= self.y_max + margin
        )
