"""What every robot knows although a copy was lost or is still in flight: the referee's
penalties, and the previous bid each team message repeats."""

from team_helpers import TeamRun

from spqr.coordination import Channel, ChannelParams, Role, TeamMessage, TeamNetwork
from spqr.coordination.teammates import Teammates

SLOW = ChannelParams(delay=0.3, jitter=0.05)


def penalty_settles(referee: bool) -> float:
    run = TeamRun(TeamNetwork(Channel(SLOW, seed=4)), referee=referee)
    assert run.run_until(run.consistent, seconds=3.0) is not None
    run.run(1.0)
    run.penalized.add(run.last[1].holder(Role.STRIKER))
    took = run.run_until(run.consistent, seconds=3.0)
    assert took is not None
    return took


def test_a_penalty_the_referee_publishes_is_reassigned_without_the_radio_latency():
    assert penalty_settles(referee=True) <= 2 / 30
    assert penalty_settles(referee=False) >= 0.3  # waits for the announcement to arrive


def bid(seq: int, time: float, striker: int, previous: int | None = None) -> TeamMessage:
    return TeamMessage(0, 2, seq, time, utilities=(1, striker, 500, 500), role=Role.STRIKER,
                       previous=(1, previous, 500, 500) if previous is not None else (),
                       previous_role=Role.STRIKER, previous_age=0.033 if previous else 0.0)


def test_a_lost_copy_is_recovered_from_the_next_message():
    whole, lossy = Teammates(delay=0.4), Teammates(delay=0.4)
    sent = [bid(1, 10.0, 7000), bid(2, 10.033, 6000, previous=7000),
            bid(3, 10.066, 5000, previous=6000)]
    for m in sent:
        whole.hear(m)
    lossy.hear(sent[0])
    lossy.hear(sent[2])  # the copy of message 2 lost on this link
    at = 10.04 + 0.4     # the consensus instant reads message 2
    assert lossy.bids(at) == whole.bids(at)
    assert lossy.bids(at)[0].utilities[1] == 6000
