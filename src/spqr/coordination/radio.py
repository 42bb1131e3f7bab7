"""The radio's fate of one packet copy, a pure function of (seed, sender, receiver, send time):
lost or due when. The in-process channel, a robot process's UDP endpoint (which drops before
it sends and holds back until due) and the simulator of a process match (which counts what
each robot must have heard) ask the same `Radio`, so both transports lose and delay exactly
the same packets (docs/processes.md).
"""

from __future__ import annotations

from collections.abc import Hashable
from dataclasses import dataclass, field

import numpy as np
from numba import njit

from spqr.coordination.draws import fate_draws, fate_row, key_word, word
from spqr.coordination.loss import BurstSchedule, BurstyLoss

FATE = 3  # the purpose of a draw (loss.STATE is 1)


def is_due(due: float, now: float) -> bool:
    """Whether a copy due at `due` has arrived by `now`. The radio keeps time to the ms (a
    team message's stamp), so both sides compare on that clock."""
    return due <= due_by(now)


def due_by(now: float) -> float:
    """The latest due time (s) of the copies arrived by `now` (`is_due`)."""
    return round(now * 1000.0) / 1000.0 + 1e-9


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
    _frames: dict[tuple[tuple[Hashable, tuple[Hashable, ...]], ...], FrameLinks] = field(
        default_factory=dict, compare=False, repr=False)

    def link_word(self, link: tuple[Hashable, Hashable]) -> int:
        """word(seed, link, FATE): the part of every fate draw on this link that stays."""
        h = self._links.get(link)
        if h is None:
            h = self._links[link] = word(self.seed, key_word(link), FATE)
        return h

    def frame_fates(self, broadcasts: tuple[tuple[Hashable, tuple[Hashable, ...]], ...],
                    now: float) -> tuple[list[int], list[tuple[int, float]]]:
        """Every link of the (sender, receivers) broadcasts sent at `now`, in that order:
        the copies that go out on each (1, or 2: duplicated), and (link index, due time) of every
        copy that is not lost, link after link and copy after copy. One compiled call draws
        every link's uniforms and decides its losses and due times (`frame_kernel`: the float
        operations of `_fate`; numpy on ~56 links cost ~80 µs a frame in a dozen calls); a
        link's burst state is asked of its schedule only when `now` leaves the spell it was
        last in."""
        links = self._frames.get(broadcasts)
        if links is None:
            links = self._frames[broadcasts] = FrameLinks(
                [(sender, r) for sender, receivers in broadcasts for r in receivers], self)
        ms = round(now * 1000.0)
        copies, arriving, due = frame_kernel(links.words, ms, links.bad_at(now, self.loss),
                                             self.loss.loss, self.loss.burst_loss, self.duplicate,
                                             self.delay, self.jitter, self.reorder,
                                             self.reorder_delay)
        return copies.tolist(), list(zip(arriving.tolist(), due.tolist(), strict=True))

    def _fate(self, link: tuple[Hashable, Hashable], now: float, ms: int, draws: list[float]
              ) -> tuple[int, list[float]]:
        copies = 1 if self.duplicate <= 0.0 else 1 + (draws[0] < self.duplicate)
        out = []
        for copy in range(copies):
            u_loss, u_jitter, u_reorder = draws[1 + 3 * copy:4 + 3 * copy]
            if self.loss.lost_with(link, now, u_loss):
                continue
            due = ms / 1000.0 + self.delay + self.jitter * u_jitter
            if self.reorder > 0.0 and u_reorder < self.reorder:
                due += self.reorder_delay
            out.append(due)
        return copies, out

    def copies(self, sender: Hashable, receiver: Hashable, now: float) -> int:
        """How many copies of a packet sent at `now` go out on the link (1, or 2: duplicated)."""
        return self._one(sender, receiver, now)[0]

    def arrivals(self, sender: Hashable, receiver: Hashable, now: float) -> list[float]:
        """The due times (s) of the copies of a packet sent at `now` (to the ms) that are not
        lost, in copy order; empty when every copy is lost."""
        return self._one(sender, receiver, now)[1]

    def _one(self, sender: Hashable, receiver: Hashable, now: float) -> tuple[int, list[float]]:
        """One link's fate, hashed in Python: a robot's own endpoint asks for a few links and
        never waits for a kernel to compile."""
        link, ms = (sender, receiver), round(now * 1000.0)
        return self._fate(link, now, ms, fate_row(self.link_word(link), ms))


class FrameLinks:
    """The links of one set of broadcasts: their `link_word`s, and each link's burst
    spell (the state, and the times it holds between) as last asked of its schedule."""

    __slots__ = ("words", "schedules", "bad", "start", "end")

    def __init__(self, links: list[tuple[Hashable, Hashable]], radio: Radio) -> None:
        self.words = np.array([radio.link_word(link) for link in links], dtype=np.uint64)
        bursts = radio.loss.burst_fraction > 0.0
        self.schedules: list[BurstSchedule | None] = [
            radio.loss.schedule(link) if bursts else None for link in links]
        self.bad = np.zeros(len(links), dtype=bool)
        self.start = np.full(len(links), -np.inf if not bursts else np.inf)
        self.end = np.full(len(links), np.inf if not bursts else -np.inf)

    def bad_at(self, now: float, loss: BurstyLoss) -> np.ndarray:
        """Each link's state at `now` (`BurstyLoss.bad`), its schedule asked only for the
        links whose spell does not hold `now`."""
        for i in outside_spells(self.start, self.end, now).tolist():
            self.bad[i], self.start[i], self.end[i] = self.schedules[i].spell(now)
        return self.bad


@njit(cache=True)
def frame_kernel(words: np.ndarray, ms: int, bad: np.ndarray, loss: float, burst_loss: float,
                 duplicate: float, delay: float, jitter: float, reorder: float,
                 reorder_delay: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """`Radio.frame_fates` of the links whose words are `words`, sent at `ms`: each link's
    copies, and the link index and due time of every copy that arrives (link after link,
    copy after copy). The float operations of `Radio._fate`, in its order."""
    draws = fate_draws(words, ms)
    n = words.shape[0]
    copies = np.ones(n, dtype=np.int64)
    arriving = np.empty(2 * n, dtype=np.int64)
    due = np.empty(2 * n)
    sent = ms / 1000.0 + delay
    k = 0
    for i in range(n):
        if duplicate > 0.0 and draws[i, 0] < duplicate:
            copies[i] = 2
        threshold = burst_loss if bad[i] else loss
        for copy in range(copies[i]):
            if draws[i, 1 + 3 * copy] >= threshold:  # not lost
                at = sent + jitter * draws[i, 2 + 3 * copy]
                if reorder > 0.0 and draws[i, 3 + 3 * copy] < reorder:
                    at += reorder_delay
                arriving[k], due[k] = i, at
                k += 1
    return copies, arriving[:k], due[:k]


@njit(cache=True)
def outside_spells(start: np.ndarray, end: np.ndarray, now: float) -> np.ndarray:
    """The links whose burst spell [start, end) does not hold `now`."""
    out = np.empty(start.shape[0], dtype=np.int64)
    k = 0
    for i in range(start.shape[0]):
        if now < start[i] or now >= end[i]:
            out[k] = i
            k += 1
    return out[:k]
