"""PNP plan synchronisation carried inside team messages.

`PlanTokens` is one robot's side of the PNP `Transport` interface (`send(sender, receiver,
message)`, `receive(receiver)`): the executor's FIRE/ACK/BEAT dicts become `PlanToken`s that
ride in this robot's next team message, and tokens addressed to it in accepted messages become
dicts again. Tokens that do not fit in one message wait for the next; the queue is bounded
(the PNP protocol retransmits whatever is lost). PNP names robots by string, the wire by
player number: `names` maps one to the other.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Mapping

from spqr.coordination.message import MAX_BYTES, MIN_BYTES, PlanToken, TeamMessage, TokenKind

TOKEN_SPACE = MAX_BYTES - MIN_BYTES  # bytes left for tokens in a full message
KIND = {"fire": TokenKind.FIRE, "ack": TokenKind.ACK, "beat": TokenKind.BEAT}
KIND_NAME = {v: k for k, v in KIND.items()}


class PlanTokens:
    def __init__(self, robot: str, names: Mapping[str, int], capacity: int = 64) -> None:
        self.robot, self.number = robot, names[robot]
        self.numbers = dict(names)
        self.names = {n: r for r, n in names.items()}
        self.outbox: deque[PlanToken] = deque(maxlen=capacity)
        self.inbox: list[dict] = []

    def send(self, sender: str, receiver: str, message: dict) -> None:
        kind = KIND[message["type"]]
        if kind is TokenKind.BEAT:
            if any(t.kind is TokenKind.BEAT for t in self.outbox):
                return  # one broadcast beat covers every peer
            self.outbox.append(PlanToken(kind))
            return
        self.outbox.append(PlanToken(kind, self.numbers[receiver], int(message["seq"]),
                                     str(message.get("transition", ""))))

    def receive(self, receiver: str) -> list[dict]:
        out, self.inbox = self.inbox, []
        return out

    def take(self, space: int = TOKEN_SPACE) -> tuple[PlanToken, ...]:
        """The oldest tokens that fit in `space` bytes, removed from the queue."""
        taken = []
        while self.outbox and self.outbox[0].size <= space:
            token = self.outbox.popleft()
            space -= token.size
            taken.append(token)
        return tuple(taken)

    def hear(self, message: TeamMessage) -> None:
        """Keep the tokens of an accepted message meant for this robot."""
        sender = self.names.get(message.player)
        if sender is None:
            return
        for t in message.tokens:
            if t.peer not in (0, self.number):
                continue
            msg: dict = {"type": KIND_NAME[t.kind], "from": sender}
            if t.kind is not TokenKind.BEAT:
                msg["seq"] = t.seq
            if t.kind is TokenKind.FIRE:
                msg["transition"] = t.transition
            self.inbox.append(msg)
