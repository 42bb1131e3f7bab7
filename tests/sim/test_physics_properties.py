"""Properties of the world physics that must hold from any start (hypothesis).

Robots never overlap after collision resolution, the ball never speeds up on its own,
nothing leaves the carpet, penalised robots never move, and a seed fixes the whole run.
"""

import math

import numpy as np
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from spqr.representations.game import TeamColor
from spqr.representations.motion import KickType, MotionRequest, MotionType
from spqr.sim import state as S
from spqr.sim.world import TICK, World

SETTINGS = settings(max_examples=60, deadline=None, derandomize=True,
                    suppress_health_check=[HealthCheck.filter_too_much, HealthCheck.too_slow])
OVERLAP_TOLERANCE = 1.0  # mm
HALF_LENGTH, RADIUS, BLOCK_HALF = 53.0, 67.2, 190.0

poses = st.tuples(st.floats(-2870, 2870), st.floats(-1870, 1870), st.floats(-math.pi, math.pi))
# robots crowded around one spot, so that most examples end in contact
def _crowd(c):
    near = st.tuples(st.floats(c[0] - 350, c[0] + 350), st.floats(c[1] - 350, c[1] + 350),
                     st.floats(-math.pi, math.pi))
    return st.lists(near, min_size=2, max_size=7)


crowds = st.tuples(st.floats(-2500, 2500), st.floats(-1500, 1500)).flatmap(_crowd)
walks = st.tuples(st.floats(-600, 600), st.floats(-400, 400), st.floats(-4, 4))
motions = st.one_of(
    walks.map(lambda w: MotionRequest(MotionType.WALK, *w)),
    st.sampled_from(list(KickType)).map(lambda k: MotionRequest(MotionType.KICK, kick=k)),
    st.just(MotionRequest(MotionType.BLOCK, gait="goalkeeper")),
    st.just(MotionRequest()),
)


def axis(robots, i):
    """Endpoints of robot i's capsule axis (across the heading in a block)."""
    x, y, th = robots[i, S.X], robots[i, S.Y], robots[i, S.TH]
    if robots[i, S.POSTURE] == S.POSTURE_BLOCKING:
        half, th = BLOCK_HALF - RADIUS, th + math.pi / 2
    else:
        half = HALF_LENGTH
    dx, dy = math.cos(th) * half, math.sin(th) * half
    return np.array([x - dx, y - dy]), np.array([x + dx, y + dy])


def point_segment(p, a, b):
    ab = b - a
    t = 0.0 if not ab.any() else min(1.0, max(0.0, float(np.dot(p - a, ab) / np.dot(ab, ab))))
    return float(np.linalg.norm(p - (a + t * ab)))


def segment_distance(a0, a1, b0, b1):
    """Exact distance between two segments (0 when they cross)."""
    def cross(o, p, q):
        return (p[0] - o[0]) * (q[1] - o[1]) - (p[1] - o[1]) * (q[0] - o[0])
    if (cross(a0, a1, b0) * cross(a0, a1, b1) < 0) and (cross(b0, b1, a0) * cross(b0, b1, a1) < 0):
        return 0.0
    return min(point_segment(a0, b0, b1), point_segment(a1, b0, b1),
               point_segment(b0, a0, a1), point_segment(b1, a0, a1))


def min_gap(world):
    """Smallest capsule-capsule clearance between robots on the field (mm, < 0: overlap)."""
    r = world.robots
    active = [i for i in range(len(world)) if r[i, S.POSTURE] != S.POSTURE_PENALIZED]
    gaps = [segment_distance(*axis(r, i), *axis(r, j)) - 2 * RADIUS
            for k, i in enumerate(active) for j in active[k + 1:]]
    return min(gaps, default=math.inf)


