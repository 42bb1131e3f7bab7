"""Condition scripts for `spqr plan run`: scripted condition values and action durations.

    ticks = 100            # stop after this many ticks
    period = 0.1           # seconds per tick (the clock of timeouts and the log)
    [conditions]
    ball_seen = true                 # constant
    obstacle = [false, false, true]  # value at tick 1, 2, 3, ...; the last one repeats
    [actions]
    kick = { ticks = 3 }                       # finishes on its 3rd step
    grab = { ticks = 2, outcome = "failed" }   # fails on its 2nd step
Actions not listed finish on their first step.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

from .action import Instant, Scripted
from .errors import PlanError
from .registry import Registry


@dataclass
class ConditionScript:
    ticks: int = 1000
    period: float = 0.1
    conditions: dict[str, object] = field(default_factory=dict)
    actions: dict[str, dict] = field(default_factory=dict)
    now: int = 0                      # the tick being run, advanced by the caller

    @classmethod
    def from_dict(cls, data: dict, file: str | None = None) -> ConditionScript:
        script = cls(int(data.get("ticks", 1000)), float(data.get("period", 0.1)),
                     dict(data.get("conditions", {})), dict(data.get("actions", {})))
        for name, value in script.conditions.items():
            if not isinstance(value, bool) and not (
                    isinstance(value, list) and value and all(isinstance(v, bool) for v in value)):
                raise PlanError(f"condition {name!r} must be true/false or a list of them", file)
        for name, spec in script.actions.items():
            if not isinstance(spec, dict) or spec.get("outcome", "finished") not in (
                    "finished", "failed"):
                raise PlanError(f"action {name!r} must be {{ ticks = n, outcome = "
                                "\"finished\"|\"failed\" }", file)
        return script

    def value(self, name: str) -> bool:
        value = self.conditions.get(name, False)
        if isinstance(value, list):
            return value[min(max(self.now, 1), len(value)) - 1]
        return bool(value)

    def clock(self) -> Callable[[], float]:
        return lambda: self.now * self.period

    def registry(self) -> Registry:
        registry = Registry(default=Instant)
        for name, spec in self.actions.items():
            cls = type(f"Scripted_{name}", (Scripted,),
                       {"ticks": int(spec.get("ticks", 1)),
                        "outcome": spec.get("outcome", "finished")})
            registry.action(name, cls)
        return registry
