"""The Variable Lighting Challenge in simulation: one challenger, two obstacles, changing light.

Only the challenger thinks and sees: its camera image is rendered each frame under the
lighting schedule (with `oracle` perception its percepts come from the truth instead,
through the honest percept model, or exactly: `exact`, the upper bound); the obstacles
stand still and need neither. The `ChallengeReferee` scores.
Each frame also records whether the ball and a goal were in the image (enough of their
pixels, `PRESENT` of `spqr perception eval`) and whether the robot's percepts had them:
detection recall against the light level over time.
"""

from __future__ import annotations

import dataclasses
import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from spqr.core import ConfigError
from spqr.experiments.fidelity import DEFAULT as DEFAULT_FIDELITY
from spqr.experiments.fidelity import preset_files
from spqr.experiments.robot_view import robot_view
from spqr.experiments.schedule import FRAMES_PER_SECOND, ticks_in_frame
from spqr.experiments.stats import MatchStats, game_record
from spqr.field import FIELD, Color, normalize_angle
from spqr.perception.object_metrics import PRESENT
from spqr.replay import ReplayWriter
from spqr.representations.camera import COLOR_CODE, CameraImage, PixelTruth
from spqr.representations.game import TeamColor
from spqr.representations.modeling import FrameInfo, GroundTruthPose, PlayerIdentity
from spqr.representations.motion import JointAngles
from spqr.representations.percepts import BallPercept, LandmarkPercept, Percepts
from spqr.robot.agent import Agent
from spqr.sim import state as S
from spqr.sim.camera import CameraRenderer
from spqr.sim.challenge_referee import CHALLENGER, ChallengeReferee
from spqr.sim.challenge_rules import ChallengeRules
from spqr.sim.lighting_schedule import ScheduledLighting, load_schedule
from spqr.sim.oracle import Oracle
from spqr.sim.oracle_config import OracleConfig
from spqr.sim.params import SimParams
from spqr.sim.render_scene import OBJ_BALL, OBJ_GOAL
from spqr.sim.sway import sensed_stance
from spqr.sim.world import TICK, World

SEGMENTERS = {"dynamic": ("spqr", "camera"), "color_table": ("spqr_color_table", "camera"),
              "oracle": ("spqr", "oracle"), "exact": ("spqr", "oracle")}
"""--segmenter -> (team config of the challenger, perception source). `oracle` percepts go
through the fidelity preset's percept model (the honest one by default), `exact` ones are
the visible truth (`OracleConfig.exact()`): the upper bound of perception."""
CHALLENGER_NUMBER = 2  # a field player: number 1 would be the keeper of the role assignment
NO_IMAGE = CameraImage()


@dataclass(slots=True)
class ChallengeConfig:
    """Everything one challenge run is reproducible from (with the code version)."""

    seed: int = 1
    segmenter: str = "dynamic"
    schedule: str = "combined"  # NAME of configs/lighting.toml, FILE.toml:NAME, random[:N]
    duration: float | None = None  # s; None: the rules' 3 minutes
    rules: Path | None = None  # TOML with a [rules] table (ChallengeRules and league Rules keys)
    team: str | None = None  # the challenger's team config; None: the segmenter's
    out: Path | None = None
    fidelity: str = DEFAULT_FIDELITY

    def check(self) -> None:
        if self.segmenter not in SEGMENTERS:
            raise ConfigError(f"--segmenter {self.segmenter!r}: expected one of "
                              f"{', '.join(SEGMENTERS)}")
        if self.duration is not None and not self.duration > 0:
            raise ConfigError(f"--duration {self.duration}: must be > 0 s")
        preset_files(self.fidelity)

    def to_dict(self) -> dict[str, Any]:
        return {k: (str(v) if isinstance(v, Path) else v)
                for k, v in dataclasses.asdict(self).items()}


