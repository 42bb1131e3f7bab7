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
