"""The simulator's wireless: one broadcast medium in one process, carrying the same bytes as
UDP, with seeded bursty loss, delay, jitter, reordering, duplication and a team budget.

Each copy of a broadcast (one per listening endpoint) is lost, delayed and duplicated on its
own link, as on a real radio where each receiver hears or misses a frame on its own; losses
come in bursts per link (Gilbert-Elliott, `spqr.coordination.loss`). Each copy's fate is a
pure function of (seed, sender, receiver, send time) (`spqr.coordination.radio`), so robots
as processes over UDP lose and delay the very same copies.
Delivery is by simulated time: a packet sent at `t` with latency `d` is received by the first
`receive(..., now)` with `now >= t + d`, so the order in which robots think does not matter.
"""

from __future__ import annotations

import heapq
from collections.abc import Hashable, Iterable
from dataclasses import dataclass, field

from spqr.coordination.loss import BurstyLoss, TeamBudget, team_of
from spqr.coordination.radio import Radio, due_by


@dataclass(frozen=True, slots=True)
class ChannelParams:
    """Probabilities in [0, 1], times in s. The defaults are a perfect channel; a match's
    default radio is the realistic one of `configs/coordination.toml` (docs/coordination.md)."""

    loss: float = 0.0          # loss of a copy while its link is good
    delay: float = 0.0
    jitter: float = 0.0        # uniform extra delay in [0, jitter]
    reorder: float = 0.0       # probability that a copy is held back by `reorder_delay`
    reorder_delay: float = 0.1
    duplicate: float = 0.0     # probability that a copy arrives twice (independent latency)
    burst_fraction: float = 0.0  # share of the time a link is bad (Gilbert-Elliott)...
    burst_length: float = 0.5    # ...in bursts of this mean length (s)...
    burst_loss: float = 0.9      # ...losing this share of its copies
    team_budget: int = 0       # messages a team may send per budget_period s (0: no limit)
    budget_period: float = 600.0

    def loss_model(self, seed: int = 0) -> BurstyLoss:
        return BurstyLoss(self.loss, self.burst_fraction, self.burst_length, self.burst_loss, seed)

    def radio(self, seed: int) -> Radio:
        """Every copy's fate on this radio for a match seeded `seed`."""
        return Radio(self.loss_model(seed), self.delay, self.jitter, self.reorder,
                     self.reorder_delay, self.duplicate, seed)

    def budget(self) -> TeamBudget:
        return TeamBudget(self.team_budget, self.budget_period)


@dataclass(slots=True)
class Channel:
    params: ChannelParams = field(default_factory=ChannelParams)
    seed: int = 0
    sent: int = 0
    lost: int = 0
    delivered: int = 0
    bytes_sent: int = 0
    down: set[Hashable] = field(default_factory=set)
    _endpoints: dict[Hashable, list] = field(default_factory=dict)
    _order: int = 0
    _reach_state: tuple[int, frozenset[Hashable]] = (0, frozenset())
    _reached: dict[Hashable, tuple[int, tuple[Hashable, ...]]] = field(default_factory=dict)
    _radio: Radio = field(init=False)
    _budget: TeamBudget = field(init=False)

    def __post_init__(self) -> None:
        self._radio, self._budget = self.params.radio(self.seed), self.params.budget()

    @property
    def over_budget(self) -> int:
        """Messages not sent because their team had used its budget."""
        return self._budget.over_budget

    def join(self, endpoint: Hashable) -> None:
        self._endpoints.setdefault(endpoint, [])

    def send(self, sender: Hashable, data: bytes, now: float) -> None:
        """Broadcast `data` to every other endpoint; a `down` sender or receiver hears nothing,
        a team over its budget sends nothing."""
        self.send_all(((sender, data),), now)

    def send_all(self, outgoing: Iterable[tuple[Hashable, bytes | None]], now: float) -> None:
        """Each sender joins and broadcasts its packet (None: nothing) in turn, all at `now`,
        as `send` one after the other would; every link's fate is drawn in one pass
        (`Radio.frame_fates`)."""
        broadcasts = []
        for sender, data in outgoing:
            self.join(sender)
            if data is None or not self._budget.allow(team_of(sender), now):
                continue
            self.sent += 1
            self.bytes_sent += len(data)
            others, reached = self._reach(sender)
            self.lost += others - len(reached)
            if reached:
                broadcasts.append((sender, reached, data))
        if not broadcasts:
            return
        copies, arrivals = self._radio.frame_fates(tuple((s, r) for s, r, _ in broadcasts), now)
        self.lost += sum(copies) - len(arrivals)
        queues = [self._endpoints[r] for _, reached, _ in broadcasts for r in reached]
        packets = [data for _, reached, data in broadcasts for _ in reached]
        order = self._order
        for link, due in arrivals:
            order += 1
            heapq.heappush(queues[link], (due, order, packets[link]))
        self._order = order

    def _reach(self, sender: Hashable) -> tuple[int, tuple[Hashable, ...]]:
        """How many other endpoints there are, and those a broadcast of `sender` reaches
        (none from a `down` sender, no `down` receiver); kept while no endpoint joins and
        `down` stays the same."""
        state = (len(self._endpoints), frozenset(self.down))
        if state != self._reach_state:
            self._reach_state, self._reached = state, {}
        known = self._reached.get(sender)
        if known is None:
            others = tuple(r for r in self._endpoints if r != sender)
            reached = () if sender in self.down else tuple(r for r in others if r not in self.down)
            known = self._reached[sender] = (len(others), reached)
        return known

    def receive(self, receiver: Hashable, now: float) -> list[bytes]:
        """Packets due for `receiver` by `now`, in arrival order."""
        queue = self._endpoints.setdefault(receiver, [])  # joins
        out = []
        limit = due_by(now)
        while queue and queue[0][0] <= limit:
            out.append(heapq.heappop(queue)[2])
        if receiver in self.down:
            self.lost += len(out)
            return []
        self.delivered += len(out)
        return out
