"""One match: world, referee, oracle percepts and eight robot stacks, stepped frame by frame.

The loop per cognition frame (30 Hz): every robot perceives (oracle), thinks (its module
graph) and commands its body; the world advances 4 or 5 ticks; the referee judges; the frame
goes to the replay, flushed at once.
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

from spqr.coordination.channel import Channel
from spqr.coordination.config import DEFAULT_RADIO, load_channel
from spqr.coordination.match_wiring import NetworkedTeams
from spqr.coordination.network import TeamNetwork
from spqr.core import ConfigError, Representation
from spqr.core.threads import ThreadCrew
from spqr.experiments.fidelity import DEFAULT as DEFAULT_FIDELITY
from spqr.experiments.fidelity import preset_files
from spqr.experiments.gamecontroller_link import GameControllerLink, LinkConfig
from spqr.experiments.robot_view import robot_view
from spqr.experiments.schedule import FRAMES_PER_SECOND, ticks_in_frame
from spqr.experiments.stats import MatchStats, game_record
from spqr.field import FIELD, normalize_angle
from spqr.replay import ReplayWriter
from spqr.replay.background import BackgroundReplayWriter
from spqr.replay.rounding import round_value
from spqr.representations.camera import CameraImage
from spqr.representations.coordination import RoleAssignment, TeamMessages
from spqr.representations.deliberation import ActivePlan, PlanLogDirectory
from spqr.representations.game import TEAM_COLORS, GamePhase, GameState, TeamColor
from spqr.representations.modeling import (
    FrameInfo,
    GroundTruthPose,
    PlayerIdentity,
    RobotPose,
)
from spqr.representations.motion import (
    JointAngles,
    MotionInfo,
    MotionRequest,
    OdometryData,
    Posture,
)
from spqr.representations.perception import SegmentedImage
from spqr.representations.percepts import (
    BallPercept,
    LandmarkPercept,
    LinePercept,
    Percepts,
    RobotPercept,
)
from spqr.robot.agent import PERCEPTION_SOURCES, Agent
from spqr.robot.team import team_config_path, team_oracle
from spqr.sim import state as S
from spqr.sim.camera import CameraRenderer
from spqr.sim.lighting_schedule import match_lighting
from spqr.sim.oracle import Oracle
from spqr.sim.oracle_config import OracleConfig
from spqr.sim.params import SimParams
from spqr.sim.referee import Referee, Rules
from spqr.sim.sway import sensed_stance
from spqr.sim.world import TICK, World


def robot_sight(agent: Any, perception: str) -> dict[str, str | None]:
    """Where a robot's percepts came from: `percepts` oracle or camera, and `segmenter` the
    module that made its SegmentedImage (None when nothing segments: oracle percepts)."""
    segmenter = agent.manager.providers.get(SegmentedImage)
    return {"percepts": perception, "segmenter": segmenter.name if segmenter else None}


def stack_reads(agent: Any) -> frozenset[type[Representation]]:
    """Every representation some module of a robot's stack requires or uses."""
    return frozenset(kind for module in agent.manager.modules
                     for kind in module.requires + module.uses)


NOTHING_SEEN = Percepts()
POSTURE_NAME = {posture: posture.value for posture in Posture}  # `value` is a property
OTHER_PERCEPTS = frozenset((LandmarkPercept, LinePercept, RobotPercept))  # than the ball
NO_IMAGE = CameraImage()  # oracle mode, or a penalized robot
PROGRESS_FRAMES = FRAMES_PER_SECOND // 2


