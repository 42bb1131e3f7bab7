"""The compiled all-robot steps of the world and the oracle give exactly (bit for bit) what
the numpy expressions they replaced give: seeded matches must not change with them."""

import numpy as np

from spqr.field import ROBOT
from spqr.representations.game import TEAM_COLORS
from spqr.sim import state as S
from spqr.sim.oracle_kernel import tail_draws
from spqr.sim.visibility import chain_array, swayed_chain, swayed_chains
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
