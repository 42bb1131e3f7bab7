"""Verification of plans (`spqr plan check`): every finding comes with a counterexample.

State-space findings: `unsafe` (a place holds 2+ tokens), `unbounded`, `deadlock` (a marking
that is neither goal nor fail and enables nothing), `goal-unreachable` (a reachable marking
from which no goal marking can be reached), `dead-transition`, `resource-conflict` (two
running actions share a robot resource). Structural findings (`ill-formed`,
`uncovered-sensing`) carry the firing sequence to the first marking that shows them.
"""

from __future__ import annotations

import itertools
from collections import deque
from collections.abc import Mapping
from dataclasses import dataclass, field

from .compiled import CompiledPlan, compile_plan
from .errors import LocatedError
from .guard import Or
from .net import PetriNet
from .statespace import StateSpace, explore


@dataclass(frozen=True)
class Finding:
    kind: str
    message: str
    element: str | None = None
    trace: tuple[str, ...] = ()
    marking: Mapping[str, int] | None = None

    def __str__(self) -> str:
        return self.describe()

    def describe(self, labels: Mapping[str, str] | None = None) -> str:
        """Kind, element, message, then the firing sequence (with transition labels when
        given) and the marking it leads to."""
        labels = labels or {}

        def step(tid: str) -> str:
            label = labels.get(tid, "").strip()
            return f"{tid} {label!r}" if label else tid

        where = f" [{self.element}]" if self.element else ""
        trace = " -> ".join(map(step, self.trace)) if self.trace else "(initial marking)"
        text = f"{self.kind}{where}: {self.message}\n    firing sequence: {trace}"
        if self.marking is not None:
            text += f"\n    marking: {dict(self.marking)}"
        return text


@dataclass
class Report:
    plan: str
    findings: list[Finding] = field(default_factory=list)
    markings: int = 0
    complete: bool = True

    @property
    def ok(self) -> bool:
        return not self.findings

    def kinds(self) -> set[str]:
        return {f.kind for f in self.findings}

    def as_dict(self) -> dict:
        """Plain data for JSON: plan, markings, complete, findings with their traces."""
        return {"plan": self.plan, "markings": self.markings, "complete": self.complete,
                "findings": [{"kind": f.kind, "message": f.message, "element": f.element,
                              "trace": list(f.trace),
                              "marking": dict(f.marking) if f.marking is not None else None}
                             for f in self.findings]}


def verify(net: PetriNet | CompiledPlan, resources: Mapping[str, frozenset[str]] | None = None,
           max_states: int = 2_000_000, bound: int = 64, counts: bool = False) -> Report:
    """All checks on one plan. `resources` maps action names (or their registered prefix, as
    in the registry: `gotopose` covers `gotopose_6_2_0`) to the robot parts they use."""
    if isinstance(net, PetriNet):
        try:
            plan = compile_plan(net)
        except LocatedError as err:
            return Report(net.name, [Finding("ill-formed", err.message, err.element)])
    else:
        plan = net
    space = explore(plan, max_states, bound, counts)
    report = Report(plan.name, markings=len(space), complete=space.complete)
    found = report.findings
    found += _bounds(space, bound)
    found += _deadlocks(space)
    found += _goal_reachability(space)
    found += _dead_transitions(space)
    found += _well_formedness(space)
    found += _sensing_coverage(space)
    found += _resource_conflicts(space, resources or {})
    if not space.complete and space.overflow is None:
        found.append(Finding("incomplete", f"exploration stopped at {len(space)} markings "
                             f"(limit {max_states}); results cover only those"))
    return report


def _finding(space: StateSpace, kind: str, message: str, state: int | None,
             element: str | None = None) -> Finding:
    if state is None:
        return Finding(kind, message, element)
    return Finding(kind, message, element, tuple(space.trace(state)), space.marking_dict(state))


def _bounds(space: StateSpace, bound: int) -> list[Finding]:
    ids, out = space.plan.place_ids, []
    if space.overflow is not None:
        state, place = space.overflow
        out.append(_finding(space, "unbounded", f"place {ids[place]} exceeds {bound} tokens",
                            state, f"place {ids[place]}"))
    if space.first_unsafe is not None:
        state, place = space.first_unsafe
        most = max(max(space.counts(s)) for s in range(len(space)))
        out.append(_finding(space, "unsafe", f"place {ids[place]} holds "
                            f"{space.counts(state)[place]} tokens (net is {most}-bounded, "
                            "not 1-safe)", state, f"place {ids[place]}"))
    return out


def _deadlocks(space: StateSpace) -> list[Finding]:
    for state, n in enumerate(space.enabled):
        if n == 0 and not space.terminal(state):
            return [_finding(space, "deadlock", "no transition enabled, neither goal nor fail",
                             state)]
    return []


