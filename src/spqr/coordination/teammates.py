"""Who is on the team right now, and what each teammate bid at a common reference time.

A teammate whose newest message is older than `timeout` (by its timestamp, so that network
latency does not lengthen the wait) is dropped, so its roles go to the others; its
next accepted message brings it back. A penalized teammate announces it (flag and zero
utilities) and so leaves the assignment without waiting for the timeout; the referee's
published penalties (the GameController's state, which every robot hears at once) count
even before that announcement arrives.

Bids are read as of `now - delay`: the newest message stamped at or before that time. Every
robot then looks at the same instant of every teammate (its own announced bids included),
and robots that heard the same messages assign roles identically even while packets are in
flight; `delay` should cover the usual network latency.
"""

from __future__ import annotations

from bisect import bisect_right
from collections.abc import Collection
from dataclasses import dataclass, field

from spqr.coordination.assignment import Bid
from spqr.coordination.message import TeamMessage

HISTORY = 2.0  # s of messages kept per teammate


@dataclass(slots=True)
class BidHistory:
    """Bids stamped with the time they were announced, oldest first; the bids older than
    `HISTORY` s but the newest of them are dropped. `stamps` mirrors the bids' times for a
    binary search (a Python scan of the ~12 bids inside the consensus delay cost more than
    the rest of a teammate's bookkeeping)."""

    bids: list[tuple[float, Bid]] = field(default_factory=list)
    stamps: list[float] = field(default_factory=list)

    def add(self, time: float, bid: Bid) -> None:
        if self.stamps and time < self.stamps[-1]:  # out of order: kept sorted by stamp
            at = bisect_right(self.stamps, time)
            self.stamps.insert(at, time)
            self.bids.insert(at, (time, bid))
        else:
            self.stamps.append(time)
            self.bids.append((time, bid))
        stamps = self.stamps
        if len(stamps) > 1 and stamps[1] <= time - HISTORY:  # two or more at or before it
            old = bisect_right(stamps, time - HISTORY) - 1
            del stamps[:old], self.bids[:old]

    def at(self, time: float) -> Bid:
        """The newest bid announced at or before `time`, else the oldest one known."""
        i = bisect_right(self.stamps, time + 1e-6)
        return self.bids[i - 1 if i else 0][1]


@dataclass(slots=True)
class Teammates:
    timeout: float = 0.6  # s; at 30 messages/s, 30 % loss and 300 ms latency: 7-9 lost in a row
    delay: float = 0.4
    latest: dict[int, TeamMessage] = field(default_factory=dict)
    heard: dict[int, float] = field(default_factory=dict)
    history: dict[int, BidHistory] = field(default_factory=dict)
    dropped: int = 0

    def hear(self, message: TeamMessage) -> None:
        """Also the previous bid the message repeats, when its copy was lost on our link:
        then a lost copy leaves no gap in the bids every robot reads at `now - delay`."""
        player, time = message.player, message.time
        self.latest[player] = message
        self.heard[player] = time
        history = self.history.get(player)
        if history is None:  # not setdefault: that builds a BidHistory at every message
            history = self.history[player] = BidHistory()
        previous = message.previous
        if previous:
            stamp = time - message.previous_age
            if not history.bids or history.bids[-1][0] < stamp - 0.0015:
                history.add(stamp, Bid(player, previous, message.previous_role))
        history.add(time, Bid(player, message.utilities, message.role))

    def live(self, now: float) -> list[TeamMessage]:
        """Newest messages of the teammates heard within the timeout, by player number."""
        for player in [p for p, t in self.heard.items() if now - t > self.timeout]:
            del self.latest[player], self.heard[player], self.history[player]
            self.dropped += 1
        return [self.latest[p] for p in sorted(self.latest)]

    def bids(self, now: float, penalized: Collection[int] = (),
             live: list[TeamMessage] | None = None) -> list[Bid]:
        """The live teammates' bids as of `now - delay`; a penalty counts at once, whether
        announced by the teammate or published by the referee (`penalized`, player numbers),
        which every robot hears in the same frame, without the radio's latency or losses.
        `live`: `live(now)` when the caller has it already (nothing heard since)."""
        out = []
        for m in self.live(now) if live is None else live:
            if m.player in penalized:
                out.append(Bid(m.player, (0,) * len(m.utilities), m.role))
                continue
            bid = self.history[m.player].at(now - self.delay)
            out.append(bid if any(m.utilities) else Bid(m.player, m.utilities, m.role))
        return out
