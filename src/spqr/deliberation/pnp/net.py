"""The plan as a Petri net: places, transitions, weighted arcs, initial marking, name.

Plain data: what a PNML file says, kept losslessly (labels as written, graphics positions,
unknown tool-specific XML) so that a plan read and written back stays editable in PNML editors.
The meaning of labels is derived on demand (`place_label`, `transition_label`).
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field, replace
from functools import cached_property
from typing import ClassVar

from .errors import LocatedError, PNMLError
from .label import PlaceLabel, TransitionLabel, parse_place_label, parse_transition_label

Point = tuple[float, float]


@dataclass(frozen=True)
class Node:
    """What places and transitions share: id, label, drawing, source line (not compared)."""

    id: str
    label: str = ""
    position: Point | None = None
    size: Point | None = None
    label_offset: Point | None = None
    extra: tuple[str, ...] = ()          # unknown child elements, raw XML, written back as is
    line: int | None = field(default=None, compare=False)
    kind: ClassVar[str] = "node"

    def _parse(self):
        """The label parsed for this kind of node (places and transitions differ)."""
        raise TypeError(f"a bare {type(self).__name__} has no label grammar: use Place or Transition")

    @cached_property
    def parsed(self):
        """The label's meaning; a LabelError/GuardSyntaxError names this node and its line."""
        try:
            return self._parse()
        except LocatedError as err:
            raise err.located(line=self.line, element=f"{self.kind} {self.id}") from None


@dataclass(frozen=True)
class Place(Node):
    initial: int = 0
    kind: ClassVar[str] = "place"

    def _parse(self) -> PlaceLabel:
        return parse_place_label(self.label)

    @property
    def action(self) -> str | None:
        return self.parsed.action


@dataclass(frozen=True)
class Transition(Node):
    kind: ClassVar[str] = "transition"

    def _parse(self) -> TransitionLabel:
        return parse_transition_label(self.label)


@dataclass(frozen=True)
class Arc:
    id: str
    source: str
    target: str
    weight: int = 1
    points: tuple[Point, ...] = ()       # bend points in the editor
    extra: tuple[str, ...] = ()
    line: int | None = field(default=None, compare=False)


@dataclass
class PetriNet:
    """A Petri Net Plan. `name` is the plan name (PLAN NAME comment, else the file stem)."""

    name: str
    places: dict[str, Place] = field(default_factory=dict)
    transitions: dict[str, Transition] = field(default_factory=dict)
    arcs: dict[str, Arc] = field(default_factory=dict)
    net_id: str = "n1"
    title: str = ""                      # the net's own <name>, e.g. "P/T net" from Jarp
    dialect: str = "jarp"                # "jarp" (PetriNetPlans) or "iso" (PNML 2009)
    name_comment: str | None = None      # id of the PLAN NAME comment, if the file had one
    page: str = "page0"                  # id of the ISO page the nodes are written in
    source: str | None = field(default=None, compare=False)

    def add_place(self, id: str, label: str = "", initial: int = 0, **kw) -> Place:
        self._check_new(id)
        place = Place(id, label, initial=initial, **kw)
        self.places[id] = place
        return place

    def add_transition(self, id: str, label: str = "", **kw) -> Transition:
        self._check_new(id)
        transition = Transition(id, label, **kw)
        self.transitions[id] = transition
        return transition

    def add_arc(self, source: str, target: str, weight: int = 1, id: str | None = None,
                **kw) -> Arc:
        if id is None:
            id = f"a{len(self.arcs) + 1}"
            if id in self.arcs:
                id = self.fresh_id("a")
        if id in self.arcs:
            raise PNMLError(f"duplicate arc id {id!r}", self.source, element=f"arc {id}")
        arc = Arc(id, source, target, weight, **kw)
        self.arcs[id] = arc
        return arc

    def fresh_id(self, prefix: str) -> str:
        taken = self.places.keys() | self.transitions.keys() | self.arcs.keys()
        n = len(taken) + 1
        while f"{prefix}{n}" in taken:
            n += 1
        return f"{prefix}{n}"

    def _check_new(self, id: str) -> None:
        if id in self.places or id in self.transitions:
            raise PNMLError(f"duplicate node id {id!r}", self.source, element=id)

    def relabel(self, node_id: str, label: str) -> None:
        if node_id in self.places:
            self.places[node_id] = replace(self.places[node_id], label=label)
        else:
            self.transitions[node_id] = replace(self.transitions[node_id], label=label)

    def inputs(self, transition_id: str) -> Iterator[Arc]:
        return (a for a in self.arcs.values() if a.target == transition_id)

    def outputs(self, transition_id: str) -> Iterator[Arc]:
        return (a for a in self.arcs.values() if a.source == transition_id)

    @property
    def initial_marking(self) -> dict[str, int]:
        return {p.id: p.initial for p in self.places.values() if p.initial}

    @property
    def goal_marking(self) -> dict[str, int]:
        return {p.id: p.parsed.goal for p in self.places.values() if p.parsed.goal is not None}

    @property
    def fail_marking(self) -> dict[str, int]:
        return {p.id: p.parsed.fail for p in self.places.values() if p.parsed.fail is not None}

    def actions(self) -> list[str]:
        """Action names of the exec places, in document order, without repeats."""
        return list(dict.fromkeys(p.action for p in self.places.values() if p.action))

    def validate(self) -> None:
        """Structural checks every plan must pass: arcs join a place and a transition, weights
        are positive, labels parse. Raises PNMLError naming the element."""
        for arc in self.arcs.values():
            self._validate_arc(arc)
        for node in [*self.places.values(), *self.transitions.values()]:
            try:
                node.parsed  # noqa: B018 - parsing raises a located LabelError/GuardSyntaxError
            except LocatedError as err:
                raise err.located(file=self.source) from None

    def _validate_arc(self, arc: Arc) -> None:
        def fail(why: str) -> PNMLError:
            return PNMLError(why, self.source, arc.line, f"arc {arc.id}")

        for end in (arc.source, arc.target):
            if end not in self.places and end not in self.transitions:
                raise fail(f"refers to unknown node {end!r}")
        if (arc.source in self.places) == (arc.target in self.places):
            kind = "places" if arc.source in self.places else "transitions"
            raise fail(f"joins two {kind} ({arc.source} -> {arc.target}); "
                       "arcs go from a place to a transition or back")
        if arc.weight < 1:
            raise fail(f"weight {arc.weight} must be a positive integer")
