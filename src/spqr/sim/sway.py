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
from numba import njit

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
        stepping = world.robots[:, S.POSTURE] == S.POSTURE_WALKING
        frequency, std = self.gait_table(world)
        a = math.exp(-dt / RESIDUAL_CORRELATION)
        noise = self.rng.standard_normal(self.residue.shape)
        sway_step(self.phase, self.activity, self.residue, self.offsets, stepping, frequency,
                  std, noise, dt, a, math.sqrt(1.0 - a * a),
                  math.sqrt(2.0 * (1.0 - RESIDUAL * RESIDUAL)), CAMERA_LEVER)


@njit(cache=True)
def sway_step(phase: np.ndarray, activity: np.ndarray, residue: np.ndarray,
              offsets: np.ndarray, stepping: np.ndarray, frequency: np.ndarray,
              std: np.ndarray, noise: np.ndarray, dt: float, keep: float, fresh: float,
              cycle_share: float, lever: float) -> None:
    """One frame of every robot's sway, in place: the activity fades in or out over FADE s,
    the phase runs at the step frequency, the residue is an AR(1) (keep, fresh: its memory
    and the weight of this frame's normal `noise`). The periodic part carries cycle_share of
    each std; the camera height is in quadrature with the pitch (times `lever`), so that it
    has the measured std. One loop instead of ~20 numpy calls on 8-row arrays."""
    two_pi = 2.0 * math.pi
    for i in range(phase.shape[0]):
        act = min(max(activity[i] + (dt if stepping[i] else -dt) / FADE, 0.0), 1.0)
        activity[i] = act
        phase[i] = (phase[i] + frequency[i] * dt * (1.0 if act > 0.0 else 0.0)) % 1.0
        for k in range(3):
            residue[i, k] = keep * residue[i, k] + fresh * noise[i, k]
        pitch_amp, roll_amp = cycle_share * std[i, 0], cycle_share * std[i, 1]
        height_cycle, pitch_lift = cycle_share * std[i, 2], lever * pitch_amp
        height_amp = math.sqrt(max(height_cycle * height_cycle - pitch_lift * pitch_lift, 0.0))
        angle = two_pi * phase[i]
        periodic = (pitch_amp * math.sin(2.0 * angle), roll_amp * math.sin(angle),
                    height_amp * math.cos(2.0 * angle))
        for k in range(3):
            offsets[i, k] = act * (periodic[k] + RESIDUAL * std[i, k] * residue[i, k])
