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

from dataclasses import dataclass, field

from .guard import Guard, format_guard, negate, parse_guard
from .layout import layout
from .net import PetriNet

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


# ---- operators ----------------------------------------------------------------------------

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


def _action_of(step: Do | Interrupt) -> Do:
    while isinstance(step, Interrupt):
        step = step.action
    return step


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
        for child in _children(s):
            walk(child)

    walk(step)
    return found


def _children(s: Step) -> list[Step]:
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


# ---- emitting the net -----------------------------------------------------------------------

@dataclass
class _Emitter:
    net: PetriNet
    labels: dict[str, str] = field(default_factory=dict)
    jumps: list[tuple[str, str, tuple]] = field(default_factory=list)  # (transition, target, scope)
    scopes: dict[str, tuple] = field(default_factory=dict)     # label -> parallel branch scope
    scope: tuple = ()                                            # the parallel branch we are in
    fail_place: str | None = None
    counts: dict[str, int] = field(default_factory=lambda: {"p": 0, "t": 0})

    def fresh(self, prefix: str) -> str:
        self.counts[prefix] += 1
        return f"{prefix}{self.counts[prefix]}"

    def place(self, label: str = "") -> str:
        pid = self.fresh("p")
        self.net.add_place(pid, label)
        return pid

    def transition(self, label: str, src: str | None, dst: str | None) -> str:
        tid = self.fresh("t")
        self.net.add_transition(tid, label)
        if src:
            self.net.add_arc(src, tid)
        if dst:
            self.net.add_arc(tid, dst)
        return tid

    def emit(self, step: Step, entry: str) -> str | None:
        """Nodes for `step` starting at place `entry`; returns its exit place (None: jumped)."""
        method = getattr(self, f"_{type(step).__name__.lower()}")
        return method(step, entry)

    def _action(self, s: Do, entry: str) -> tuple[str, str]:
        exec_place = self.place(f"{s.name}.exec")
        self.transition(f"{s.name}.start", entry, exec_place)
        out = self.place()
        self.transition(f"{s.name}.end", exec_place, out)
        return exec_place, out

    def _do(self, s: Do, entry: str) -> str:
        return self._action(s, entry)[1]

    def _seq(self, s: Seq, entry: str) -> str | None:
        here: str | None = entry
        for step in s.steps:
            if here is None:
                raise ValueError("steps after a goto/goal/fail can never run")
            here = self.emit(step, here)
        return here

    def _branches(self, branches, source: str, label_of) -> str:
        out = self.place()
        for guard, step in branches:
            start = self.place()
            self.transition(label_of(guard), source, start)
            end = self.emit(step, start)
            if end is not None:
                self.transition("", end, out)
        return out

    def _sense(self, s: Sense, entry: str) -> str:
        exec_place = self.place(f"{s.name}.exec")
        self.transition(f"{s.name}.start", entry, exec_place)
        return self._branches(s.outcomes, exec_place,
                              lambda g: f"{s.name}.end [{format_guard(g)}]")

    def _choose(self, s: Choose, entry: str) -> str:
        return self._branches(s.branches, entry, lambda g: f"[{format_guard(g)}]")

    def _loop(self, s: Loop, entry: str) -> str:
        body = self.place()
        self.transition(f"[{format_guard(s.condition)}]", entry, body)
        end = self.emit(s.body, body)
        if end is not None:
            self.transition("", end, entry)
        out = self.place()
        self.transition(f"[{format_guard(negate(s.condition))}]", entry, out)
        return out

    def _parallel(self, s: Parallel, entry: str) -> str:
        fork = self.transition("fork", entry, None)
        join = self.fresh("t")
        self.net.add_transition(join, "join")
        outer = self.scope
        for number, branch in enumerate(s.branches):
            start = self.place()
            self.net.add_arc(fork, start)
            self.scope = (*outer, (fork, number))
            end = self.emit(branch, start)
            self.scope = outer
            if end is None:
                raise ValueError("a parallel branch must not jump away (it would never join)")
            self.net.add_arc(end, join)
        out = self.place()
        self.net.add_arc(join, out)
        return out

    def _interrupt(self, s: Interrupt, entry: str) -> str:
        return self._ruled(s, entry)[1]

    def _ruled(self, s: Do | Interrupt, entry: str) -> tuple[str, str]:
        """Exec and exit place of an action with its execution rules, innermost first."""
        if isinstance(s, Do):
            return self._action(s, entry)
        exec_place, out = self._ruled(s.action, entry)
        name = _action_of(s).name
        start = self.place()
        self.transition(f"{name}.interrupt [{format_guard(s.condition)}]", exec_place, start)
        end = self.emit(s.recovery, start)
        if end is not None:
            target = {"skip_action": out, "restart_action": entry}.get(s.then)
            tid = self.transition("", end, target)
            if target is None:
                self.jumps.append((tid, {"restart_plan": "init", "fail_plan": "fail",
                                         "goal": "goal"}[s.then], self.scope))
        return exec_place, out

    def _jump(self, s: Jump, entry: str) -> None:
        self.jumps.append((self.transition(f"goto_{s.target}", entry, None), s.target,
                           self.scope))
        return None

    def _label(self, s: Label, entry: str) -> str:
        if s.name in self.labels:
            raise ValueError(f"label {s.name!r} defined twice")
        self.labels[s.name], self.scopes[s.name] = entry, self.scope
        return entry

    def resolve(self, init: str, goal_place: str | None) -> None:
        targets = dict(self.labels, init=init)
        if goal_place:
            targets["goal"] = goal_place
        for tid, target, scope in self.jumps:
            if target not in ("goal", "fail") and self.scopes.get(target, ()) != scope:
                where = "restart_plan" if target == "init" else f"goto {target!r}"
                raise ValueError(f"{where} leaves a parallel branch while the others run "
                                 "(the net would not be 1-safe)")
            if target == "fail":
                if self.fail_place is None:
                    self.fail_place = self.place("fail")
                place = self.fail_place
            elif target in targets:
                place = targets[target]
            else:
                raise ValueError(f"goto {target!r}: no such label")
            self.net.add_arc(tid, place)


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
