"""Token-bucket rate limit on team messages (the SPL budgets team messages per game)."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(slots=True)
class RateLimit:
    """At most `rate` messages per second on average, `burst` at once (so an announcement
    such as a penalty can go out at once after a quiet spell)."""

    rate: float = 10.0
    burst: float = 2.0
    tokens: float = 1.0
    last: float | None = None
    sent: int = 0

    def allow(self, now: float) -> bool:
        """Take a token if one is there; call once per message wanted."""
        if self.last is not None:
            self.tokens = min(self.burst, self.tokens + (now - self.last) * self.rate)
        self.last = now
        if self.tokens < 1.0:
            return False
        self.tokens -= 1.0
        self.sent += 1
        return True
