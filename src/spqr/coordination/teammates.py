"""Who is on the team right now: the newest message of every teammate heard recently.

A teammate silent for longer than `timeout` is dropped, so its roles go to the others; its
next accepted message brings it back. A penalized teammate announces it (flag and zero
utilities) and leaves the assignment at once, without waiting for the timeout.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from spqr.coordination.assignment import Bid
from spqr.coordination.message import TeamMessage


@dataclass(slots=True)
class Teammates:
    timeout: float = 0.8  # s; at 10 messages/s and 30 % loss, 8 lost in a row has p = 7e-5
    latest: dict[int, TeamMessage] = field(default_factory=dict)
    heard: dict[int, float] = field(default_factory=dict)
    dropped: int = 0

    def hear(self, message: TeamMessage, now: float) -> None:
        self.latest[message.player] = message
        self.heard[message.player] = now

    def live(self, now: float) -> list[TeamMessage]:
        """Messages of teammates heard within the timeout, by player number."""
        for player in [p for p, t in self.heard.items() if now - t > self.timeout]:
            del self.latest[player], self.heard[player]
            self.dropped += 1
        return [self.latest[p] for p in sorted(self.latest)]

    def bids(self, now: float) -> list[Bid]:
        return [Bid(m.player, m.utilities, m.role) for m in self.live(now)]
