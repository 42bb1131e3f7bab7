"""The `monte_carlo` module: Monte Carlo localization on the percepts, providing `RobotPose`.

The game shapes the filter: before a half (INITIAL) and after a penalty the rules put the
robot on a side line of its own half, so the set is re-seeded there; a penalized robot is
off the field and sees nothing, so it keeps its last estimate, marked invalid; when the team
changes sides the team frame turns, so the set is re-seeded too. Everything else (a manual
kick-off placement, a push) is found by sensor resetting.
"""

from __future__ import annotations

import numpy as np

from spqr.core import Blackboard, Module, register
from spqr.localization import priors
from spqr.localization.field_map import FieldMap, field_map
from spqr.localization.filter import MonteCarloFilter
from spqr.localization.motion import StartLag, odometry_delta
from spqr.localization.params import MclParams
from spqr.localization.particles import rounded_poses
from spqr.localization.percepts import observations
from spqr.representations.game import GamePhase, GameState
from spqr.representations.modeling import FrameInfo, ParticleCloud, PlayerIdentity, RobotPose
from spqr.representations.motion import OdometryData
from spqr.representations.percepts import LandmarkPercept, LinePercept


@register("monte_carlo")
class MonteCarloLocalization(Module):
    """Particle filter localization with sensor resetting (seed report §4). Parameters:
    `spqr.localization.params.MclParams`, from `[params.monte_carlo]`."""

    requires = (OdometryData, LandmarkPercept, LinePercept, GameState, PlayerIdentity, FrameInfo)
    provides = (RobotPose, ParticleCloud)

    Params = MclParams

    def __init__(self, params: MclParams | None = None) -> None:
        super().__init__(params)
        self.config = self.params
        self.filter: MonteCarloFilter | None = None  # built once the robot's identity is known
        self.last_odometry: OdometryData | None = None
        self.flipped: bool | None = None
        self.phase: GamePhase | None = None
        self.penalized = False
        self.pose = RobotPose(valid=False)
        self.lag: StartLag | None = None  # the walk's lag, once the robot's number is known
        self.last_time: float | None = None
        k = min(self.config.cloud_size, self.config.particles)
        self._cloud_pick = np.linspace(0, self.config.particles - 1, k).astype(np.int64)

    def update(self, bb: Blackboard) -> None:
        me, game = bb[PlayerIdentity], bb[GameState]
        if self.filter is None:
            rng = np.random.default_rng([self.config.seed, me.seed, me.team.code, me.number])
            self.filter = MonteCarloFilter(self.config, rng)
            self.lag = start_lag(self.config, me)
        flipped, penalized = _side_and_penalty(game, me)
        field = field_map(flipped)
        delta = self._odometry(bb[OdometryData], bb[FrameInfo].time)
        self._follow_game(game.phase, flipped, penalized, field)
        if penalized:
            self.pose = RobotPose(self.pose.x, self.pose.y, self.pose.theta, self.pose.deviation,
                                  False)
            bb[RobotPose] = self.pose
            bb[ParticleCloud] = self._cloud(0.0, 1.0, 0)
            return
        self.filter.predict(delta)
        seen = observations(bb[LandmarkPercept], bb[LinePercept], field, self.config)
        correction = self.filter.correct(seen, field)
        estimate = self.filter.estimate()
        deviation = estimate.deviation
        valid = (deviation <= self.config.valid_deviation and estimate.weight >= 0.5
                 and not self.filter.lost)
        self.pose = RobotPose(estimate.x, estimate.y, estimate.theta, deviation, valid)
        bb[RobotPose] = self.pose
        bb[ParticleCloud] = self._cloud(estimate.weight, correction.quality, correction.replaced,
                                        estimate.covariance)

    def _odometry(self, odometry: OdometryData, time: float) -> tuple[float, float, float]:
        """What the body moved since the last frame: the odometry's displacement, behind it
        while a walk starts from standing (`StartLag`)."""
        last, self.last_odometry = self.last_odometry, odometry
        before, self.last_time = self.last_time, time
        if last is None:
            return 0.0, 0.0, 0.0
        return self.lag.body(odometry_delta(last, odometry), time - before)

    def _follow_game(self, phase: GamePhase, flipped: bool, penalized: bool,
                     field: FieldMap) -> None:
        """Re-seed where the rules put the robot: a new half (or a new team frame), a return."""
        first = self.phase is None
        cfg, rng = self.config, self.filter.rng
        n = cfg.particles
        if (phase is GamePhase.INITIAL and self.phase is not GamePhase.INITIAL) or (
                not first and flipped != self.flipped):
            self.filter.reset(priors.side_lines(n, rng, -cfg.initial_depth, 0.0, field.half_width))
        elif first:
            self.filter.reset(priors.uniform(n, rng, field.half_length, field.half_width))
        elif self.penalized and not penalized:
            self.filter.reset(priors.side_lines(n, rng, -cfg.return_depth, 0.0, field.half_width))
        self.phase, self.flipped, self.penalized = phase, flipped, penalized

    def _cloud(self, weight: float, quality: float, resets: int,
               covariance: np.ndarray | None = None) -> ParticleCloud:
        p = self.filter.particles
        return ParticleCloud(rounded_poses(p.x, p.y, p.theta, self._cloud_pick),
                             np.zeros((3, 3)) if covariance is None else covariance, weight,
                             quality, resets)


def start_lag(config: MclParams, me: PlayerIdentity) -> StartLag:
    """The body's start lag of the gait this player walks: the goalkeeper's (player 1) or
    the field players' normal gait."""
    if me.is_goalkeeper:
        return StartLag(config.keeper_start_lag_forward, config.keeper_start_lag_turn)
    return StartLag(config.start_lag_forward, config.start_lag_turn)


def _side_and_penalty(game: GameState, me: PlayerIdentity) -> tuple[bool, bool]:
    """Whether my team defends the goal at +x (its frame is turned), whether I am penalized."""
    team = next((t for t in game.teams if t.color == me.team), None)
    if team is None:
        return False, False
    return team.defends_positive_x, game.penalized(me.team, me.number)
