"""A library of plans: sub-plans by name, and plan selection by goal name."""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from pathlib import Path

from .compiled import CompiledPlan, compile_plan
from .errors import PlanError
from .guard import TRUE, Guard, parse_guard
from .net import PetriNet
from .pnml import load


class PlanLibrary:
    """Plans by name. A plan serves the goals it is registered for (its own name always), and
    may have a precondition guard; `select(goal, sample)` picks the first applicable one in
    registration order, so the order of `add` is the order of preference."""

    def __init__(self, plans: Iterable[PetriNet] = ()) -> None:
        self._plans: dict[str, CompiledPlan] = {}
        self._goals: list[tuple[str, str, Guard]] = []
        for net in plans:
            self.add(net)

    @classmethod
    def from_folder(cls, folder: str | Path) -> PlanLibrary:
        return cls(load(p) for p in sorted(Path(folder).glob("*.pnml")))

    def add(self, net: PetriNet, goals: Iterable[str] = (), precondition: str = "") -> None:
        self._plans[net.name] = compile_plan(net)
        guard = parse_guard(precondition) if precondition else TRUE
        for goal in [net.name, *goals]:
            self._goals.append((goal, net.name, guard))

    def __contains__(self, name: str) -> bool:
        return name in self._plans

    def __getitem__(self, name: str) -> CompiledPlan:
        return self._plans[name]

    def names(self) -> list[str]:
        return list(self._plans)

    def select(self, goal: str, sample: Mapping[str, bool] | None = None) -> CompiledPlan:
        """The first plan for `goal` whose precondition holds under the condition values."""
        values = sample or {}
        for served, name, guard in self._goals:
            if served == goal and guard.evaluate(lambda a: bool(values.get(a, False))):
                return self._plans[name]
        raise PlanError(f"no applicable plan for goal {goal!r} "
                        f"(library: {', '.join(self._plans) or 'empty'})")