@dataclass(slots=True)
class ChallengeResult:
    """The score and what it cost: goals, own goals, penalties, their times (s)."""

    goals: int
    own_goals: int
    penalties: int
    points: int
    goal_times: list[float]
    own_goal_times: list[float]
    penalty_list: list[tuple[float, str]]
    frames: int
    sim_seconds: float
    cpu_seconds: float
    wall_seconds: float
    replay: Path | None
    stats: MatchStats = field(repr=False)  # per robot: walked, touches, kicks, penalized
    detections: np.ndarray = field(repr=False)  # per frame: DETECTION_COLUMNS

    @property
    def score(self) -> dict[str, int]:
        """As a match's: the challenger's goals (red), the balls into its own goal (blue)."""
        return {"red": self.goals, "blue": self.own_goals}

    def to_dict(self) -> dict[str, Any]:
        return {"goals": self.goals, "own_goals": self.own_goals, "penalties": self.penalties,
                "points": self.points, "goal_times": self.goal_times,
                "own_goal_times": self.own_goal_times,
                "penalty_list": [list(p) for p in self.penalty_list], "frames": self.frames,
                "sim_seconds": round(self.sim_seconds, 2),
                "cpu_seconds": round(self.cpu_seconds, 2),
                "wall_seconds": round(self.wall_seconds, 2),
                "replay": None if self.replay is None else str(self.replay),
                "recall": recall(self.detections)}


DETECTION_COLUMNS = ("time", "light", "ball_present", "ball_seen", "goal_present", "goal_seen")


def recall(detections: np.ndarray) -> dict[str, float | None]:
    """Share of the frames with the ball (a goal) in the image in which the robot saw it."""
    out: dict[str, float | None] = {}
    for k, name in ((2, "ball"), (4, "goal")):
        present = detections[:, k] > 0 if len(detections) else np.zeros(0, bool)
        out[name] = (round(float(detections[present, k + 1].mean()), 3) if present.any()
                     else None)
    return out


