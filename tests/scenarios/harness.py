"""A small scenario harness: set up a world, script each robot, run it with the referee.

A controller maps (robot index, world, game state) to a `MotionRequest`, once per cognition
frame, like a robot's stack would (scripted controllers may read the true world). Frames
follow the match schedule: tick(k) = floor(k * 25 / 6), so 4 or 5 ticks of 8 ms at 30 Hz.

    world = make_world([(RED, 2, -500, 0, 0)], ball=(-300, 0))
    referee = Referee(world, Rules(), phase=GamePhase.PLAYING)
    events = run(world, referee, {0: striker()}, seconds=20, until=scored)
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping

import numpy as np

from spqr.field import normalize_angle
from spqr.representations.game import GamePhase, GameState, RefereeEvent, TeamColor
from spqr.representations.motion import KickType, MotionRequest, MotionType
from spqr.sim.params import SimParams
from spqr.sim.referee import Referee
from spqr.sim.world import TICK, World

Controller = Callable[[int, World, GameState], MotionRequest]
Stop = Callable[[World, Referee], bool]

RED, BLUE = TeamColor.RED, TeamColor.BLUE
FRAMES_PER_SECOND = 30


def frame_ticks(k: int) -> int:
    """Ticks in cognition frame k (4 or 5, averaging 30 Hz)."""
    return (k + 1) * 25 // 6 - k * 25 // 6


def make_world(robots: list[tuple[TeamColor, int, float, float, float]],
               ball: tuple[float, float] = (0.0, 0.0), seed: int = 0,
               params: SimParams | None = None) -> World:
    """A world with robots (team, number, x, y, theta) at their poses and the ball still."""
    world = World([(team, number) for team, number, *_ in robots], np.random.default_rng(seed),
                  params)
    for i, (_, _, x, y, theta) in enumerate(robots):
        world.place_robot(i, x, y, theta)
    world.place_ball(*ball)
    return world


def run(world: World, referee: Referee,
        controllers: Mapping[int, Controller] | Controller | None, seconds: float,
        until: Stop | None = None) -> list[RefereeEvent]:
    """Run up to `seconds` of simulated time; returns the referee events of the run.

    `controllers` maps robot indices to controllers (robots without one stand), or is one
    controller for every robot. Stops early when `until(world, referee)` holds.
    """
    if callable(controllers):
        controllers = dict.fromkeys(range(len(world)), controllers)
    controllers = controllers or {}
    first = len(referee.events)
    stand = MotionRequest()
    for k in range(round(seconds * FRAMES_PER_SECOND)):
        state, n = referee.state, frame_ticks(k)
        for i in range(len(world)):
            control = controllers.get(i)
            world.command(i, control(i, world, state) if control else stand, n * TICK)
        events = world.step(n)
        referee.update(events, events.ticks * TICK)
        if referee.finished or (until and until(world, referee)):
            break
    return referee.events[first:]


# --- scripted controllers ------------------------------------------------------------------

def stand() -> Controller:
    return lambda i, world, state: MotionRequest()


def walk(vx: float = 0.0, vy: float = 0.0, omega: float = 0.0, gait: str = "normal") -> Controller:
    """Walk at a constant robot-frame velocity (mm/s, rad/s)."""
    return lambda i, world, state: MotionRequest(MotionType.WALK, vx, vy, omega, gait=gait)


def go_to(x: float, y: float, theta: float, gait: str = "normal") -> Controller:
    """Walk to a global pose with a proportional controller, then stand."""
    def control(i: int, world: World, state: GameState) -> MotionRequest:
        pose = world.pose(i)
        lx, ly = pose.to_local(x, y)
        turn = normalize_angle(theta - pose.theta)
        if math.hypot(lx, ly) < 20.0 and abs(turn) < 0.05:
            return MotionRequest(gait=gait)
        return MotionRequest(MotionType.WALK, 3.0 * lx, 3.0 * ly, 3.0 * turn, gait=gait)
    return control


def striker(target: tuple[float, float], kick: KickType = KickType.FORWARD) -> Controller:
    """Walk behind the ball on the line to `target` and kick when the ball is in the window."""
    def control(i: int, world: World, state: GameState) -> MotionRequest:
        pose = world.pose(i)
        bx, by = world.ball_position
        aim = math.atan2(target[1] - by, target[0] - bx)
        lx, ly = pose.to_local(bx, by)
        window = world.params.kicks[kick.value]
        ready = window.x_min < lx < window.x_max and abs(ly) < 0.5 * window.y_max
        if ready and abs(normalize_angle(aim - pose.theta)) < 0.15:
            return MotionRequest(MotionType.KICK, kick=kick)
        reach = (window.x_min + window.x_max) / 2
        along = (pose.x - bx) * math.cos(aim) + (pose.y - by) * math.sin(aim)
        across = (pose.y - by) * math.cos(aim) - (pose.x - bx) * math.sin(aim)
        back, side = reach, 0.0
        if along > -reach + 20.0 and abs(across) < 250.0:  # on the wrong side: go around
            back, side = reach + 150.0, math.copysign(250.0, across)
        behind = (bx - back * math.cos(aim) - side * math.sin(aim),
                  by - back * math.sin(aim) + side * math.cos(aim))
        return go_to(*behind, aim)(i, world, state)
    return control


def sequence(*steps: tuple[float, Controller]) -> Controller:
    """Each controller for its duration (s of world time from the first call), then stand."""
    start: list[int] = []

    def control(i: int, world: World, state: GameState) -> MotionRequest:
        if not start:
            start.append(world.tick)
        elapsed = (world.tick - start[0]) * TICK
        for duration, step in steps:
            if elapsed < duration:
                return step(i, world, state)
            elapsed -= duration
        return MotionRequest()
    return control


def when_playing(control: Controller) -> Controller:
    """Run `control` only in PLAYING (stand otherwise), as a robot obeying the game state."""
    stand_still = MotionRequest()
    return lambda i, world, state: (
        control(i, world, state) if state.phase is GamePhase.PLAYING else stand_still)


# --- stop conditions and queries -------------------------------------------------------------

def phase_is(phase: GamePhase) -> Stop:
    return lambda world, referee: referee.state.phase is phase


def scored(world: World, referee: Referee) -> bool:
    return any(t.score for t in referee.state.teams)


def of_kind(events: list[RefereeEvent], kind: str) -> list[RefereeEvent]:
    return [e for e in events if e.kind.value == kind]
