"""The motion model, kicks and the ball: limits per gait, kick windows, friction, goal frame."""

import dataclasses
import math

import numpy as np
import pytest

from spqr.representations.game import TeamColor
from spqr.representations.motion import KickType, MotionRequest, MotionType, Posture
from spqr.sim import state as S
from spqr.sim.params import SimParams
from spqr.sim.world import TICK, World

PARAMS = SimParams()
RED = TeamColor.RED
# Requests execute at once (no motion buffer) and without the body's speed error, so that
# figures are exact; the buffer, the error and odometry have their own tests
# (test_walk_fidelity.py).
EXACT = dataclasses.replace(
    PARAMS, motion=dataclasses.replace(PARAMS.motion, latency_frames=0, scale_spread=0.0),
    gaits={name: dataclasses.replace(g, noise_forward=0.0, noise_backward=0.0, noise_side=0.0,
                                     noise_turn=0.0) for name, g in PARAMS.gaits.items()})


def one_robot(x=0.0, y=0.0, theta=0.0, seed=0):
    world = World([(RED, 2)], np.random.default_rng(seed), EXACT)
    world.place_robot(0, x, y, theta)
    world.place_ball(0.0, 1500.0)
    return world


def hold(world, request, ticks):
    for _ in range(ticks):
        world.command(0, request, TICK)
        world.step(1)


# --- walking -------------------------------------------------------------------------------
@pytest.mark.parametrize("gait", ["normal", "goalkeeper"])
def test_the_walk_engine_speeds_up_at_its_acceleration(gait):
    limits, world = PARAMS.gaits[gait], one_robot()
    hold(world, MotionRequest(MotionType.WALK, 1000.0, gait=gait), 10)
    assert math.isclose(world.robots[0, S.EVX], 10 * limits.engine_accel_forward * TICK)


@pytest.mark.parametrize("gait", ["normal", "goalkeeper"])
def test_the_body_follows_the_walk_engine_with_its_lag(gait):
    limits, world = PARAMS.gaits[gait], one_robot()
    hold(world, MotionRequest(MotionType.WALK, 1000.0, gait=gait), 1)
    engine, body = world.robots[0, S.EVX], world.robots[0, S.VX]
    assert body == pytest.approx(engine * limits.scale_forward * -math.expm1(-TICK / limits.lag_forward))


@pytest.mark.parametrize("gait", ["normal", "goalkeeper"])
@pytest.mark.parametrize("axis, command, limit, scale", [
    (S.VX, (2000.0, 0.0, 0.0), "max_forward", "scale_forward"),
    (S.VX, (-2000.0, 0.0, 0.0), "max_backward", "scale_backward"),
    (S.VY, (0.0, 2000.0, 0.0), "max_side", "scale_side"),
    (S.VW, (0.0, 0.0, 20.0), "max_turn", "scale_turn"),
])
def test_a_walk_settles_at_the_envelope_times_the_body_scale(gait, axis, command, limit, scale):
    world, limits = one_robot(), PARAMS.gaits[gait]
    hold(world, MotionRequest(MotionType.WALK, *command, gait=gait), 800)
    expected = getattr(limits, limit) * getattr(limits, scale)
    assert math.isclose(abs(world.robots[0, axis]), expected)


def test_a_robot_walks_where_it_faces():
    world = one_robot(theta=math.pi / 2)
    hold(world, MotionRequest(MotionType.WALK, 200.0), 250)  # 2 s
    pose = world.pose(0)
    assert abs(pose.x) < 1e-6 and 300.0 < pose.y < 400.0  # 2 s at 200 mm/s, less the ramp


def test_a_fallen_robot_lies_still_and_gets_up_after_the_getup_time():
    world = one_robot()
    world.fall(0)
    hold(world, MotionRequest(MotionType.WALK, 300.0), round(PARAMS.body.getup_duration / TICK) - 2)
    assert world.posture(0) is Posture.FALLEN and world.pose(0).x == 0.0
    hold(world, MotionRequest(), 3)
    assert world.posture(0) is Posture.STANDING


# --- kicks ---------------------------------------------------------------------------------

def kick(kick_type, ball_local, seed=0):
    """Robot at the origin facing +x kicks with the ball at `ball_local`; ball velocity just
    after contact and the kick count."""
    world = one_robot(seed=seed)
    world.place_ball(*ball_local)
    world.command(0, MotionRequest(MotionType.KICK, kick=kick_type), TICK)
    model = PARAMS.kicks[kick_type.value]
    for _ in range(round(model.duration / TICK) + 2):
        world.step(1)
        if world.kick_count[0]:
            break
    return np.array(world.ball_velocity), int(world.kick_count[0])


def in_window(kick_type):
    model = PARAMS.kicks[kick_type.value]
    touching = PARAMS.body.half_length + PARAMS.body.radius + 42.0 + 1.0
    return max(touching, (model.x_min + model.x_max) / 2), (model.y_min + model.y_max) / 2


@pytest.mark.parametrize("kick_type", list(KickType))
def test_a_kick_sends_the_ball_in_its_direction_at_about_its_speed(kick_type):
    model = PARAMS.kicks[kick_type.value]
    for seed in range(5):
        velocity, kicks = kick(kick_type, in_window(kick_type), seed)
        assert kicks == 1
        speed, heading = np.hypot(*velocity), math.atan2(velocity[1], velocity[0])
        assert abs(speed - model.speed) < 4 * model.speed_std + 10.0
        assert abs(math.remainder(heading - model.direction, math.tau)) < 4 * model.direction_std


