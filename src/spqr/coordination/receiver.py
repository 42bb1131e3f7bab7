"""The receiving end of team messages: every packet is checked before anything reads it.

Checks in order, each rejection counted under its reason: size, magic, version, team (a
foreign team's packet is named as such before its tag is checked), HMAC tag (tampered or
signed with another key), layout, freshness of the timestamp (a recorded packet replayed
later is stale), and the sender's sequence number (a packet at or below the last accepted one
is a replay, a duplicate or overtaken by a newer one: only the newest state counts). A sender
silent for longer than `restart_after` may start its sequence again (a rebooted robot);
replaying its old packets then still fails the freshness check. `accept` never raises.
"""

from __future__ import annotations

import hmac
import struct
from collections import Counter
from dataclasses import dataclass, field
from enum import Enum
from functools import lru_cache

from spqr.coordination.message import (
    MAGIC,
    MAX_BYTES,
    MIN_BYTES,
    SEEN_PACKETS,
    TAG_BYTES,
    TEAM_BYTE,
    VERSION,
    TeamMessage,
    parse,
    sign,
)

PERIOD = 2**32 / 1000.0  # s: the wire's millisecond clock wraps at 2**32 ms
HALF_PERIOD = PERIOD / 2


class Rejection(str, Enum):
    TOO_SHORT = "shorter than the smallest message (truncated)"
    TOO_LONG = "longer than 128 bytes"
    BAD_MAGIC = "not a team message (bad magic)"
    BAD_VERSION = "unknown format version"
    FOREIGN_TEAM = "from another team"
    BAD_TAG = "authentication tag does not match (tampered or wrong key)"
    MALFORMED = "inconsistent layout"
    OWN = "our own message"
    STALE = "timestamp too far from our clock"
    REPLAYED = "sequence number not newer than the last accepted (replayed or overtaken)"


@dataclass(slots=True)
class SenderState:
    seq: int
    heard: float


@dataclass(slots=True)
class TeamReceiver:
    """Accepts the authentic, fresh, newest messages of one team for robot `player`."""

    team: int
    key: bytes
    player: int = 0
    max_skew: float = 1.0          # s between a message's timestamp and our clock
    restart_after: float = 2.0     # s of silence after which a sender's sequence may restart
    accepted: int = 0
    rejected: Counter[Rejection] = field(default_factory=Counter)
    last_rejection: tuple[Rejection, str] | None = None  # the newest refusal and its detail
    senders: dict[int, SenderState] = field(default_factory=dict)

    @property
    def last_reason(self) -> str:
        """The newest refusal in words; formatted when asked, not at each of the other
        team's packets (half of what a robot hears on the shared medium)."""
        if self.last_rejection is None:
            return ""
        reason, detail = self.last_rejection
        return f"{reason.value}{': ' + detail if detail else ''}"

    def accept(self, data: bytes, now: float) -> TeamMessage | None:
        """The message if it passes every check, else None (reason counted, `last_reason` set).
        One function for all checks: a robot hears ~6 packets a frame."""
        reason, message, detail = authentic(data if type(data) is bytes else bytes(data),
                                            self.team, self.key)
        if message is not None:
            player = message.player
            sender = self.senders.get(player)
            skew = (message.time - now + HALF_PERIOD) % PERIOD - HALF_PERIOD  # wrapped stamp - now
            if player == self.player:
                reason = Rejection.OWN
            elif abs(skew) > self.max_skew:
                reason, detail = Rejection.STALE, f"{skew:+.3f} s"
            elif (sender is not None and not now - sender.heard > self.restart_after
                  and message.seq <= sender.seq):  # a sender silent that long may restart
                reason, detail = Rejection.REPLAYED, \
                    f"player {player} seq {message.seq} <= {sender.seq}"
            else:
                self.accepted += 1
                if sender is None:
                    self.senders[player] = SenderState(message.seq, now)
                else:
                    sender.seq, sender.heard = message.seq, now
                return message
        self.rejected[reason] += 1
        self.last_rejection = (reason, detail)
        return None


@lru_cache(maxsize=SEEN_PACKETS)
def authentic(data: bytes, team: int, key: bytes
              ) -> tuple[Rejection | None, TeamMessage | None, str]:
    """The checks that depend on the bytes alone (size, magic, version, team, tag, layout),
    kept per packet: every robot on the medium checks the same broadcast in a frame."""
    if len(data) < MIN_BYTES:
        return Rejection.TOO_SHORT, None, f"{len(data)} bytes"
    if len(data) > MAX_BYTES:
        return Rejection.TOO_LONG, None, f"{len(data)} bytes"
    if data[:2] != MAGIC:
        return Rejection.BAD_MAGIC, None, repr(data[:2])
    if data[2] != VERSION:
        return Rejection.BAD_VERSION, None, f"version {data[2]}"
    if data[TEAM_BYTE] != team:
        return Rejection.FOREIGN_TEAM, None, f"team {data[TEAM_BYTE]}"
    body, tag = data[:-TAG_BYTES], data[-TAG_BYTES:]
    if not hmac.compare_digest(sign(key, body), tag):
        return Rejection.BAD_TAG, None, ""
    try:
        return None, parse(body), ""
    except (ValueError, IndexError, struct.error) as err:
        return Rejection.MALFORMED, None, str(err)