@dataclass(slots=True)
class MatchConfig:
    """Everything a match is reproducible from (with the code version)."""

    seed: int = 1
    half_duration: float = 600.0  # s of PLAYING per half
    halves: int = 2
    teams: tuple[str, str] = ("baseline", "baseline")  # red, blue team configs
    perception: str = "oracle"
    out: Path | None = None
    sim_params: Path | None = None
    players_per_team: int = 4
    numbers: tuple[tuple[int, ...], tuple[int, ...]] | None = None  # red, blue; else 1..players
    rules: Path | None = None  # TOML with a [rules] table (durations, penalties)
    gamecontroller: LinkConfig | None = None  # also broadcast GameController packets (port, version)
    robots_hear_gamecontroller: bool = False  # robots read the game state only from the packets
    lighting: str = "constant"  # camera renderer's light: a scenario or schedule of configs/lighting.toml
    radio: Path | None = None  # team network: a coordination TOML's [channel] (loss, delay...)
    record_camera: int | None = None  # robot index whose camera frames go into the replay
    camera_every: int = 1  # record every k-th frame of that robot's camera
    plan_logs: Path | None = None  # folder for each robot's plan log (<team><number>.pnp.jsonl)
    particles_every: int = 10  # record the particle clouds every k-th frame (3 Hz: they are bulky)
    replay_process: bool = False  # a second process encodes and writes the replay (2 cores)
    oracle: Path | None = None  # percept model: a TOML's [oracle] table (OracleConfig)
    fidelity: str = DEFAULT_FIDELITY  # preset of configs/fidelity.toml: "honest" or "ideal"

    def check(self) -> None:
        if self.perception not in PERCEPTION_SOURCES:
            raise ConfigError(f"--perception {self.perception!r}: expected one of "
                              f"{', '.join(PERCEPTION_SOURCES)}")
        if self.half_duration <= 0 or self.halves < 1:
            raise ConfigError("match duration: --duration must be > 0 s and --halves >= 1")
        if not 1 <= self.players_per_team <= 4:
            raise ConfigError("players per team must be 1..4")
        for numbers in self.numbers or ():
            if not numbers or len(set(numbers)) != len(numbers) or not all(1 <= n <= 4 for n in numbers):
                raise ConfigError(f"player numbers {numbers}: expected 1 to 4 distinct numbers 1..4")
        for team in self.teams:
            team_config_path(team)
        preset_files(self.fidelity)
        if self.record_camera is not None:
            robots = sum(len(numbers) for numbers in self.team_numbers())
            if not 0 <= self.record_camera < robots:
                raise ConfigError(f"--record-camera {self.record_camera}: expected a robot index "
                                  f"0..{robots - 1} (the replay's robot order)")
            if self.perception != "camera":
                raise ConfigError("--record-camera needs --perception camera")
            if self.camera_every < 1:
                raise ConfigError("--camera-every must be >= 1")
        if self.particles_every < 1:
            raise ConfigError("particles_every must be >= 1")

    def team_numbers(self) -> tuple[tuple[int, ...], tuple[int, ...]]:
        """The player numbers of red and blue on the field."""
        return self.numbers or (tuple(range(1, self.players_per_team + 1)),) * 2

    def to_dict(self) -> dict[str, Any]:
        return {k: (str(v) if isinstance(v, Path) else v)
                for k, v in dataclasses.asdict(self).items()}


@dataclass(slots=True)
class MatchResult:
    score: dict[str, int]
    stats: MatchStats
    replay: Path | None
    frames: int
    sim_seconds: float
    wall_seconds: float
    events: list[dict[str, Any]] = field(default_factory=list)

    @property
    def real_time_factor(self) -> float:
        return self.sim_seconds / self.wall_seconds if self.wall_seconds else float("inf")


