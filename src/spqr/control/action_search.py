"""Kick and block optimisation in MuJoCo: CMA-ES over keyframes, for ball speed and aim
(kicks) or goal coverage (blocks).

The middle keyframes of a kick (all but the first, which settles into the kick stance, and
the last, which returns) are the search space: each named angle within ±40° of its start
(and its joint range), each duration in 0.08..0.5 s, and the ball window's x shifted by up
to ±20 mm. A shot that tips the trunk past `tilt_limit` is penalised: the seed wants kicks
that keep the robot safe. A `symmetric` search ties each right leg to its left twin (and
leaves pans alone), so a centred kick stays left-right symmetric and aims straight. Blocks
search the twelve leg angles of their posture.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from spqr.control.actions import Action, BallWindow
from spqr.control.gait import GaitParameters
from spqr.control.joint import HIGH, JOINT_NAMES, LOW, index
from spqr.control.keyframe import Keyframe, KeyframeMotion
from spqr.control.mujoco.trials import (
    GOAL_WIDTH,
    Coverage,
    KickEffect,
    block_coverage,
    kick_effect,
)
from spqr.control.optimize import Mapper, cma_search

SPAN = math.radians(40.0)
DURATION = (0.08, 0.5)
SHIFT = 20.0  # mm
FALL_PENALTY = 1000.0


@dataclass(frozen=True, slots=True)
class KickObjective:
    """Score = speed x hit rate - aim x direction std (deg) - falls - tilt beyond the limit.

    With a target speed (a precise kick) the speed term becomes (target - |speed - target|
    - speed std) x hit rate: the ball should go as fast as asked, every time. With a target
    direction (deg, robot frame) the aim term also counts the mean's miss of it.
    """

    tilt_limit: float = 25.0  # deg
    tilt_weight: float = 20.0  # score per degree beyond the limit
    aim_weight: float = 3.0
    target_speed: float | None = None  # mm/s
    target_direction: float | None = None  # deg

    def score(self, e: KickEffect) -> float:
        if self.target_speed is None:
            speed = e.speed_mean
        else:
            speed = self.target_speed - abs(e.speed_mean - self.target_speed) - e.speed_std
        aim = e.direction_std
        if self.target_direction is not None:
            aim += abs(e.direction_mean - self.target_direction)
        return (speed * e.hit_rate - self.aim_weight * aim
                - FALL_PENALTY * e.falls / e.shots
                - self.tilt_weight * max(0.0, e.max_tilt - self.tilt_limit))


@dataclass(slots=True)
class KickSpace:
    """Unit cube ↔ the middle keyframes of a kick (angles, durations) and its window shift;
    `symmetric`: only the left legs (and the head's tilt and nod) are searched, each right
    leg copies its left twin."""

    base: Action
    symmetric: bool = False
    shift: float = SHIFT  # mm the window's x may move; 0 keeps the window where it is
    slots: list[tuple[int, str]] = field(init=False)

    def __post_init__(self) -> None:
        middle = range(1, len(self.base.motion.frames) - 1)
        self.slots = [(i, n) for i in middle for n in self.base.motion.frames[i].joints
                      if not self.symmetric or not _tied(n)]

    def _bounds(self, i: int, name: str) -> tuple[float, float]:
        start = self.base.motion.frames[i].joints[name]
        j = index(name)
        return max(LOW[j], start - SPAN), min(HIGH[j], start + SPAN)

    @property
    def size(self) -> int:
        return len(self.slots) + len(self.base.motion.frames) - 2 + 1

    def encode(self) -> np.ndarray:
        angles = [(self.base.motion.frames[i].joints[n] - lo) / (hi - lo)
                  for (i, n), (lo, hi) in ((s, self._bounds(*s)) for s in self.slots)]
        durations = [(f.duration - DURATION[0]) / (DURATION[1] - DURATION[0])
                     for f in self.base.motion.frames[1:-1]]
        return np.clip(np.array(angles + durations + [0.5]), 0.0, 1.0)

    def decode(self, x: np.ndarray) -> Action:
        x = np.clip(x, 0.0, 1.0)
        frames = [dict(f.joints) for f in self.base.motion.frames]
        for k, (i, name) in enumerate(self.slots):
            lo, hi = self._bounds(i, name)
            frames[i][name] = lo + float(x[k]) * (hi - lo)
            if self.symmetric and name[:1] == "l" and name[2:3] == "_":
                frames[i]["r" + name[1:]] = frames[i][name]
        n = len(self.slots)
        durations = [f.duration for f in self.base.motion.frames]
        for k in range(1, len(durations) - 1):
            durations[k] = DURATION[0] + float(x[n + k - 1]) * (DURATION[1] - DURATION[0])
        motion = KeyframeMotion(self.base.name, tuple(
            Keyframe(d, j) for d, j in zip(durations, frames, strict=True)))
        window = self.base.window
        if window is not None:
            shift = (float(x[-1]) - 0.5) * 2 * self.shift
            window = BallWindow((window.x[0] + shift, window.x[1] + shift), window.y)
        return dataclasses.replace(self.base, motion=motion, window=window)


def _tied(name: str) -> bool:
    """Joints a symmetric kick does not search: right legs (they copy the left) and pans."""
    return (name[:1] == "r" and name[2:3] == "_") or name in ("head_pan", "tail_pan")


@dataclass(slots=True)
class KickResult:
    """Best kick found, its measured effect, the start kick's effect, the learning curve."""

    best: Action
    effect: KickEffect
    start: KickEffect
    curve: list[dict[str, float]]


def evaluate_kick(action: Action, gait: GaitParameters, objective: KickObjective
                  ) -> tuple[float, KickEffect]:
    effect = kick_effect(action, gait)
    return objective.score(effect), effect


def optimize_kick(action: Action, gait: GaitParameters, generations: int = 15,
                  population: int = 10, sigma: float = 0.2, seed: int = 1,
                  objective: KickObjective = KickObjective(), mapper: Mapper | None = None,
                  progress: Callable[[int, float], None] | None = None,
                  symmetric: bool = False, shift: float = SHIFT) -> KickResult:
    """CMA-ES from `action`'s keyframes; returns the best kick and its measured effect."""
    space = KickSpace(action, symmetric, shift)
    start_score, start = evaluate_kick(action, gait, objective)
    found = cma_search(space.encode(), space.decode,
                       functools.partial(evaluate_kick, gait=gait, objective=objective),
                       (start_score, action, start), generations, population, sigma, seed,
                       mapper, progress)
    return KickResult(found.candidate, found.info, start, found.curve)


_PARTS = ("lf", "rf", "lh", "rh", "head")


def action_to_toml(action: Action) -> str:
    """`[kick.<name>]` with its window and keyframes, in the motion-actions format."""
    lines = [f"[{action.kind}.{action.name}]", f'doc = "{action.doc}"']
    if action.window is not None:
        lines += [f"ball_x = [{action.window.x[0]:.1f}, {action.window.x[1]:.1f}]",
                  f"ball_y = [{action.window.y[0]:.1f}, {action.window.y[1]:.1f}]"]
    for frame in action.motion.frames:
        lines += [f"[[{action.kind}.{action.name}.frame]]", f"duration = {frame.duration:.3f}"]
        for part in _PARTS:
            names = (("head_tilt", "head_pan", "head_nod") if part == "head" else
                     (f"{part}_rotator", f"{part}_elevator", f"{part}_knee"))
            if all(n in frame.joints for n in names):
                values = ", ".join(f"{math.degrees(frame.joints[n]):.1f}" for n in names)
                lines.append(f"{part} = [{values}]")
    return "\n".join(lines) + "\n"


@dataclass(frozen=True, slots=True)
class BlockObjective:
    """Score = reach on the block's side + half the reach on the other (mm, from where the
    keeper stood, each capped at the goal's half width); a fall costs FALL_PENALTY / 2."""

    side: str = "left"  # "left", "right" or "center" (then both sides count fully)

    def score(self, c: Coverage) -> float:
        left, right = min(c.left, GOAL_WIDTH / 2), min(-c.right, GOAL_WIDTH / 2)
        near, far = (left, right) if self.side != "right" else (right, left)
        weight = 1.0 if self.side == "center" else 0.5
        return near + weight * far - FALL_PENALTY / 2 * c.fell


@dataclass(slots=True)
class BlockSpace:
    """Unit cube ↔ the twelve leg angles of a block's posture (its first keyframe)."""

    base: Action
    names: tuple[str, ...] = field(init=False)

    def __post_init__(self) -> None:
        self.names = JOINT_NAMES[:12]

    def encode(self) -> np.ndarray:
        pose = self.base.motion.frames[0].joints
        return np.clip(np.array([(pose.get(n, 0.0) - LOW[index(n)]) / (HIGH[index(n)] -
                                                                      LOW[index(n)])
                                 for n in self.names]), 0.0, 1.0)

    def decode(self, x: np.ndarray) -> Action:
        first, *rest = self.base.motion.frames
        joints = dict(first.joints)
        for n, u in zip(self.names, np.clip(x, 0.0, 1.0), strict=True):
            joints[n] = float(LOW[index(n)] + u * (HIGH[index(n)] - LOW[index(n)]))
        held = tuple(Keyframe(f.duration, {k: joints.get(k, v) for k, v in f.joints.items()})
                     for f in rest)
        motion = KeyframeMotion(self.base.name, (Keyframe(first.duration, joints), *held))
        return dataclasses.replace(self.base, motion=motion)


@dataclass(slots=True)
class BlockSearch:
    """Best block found, its coverage, the start block's coverage, the learning curve."""

    best: Action
    coverage: Coverage
    start: Coverage
    curve: list[dict[str, float]]


def evaluate_block(action: Action, gait: GaitParameters, objective: BlockObjective
                   ) -> tuple[float, Coverage]:
    coverage = block_coverage(action, gait)
    return objective.score(coverage), coverage


def optimize_block(action: Action, gait: GaitParameters, generations: int = 20,
                   population: int = 10, sigma: float = 0.25, seed: int = 1,
                   mapper: Mapper | None = None,
                   progress: Callable[[int, float], None] | None = None) -> BlockSearch:
    """CMA-ES over a block's leg posture for goal coverage on its side, without falling."""
    space = BlockSpace(action)
    objective = BlockObjective(action.name)
    start_score, start = evaluate_block(action, gait, objective)
    found = cma_search(space.encode(), space.decode,
                       functools.partial(evaluate_block, gait=gait, objective=objective),
                       (start_score, action, start), generations, population, sigma, seed,
                       mapper, progress)
    return BlockSearch(found.candidate, found.info, start, found.curve)


