"""Emitting a step tree as a Petri net: each construct between one entry and one exit place,
with the PetriNetPlans labels; jumps (goto, restart_plan, fail_plan, goal) resolved last."""

from __future__ import annotations

from dataclasses import dataclass, field

from .guard import format_guard, negate
from .net import PetriNet
from .steps import Choose, Do, Interrupt, Jump, Label, Loop, Parallel, Sense, Seq, Step, action_of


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
        name = action_of(s).name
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