@pytest.mark.parametrize("ball_local", [(400.0, 0.0), (160.0, 250.0), (-200.0, 0.0)])
def test_a_kick_without_the_ball_in_its_window_does_nothing_to_the_ball(ball_local):
    velocity, kicks = kick(KickType.FORWARD, ball_local)
    assert kicks == 0 and not velocity.any()


def test_a_kick_is_counted_once_as_a_kick_and_a_touch():
    world = one_robot()
    world.place_ball(*in_window(KickType.FORWARD))
    world.command(0, MotionRequest(MotionType.KICK), TICK)
    counts = []
    for _ in range(30):
        world.step(5)
        counts.append(int(world.kick_count[0]))
    assert counts[-1] == 1 and counts[0] == 0  # the contact comes during the kick, once
    assert world.touch_count[0] == 1


def test_distance_walked_counts_own_walking_only():
    world = one_robot()
    world.command(0, MotionRequest(MotionType.WALK, 200.0), TICK)
    for _ in range(125):  # 125 steps of 4 ticks of 8 ms: 4 s
        world.step(4)
    x0 = world.pose(0).x
    walked = world.distance_walked[0]
    world.place_robot(0, x0 + 1000.0, world.pose(0).y, 0.0)  # a teleport is not walking
    world.set_penalized(0, True)
    world.step(4)
    assert walked == world.distance_walked[0]
    assert 700.0 < walked < 800.0  # 4 s at 200 mm/s, less the acceleration phase


# --- the ball ------------------------------------------------------------------------------

def free_ball(x, y, vx, vy):
    world = World([(RED, 2)], np.random.default_rng(0))
    world.place_robot(0, -2500.0, -1500.0, 0.0)
    world.place_ball(x, y, vx, vy)
    return world


def test_a_rolling_ball_slows_down_at_the_friction_rate():
    world = free_ball(-2000.0, 0.0, 1500.0, 0.0)
    for n in (25, 50, 100):
        world.step(25 if n == 25 else n // 2)
        expected = 1500.0 - PARAMS.ball.deceleration * n * TICK
        assert math.isclose(world.ball_velocity[0], expected, rel_tol=1e-9)


def test_a_ball_comes_to_rest_and_stays_there():
    world = free_ball(-2000.0, 0.0, 900.0, 0.0)
    world.step(round(900.0 / PARAMS.ball.deceleration / TICK) + 5)
    rest = world.ball_position
    world.step(50)
    assert world.ball_velocity == (0.0, 0.0) and world.ball_position == rest


def test_the_ball_bounces_off_a_goal_post():
    world = free_ball(2300.0, 400.0, 2500.0, 0.0)  # straight at the left post of the +x goal
    closest = math.inf
    for _ in range(60):
        world.step(1)
        closest = min(closest, math.dist(world.ball_position, (2700.0, 400.0)))
    assert world.ball_velocity[0] < 0.0
    assert closest >= 25.0 + 42.0 - 1.0


@pytest.mark.parametrize("speed", [1000.0, 4000.0])
def test_the_ball_cannot_pass_through_the_side_net_of_a_goal(speed):
    world = free_ball(2850.0, 1000.0, 0.0, -speed)  # behind the goal line, beside the goal
    lowest = math.inf
    for _ in range(100):
        events = world.step(1)
        assert events.goal == 0
        lowest = min(lowest, world.ball_position[1])
    assert lowest >= 400.0 + 8.0 + 42.0 - 1.0
    assert world.ball_velocity[1] > 0.0


def test_a_ball_rolling_into_the_goal_is_a_goal_and_stops_the_step():
    world = free_ball(2400.0, 0.0, 2000.0, 0.0)
    events = world.step(100)
    assert events.goal == 1 and events.ticks < 100
    assert world.ball_position[0] > 2700.0 + 42.0


def test_commanding_all_robots_at_once_is_commanding_each_in_turn():
    """`command_all` (the match loop's) moves the heads of all robots in one array step:
    the world it leaves is the one of `command` called robot by robot, kicks included (they
    draw from the world's rng in robot order)."""
    roster = [(RED, n) for n in (1, 2, 3)] + [(TeamColor.BLUE, n) for n in (1, 2, 3)]
    rng = np.random.default_rng(11)
    frames = [[MotionRequest(MotionType(rng.choice(["walk", "kick", "stand"])),
                             *rng.uniform(-300.0, 300.0, 2), rng.uniform(-1.0, 1.0),
                             head_tilt=rng.uniform(-1.5, 0.3), head_pan=rng.uniform(-2.0, 2.0),
                             head_nod=rng.uniform(-0.2, 0.8)) for _ in roster]
              for _ in range(40)]
    one, all_ = (World(roster, np.random.default_rng(5), PARAMS) for _ in range(2))
    for requests in frames:
        for i, request in enumerate(requests):
            one.command(i, request, 4 * TICK)
        all_.command_all(requests, 4 * TICK)
        one.step(4)
        all_.step(4)
    assert np.array_equal(one.heads, all_.heads) and np.array_equal(one.robots, all_.robots)
    assert np.array_equal(one.sway.offsets, all_.sway.offsets)
    assert [s.head.tolist() for s in all_.slots] == all_.heads.tolist()  # the slots' views
    assert all_.odometry_all() == [one.odometry(i) for i in range(len(roster))]
