"""A team of four coordinators over the simulator's channel: steady state, failures, returns,
and consistency under loss, delay and reordering."""

import numpy as np
import pytest
from team_helpers import SPOTS, TeamRun, ball_path

from spqr.coordination import Channel, ChannelParams, CoordinationParams, Rejection, Role, TeamNetwork

LOSSY = ChannelParams(loss=0.3, delay=0.1, jitter=0.1, reorder=0.1, duplicate=0.05)


IDEAL = ChannelParams()


def team(params: ChannelParams = IDEAL, seed: int = 3) -> TeamRun:
    return TeamRun(TeamNetwork(Channel(params, seed=seed)))


def settle(run: TeamRun) -> None:
    assert run.run_until(run.consistent, seconds=3.0) is not None


def test_in_steady_state_every_role_is_filled_once_and_all_robots_agree():
    run = team()
    run.run(2.0)
    for _ in range(60):
        run.step()
        assert run.consistent()
    assert {p: a.role for p, a in run.last.items()} == {
        1: Role.GOALKEEPER, 2: Role.STRIKER, 3: Role.DEFENDER, 4: Role.SUPPORTER}


def test_a_killed_striker_is_replaced_within_a_second():
    run = team(LOSSY)
    settle(run)
    run.run(1.0)
    striker = run.last[1].holder(Role.STRIKER)
    run.dead.add(striker)
    took = run.run_until(run.consistent, seconds=3.0)
    assert took is not None and took < 1.0
    run.run(0.5)
    assert run.agree() and striker not in dict(run.last[1].team_roles)


def test_a_penalized_robot_leaves_at_once_and_returns_when_unpenalized():
    run = team(LOSSY)
    settle(run)
    run.penalized.add(2)
    took = run.run_until(run.consistent, seconds=3.0)
    assert took is not None and took < 0.5  # announced: no timeout wait
    assert run.last[2].role is Role.NONE
    run.penalized.discard(2)
    assert run.run_until(lambda: run.consistent() and run.last[2].role is not Role.NONE, 3.0)


@pytest.mark.parametrize("player", [1, 2])
def test_a_robot_back_from_a_penalty_takes_the_vacant_role_at_once_without_a_duplicate(player):
    run = team(ChannelParams(delay=0.3, jitter=0.05))
    settle(run)
    run.penalized.add(player)
    assert run.run_until(run.consistent, seconds=3.0) is not None
    run.run(1.0)
    run.penalized.discard(player)
    for _ in range(60):  # through the consensus time, when everybody counts it again
        run.step()
        assert run.consistent(), {p: a.role for p, a in run.last.items()}
    assert run.agree()


def test_a_restarted_robot_re_enters_the_assignment():
    run = team(LOSSY)
    settle(run)
    run.dead.add(3)
    run.run(3.0)
    assert run.consistent() and 3 not in dict(run.last[1].team_roles)
    run.restart(3)
    assert run.run_until(lambda: run.consistent() and len(run.last[1].team_roles) == 4, 4.0)


def test_a_dead_goalkeeper_is_not_replaced_when_the_keeper_is_fixed():
    run = team()
    settle(run)
    run.dead.add(1)
    run.run(2.0)
    assert run.consistent() and Role.GOALKEEPER not in {a.role for a in run.last.values()}


def test_the_other_team_on_the_same_channel_is_rejected_as_foreign():
    channel = Channel(seed=5)
    ours, theirs = TeamRun(TeamNetwork(channel), team=0), TeamRun(TeamNetwork(channel), team=1)
    for _ in range(60):
        ours.step()
        theirs.step()
    assert ours.consistent() and theirs.consistent()
    assert all(c.receiver.rejected[Rejection.FOREIGN_TEAM] > 0 for c in ours.coordinators.values())


@pytest.mark.parametrize("loss", [0.0, 0.3, 0.5])
def test_roles_stay_consistent_most_of_the_time_under_loss_delay_and_reordering(loss):
    params = ChannelParams(loss=loss, delay=0.1, jitter=0.2, reorder=0.1, duplicate=0.05)
    run = team(params, seed=11)
    run.run(2.0)
    frames = 30 * 20
    good = agreed = 0
    for _ in range(frames):
        run.step(ball=ball_path(run.now))
        good += run.consistent()
        agreed += run.agree()
    print(f"loss {loss}: consistent {good / frames:.3f}, same view {agreed / frames:.3f}")
    assert good / frames > {0.0: 0.99, 0.3: 0.98, 0.5: 0.95}[loss]


def role_changes(hysteresis: int) -> int:
    """Robots 2 and 4 mirror images about a noisy ball: their striker utilities are close."""
    spots = SPOTS | {2: (-500.0, 300.0), 4: (-500.0, -300.0)}
    run = TeamRun(TeamNetwork(Channel(seed=2)), spots=spots,
                  params=CoordinationParams(hysteresis=hysteresis))
    rng = np.random.default_rng(5)
    changes, previous = 0, None
    for _ in range(30 * 20):
        run.step(ball=tuple(rng.normal(0.0, 60.0, 2)))
        roles = {p: a.role for p, a in run.last.items()}
        changes += previous is not None and roles != previous
        previous = roles
    return changes


def test_hysteresis_keeps_roles_when_two_robots_are_equally_good():
    steady, flipping = role_changes(2000), role_changes(0)
    assert steady <= 2 < flipping
