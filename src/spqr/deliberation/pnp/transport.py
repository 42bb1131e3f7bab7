"""Transports for multi-robot plan synchronisation: anything with `send` and `receive`.
`InProcessChannel` connects executors in one process, with seeded loss and delay for tests;
`UdpTransport` is one robot's end of a real UDP link."""

from __future__ import annotations

import json
import random
import socket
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


class UdpTransport:
    """One robot's end of a UDP link: JSON datagrams to the peers' (host, port) addresses.
    Unreadable datagrams are dropped, like lost ones; the protocol retransmits."""

    def __init__(self, robot: str, peers: dict[str, tuple[str, int]],
                 bind: tuple[str, int] = ("127.0.0.1", 0)) -> None:
        self.robot, self.peers = robot, dict(peers)
        self.socket = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.socket.bind(bind)
        self.socket.setblocking(False)

    @property
    def address(self) -> tuple[str, int]:
        return self.socket.getsockname()

    def send(self, sender: str, receiver: str, message: dict) -> None:
        try:
            self.socket.sendto(json.dumps(message).encode(), self.peers[receiver])
        except OSError:
            pass                         # a send that fails is a lost message

    def receive(self, receiver: str) -> list[dict]:
        messages = []
        while True:
            try:
                data, _ = self.socket.recvfrom(65536)
            except OSError:              # nothing more waiting (BlockingIOError) or link down
                return messages
            try:
                message = json.loads(data)
            except ValueError:
                continue
            if isinstance(message, dict) and {"type", "from"} <= message.keys():
                messages.append(message)

    def close(self) -> None:
        self.socket.close()
