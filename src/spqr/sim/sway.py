"""Body sway: the trunk's pitch, roll and height while the robot steps, which move its camera.

MuJoCo (`configs/motion_measured.toml`, forward at the envelope, 10 s traces of the normal
gait): the sway is almost all periodic, pitch and height at twice the step frequency (one
stance per diagonal pair), roll at the step frequency; what the walk phase does not explain
(`sway_residue_*`: pitch 0.38 of 1.65 deg, roll 0.38 of 1.19 deg, camera height 1.16 of
7.7 mm, correlated over 0.03-0.07 s) is irregular residue. Standing robots do not sway;
stepping ones sway the same at any speed (MuJoCo: stepping in place sways as much).

The renderer and the oracle see through the swayed camera (`offsets`). The robot knows the
periodic part, from the walk phase it commands (`believed`, its camera matrix's stance:
forward kinematics of the leg joints alone shows almost none of the sway, MuJoCo's trunk
rocks about the stance diagonal, `spqr.control.mujoco.body_pose`); the residue is its error.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numba import njit

from spqr.field import ROBOT, camera_transform
from spqr.sim import state as S

if TYPE_CHECKING:
    from spqr.sim.params import GaitLimits
    from spqr.sim.world import World

FADE = 0.25  # s the sway takes to build up or die down (the walk engine's step-height ramp)
# camera height change per rad of body pitch (nose down lowers the camera ahead of the body)
CAMERA_LEVER = float(camera_transform(0.0, 0.0, 0.0, ROBOT)[0, 3])


def sensed_stance(stance: tuple[float, float], believed: np.ndarray
                  ) -> tuple[float, float, float]:
    """(body height mm, pitch rad, roll rad) a robot's joints give it: its standing
    `stance` (height, pitch) moved by its `believed` (pitch, roll, height) offsets, as the
    oracle's believed chain adds them (`visibility.swayed_chain`)."""
    return stance[0] + float(believed[2]), stance[1] + float(believed[0]), float(believed[1])


class BodySway:
    """Per robot: the gait phase, how much it steps (0..1) and the residue; `offsets` (n, 3)
    is this frame's (pitch, roll, height) from the standing stance (rad, rad, mm), `believed`
    the periodic part of it that the robot knows from its walk phase."""

    def __init__(self, n: int, rng: np.random.Generator) -> None:
        self.rng = rng
        self.phase: np.ndarray | None = None  # drawn at the first swaying step
        self.activity = np.zeros(n)
        self.residue = np.zeros((n, 3))
        self.offsets = np.zeros((n, 3))
        self.believed = np.zeros((n, 3))
        self._gaits: tuple[object, tuple[str, ...], GaitTable] | None = None
        self._decays: dict[float, tuple[np.ndarray, np.ndarray]] = {}  # of the gait table

    def gait_table(self, world: World) -> GaitTable:
        """The sway figures of the gaits the robots walk with now (kept until one changes)."""
        names, known = tuple(slot.gait for slot in world.slots), world.params.gaits
        if self._gaits is None or self._gaits[0] is not known or self._gaits[1] != names:
            self._gaits = (known, names, GaitTable.of([known[name] for name in names]))
            self._decays = {}
        return self._gaits[2]

    def decay(self, table: GaitTable, dt: float) -> tuple[np.ndarray, np.ndarray]:
        """The residue's memory over dt s and the weight of its fresh draw (n, 3), kept per
        dt while the gait table stands (a frame is 4 or 5 ticks)."""
        if dt not in self._decays:
            keep = np.exp(-dt / table.residue_time)
            self._decays[dt] = keep, np.sqrt(1.0 - keep * keep)
        return self._decays[dt]

    def step(self, world: World, dt: float) -> None:
        if not world.params.motion.body_sway:
            return
        if self.phase is None:
            self.phase = self.rng.random(len(self.activity))
        stepping = world.robots[:, S.POSTURE] == S.POSTURE_WALKING
        table = self.gait_table(world)
        keep, fresh = self.decay(table, dt)
        noise = self.rng.standard_normal(self.residue.shape)
        sway_step(self.phase, self.activity, self.residue, self.offsets, self.believed,
                  stepping, table.frequency, table.std, table.residue_std, noise, dt, keep,
                  fresh, CAMERA_LEVER)