class LightingChallenge:
    """Builds the world of a `ChallengeConfig` and runs the challenge to its time limit."""

    def __init__(self, config: ChallengeConfig) -> None:
        config.check()
        self.config = config
        rules = ChallengeRules.load(config.rules) if config.rules else ChallengeRules()
        if config.duration is not None:
            rules = dataclasses.replace(rules, duration=config.duration)
        self.rules = rules
        root = np.random.default_rng(config.seed)
        world_rng, place_rng, self.oracle_rng = (np.random.default_rng(s)
                                                 for s in root.integers(2**63, size=3))
        team, self.perception = SEGMENTERS[config.segmenter]
        self.team = config.team or team
        color = TeamColor.RED
        roster = [(color, CHALLENGER_NUMBER)] + [(color.opponent, CHALLENGER_NUMBER + k)
                                                 for k in range(rules.obstacles)]
        files = preset_files(config.fidelity)
        self.world = World(roster, world_rng, SimParams.load(files.get("sim_params")))
        self.referee = ChallengeReferee(self.world, rules, place_rng)
        self.lighting: ScheduledLighting = load_schedule(config.schedule, seed=config.seed)
        self.camera = CameraRenderer(self.lighting) if self.perception == "camera" else None
        self.oracle = None if self.camera is not None else Oracle(
            OracleConfig.exact() if config.segmenter == "exact"
            else OracleConfig.load(files["oracle"]) if "oracle" in files else OracleConfig())
        self.agent = Agent(self.team, PlayerIdentity(color, CHALLENGER_NUMBER), self.perception)
        self.stats = MatchStats(self.world)
        self.flip = rules.attack_sign < 0  # the team frame is the global one turned
        self.frame = 0
        self.detections: list[tuple[float, ...]] = []
        # the schedule's changes, as timeline events of the replay beside the referee's
        self.light_events = [{"time": at, "kind": "lighting", "team": None, "player": 0,
                              "detail": text} for at, text in self.lighting.schedule.events()]

    def header(self) -> dict[str, Any]:
        schedule = self.lighting.schedule
        return {
            "seed": self.config.seed, "config": self.config.to_dict(),
            "challenge": "lighting", "rules": rules_record(self.rules),
            "field": dataclasses.asdict(FIELD),
            "teams": [{"color": "red", "config": self.team}, {"color": "blue", "config": "obstacles"}],
            "robots": [{"team": s.team.value, "number": s.number} for s in self.world.slots],
            "frames_per_second": FRAMES_PER_SECOND, "particles_every": 10,
            "lighting": {"schedule": schedule.name, "description": schedule.description,
                         "changes": [{"time": at, "detail": text}
                                     for at, text in schedule.events()]},
        }

    def run(self, progress: Callable[[float, int], None] | None = None,
            on_frame: Callable[[dict[str, Any]], None] | None = None) -> ChallengeResult:
        """Play to the time limit; `progress(sim seconds, points)` twice a simulated second,
        `on_frame` with every frame's replay record (the live viewer)."""
        wall, cpu = time.perf_counter(), time.process_time()
        writer = ReplayWriter(self.config.out, self.header()) if self.config.out else None
        try:
            while not self.referee.finished:
                record = self.step(writer is not None or on_frame is not None)
                if writer:
                    writer.frame(record)
                if on_frame:
                    on_frame(record)
                if progress and self.frame % (FRAMES_PER_SECOND // 2) == 0:
                    progress(self.world.tick * TICK, self.referee.points)
            result = self.result(time.perf_counter() - wall, time.process_time() - cpu)
            if writer:
                writer.summary({"score": result.score, "stats": result.stats.rows(),
                                "challenge": result.to_dict(), "frames": result.frames})
        finally:
            if writer:
                writer.close()
        return result

    def step(self, record: bool = True) -> dict[str, Any] | None:
        """One cognition frame of the challenger; its replay record when `record`."""
        world, game = self.world, self.referee.state
        now = world.tick * TICK
        dt = ticks_in_frame(self.frame) * TICK
        x, y, theta = (float(v) for v in world.robots[CHALLENGER, [S.X, S.Y, S.TH]])
        truth_pose = (GroundTruthPose(-x, -y, normalize_angle(theta + math.pi)) if self.flip
                      else GroundTruthPose(x, y, theta))
        penalized = world.robots[CHALLENGER, S.POSTURE] == S.POSTURE_PENALIZED
        sensed, truth = self.sense(now, penalized)
        request = self.agent.think((game, FrameInfo(self.frame, now), world.odometry(CHALLENGER),
                                    world.motion_info(CHALLENGER), truth_pose, *sensed))
        if not penalized:
            self.detect(now, x, y, truth)
        world.command(CHALLENGER, request, dt)
        n_before = len(self.referee.events)
        events = world.step(ticks_in_frame(self.frame))
        game = self.referee.update(events, events.ticks * TICK)
        self.stats.record(events.ticks * TICK)
        self.frame += 1
        if not record:
            return None
        end = world.tick * TICK
        views = [robot_view(self.agent.blackboard, self.flip, request, bool(penalized), now)]
        views += [{"motion": "stand", "walk": [0, 0, 0], "penalized": False}] * self.rules.obstacles
        lights = [e for e in self.light_events if now <= e["time"] < end]
        return {"frame": self.frame - 1, "tick": world.tick, "time": round(end, 3),
                "game": game_record(game), "truth": self.truth(), "robots": views,
                "light": round(self.lighting.level(now, x, y), 3),
                "events": [e.to_dict() for e in self.referee.events[n_before:]] + lights}

    def sense(self, now: float, penalized: bool) -> tuple[tuple[Any, ...], PixelTruth | None]:
        """The challenger's camera image and joint angles, or its oracle percepts; nothing
        seen while penalized (off the field). As in a match (`spqr.experiments.match`) the
        walking body's sway moves the true camera of the renderer and the oracle, and the
        joints tell the robot its stance plus the part of the sway its walk phase knows."""
        world = self.world
        head = world.slots[CHALLENGER].head
        on = np.flatnonzero(world.robots[:, S.POSTURE] != S.POSTURE_PENALIZED)
        bodies = np.ascontiguousarray(world.robots[on][:, [S.X, S.Y, S.TH]])
        teams = world.robots[on, S.TEAM].astype(np.int64)
        heads = np.array([world.slots[i].head for i in on]).reshape(-1, 3)
        sway, believed = world.sway.offsets[on], world.sway.believed[on]
        if self.camera is not None:
            joints = JointAngles(*(float(a) for a in head),
                                 *sensed_stance(self.camera.stance, world.sway.believed[CHALLENGER]))
            if penalized:
                return (NO_IMAGE, joints), None
            image, truth = self.camera.render(bodies, teams, heads, world.ball_position,
                                              CHALLENGER, now, indices=on, sway=sway)
            return (image, joints), truth
        seen = Percepts()
        if not penalized:
            row = np.flatnonzero(on == CHALLENGER)[:1]
            seen = self.oracle.perceive_team(bodies, heads[row], world.ball_position, teams,
                                             self.oracle_rng, observers=row, ids=on,
                                             time=now, sway=sway[row],
                                             believed=believed[row])[0]
        return (seen.ball, seen.landmarks, seen.lines, seen.robots, NO_IMAGE), None

    def detect(self, now: float, x: float, y: float, truth: PixelTruth | None) -> None:
        """Was the ball (the attacked goal) in the image, and did the percepts have it?"""
        bb = self.agent.blackboard
        goal_color = Color.SKYBLUE if self.rules.attack_sign > 0 else Color.YELLOW
        ball_seen = bb[BallPercept].seen
        goal_seen = any(g.color is goal_color for g in bb[LandmarkPercept].goals)
        if truth is None:  # oracle: no image; what it perceives is what was there
            ball_present, goal_present = ball_seen, goal_seen
        else:
            ball_present = pixels(truth, OBJ_BALL, Color.ORANGE) >= PRESENT["ball"]
            goal_present = pixels(truth, OBJ_GOAL[goal_color], goal_color) >= PRESENT["goal"]
        self.detections.append((now, self.lighting.level(now, x, y), ball_present,
                                ball_present and ball_seen, goal_present,
                                goal_present and goal_seen))

    def truth(self) -> dict[str, Any]:
        w = self.world
        bodies = np.round(w.robots[:, [S.X, S.Y, S.TH]], 3).tolist()
        heads = np.round(np.array([s.head for s in w.slots]), 3).tolist()
        return {"robots": [[*b, w.posture(i).value, h]
                           for i, (b, h) in enumerate(zip(bodies, heads, strict=True))],
                "ball": np.round(w.ball, 1).tolist()}

    def result(self, wall: float, cpu: float) -> ChallengeResult:
        score = self.referee.score
        return ChallengeResult(
            len(score.goal_times), len(score.own_goal_times), len(score.penalties),
            self.referee.points, score.goal_times, score.own_goal_times, score.penalties,
            self.frame, self.world.tick * TICK, cpu, wall, self.config.out, self.stats,
            np.array(self.detections, dtype=float).reshape(-1, len(DETECTION_COLUMNS)))


def pixels(truth: PixelTruth, obj: int, color: Color) -> int:
    """Pixels of object `obj` that show in its own colour."""
    return int(np.count_nonzero((truth.objects == obj) & (truth.labels == COLOR_CODE[color])))


def rules_record(rules: ChallengeRules) -> dict[str, Any]:
    out = dataclasses.asdict(rules)
    out["league"] = {k: out["league"][k] for k in ("penalty_time", "leaving_margin",
                                                    "holding_time", "fallen_time")}
    return out
