"""The simulator's wireless: one broadcast medium in one process, carrying the same bytes as
UDP, with seeded loss, delay, jitter, reordering and duplication.

Each copy of a broadcast (one per listening endpoint) is lost, delayed and duplicated
independently, as on a real radio where each receiver hears or misses a frame on its own.
Delivery is by simulated time: a packet sent at `t` with latency `d` is received by the first
`receive(..., now)` with `now >= t + d`, so the order in which robots think does not matter.
"""

from __future__ import annotations

import heapq
from collections.abc import Hashable
from dataclasses import dataclass, field

import numpy as np


@dataclass(frozen=True, slots=True)
class ChannelParams:
    """Probabilities in [0, 1], times in s."""

    loss: float = 0.0
    delay: float = 0.0
    jitter: float = 0.0        # uniform extra delay in [0, jitter]
    reorder: float = 0.0       # probability that a copy is held back by `reorder_delay`
    reorder_delay: float = 0.1
    duplicate: float = 0.0     # probability that a copy arrives twice (independent latency)


@dataclass(slots=True)
class Channel:
    params: ChannelParams = field(default_factory=ChannelParams)
    seed: int = 0
    sent: int = 0
    lost: int = 0
    delivered: int = 0
    bytes_sent: int = 0
    down: set[Hashable] = field(default_factory=set)
    _rng: np.random.Generator = field(init=False)
    _endpoints: dict[Hashable, list] = field(default_factory=dict)
    _order: int = 0

    def __post_init__(self) -> None:
        self._rng = np.random.default_rng(self.seed)

    def join(self, endpoint: Hashable) -> None:
        self._endpoints.setdefault(endpoint, [])

    def send(self, sender: Hashable, data: bytes, now: float) -> None:
        """Broadcast `data` to every other endpoint; a `down` sender or receiver hears nothing."""
        self.join(sender)
        self.sent += 1
        self.bytes_sent += len(data)
        for receiver, queue in self._endpoints.items():
            if receiver == sender:
                continue
            if sender in self.down or receiver in self.down:
                self.lost += 1
                continue
            copies = 1 + (self._rng.random() < self.params.duplicate)
            for _ in range(copies):
                self._enqueue(queue, data, now)

    def _enqueue(self, queue: list, data: bytes, now: float) -> None:
        p = self.params
        if self._rng.random() < p.loss:
            self.lost += 1
            return
        due = now + p.delay + p.jitter * self._rng.random()
        if self._rng.random() < p.reorder:
            due += p.reorder_delay
        self._order += 1
        heapq.heappush(queue, (due, self._order, data))

    def receive(self, receiver: Hashable, now: float) -> list[bytes]:
        """Packets due for `receiver` by `now`, in arrival order."""
        self.join(receiver)
        queue = self._endpoints[receiver]
        out = []
        while queue and queue[0][0] <= now + 1e-9:
            out.append(heapq.heappop(queue)[2])
        if receiver in self.down:
            self.lost += len(out)
            return []
        self.delivered += len(out)
        return out