@dataclass(frozen=True, slots=True)
class GaitTable:
    """Per robot, of the gait it walks with: step frequency (Hz), sway std, residue std and
    the residue's correlation time (n, 3: pitch, roll, camera height; rad, rad, mm; s)."""

    frequency: np.ndarray
    std: np.ndarray
    residue_std: np.ndarray
    residue_time: np.ndarray

    @classmethod
    def of(cls, gaits: list[GaitLimits]) -> GaitTable:
        return cls(np.array([g.step_frequency for g in gaits]),
                   np.array([(g.sway_pitch, g.sway_roll, g.sway_camera_height)
                             for g in gaits]).reshape(-1, 3),
                   np.array([(g.sway_residue_pitch, g.sway_residue_roll,
                              g.sway_residue_camera_height) for g in gaits]).reshape(-1, 3),
                   np.array([(g.sway_residue_pitch_time, g.sway_residue_roll_time,
                              g.sway_residue_camera_height_time) for g in gaits]
                            ).reshape(-1, 3).clip(1e-6))


@njit(cache=True)
def sway_step(phase: np.ndarray, activity: np.ndarray, residue: np.ndarray,
              offsets: np.ndarray, believed: np.ndarray, stepping: np.ndarray,
              frequency: np.ndarray, std: np.ndarray, residue_std: np.ndarray,
              noise: np.ndarray, dt: float, keep: np.ndarray, fresh: np.ndarray,
              lever: float) -> None:
    """One frame of every robot's sway, in place: the activity fades in or out over FADE s,
    the phase runs at the step frequency, the residue is a unit AR(1) per axis (keep, fresh:
    its memory and the weight of this frame's normal `noise`, per robot and axis). The periodic part
    carries the variance of each std that the residue leaves; the camera height is in
    quadrature with the pitch (times `lever`), so that it has the measured std. `believed`
    gets the periodic part, `offsets` adds the residue. One loop instead of ~20 numpy calls
    on 8-row arrays."""
    two_pi = 2.0 * math.pi
    for i in range(phase.shape[0]):
        act = min(max(activity[i] + (dt if stepping[i] else -dt) / FADE, 0.0), 1.0)
        activity[i] = act
        phase[i] = (phase[i] + frequency[i] * dt * (1.0 if act > 0.0 else 0.0)) % 1.0
        for k in range(3):
            residue[i, k] = keep[i, k] * residue[i, k] + fresh[i, k] * noise[i, k]
        pitch_amp = _cycle_amplitude(std[i, 0], residue_std[i, 0])
        roll_amp = _cycle_amplitude(std[i, 1], residue_std[i, 1])
        height_cycle = _cycle_amplitude(std[i, 2], residue_std[i, 2])
        pitch_lift = lever * pitch_amp
        height_amp = math.sqrt(max(height_cycle * height_cycle - pitch_lift * pitch_lift, 0.0))
        angle = two_pi * phase[i]
        periodic = (pitch_amp * math.sin(2.0 * angle), roll_amp * math.sin(angle),
                    height_amp * math.cos(2.0 * angle))
        for k in range(3):
            believed[i, k] = act * periodic[k]
            offsets[i, k] = believed[i, k] + act * residue_std[i, k] * residue[i, k]


@njit(cache=True)
def _cycle_amplitude(std: float, residue_std: float) -> float:
    """Amplitude of the sine that carries the variance of `std` the residue leaves."""
    return math.sqrt(2.0 * max(std * std - residue_std * residue_std, 0.0))
