"""What the robot's plan is doing: for the replay, the viewer and the match statistics."""

from __future__ import annotations

from dataclasses import dataclass, field

from spqr.core.representation import Representation


@dataclass(slots=True)
class ActivePlan(Representation):
    """The running Petri Net Plan after this frame's tick.

    `marking` maps marked places (by label, or id for unlabelled places) to tokens, `actions`
    lists the running actions, `fired` the labels of the transitions fired this tick;
    `started` counts the plans started so far (a plan ends and the library picks the next).
    """

    name: str = ""
    tick: int = 0
    marking: dict[str, int] = field(default_factory=dict)
    actions: list[str] = field(default_factory=list)
    fired: list[str] = field(default_factory=list)
    started: int = 0


@dataclass(slots=True)
class PlanLogDirectory(Representation):
    """Where this robot writes its plan execution log (empty: no log)."""

    path: str = ""
