"""Body sway: the trunk's pitch, roll and height while the robot steps, which move its camera.

MuJoCo (`configs/motion_measured.toml`, forward at the envelope; fitted harmonics of the step
frequency over a 10 s trace of the normal gait): the sway is almost all periodic, pitch and
height at twice the step frequency (one stance per diagonal pair), roll at the step
frequency, and ~20 % of each std is slower, irregular residue (pitch 0.34 of 1.65 deg, roll
0.35 of 1.19 deg, camera height 1.06 of 7.7 mm). Standing robots do not sway; stepping ones
sway the same at any speed (MuJoCo: stepping in place sways as much). The renderer and the
oracle see through the swayed camera; the robot believes in its standing stance.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from spqr.field import ROBOT, camera_transform
from spqr.sim import state as S

if TYPE_CHECKING:
    from spqr.sim.world import World

RESIDUAL = 0.2  # share of each std that is slow residue rather than the gait cycle
RESIDUAL_CORRELATION = 0.3  # s
FADE = 0.25  # s the sway takes to build up or die down (the walk engine's step-height ramp)
# camera height change per rad of body pitch (nose down lowers the camera ahead of the body)
CAMERA_LEVER = float(camera_transform(0.0, 0.0, 0.0, ROBOT)[0, 3])


class BodySway:
    """Per robot: the gait phase, how much it steps (0..1) and the slow residue; `offsets`
    (n, 3) is this frame's (pitch, roll, height) from the standing stance (rad, rad, mm)."""

    def __init__(self, n: int, rng: np.random.Generator) -> None:
        self.rng = rng
        self.phase: np.ndarray | None = None  # drawn at the first swaying step
        self.activity = np.zeros(n)
        self.residue = np.zeros((n, 3))
        self.offsets = np.zeros((n, 3))
        self._gaits: tuple[object, tuple[str, ...], np.ndarray, np.ndarray] | None = None

    def gait_table(self, world: World) -> tuple[np.ndarray, np.ndarray]:
        """Each robot's step frequency (Hz) and sway std (pitch, roll, height), for the gaits
        the robots walk with now (kept until one changes gait)."""
        names, known = tuple(slot.gait for slot in world.slots), world.params.gaits
        if self._gaits is None or self._gaits[0] is not known or self._gaits[1] != names:
            gaits = [known[name] for name in names]
            self._gaits = (known, names, np.array([g.step_frequency for g in gaits]),
                           np.array([(g.sway_pitch, g.sway_roll, g.sway_camera_height)
                                     for g in gaits]).reshape(-1, 3))
        return self._gaits[2], self._gaits[3]

    def step(self, world: World, dt: float) -> None:
        if not world.params.motion.body_sway:
            return
        if self.phase is None:
            self.phase = self.rng.random(len(self.activity))
        r = world.robots
        stepping = r[:, S.POSTURE] == S.POSTURE_WALKING
        self.activity = np.clip(self.activity + np.where(stepping, dt, -dt) / FADE, 0.0, 1.0)
        frequency, std = self.gait_table(world)
        self.phase = (self.phase + frequency * dt * (self.activity > 0.0)) % 1.0
        a = math.exp(-dt / RESIDUAL_CORRELATION)
        self.residue = a * self.residue + math.sqrt(1.0 - a * a) * self.rng.standard_normal(
            self.residue.shape)
        cycle = math.sqrt(2.0 * (1.0 - RESIDUAL * RESIDUAL)) * std
        pitch_amp = cycle[:, 0]
        # height in quadrature with pitch, so that the camera's height has the measured std
        height_amp = np.sqrt(np.maximum(cycle[:, 2] ** 2 - (CAMERA_LEVER * pitch_amp) ** 2, 0.0))
        angle = 2.0 * math.pi * self.phase
        periodic = np.column_stack((pitch_amp * np.sin(2.0 * angle),
                                    cycle[:, 1] * np.sin(angle),
                                    height_amp * np.cos(2.0 * angle)))
        self.offsets = self.activity[:, None] * (periodic + RESIDUAL * std * self.residue)
