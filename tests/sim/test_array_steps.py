"""The compiled all-robot steps of the world and the oracle give exactly (bit for bit) what
the code they replaced gives: seeded matches must not change with them."""

import numpy as np

from spqr.field import ROBOT
from spqr.representations.game import TEAM_COLORS
from spqr.sim import state as S
from spqr.sim.oracle_kernel import tail_draws
from spqr.sim.visibility import (
    camera_in_world,
    chain_array,
    in_image,
    in_view_cone,
    lens_array,
    occluded,
    swayed_chain,
    swayed_chains,
    to_camera,
)
from spqr.sim.world import World, drift_errors


def test_tail_draws_scale_exactly_the_draws_inside_their_share():
    rng = np.random.default_rng(4)
    g, o = rng.standard_normal((8, 80)), rng.random((8, 80))
    share, scale = rng.random(80) * 0.2, 1.0 + 5.0 * rng.random(80)
    expected = g.copy()
    np.copyto(expected, expected * scale, where=o < share)
    tail_draws(g, o, share, scale)
    assert np.array_equal(g, expected)
    assert 0 < (o < share).sum() < o.size  # some draws were scaled, some not


def test_drift_errors_is_the_numpy_ornstein_uhlenbeck_step():
    rng = np.random.default_rng(5)
    robots = rng.standard_normal((8, S.ROBOT_COLUMNS))
    shocks = rng.standard_normal((8, S.ERR_W + 1 - S.ERR_X))
    a, c = 0.94, float(np.sqrt(1.0 - 0.94 ** 2))
    expected = robots.copy()
    err = expected[:, S.ERR_X:S.ERR_W + 1]
    err *= a
    err += c * shocks
    drift_errors(robots, S.ERR_X, a, c, shocks)
    assert np.array_equal(robots, expected)


def test_swayed_chain_is_a_row_of_swayed_chains():
    chain = chain_array(ROBOT)
    sway = np.random.default_rng(6).normal(0.0, [0.02, 0.02, 3.0], (5, 3))
    out = np.empty_like(chain)
    for m, row in enumerate(swayed_chains(chain, sway)):
        swayed_chain(chain, sway[m], out)
        assert np.array_equal(out, row)


def test_postures_and_motion_infos_of_all_robots_are_each_robots():
    teams = [(color, number) for color in TEAM_COLORS for number in range(1, 5)]
    world = World(teams, np.random.default_rng(7))
    world.fall(2)
    world.set_penalized(5, True)
    assert world.postures() == [world.posture(i) for i in range(len(world))]
    assert world.motion_infos() == [world.motion_info(i) for i in range(len(world))]
    assert world.motion_infos()[2].busy and not world.motion_infos()[0].busy


def test_a_body_outside_the_view_cone_never_hides_a_point_in_the_image():
    """The oracle skips such bodies in its occlusion tests; this is why that changes nothing."""
    rng = np.random.default_rng(8)
    lens, chain, box = lens_array(ROBOT, 10.0), chain_array(ROBOT), np.array([300.0, 150.0, 290.0])
    hidden = outside = 0
    for _ in range(20000):
        world = camera_in_world(0.0, 0.0, 0.0, rng.uniform(-1.3, 0.3), rng.uniform(-1.6, 1.6),
                                rng.uniform(-0.3, 0.6), chain)
        p = rng.uniform([-400.0, -2000.0, 0.0], [3000.0, 2000.0, 400.0])
        if not in_image(*to_camera(world, *p), lens):
            continue
        body = np.array([[*rng.uniform([-300.0, -800.0], [1500.0, 800.0]),
                          rng.uniform(-np.pi, np.pi)]])
        trig = np.array([[np.cos(body[0, 2]), np.sin(body[0, 2]), 1.0]])
        blocks = occluded(world, *p, body, trig, -1, -1, box)
        in_cone = in_view_cone(world, body[0, 0], body[0, 1], 0.5 * box[2],
                               float(np.linalg.norm(box / 2)) + 1.0, lens)
        hidden += blocks
        outside += not in_cone
        assert in_cone or not blocks
    assert hidden > 100 and outside > 500  # both cases were tried
