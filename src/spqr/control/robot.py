"""The ERS-7 numbers control needs (FIELD.md), in one place.

This is the single switch point to `spqr.field.robot`: once the lead's `ERS7` dataclass is
committed, replace the local copy below by `from spqr.field.robot import ERS7, JointLimit`.
Field names match that module on purpose. Lengths mm, angles rad, speeds rad/s, mass kg.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

deg = math.radians

LEGS: tuple[str, ...] = ("lf", "rf", "lh", "rh")


@dataclass(frozen=True, slots=True)
class JointLimit:
    """Range (rad) and maximum speed (rad/s) of one joint."""

    low: float
    high: float
    max_speed: float = math.inf

    def clip(self, angle: float) -> float:
        return min(self.high, max(self.low, angle))


def _limits() -> dict[str, JointLimit]:
    """FIELD.md limits; the rotator sign is body-fixed (positive swings the paw forward)."""
    legs: dict[str, JointLimit] = {}
    for leg in LEGS:
        front = leg.endswith("f")
        rot = (deg(-115), deg(130)) if front else (deg(-130), deg(115))
        legs[f"{leg}_rotator"] = JointLimit(*rot, 4.865)
        legs[f"{leg}_elevator"] = JointLimit(deg(-10), deg(88), 5.280)
        legs[f"{leg}_knee"] = JointLimit(deg(-25), deg(122), 5.280)
    return legs | {
        "head_tilt": JointLimit(deg(-75), deg(0), 3.185),
        "head_pan": JointLimit(deg(-88), deg(88), 10.06),
        "head_nod": JointLimit(deg(-15), deg(45), 5.78),
        "tail_tilt": JointLimit(deg(5), deg(60)),
        "tail_pan": JointLimit(deg(-45), deg(45)),
        "mouth": JointLimit(deg(-55), deg(-3)),
        "ear_left": JointLimit(0.0, 1.0),
        "ear_right": JointLimit(0.0, 1.0),
    }


@dataclass(frozen=True, slots=True)
class ERS7:
    """Dimensions (mm, kg) and joint limits of the ERS-7 (FIELD.md, sources there)."""

    motion_frame: float = 0.008
    shoulder_to_hip: float = 130.0
    leg_spacing: float = 125.0
    body_width: float = 134.4
    body_length: float = 240.0
    upper_leg: float = 69.5
    knee_offset: float = 9.0
    lower_leg_front: float = 77.36
    lower_leg_hind: float = 83.14
    shoulder_height_front: float = 100.0
    shoulder_height_hind: float = 132.0
    neck_tilt_x: float = 67.5
    neck_tilt_z: float = 19.5
    neck_length: float = 80.0
    camera_forward: float = 81.06
    camera_up: float = 14.6
    mass: float = 1.6
    joint_limits: dict[str, JointLimit] = field(default_factory=_limits)

    @property
    def joint_names(self) -> tuple[str, ...]:
        """The 20 joints: 4 legs x 3, head tilt/pan/nod, tail tilt/pan, mouth, two ears."""
        return tuple(self.joint_limits)


ROBOT = ERS7()
