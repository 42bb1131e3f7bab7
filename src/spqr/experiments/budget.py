"""Where a match's time goes, per robot and cognition frame (`spqr match --profile`,
benchmarks/team_speed.py).

The budget wraps the parts of a built `Match` with wall-clock timers: the renderer and the
oracle, every robot module by what it provides (perception, localization, ball,
coordination, plans), the team radio, the replay records and writer (logging) and the world
(sim: motion commands, physics, referee, statistics). What no timer covers (building each
frame's sensor inputs, the loop itself) is `other`. Figures are microseconds per
robot-frame: a stage's seconds over frames x robots.
"""

from __future__ import annotations

import time
from collections import defaultdict
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from spqr.core import Module, Representation
from spqr.representations.camera import CameraImage
from spqr.representations.coordination import (
    OutgoingTeamMessage,
    PlanSync,
    RoleAssignment,
    TeamBall,
)
from spqr.representations.deliberation import ActivePlan
from spqr.representations.modeling import BallModel, ParticleCloud, RobotPose
from spqr.representations.motion import MotionRequest

STAGES = ("render", "oracle", "perception", "localization", "ball", "coordination", "plans",
          "modules", "logging", "sim", "other")
"""The budget's rows in order; `modules`: robot modules that fit no named stage."""
MODULE_STAGES: tuple[tuple[str, tuple[type[Representation], ...]], ...] = (
    ("localization", (RobotPose, ParticleCloud)),
    ("ball", (BallModel,)),
    ("coordination", (RoleAssignment, TeamBall, OutgoingTeamMessage)),
    ("plans", (MotionRequest, ActivePlan, PlanSync)),
)
PERCEPTION_PACKAGES = ("spqr.representations.perception", "spqr.representations.percepts",
                       CameraImage.__module__)


def module_stage(module: Module) -> str:
    """The stage a robot module's time counts to, from the first representation it provides."""
    for kind in module.provides:
        if kind.__module__ in PERCEPTION_PACKAGES:
            return "perception"
        for stage, kinds in MODULE_STAGES:
            if kind in kinds:
                return stage
    return "modules"


@dataclass(frozen=True, slots=True)
class BudgetRow:
    stage: str
    us_per_robot_frame: float
    share: float  # of the match's wall time


class FrameBudget:
    """Timers on one match; `attach` before `run`, `rows` after."""

    def __init__(self) -> None:
        self.seconds: dict[str, float] = defaultdict(float)
        self.robots = 0

    def timed(self, stage: str, fn: Callable[..., Any]) -> Callable[..., Any]:
        seconds, clock = self.seconds, time.perf_counter

        def run(*args: Any, **kwargs: Any) -> Any:
            start = clock()
            try:
                return fn(*args, **kwargs)
            finally:
                seconds[stage] += clock() - start

        return run

    def attach(self, match: Any) -> FrameBudget:
        """Wrap the parts of `match` (an in-process `Match`) with the timers."""
        if not match.robots_in_process:
            raise ValueError("the frame budget times robot modules in this process: "
                             "not with --processes")
        self.robots = len(match.agents)
        if match.camera is not None:
            match.camera.render_team = self.timed("render", match.camera.render_team)
        match.perceive = self.timed("oracle", match.perceive)
        threaded = match.sight_crew is not None
        if threaded:  # the sight phase's wall time: its threads' module times would overlap
            match.see_all = self.timed("perception", match.see_all)
        for agent in match.agents:
            for module in agent.manager.modules:
                if not (threaded and module in agent.sight):
                    module.update = self.timed(module_stage(module), module.update)
        if match.network is not None:
            hub = match.network
            hub.receive = self.timed("coordination", hub.receive)
            hub.send = self.timed("coordination", hub.send)
        for name in ("view", "frame_record"):
            setattr(match, name, self.timed("logging", getattr(match, name)))
        opened = match.replay_writer

        def replay_writer() -> Any:
            writer = opened()
            if writer is not None:
                writer.frame = self.timed("logging", writer.frame)
            return writer

        match.replay_writer = replay_writer
        world = match.world
        world.command = self.timed("sim", world.command)
        world.step = self.timed("sim", world.step)
        match.referee.update = self.timed("sim", match.referee.update)
        match.stats.record = self.timed("sim", match.stats.record)
        return self

    def rows(self, frames: int, wall_seconds: float) -> list[BudgetRow]:
        """Every stage that took time, plus `other` (the match's wall time not covered)."""
        robot_frames = max(1, frames * self.robots)
        seconds = dict(self.seconds)
        seconds["other"] = max(0.0, wall_seconds - sum(seconds.values()))
        return [BudgetRow(stage, 1e6 * seconds[stage] / robot_frames,
                          seconds[stage] / wall_seconds if wall_seconds else 0.0)
                for stage in STAGES if seconds.get(stage)]

    def to_dict(self, frames: int, wall_seconds: float) -> dict[str, Any]:
        rows = self.rows(frames, wall_seconds)
        return {"robots": self.robots, "frames": frames,
                "us_per_robot_frame": {r.stage: round(r.us_per_robot_frame, 1) for r in rows},
                "total_us_per_robot_frame": round(
                    1e6 * wall_seconds / max(1, frames * self.robots), 1)}