class Match:
    """Builds the world and the teams of a `MatchConfig` and plays it."""

    robots_in_process = True  # the robot stacks run here (`ProcessMatch`: one process each)

    def __init__(self, config: MatchConfig) -> None:
        config.check()
        self.config = config
        root = np.random.default_rng(config.seed)
        self.world_rng, self.oracle_rng = (np.random.default_rng(s)
                                           for s in root.integers(2**63, size=2))
        colors = TEAM_COLORS
        roster = [(c, n) for c, team in zip(colors, config.team_numbers(), strict=True)
                  for n in team]
        self.files = files = preset_files(config.fidelity) | {
            part: path for part in ("oracle", "radio", "sim_params")
            if (path := getattr(config, part)) is not None}
        self.world = World(roster, self.world_rng, SimParams.load(files.get("sim_params")))
        rules = Rules.load(config.rules) if config.rules else Rules()
        self.referee = Referee(self.world, dataclasses.replace(
            rules, half_duration=config.half_duration, halves=config.halves))
        self.oracles = self.team_oracles(config, files.get("oracle"))
        # Camera mode renders every robot's image each frame and the robots' own perception
        # modules make the percepts from it and the head joint angles; oracle mode gives them.
        self.camera = (CameraRenderer(match_lighting(config.lighting, seed=config.seed))
                       if config.perception == "camera" else None)
        self.sight_crew = (ThreadCrew(self.camera.workers, "sight")
                           if self.camera is not None and self.camera.workers > 1 else None)
        self.recorder = None
        if config.record_camera is not None:
            from spqr.replay.camera_frames import CameraRecorder

            self.recorder = CameraRecorder(config.record_camera, config.camera_every)
        self.agents = self.make_agents(roster)
        if config.plan_logs is not None:
            self.open_plan_logs(config.plan_logs, roster)
        self.network = self.team_network(config, root)
        if self.network is not None:
            self.agents = self.network.wrap(self.agents)
        self.stats = MatchStats(self.world)
        self.roles: list[str | None] = [None] * len(self.agents)  # last real role of each robot
        # modules that declare a truth representation; a pose read from the truth has no error
        self.stats.truth_modules = [[m.name for m in a.manager.truth_readers()] for a in self.agents]
        self.stats.sight = [robot_sight(a, config.perception) for a in self.agents]
        self.reads_truth = {i for i, a in enumerate(self.agents)
                            if (pose := a.manager.providers.get(RobotPose)) and pose.reads_truth()}
        # robots whose stacks read no percept but the ball: the oracle makes only their ball
        self.ball_only = np.array([not (stack_reads(a) & OTHER_PERCEPTS) for a in self.agents])
        self.frame = 0
        self.gamecontroller = (
            GameControllerLink(config.gamecontroller or LinkConfig(), config.robots_hear_gamecontroller,
                               robots_answer=self.robots_in_process)
            if config.gamecontroller or config.robots_hear_gamecontroller else None)
        # body inputs that no module of the match reads are not made (the baseline team reads
        # neither); a GameController link's robot reports read the motion info
        reads = frozenset().union(*map(stack_reads, self.agents))
        self.body_parts = [make for make, wanted in (
            (self.world.odometry_all, OdometryData in reads),
            (self.world.motion_infos, MotionInfo in reads or self.gamecontroller is not None))
            if wanted]

    def make_agents(self, roster: list[tuple[TeamColor, int]]) -> list[Any]:
        """One robot stack per roster entry, in this process (`ProcessMatch`: one process each)."""
        colors = (TeamColor.RED, TeamColor.BLUE)
        return [Agent(self.config.teams[colors.index(c)], PlayerIdentity(c, n, self.config.seed),
                      self.config.perception) for c, n in roster]

    def think_all(self, inputs: list[tuple[Any, ...]]) -> list[MotionRequest]:
        """Every robot's cognition frame on its sensor inputs, in roster order; with camera
        perception every robot's sight first, on the renderer's threads (each robot's
        percepts depend on its own image alone: the same whatever the thread count)."""
        if self.sight_crew is not None:
            self.see_all(inputs)
        return [agent.think(x) for agent, x in zip(self.agents, inputs, strict=True)]

    def see_all(self, inputs: list[tuple[Any, ...]]) -> None:
        """Every robot's sight modules (`Agent.see`) on the sight crew's threads."""
        self.sight_crew.map(lambda _, pair: pair[0].see(pair[1]),
                            list(zip(self.agents, inputs, strict=True)))

    def open_plan_logs(self, folder: Path, roster: list[tuple[TeamColor, int]]) -> None:
        """Tell every robot that plays plans where its log goes."""
        planners = [(c, n, a) for (c, n), a in zip(roster, self.agents, strict=True)
                    if any(ActivePlan in m.provides for m in a.manager.modules)]
        if planners:
            folder.mkdir(parents=True, exist_ok=True)
        for color, number, agent in planners:
            agent.blackboard[PlanLogDirectory] = PlanLogDirectory(
                str(folder / f"{color.value}{number}.pnp.jsonl"))

    @staticmethod
    def team_oracles(config: MatchConfig, path: Path | None) -> list[Oracle]:
        """The oracle of each team (red, blue): the match's percept model with the team
        config's [oracle] table on top; one oracle for both when they agree."""
        base = OracleConfig.load(path) if path else OracleConfig()
        configs = []
        for team in config.teams:
            table, where = team_oracle(team)
            configs.append(OracleConfig.from_table(table, where, base) if table else base)
        if configs[0] == configs[1]:
            return [Oracle(configs[0])] * 2
        return [Oracle(c) for c in configs]

    def perceive(self, bodies: np.ndarray, heads: np.ndarray, teams: np.ndarray,
                 on_field: np.ndarray, now: float) -> list[Percepts]:
        """This frame's oracle percepts of the robots on the field, each by its team's oracle
        (their bodies' sway and the part of it they know: `spqr.sim.sway`)."""
        ball = self.world.ball_position
        sway, believed = self.world.sway.offsets[on_field], self.world.sway.believed[on_field]
        ball_only = self.ball_only[on_field]
        if self.oracles[0] is self.oracles[1]:
            return self.oracles[0].perceive_team(bodies, heads, ball, teams, self.oracle_rng,
                                                 ids=on_field, time=now, sway=sway,
                                                 believed=believed, ball_only=ball_only)
        seen: list[Percepts] = [NOTHING_SEEN] * len(on_field)
        for code, oracle in enumerate(self.oracles):
            rows = np.flatnonzero(teams == code)
            for row, percepts in zip(rows, oracle.perceive_team(
                    bodies, heads[rows], ball, teams, self.oracle_rng, observers=rows,
                    ids=on_field, time=now, sway=sway[rows], believed=believed[rows],
                    ball_only=ball_only[rows]),
                    strict=True):
                seen[row] = percepts
        return seen

    def team_network(self, config: MatchConfig, root: np.random.Generator) -> NetworkedTeams | None:
        """The simulated radio, when some robot's modules read team messages."""
        if not self.hears_team_messages():
            return None
        params = load_channel(self.radio_file())
        return NetworkedTeams(TeamNetwork(Channel(params, seed=int(root.integers(2**31)))))

    def hears_team_messages(self) -> bool:
        return any(TeamMessages in module.requires
                   for agent in self.agents for module in agent.manager.modules)

    def radio_file(self) -> Path:
        return Path(self.files.get("radio", DEFAULT_RADIO))

    def header(self) -> dict[str, Any]:
        return {
            "seed": self.config.seed,
            "config": self.config.to_dict(),
            "field": dataclasses.asdict(FIELD),
            "teams": [{"color": c.value, "config": t}
                      for c, t in zip(TEAM_COLORS, self.config.teams,
                                      strict=True)],
            "robots": [{"team": s.team.value, "number": s.number} | sight
                       for s, sight in zip(self.world.slots, self.stats.sight, strict=True)],
            "frames_per_second": FRAMES_PER_SECOND,
            "particles_every": self.config.particles_every,
            **({"camera": self.recorder.header()} if self.recorder else {}),
        }

    def run(self, progress: Callable[[float, GameState], None] | None = None,
            on_frame: Callable[[dict[str, Any]], None] | None = None) -> MatchResult:
        """Play to the end; `progress` is called twice per simulated second, `on_frame` with
        every frame's replay record (live viewers)."""
        start = time.perf_counter()
        writer = self.replay_writer()
        try:
            keep = writer is not None or on_frame is not None
            while not self.referee.finished:
                if self.gamecontroller:
                    self.gamecontroller.publish(self.referee.state, self.world.tick * TICK,
                                                [a.blackboard for a in self.agents])
                record = self.step(keep)
                if writer:
                    writer.frame(record)
                if on_frame:
                    on_frame(record)
                if progress and self.frame % PROGRESS_FRAMES == 0:
                    progress(self.world.tick * TICK, self.referee.state)
            result = self.result(time.perf_counter() - start)
            if writer:
                writer.summary({"score": result.score, "stats": result.stats.rows(),
                                "frames": result.frames})
        finally:
            if writer:
                writer.close()
            if self.gamecontroller:
                self.gamecontroller.close()
        return result

    def replay_writer(self) -> ReplayWriter | BackgroundReplayWriter | None:
        """The writer of this match's replay (None without `out`), in a process of its own
        with `replay_process` (the same bytes)."""
        if self.config.out is None:
            return None
        writer = BackgroundReplayWriter if self.config.replay_process else ReplayWriter
        return writer(self.config.out, self.header())

    def step(self, record: bool = True) -> dict[str, Any] | None:
        """One cognition frame; returns its replay record (None when `record` is False)."""
        game = self.referee.state
        world = self.world
        now = world.tick * TICK
        dt = ticks_in_frame(self.frame) * TICK
        defends = {t.color: t.defends_positive_x for t in game.teams}
        flips = [defends[slot.team] for slot in world.slots]  # robot i's frame is turned
        on_field = (world.robots[:, S.POSTURE] != S.POSTURE_PENALIZED).nonzero()[0]
        bodies = world.robots[on_field, S.X:S.TH + 1]  # a new C-contiguous (m, 3) array
        teams = world.robots[on_field, S.TEAM].astype(np.int64)
        heads = world.heads[on_field]
        playing = {i: row for row, i in enumerate(on_field.tolist())}  # robot -> its row here
        images, rendered, percepts_of = {}, [], {}
        if self.camera is not None and len(on_field):
            rendered = self.camera.render_team(bodies, teams, heads, world.ball_position, now,
                                               indices=on_field, sway=world.sway.offsets[on_field])
            images = {int(i): image for i, (image, _) in zip(on_field, rendered, strict=True)}
        elif len(on_field):
            seen = self.perceive(bodies, heads, teams, on_field, now)
            percepts_of = dict(zip(on_field.tolist(), seen, strict=True))
        poses = world.robots[:, S.X:S.TH + 1].tolist()
        frame_info = FrameInfo(self.frame, now)
        heard = self.gamecontroller.robot_state(game) if self.gamecontroller else game
        truths, inputs = [], []
        body = self.body_inputs()
        for i in range(len(self.agents)):
            x, y, theta = poses[i]
            truths.append(GroundTruthPose(-x, -y, normalize_angle(theta + math.pi))
                          if flips[i] else GroundTruthPose(x, y, theta))
            inputs.append((heard, frame_info, *body[i], truths[i],
                           *self.sensed(i, images, percepts_of)))
        views = []
        requests = self.think_all(inputs)
        world.command_all(requests, dt)
        if game.phase is GamePhase.PLAYING and self.stats.ball.samples(self.frame):
            self.sample_balls(on_field.tolist(), percepts_of, bodies, heads,
                              world.sway.offsets[on_field])
        for i, (agent, request) in enumerate(zip(self.agents, requests, strict=True)):
            if game.phase is GamePhase.PLAYING and i in playing:
                self.observe(i, agent, truths[i])
            if record:
                views.append(self.view(agent, flips[i], request, i not in playing, now))
        n_before = len(self.referee.events)
        events = world.step(ticks_in_frame(self.frame))
        game = self.referee.update(events, events.ticks * TICK)
        self.stats.record(events.ticks * TICK)
        self.frame += 1
        if not record:
            return None
        out = self.frame_record(game, views, n_before, now)
        if self.recorder is not None and self.recorder.wants(self.frame - 1):
            out["camera"] = self.camera_record(on_field, rendered, bodies, heads)
        return out

    def view(self, agent: Any, flip: bool, request: MotionRequest, penalized: bool, now: float
             ) -> dict[str, Any]:
        """One robot's record of this frame (`robot_view`; particles every few frames)."""
        return robot_view(agent.blackboard, flip, request, penalized, now,
                          particles=self.frame % self.config.particles_every == 0)

    def frame_record(self, game: GameState, views: list[dict[str, Any]], n_before: int,
                     now: float) -> dict[str, Any]:
        """The replay record of the frame just stepped (events from referee event `n_before`)."""
        world = self.world
        return {
            "frame": self.frame - 1, "tick": world.tick, "time": round_value(world.tick * TICK, 3),
            "game": game_record(game), "truth": self.truth(), "robots": views,
            "events": [e.to_dict() for e in self.referee.events[n_before:]]
            + self.role_changes(views, now, game.phase is not GamePhase.INITIAL),
        }

    def body_inputs(self) -> list[tuple[Representation, ...]]:
        """Each robot's odometry and motion info this frame, those the match makes."""
        made = [make() for make in self.body_parts]
        return list(zip(*made, strict=True)) if made else [()] * len(self.agents)

    def sensed(self, i: int, images: dict[int, CameraImage], percepts_of: dict[int, Percepts]
               ) -> tuple[Representation, ...]:
        """What robot i senses besides the game, its body and its pose truth: the camera
        image and joint angles (head, and the stance its legs hold with the sway they know:
        camera perception), or the oracle's percepts; a penalized robot is off the field and
        sees nothing."""
        if self.camera is not None:
            head = self.world.slots[i].head
            return images.get(i, NO_IMAGE), JointAngles(
                *(float(a) for a in head),
                *sensed_stance(self.camera.stance, self.world.sway.believed[i]))
        percepts = percepts_of.get(i, NOTHING_SEEN)
        return (percepts.ball, percepts.landmarks, percepts.lines, percepts.robots, NO_IMAGE)

    def sample_balls(self, robots: list[int], percepts_of: dict[int, Percepts],
                     bodies: np.ndarray, heads: np.ndarray, sway: np.ndarray) -> None:
        """The ball percepts of this frame of the robots on the field (rows of bodies, heads
        and sway, where they were when the image was taken) against the truth (the oracle's,
        or what their own perception made of the image), for the summary's percept quality."""
        rows, percepts = [], []
        for row, i in enumerate(robots):
            percept = (percepts_of[i].ball if i in percepts_of
                       else self.agents[i].blackboard.get(BallPercept))
            if percept is not None:
                rows.append(row)
                percepts.append(percept)
        if rows:
            self.stats.ball.observe_team([robots[r] for r in rows], bodies[rows], heads[rows],
                                         self.world.ball_position, percepts, sway[rows])

    def observe(self, i: int, agent: Agent, truth: GroundTruthPose) -> None:
        """Robot i's stack in this frame of play, for the summary statistics."""
        bb = agent.blackboard
        pose, roles, plan = bb.get(RobotPose), bb.get(RoleAssignment), bb.get(ActivePlan)
        estimated = pose is not None and i not in self.reads_truth
        self.stats.observe(i, math.hypot(pose.x - truth.x, pose.y - truth.y) if estimated else None,
                           roles.role.value if roles is not None else None,
                           plan.started if plan is not None else None)

    def role_changes(self, views: list[dict[str, Any]], now: float, report: bool
                     ) -> list[dict[str, Any]]:
        """Timeline events for robots that changed between two real roles this frame (a
        role of `none` comes with a penalty or a fall, which have their own events); not
        `report`ed while the team first agrees on its roles (INITIAL)."""
        changes = []
        for i, view in enumerate(views):
            role, before = view.get("role"), self.roles[i]
            if role is not None and role != "none":
                if report and before is not None and before != role:
                    slot = self.world.slots[i]
                    changes.append({"time": round(now, 3), "kind": "role", "team": slot.team.value,
                                    "player": slot.number, "detail": f"{before} → {role}"})
                self.roles[i] = role
        return changes

    def camera_record(self, on_field: np.ndarray, rendered: list, bodies: np.ndarray,
                      heads: np.ndarray) -> dict[str, Any]:
        """The recorded robot's camera this frame (before the world stepped) with what its
        perception made of it; a penalized robot has none."""
        i = self.recorder.robot
        rows = on_field.tolist()
        if i not in rows:
            return {"robot": i, "penalized": True}
        row = rows.index(i)
        image, truth = rendered[row]
        bb = self.agents[i].blackboard
        percepts = Percepts(bb[BallPercept], bb[LandmarkPercept], bb[LinePercept],
                            bb[RobotPercept])
        segmented = bb.get(SegmentedImage)
        return self.recorder.record(image, truth, percepts, tuple(bodies[row]),
                                    self.camera.camera(bodies[row], heads[row]),
                                    None if segmented is None else segmented.classes)

    def truth(self) -> dict[str, Any]:
        """True robots (x, y, theta, posture, head tilt/pan/nod) and ball (x, y, vx, vy)."""
        w = self.world
        rows = np.concatenate((w.robots[:, S.X:S.TH + 1], w.heads), axis=1).round(3).tolist()
        robots = [[x, y, theta, POSTURE_NAME[posture], [tilt, pan, nod]]
                  for (x, y, theta, tilt, pan, nod), posture in zip(rows, w.postures(),
                                                                     strict=True)]
        return {"robots": robots, "ball": w.ball.round(1).tolist()}

    def result(self, wall: float) -> MatchResult:
        game = self.referee.state
        return MatchResult(
            score={t.color.value: t.score for t in game.teams}, stats=self.stats,
            replay=self.config.out, frames=self.frame, sim_seconds=self.world.tick * TICK,
            wall_seconds=wall, events=[e.to_dict() for e in self.referee.events],
        )