def _goal_reachability(space: StateSpace) -> list[Finding]:
    plan = space.plan
    if not plan.goal:
        return [Finding("no-goal", "the plan has no goal place: it never succeeds")]
    if not space.complete:
        return []
    # a plan's outcomes are its goal and, if it has one, its fail marking (e.g. fail_plan)
    goal = [s for s in range(len(space)) if space.terminal(s)]
    back: list[list[int]] = [[] for _ in range(len(space))]
    for a, b in space.edges:
        back[b].append(a)
    reach = [False] * len(space)
    queue = deque(goal)
    for s in goal:
        reach[s] = True
    while queue:
        for a in back[queue.popleft()]:
            if not reach[a]:
                reach[a] = True
                queue.append(a)
    for state in range(len(space)):
        if not reach[state]:
            return [_finding(space, "goal-unreachable",
                             "no goal (or fail) marking is reachable from this marking", state)]
    return []


def _dead_transitions(space: StateSpace) -> list[Finding]:
    if not space.complete:
        return []
    return [Finding("dead-transition", f"{t.id} {t.label!r} is never enabled in "
                    f"{len(space)} reachable markings", f"transition {t.id}")
            for t in space.plan.transitions if t.index not in space.ever_enabled]


def _first_marking_with(space: StateSpace, place: int) -> int | None:
    return next((s for s in range(len(space)) if space.tokens(s, place)), None)


def _well_formedness(space: StateSpace) -> list[Finding]:
    plan, out = space.plan, []
    for t in plan.transitions:
        if not t.pre:
            out.append(Finding("ill-formed", f"{t.id} {t.label!r} has no input place, so it "
                               "never fires", f"transition {t.id}"))
    for p, action in enumerate(plan.place_action):
        if action is None:
            continue
        pid = plan.place_ids[p]
        into = [t for t in plan.transitions if any(q == p for q, _ in t.post)]
        begins = [t for t in into if (action, "start") in t.calls or (action, "resume") in t.calls]
        ways_out = [t for t in plan.transitions if any(q == p for q, _ in t.pre) and any(
            a == action and fn in ("end", "interrupt", "fail") for a, fn in t.calls)]
        state = _first_marking_with(space, p)
        if len(begins) < len(into) or (not into and not plan.initial[p]):
            bad = next((t.id for t in into if t not in begins), None)
            why = f"entered by {bad} which does not call {action}.start" if bad else "never entered"
            out.append(_finding(space, "ill-formed", f"exec place of {action} {why}", state,
                                f"place {pid}"))
        if not ways_out:
            out.append(_finding(space, "ill-formed", f"exec place of {action} has no "
                                f"{action}.end/.interrupt/.fail way out", state, f"place {pid}"))
    return out


def _sensing_coverage(space: StateSpace) -> list[Finding]:
    plan, out = space.plan, []
    for p, action in enumerate(plan.place_action):
        if action is None:
            continue
        ends = [t for t in plan.transitions if any(q == p for q, _ in t.pre)
                and (action, "end") in t.calls]
        if not ends or any(str(t.guard) == f"{action}.finished" for t in ends):
            continue
        cover = Or(tuple(t.guard for t in ends)) if len(ends) > 1 else ends[0].guard
        atoms = sorted(set(cover.atoms()))
        if len(atoms) > 16:
            continue
        for values in itertools.product((False, True), repeat=len(atoms)):
            sample = dict(zip(atoms, values, strict=True))
            if not cover.evaluate(sample.__getitem__):
                out.append(_finding(space, "uncovered-sensing", f"no end of {action} holds when "
                                    f"{sample}: the token would stay forever",
                                    _first_marking_with(space, p),
                                    f"place {plan.place_ids[p]}"))
                break
    return out


def _resources_of(action: str, resources: Mapping[str, frozenset[str]]) -> frozenset[str]:
    name = action.rpartition("#")[2]
    parts = name.split("_")
    for cut in range(len(parts), 0, -1):
        found = resources.get("_".join(parts[:cut]))
        if found is not None:
            return frozenset(found)
    return frozenset()


def _resource_conflicts(space: StateSpace, resources: Mapping[str, frozenset[str]]) -> list:
    plan = space.plan
    used = {p: _resources_of(a, resources) for p, a in enumerate(plan.place_action) if a}
    pairs = [(p, q, used[p] & used[q]) for p, q in itertools.combinations(sorted(used), 2)
             if used[p] & used[q] and _robot(plan.place_action[p]) == _robot(plan.place_action[q])]
    out = []
    for p, q, shared in pairs:
        state = next((s for s in range(len(space))
                      if space.tokens(s, p) and space.tokens(s, q)), None)
        if state is not None:
            a, b = plan.place_action[p], plan.place_action[q]
            out.append(_finding(space, "resource-conflict", f"{a} and {b} run together and both "
                                f"use {', '.join(sorted(shared))}", state,
                                f"places {plan.place_ids[p]}, {plan.place_ids[q]}"))
    return out


def _robot(action: str) -> str:
    return action.rpartition("#")[0]
