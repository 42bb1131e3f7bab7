"""The radio's fate of one packet copy, a pure function of (seed, sender, receiver, send time):
lost or due when. The in-process channel, a robot process's UDP endpoint (which drops before
it sends and holds back until due) and the simulator of a process match (which counts what
each robot must have heard) ask the same `Radio`, so both transports lose and delay exactly
the same packets (docs/processes.md).
"""

from __future__ import annotations

from collections.abc import Hashable
from dataclasses import dataclass, field

from spqr.coordination.draws import extend, halves, key_word, word
from spqr.coordination.loss import BurstyLoss

FATE = 3  # the purpose of a draw (loss.STATE is 1)


def is_due(due: float, now: float) -> bool:
    """Whether a copy due at `due` has arrived by `now`. The radio keeps time to the ms (a
    team message's stamp), so both sides compare on that clock."""
    return due <= round(now * 1000.0) / 1000.0 + 1e-9


@dataclass(slots=True)
class Radio:
    """Latency `delay` + uniform [0, `jitter`], held back `reorder_delay` with probability
    `reorder`, a second copy with probability `duplicate`, losses from `loss`."""

    loss: BurstyLoss
    delay: float = 0.0
    jitter: float = 0.0
    reorder: float = 0.0
    reorder_delay: float = 0.1
    duplicate: float = 0.0
    seed: int = 0
    _links: dict[tuple[Hashable, Hashable], int] = field(default_factory=dict, compare=False,
                                                          repr=False)

    def link_word(self, link: tuple[Hashable, Hashable]) -> int:
        """word(seed, link, FATE): the part of every fate draw on this link that stays."""
        h = self._links.get(link)
        if h is None:
            h = self._links[link] = word(self.seed, key_word(link), FATE)
        return h

    def copies(self, sender: Hashable, receiver: Hashable, now: float) -> int:
        """How many copies of a packet sent at `now` go out on the link (1, or 2: duplicated)."""
        if self.duplicate <= 0.0:
            return 1
        h = extend(self.link_word((sender, receiver)), round(now * 1000.0), 7)
        return 1 + (halves(h)[1] < self.duplicate)

    def arrivals(self, sender: Hashable, receiver: Hashable, now: float) -> list[float]:
        """The due times (s) of the copies of a packet sent at `now` (to the ms) that are not
        lost, in copy order; empty when every copy is lost."""
        link = (sender, receiver)
        ms = round(now * 1000.0)
        base = extend(self.link_word(link), ms)
        out = []
        for copy in range(self.copies(sender, receiver, now)):
            h = word(base, copy)
            u_loss, u_jitter = halves(h)
            if self.loss.lost_with(link, now, u_loss):
                continue
            due = ms / 1000.0 + self.delay + self.jitter * u_jitter
            if self.reorder > 0.0 and halves(word(h))[0] < self.reorder:
                due += self.reorder_delay
            out.append(due)
        return out
