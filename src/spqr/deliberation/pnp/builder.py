"""Building plans in Python from the PNP operators; each operator is a small step tree,
`build` turns the tree into a PetriNet with the PetriNetPlans labels and a layout.

    build("attack", seq(action("look"),
                        sense("check_ball", {"ball_seen": action("kick"),
                                             "not ball_seen": action("search")})))

Every construct has one entry and one exit place, so plans built from them are 1-safe and
can always reach the goal when guards are free choices (what `verify` proves); a `goto` must
stay inside its parallel branch to keep that true.
"""

from __future__ import annotations

from .emit import _Emitter
from .guard import Guard, negate, parse_guard
from .layout import layout
from .net import PetriNet
from .steps import (
    THEN,
    Choose,
    Do,
    Interrupt,
    Jump,
    Label,
    Loop,
    Parallel,
    Sense,
    Seq,
    Step,
    children,
)

__all__ = ["THEN", "Choose", "Do", "Interrupt", "Jump", "Label", "Loop", "Parallel", "Seq",
           "Sense", "Step", "action", "build", "call", "fail", "goal", "goto", "if_",
           "interrupt", "label", "parallel", "resources", "seq", "sense", "timed", "while_"]


def _guard(g: str | Guard) -> Guard:
    return parse_guard(g) if isinstance(g, str) else g


def action(name: str, resources: set[str] | frozenset[str] = frozenset()) -> Do:
    return Do(name, frozenset(resources))


def call(plan_name: str) -> Do:
    """Run another plan of the library as one action (a sub-plan)."""
    return Do(plan_name)


def seq(*steps: Step) -> Seq:
    return Seq(tuple(steps))


def sense(name: str, outcomes: dict[str | Guard, Step]) -> Sense:
    return Sense(name, tuple((_guard(g), s) for g, s in outcomes.items()))


def if_(condition: str | Guard, then: Step, otherwise: Step | None = None) -> Choose:
    g = _guard(condition)
    return Choose(((g, then), (negate(g), otherwise or seq())))


def while_(condition: str | Guard, body: Step) -> Loop:
    return Loop(_guard(condition), body)


def parallel(*branches: Step) -> Parallel:
    return Parallel(tuple(branches))


def interrupt(step: Do | Interrupt, condition: str | Guard, recovery: Step | None = None,
              then: str = "skip_action") -> Interrupt:
    if then not in THEN:
        raise ValueError(f"then must be one of {', '.join(THEN)}, not {then!r}")
    return Interrupt(step, _guard(condition), recovery or seq(), then)


def timed(step: Do, seconds: float, on_timeout: Step | None = None,
          then: str = "skip_action") -> Interrupt:
    """An action given `seconds` to finish; after that it is interrupted."""
    return interrupt(step, f"{step.name}.timeout_{seconds:g}", on_timeout, then)


def label(name: str) -> Label:
    return Label(name)


def goto(name: str) -> Jump:
    return Jump(name)


def goal() -> Jump:
    return Jump("goal")


def fail() -> Jump:
    return Jump("fail")


def resources(step: Step) -> dict[str, frozenset[str]]:
    """Action name → resources declared in the tree, the input `verify` wants."""
    found: dict[str, frozenset[str]] = {}

    def walk(s: Step) -> None:
        if isinstance(s, Do) and s.resources:
            found[s.name] = found.get(s.name, frozenset()) | s.resources
        for child in children(s):
            walk(child)

    walk(step)
    return found


def build(name: str, step: Step) -> PetriNet:
    """The PetriNet of a step tree: `init` holds the token, the final exit is `goal`."""
    net = PetriNet(name, name_comment="plan_name")
    emitter = _Emitter(net)
    init = emitter.place("init")
    net.places[init] = net.places[init].__class__(init, "init", initial=1)
    exit_place = emitter.emit(step, init)
    if exit_place == init:                       # an empty plan: goal at once
        exit_place = emitter.place()
        emitter.transition("", init, exit_place)
    if exit_place is not None:
        net.relabel(exit_place, "goal")
    emitter.resolve(init, exit_place)
    layout(net)
    return net