def build(start, seed=0):
    teams = [(TeamColor.RED if k % 2 == 0 else TeamColor.BLUE, k // 2 + 1)
             for k in range(len(start))]
    world = World(teams, np.random.default_rng(seed))
    for i, (x, y, th) in enumerate(start):
        world.place_robot(i, x, y, th)
    return world


def drive(world, commands, ticks, frames=1):
    for _ in range(frames):
        for i, request in enumerate(commands):
            world.command(i, request, ticks * TICK)
        world.step(ticks)


@SETTINGS
@given(crowds, st.data(), st.integers(1, 40))
def test_robots_never_overlap_after_collision_resolution(start, data, ticks):
    world = build(start)
    assume(min_gap(world) > 0.0)
    commands = data.draw(st.lists(motions, min_size=len(start), max_size=len(start)))
    for _ in range(3):
        drive(world, commands, ticks)
        assert min_gap(world) >= -OVERLAP_TOLERANCE


@SETTINGS
@given(st.lists(poses, min_size=0, max_size=6), poses, st.floats(0, 4000),
       st.lists(walks, min_size=6, max_size=6))
def test_the_ball_never_speeds_up_without_a_kick_or_a_robot_contact(start, ball, speed, walk):
    world = build(start)
    world.place_ball(ball[0], ball[1], speed * math.cos(ball[2]), speed * math.sin(ball[2]))
    for i in range(len(start)):  # walking robots only: a kick would be a kick
        world.command(i, MotionRequest(MotionType.WALK, *walk[i]), TICK)
    reach = RADIUS + HALF_LENGTH + world.field.ball_radius + 40.0
    for _ in range(150):
        before = math.hypot(*world.ball_velocity)
        near_before = _near_ball(world, reach)
        world.step(1)
        if not (near_before or _near_ball(world, reach)):
            assert math.hypot(*world.ball_velocity) <= before + 1e-9


def _near_ball(world, reach):
    bx, by = world.ball_position
    return bool(np.any(np.hypot(world.robots[:, S.X] - bx, world.robots[:, S.Y] - by) < reach))


@SETTINGS
@given(st.lists(poses, min_size=1, max_size=7), st.data(), poses, st.floats(0, 6000))
def test_nothing_leaves_the_carpet(start, data, ball, speed):
    world = build(start)
    world.place_ball(ball[0], ball[1], speed * math.cos(ball[2]), speed * math.sin(ball[2]))
    commands = data.draw(st.lists(motions, min_size=len(start), max_size=len(start)))
    f = world.field
    drive(world, commands, 25, frames=8)
    r = world.robots
    assert np.all(np.abs(r[:, S.X]) <= f.carpet_length / 2 - RADIUS - HALF_LENGTH + 1e-6)
    assert np.all(np.abs(r[:, S.Y]) <= f.carpet_width / 2 - RADIUS - HALF_LENGTH + 1e-6)
    bx, by = world.ball_position
    assert abs(bx) <= f.carpet_length / 2 and abs(by) <= f.carpet_width / 2


@SETTINGS
@given(st.lists(poses, min_size=2, max_size=7), st.data())
def test_penalised_robots_never_move(start, data):
    world = build(start)
    penalised = data.draw(st.lists(st.booleans(), min_size=len(start), max_size=len(start)))
    for i, out in enumerate(penalised):
        world.set_penalized(i, out)
    commands = data.draw(st.lists(motions, min_size=len(start), max_size=len(start)))
    before = world.robots[:, [S.X, S.Y, S.TH]].copy()
    drive(world, commands, 20, frames=5)
    out = np.array(penalised)
    assert np.array_equal(world.robots[out][:, [S.X, S.Y, S.TH]], before[out])


@settings(max_examples=15, deadline=None, derandomize=True)
@given(st.lists(poses, min_size=1, max_size=6), st.data(), st.integers(0, 2**32))
def test_a_seed_fixes_the_whole_run(start, data, seed):
    commands = data.draw(st.lists(motions, min_size=len(start), max_size=len(start)))
    runs = []
    for _ in range(2):
        world = build(start, seed)
        world.place_ball(*start[0][:2])
        drive(world, commands, 5, frames=12)
        runs.append((world.robots.copy(), world.ball.copy(), world.odometry(0), world.push.copy()))
    (ra, ba, oa, pa), (rb, bb, ob, pb) = runs
    assert np.array_equal(ra, rb) and np.array_equal(ba, bb) and oa == ob
    assert np.array_equal(pa, pb)


# balls anywhere on the carpet outside the two goals' interiors
balls = st.tuples(st.floats(-2950, 2950), st.floats(-1950, 1950), st.floats(-math.pi, math.pi),
                  st.floats(0, 4000)).filter(lambda b: abs(b[0]) < 2700 or abs(b[1]) > 460)


@SETTINGS
@given(st.lists(poses, min_size=0, max_size=6), balls, st.lists(walks, min_size=6, max_size=6))
def test_a_goal_is_only_scored_through_the_goal_mouth(start, ball, walk):
    world = build(start)
    x, y, heading, speed = ball
    world.place_ball(x, y, speed * math.cos(heading), speed * math.sin(heading))
    for i in range(len(start)):
        world.command(i, MotionRequest(MotionType.WALK, *walk[i]), TICK)
    for _ in range(250):
        before = world.ball_position
        if world.step(1).goal:
            assert abs(before[1]) < world.field.goal_width / 2
            break
