"""Bursty packet loss (Gilbert-Elliott) and the team message budget, shared by the in-process
channel and the UDP path.

Wi-Fi does not lose packets one by one: interference, a robot behind a crowd, the access
point's retries lose everything for a while, then the link comes back. Gilbert and Elliott's
two-state channel models that: a good state with a small loss and a bad one with a large
loss. Here the state is a Markov process in continuous time per link (sender, receiver),
bad `burst_fraction` of the time in bursts of `burst_length` s on average, so its
statistics do not depend on how often robots send.

Every draw is a pure function of (seed, link, time): the link's state comes from a schedule of
alternating good and bad spells drawn from counters (`spqr.coordination.draws`), and a
packet's loss from a hash of its send time, so the channel, a robot process's UDP endpoint and
the simulator counting due packets all lose the same packets whatever else they drew.
"""

from __future__ import annotations

import math
from bisect import bisect_right
from collections.abc import Hashable
from dataclasses import dataclass, field

from spqr.coordination.draws import halves, key_word, word

STATE = 1  # the purpose of a draw (radio.FATE is another)


class BurstSchedule:
    """One link's state in time: alternating spells with exponential lengths (mean
    `burst_length` bad, `burst_length * (1 - f) / f` good), the first state drawn from the
    stationary distribution; spell i's length is a hash of (base, i), so the schedule does not
    depend on when it is asked."""

    __slots__ = ("base", "means", "first_bad", "ends")

    def __init__(self, base: int, burst_fraction: float, burst_length: float) -> None:
        self.base = base
        self.means = (burst_length * (1.0 - burst_fraction) / burst_fraction, burst_length)
        self.first_bad = halves(word(base, 0))[0] < burst_fraction
        self.ends: list[float] = []

    def bad_at(self, t: float) -> bool:
        return self.spell(t)[0]

    def spell(self, t: float) -> tuple[bool, float, float]:
        """The state at `t` and the spell [start, end) of it that holds `t` (the state is
        the same for every time in it)."""
        ends = self.ends
        while not ends or ends[-1] <= t:
            i = len(ends)
            bad = self.first_bad ^ (i % 2 == 1)
            u = halves(word(self.base, i + 1))[0]
            ends.append((ends[-1] if ends else 0.0) - self.means[bad] * math.log1p(-u))
        k = bisect_right(ends, t)
        return self.first_bad ^ (k % 2 == 1), ends[k - 1] if k else -math.inf, ends[k]


@dataclass(slots=True)
class BurstyLoss:
    """Gilbert-Elliott loss: `loss` in the good state, `burst_loss` in the bad one."""

    loss: float = 0.0
    burst_fraction: float = 0.0
    burst_length: float = 0.5
    burst_loss: float = 0.9
    seed: int = 0
    _links: dict[Hashable, BurstSchedule] = field(default_factory=dict)

    def bad(self, link: Hashable, now: float) -> bool:
        """The link's state at `now` (s)."""
        if self.burst_fraction <= 0.0:
            return False
        return self.schedule(link).bad_at(now)

    def schedule(self, link: Hashable) -> BurstSchedule:
        """The link's spells (`burst_fraction` > 0), drawn as they are asked for."""
        schedule = self._links.get(link)
        if schedule is None:
            schedule = self._links[link] = BurstSchedule(
                word(self.seed, key_word(link), STATE), self.burst_fraction, self.burst_length)
        return schedule

    def lost_with(self, link: Hashable, now: float, u: float) -> bool:
        """Whether a packet with the uniform draw `u` is lost on `link` at `now`."""
        if u >= max(self.loss, self.burst_loss):
            return False
        return u < (self.burst_loss if self.bad(link, now) else self.loss)

    @property
    def mean_loss(self) -> float:
        return (1.0 - self.burst_fraction) * self.loss + self.burst_fraction * self.burst_loss


@dataclass(slots=True)
class TeamBudget:
    """At most `limit` messages per team in each window of `period` s (0: no limit), as the
    SPL's GameController counts a team's messages; what is over budget is not sent."""

    limit: int = 0
    period: float = 600.0
    over_budget: int = 0
    _used: dict[Hashable, tuple[int, int]] = field(default_factory=dict)

    def allow(self, team: Hashable, now: float) -> bool:
        if self.limit <= 0:
            return True
        window = int(now // self.period)
        start, used = self._used.get(team, (window, 0))
        if start != window:
            used = 0
        if used >= self.limit:
            self.over_budget += 1
            return False
        self._used[team] = (window, used + 1)
        return True


def team_of(robot: Hashable) -> Hashable:
    """The team of a robot key: (team, number) in matches; a bare key is its own team."""
    return robot[0] if isinstance(robot, tuple) else robot
