"""Transports for multi-robot plan synchronisation: anything with `send` and `receive`.
`InProcessChannel` connects executors in one process, with seeded loss and delay for tests."""

from __future__ import annotations

import random
from collections import defaultdict
from typing import Protocol


class Transport(Protocol):
    def send(self, sender: str, receiver: str, message: dict) -> None: ...

    def receive(self, receiver: str) -> list[dict]: ...


class InProcessChannel:
    """Messages between named robots in one process. `loss` is the probability that a message
    is dropped, `delay` the number of `advance` calls before it is delivered; `down` lists
    robots whose links are cut (everything to or from them is lost)."""

    def __init__(self, loss: float = 0.0, delay: int = 0, seed: int = 0) -> None:
        self.loss, self.delay = loss, delay
        self.random = random.Random(seed)
        self.down: set[str] = set()
        self._queues: dict[str, list[tuple[int, dict]]] = defaultdict(list)
        self.now = 0
        self.sent = self.dropped = 0

    def send(self, sender: str, receiver: str, message: dict) -> None:
        self.sent += 1
        if sender in self.down or receiver in self.down or self.random.random() < self.loss:
            self.dropped += 1
            return
        self._queues[receiver].append((self.now + self.delay, dict(message)))

    def receive(self, receiver: str) -> list[dict]:
        queue = self._queues[receiver]
        ready = [m for due, m in queue if due <= self.now]
        self._queues[receiver] = [(due, m) for due, m in queue if due > self.now]
        return ready

    def advance(self) -> None:
        self.now += 1
