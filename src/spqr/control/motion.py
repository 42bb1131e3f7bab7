"""The motion thread of one robot: walk or keyframe action for the body, head concurrently.

Every 8 ms `MotionEngine.step` returns one 20-joint frame: the legs from the walk engine or
the running kick/block, the head from the head controller (unless the action moves the
head itself), everything through the servo rate limiter. Head and legs are independent
resources, as in the seed's concurrency example (move the head while going to a point).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from spqr.control.actions import Action, load_actions
from spqr.control.errors import ControlError
from spqr.control.gait import GaitParameters, load_gaits
from spqr.control.head import HeadController
from spqr.control.joint import FRAME, HEAD, RateLimiter
from spqr.control.walk import WalkEngine, WalkRequest, stance
from spqr.representations.motion import (
    MotionInfo,
    MotionRequest,
    MotionType,
    OdometryData,
    Posture,
)


@dataclass(slots=True)
class MotionEngine:
    """Walk engine + action player + head controller behind one rate limiter."""

    gaits: dict[str, GaitParameters] = field(default_factory=load_gaits)
    actions: dict[tuple[str, str], Action] = field(default_factory=load_actions)
    gait_name: str = "normal"
    walk: WalkEngine = field(init=False)
    head: HeadController = field(init=False)
    limiter: RateLimiter = field(init=False)
    _action: tuple[Action, np.ndarray] | None = None
    _action_frame: int = 0

    def __post_init__(self) -> None:
        gait = self._gait(self.gait_name)
        self.walk = WalkEngine(gait)
        self.head = HeadController(gait.body_height, gait.body_pitch)
        self.limiter = RateLimiter(stance(gait))

    def _gait(self, name: str) -> GaitParameters:
        if name not in self.gaits:
            raise ControlError(f"no gait {name!r} (known: {', '.join(sorted(self.gaits))})")
        return self.gaits[name]

    @property
    def busy(self) -> bool:
        """True while a kick or block is playing (it cannot be interrupted)."""
        return self._action is not None

    @property
    def playing(self) -> str | None:
        """Kind ('kick' or 'block') of the action playing, or None."""
        return self._action[0].kind if self._action is not None else None

    def start_action(self, kind: str, name: str) -> None:
        """Start a kick or block from the current posture (ignored while one is playing)."""
        if self.busy:
            return
        action = self.actions.get((kind, name))
        if action is None:
            known = ", ".join(f"{k}.{n}" for k, n in sorted(self.actions))
            raise ControlError(f"no {kind} {name!r} (known: {known})")
        self._action = (action, action.motion.trajectory(self.limiter.angles))
        self._action_frame = 0

    def step(self, request: WalkRequest | None = None, gait: str | None = None) -> np.ndarray:
        """One 8 ms frame: walk `request` (None = stand) unless an action is playing."""
        if gait is not None and gait != self.walk.gait.name:
            g = self._gait(gait)
            self.walk.set_gait(g)
            self.head.body_height, self.head.body_pitch = g.body_height, g.body_pitch
        head = self.head.step(FRAME)
        if self._action is not None:
            action, frames = self._action
            target = frames[self._action_frame].copy()
            self._action_frame += 1
            if self._action_frame >= len(frames):
                self._action = None
            if not any(j.startswith("head") for f in action.motion.frames for j in f.joints):
                target[HEAD] = head
        else:
            target = self.walk.step(request or WalkRequest(), walking=request is not None)
            target[HEAD] = head
        return self.limiter(target)


def execute(engine: MotionEngine, request: MotionRequest) -> tuple[np.ndarray, MotionInfo,
                                                                    OdometryData]:
    """One motion frame for the stack's `MotionRequest`: joints, what runs, odometry.

    A kick or block starts when requested and plays to its end (requests meanwhile are
    ignored), the head follows the request's angles, walking uses the request's gait.
    """
    if request.motion in (MotionType.KICK, MotionType.BLOCK) and not engine.busy:
        kind = "kick" if request.motion is MotionType.KICK else "block"
        engine.start_action(kind, (request.kick if kind == "kick" else request.block).value)
    engine.head.set_angles(request.head_tilt, request.head_pan, request.head_nod)
    playing = engine.playing
    walk = WalkRequest(request.vx, request.vy, request.omega)
    joints = engine.step(walk if request.motion is MotionType.WALK else None, request.gait)
    posture = Posture.STANDING
    if playing is not None:
        posture = Posture.KICKING if playing == "kick" else Posture.BLOCKING
    elif request.motion is MotionType.WALK:
        posture = Posture.WALKING
    o = engine.walk.odometry
    return joints, MotionInfo(posture=posture, busy=engine.busy), OdometryData(o.x, o.y, o.theta)
