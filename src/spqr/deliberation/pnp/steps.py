"""The step trees the builder and the plan language produce: one class per PNP operator.

Plain data; `emit` turns a tree into places and transitions.
"""

from __future__ import annotations

from dataclasses import dataclass

from .guard import Guard

THEN = ("skip_action", "restart_action", "restart_plan", "fail_plan", "goal")


class Step:
    """A plan fragment with one entry place and (unless it jumps away) one exit place."""


@dataclass(frozen=True)
class Do(Step):
    name: str
    resources: frozenset[str] = frozenset()


@dataclass(frozen=True)
class Seq(Step):
    steps: tuple[Step, ...]


@dataclass(frozen=True)
class Sense(Step):
    """A sensing action: its end transitions carry the outcome guards."""
    name: str
    outcomes: tuple[tuple[Guard, Step], ...]


@dataclass(frozen=True)
class Choose(Step):
    """An if-then-else without an action: guarded transitions out of a plain place."""
    branches: tuple[tuple[Guard, Step], ...]


@dataclass(frozen=True)
class Loop(Step):
    condition: Guard
    body: Step


@dataclass(frozen=True)
class Parallel(Step):
    branches: tuple[Step, ...]


@dataclass(frozen=True)
class Interrupt(Step):
    """`if condition during action do recovery; then` (an execution rule); rules on the same
    action nest: `action` is then another Interrupt."""
    action: Do | Interrupt
    condition: Guard
    recovery: Step
    then: str = "skip_action"


@dataclass(frozen=True)
class Jump(Step):
    target: str          # a label name, or "goal" / "fail"


@dataclass(frozen=True)
class Label(Step):
    name: str


def action_of(step: Do | Interrupt) -> Do:
    while isinstance(step, Interrupt):
        step = step.action
    return step


def children(s: Step) -> list[Step]:
    if isinstance(s, Seq):
        return list(s.steps)
    if isinstance(s, (Sense, Choose)):
        return [b for _, b in (s.outcomes if isinstance(s, Sense) else s.branches)]
    if isinstance(s, Loop):
        return [s.body]
    if isinstance(s, Parallel):
        return list(s.branches)
    if isinstance(s, Interrupt):
        return [s.action, s.recovery]
    return []
