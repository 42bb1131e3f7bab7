"""Actions: what runs while an exec place holds a token.

The executor calls `start` when a `.start` transition fires, `step` once per tick while the
exec place is marked, and `end`, `interrupt`, `fail` or `resume` when the matching transition
fires. An action reports its outcome by setting `finished` or `failed`; these are the
implicit guards of its `.end` and `.fail` transitions.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import ClassVar


class Action:
    """Base class of actions. Parameters come from the name: `gotopose_6_2_0` → ("6","2","0")."""

    resources: ClassVar[frozenset[str]] = frozenset()   # robot parts it uses: legs, head, ...

    def __init__(self, *params: str) -> None:
        self.params = params
        self.finished = False
        self.failed = False

    def start(self) -> None:
        """Called when the action begins (its `.start` transition fired)."""

    def step(self) -> None:
        """Called once per tick while the action runs; set `finished`/`failed` when done."""

    def end(self) -> None:
        """Called when its `.end` transition fired."""

    def interrupt(self) -> None:
        """Called when an `.interrupt` transition took the token away, or at plan end."""

    def resume(self) -> None:
        """Called by a `.resume` transition after an interrupt."""

    def fail(self) -> None:
        """Called when its `.fail` transition fired."""

    def condition(self, name: str) -> bool:
        """Internal condition `action.name` other than finished/failed; unknown ones are false."""
        return False


class StepFunction(Action):
    """An action defined by one function called each step: True finishes, False fails."""

    function: ClassVar[Callable[..., bool | None]]

    def step(self) -> None:
        outcome = type(self).function(self, *self.params)
        if outcome is True:
            self.finished = True
        elif outcome is False:
            self.failed = True


class Instant(Action):
    """Finishes on its first step: the default for `plan run` when no script is given."""

    def step(self) -> None:
        self.finished = True


class Scripted(Action):
    """Finishes (or fails) after a fixed number of steps; used by `plan run` scripts."""

    ticks: ClassVar[int] = 1
    outcome: ClassVar[str] = "finished"

    def start(self) -> None:
        self.elapsed = 0

    def step(self) -> None:
        self.elapsed = getattr(self, "elapsed", 0) + 1
        if self.elapsed >= self.ticks:
            setattr(self, "failed" if self.outcome == "failed" else "finished", True)
