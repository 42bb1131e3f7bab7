"""The plan executor: the PetriNetPlans tick with its open decisions made explicit.

One tick: (1) every action whose exec place is marked gets one `step`; (2) the transitions
enabled by the marking have their guards evaluated, each atom sampled once (the values are
what the log records); (3) those whose guard holds fire in priority order (see `compiled`),
skipping any disabled by an earlier firing; fired label functions call the actions. (4) If the
goal marking is reached (every goal place holds at least its tokens; checked before fail),
or the fail marking, the plan stops and every action still running is interrupted.
"""

from __future__ import annotations

import re
import time
from collections.abc import Callable, Mapping
from enum import StrEnum
from typing import TYPE_CHECKING

from .action import Action
from .compiled import CompiledPlan, CompiledTransition, compile_plan
from .errors import PlanError
from .guard import Atom
from .net import PetriNet
from .registry import Registry

if TYPE_CHECKING:
    from .library import PlanLibrary
    from .log import ExecutionLog

_TIMEOUT = re.compile(r"^timeout_(\d+(?:\.\d+)?)$")
_PNPGEN_TIMEOUT = re.compile(r"^timeout_(.+)_(\d+(?:\.\d+)?)$")   # PNPgen: timeout_B_3
Conditions = Mapping[str, object] | Callable[[str], bool] | None


class Status(StrEnum):
    RUNNING = "running"
    GOAL = "goal"
    FAIL = "fail"


class Executor:
    """Runs one plan. `conditions` maps external condition names to bools or callables (or is
    a function of the name); registry conditions are asked first. `clock` gives seconds (for
    `a.timeout_N` guards and the log); `library` supplies sub-plans by action name."""

    def __init__(self, plan: PetriNet | CompiledPlan, registry: Registry | None = None,
                 conditions: Conditions = None, library: PlanLibrary | None = None,
                 clock: Callable[[], float] = time.monotonic, log: ExecutionLog | None = None,
                 path: str = "") -> None:
        self.plan = plan if isinstance(plan, CompiledPlan) else compile_plan(plan)
        self.registry = registry or Registry()
        self.conditions = conditions
        self._registered = self.registry.conditions()     # live: later registrations count
        self._lookup = self._condition_lookup()
        self._resolvers: dict[str, Callable[[], bool]] = {}
        self._cache: dict[str, bool] = {}
        self._sample = self._sampler(self._cache)
        self.library, self.clock, self.log = library, clock, log
        self.path = path or self.plan.name
        self.marking = list(self.plan.initial)
        self._plan_actions = frozenset(a for a in self.plan.place_action if a)
        self.instances: dict[str, Action] = {}
        self.started_at: dict[str, float] = {}
        self.ticks = 0
        self.status = Status.RUNNING
        self._fired: list[_Ready] | tuple[()] = ()
        self._events: list[tuple[str, str]] = []
        self._refresh()
        for name in self._active_names:
            self._call(name, "start")
        if self.log is not None:
            self.log.header(self)
        if self._terminal:           # a plan that starts in its goal (or fail) marking
            self._settle()

    # -- the tick --------------------------------------------------------------------------
    def tick(self) -> Status:
        """Advance the plan by one tick; returns the status after it."""
        self._fired = ()
        if self.status is not Status.RUNNING:
            return self.status
        self.ticks += 1
        for step in self._steps:
            step()
        cache = self._cache              # the atoms sampled this tick
        if cache:
            cache.clear()
        ready = self._ready_transitions(cache) if self._checks else ()
        fired = self._fire_all(ready) if ready else ()
        if fired:
            self._advance(fired)
        if self.log is not None:
            self.log.tick(self, fired, cache)
            self._events.clear()
        return self.status

    def _advance(self, fired: list[_Ready]) -> None:
        """After firing: the new views, then goal/fail. The marking after firing depends only
        on the marking before and what fired, so successor views are memoised too."""
        self._fired = fired
        succ = (self._view, fired[0].index) if len(fired) == 1 else (
            self._view, *[t.index for t in fired])
        view = self._successor.get(succ) if self._view >= 0 else None
        if view is None:
            self._refresh()
            if succ[0] >= 0 and self._view >= 0:
                self._successor[succ] = self._view
        else:
            self._view = view
            (self._active_names, self._steps, self._enabled, self._checks,
             self._terminal) = self._views[view]
        if self._terminal:
            self._settle()

    def run(self, max_ticks: int = 10_000) -> Status:
        while self.status is Status.RUNNING and self.ticks < max_ticks:
            self.tick()
        return self.status

    def stop(self) -> None:
        """Stop from outside (a parent plan interrupted us): interrupt what is running."""
        for name in self._active_names:
            self._call(name, "interrupt")
        self._active_names, self._steps = [], []

    # -- internals ---------------------------------------------------------------------------
    def _ready_transitions(self, cache: dict[str, bool]) -> list[_Ready]:
        """Enabled transitions whose guard holds. An implicit `a.finished`/`a.failed` guard
        reads the running action's flag directly (the hot path); others go through `sample`."""
        ready, sample, logging = [], self._sample, self.log is not None
        for t, inst in self._checks:
            if inst is not None:
                value = inst.finished if t.flag[1] == "finished" else inst.failed
                if logging:
                    cache[t.flag[2]] = bool(value)
                if value:
                    ready.append(t)
            elif t.guard is None:
                ready.append(t)
            elif t.check(sample):
                ready.append(t)
        return ready

    def _fire_all(self, ready: list[_Ready]) -> list[_Ready]:
        """Fire in priority order, skipping those an earlier firing disabled; returns the
        fired ones. (One loop for all of them: this is the executor's hot path.)"""
        m, marked, fired = self.marking, self._marked, []
        for t in ready:
            for p, w in t.pre:
                if m[p] < w:
                    break
            else:
                for p, w in t.pre:
                    m[p] -= w
                    if not m[p]:
                        marked.discard(p)
                for p, w in t.post:
                    m[p] += w
                    marked.add(p)
                effects = t.effects if t.effects is not None else self._bind(t)
                for effect in effects:
                    effect()
                fired.append(t)
        return fired

    def _refresh(self) -> None:
        """Recompute the running actions and the structurally enabled transitions."""
        m, plan = self.marking, self.plan
        if not hasattr(self, "_marked"):
            self._marked, self._memo = {p for p, n in enumerate(m) if n}, {}
            self._views, self._successor = [], {}
        marked = sorted(self._marked)
        key = tuple([(p, m[p]) for p in marked])
        view = self._memo.get(key)
        if view is not None:     # markings recur (loops): their views are the same
            self._view = view
            (self._active_names, self._steps, self._enabled, self._checks,
             self._terminal) = self._views[view]
            return
        self._active_names = list(dict.fromkeys(
            plan.place_action[p] for p in marked if plan.place_action[p]))
        self._steps = [self._instance(n).step for n in self._active_names]
        candidates = sorted({t for p in marked for t in plan.place_out[p]})
        self._enabled = [self._ready[t] for t in candidates
                         if all(m[p] >= w for p, w in plan.transitions[t].pre)]
        self._checks = [(t, self.instances.get(t.flag[0]) if t.flag else None)
                        for t in self._enabled]
        self._terminal = bool((plan.goal and _covers(m, plan.goal)) or
                              (plan.fail and _covers(m, plan.fail)))
        self._view = len(self._views)
        if self._view < 4096:
            self._memo[key] = self._view
            self._views.append((self._active_names, self._steps, self._enabled, self._checks,
                                self._terminal))
        else:
            self._view = -1          # not memoised: successors are not either
            self._successor.clear()

    def _settle(self) -> None:
        """Stop at the goal marking (checked first) or the fail marking."""
        m, plan = self.marking, self.plan
        if plan.goal and _covers(m, plan.goal):
            self.status = Status.GOAL
        elif plan.fail and _covers(m, plan.fail):
            self.status = Status.FAIL
        else:
            return
        self.stop()

    @property
    def _ready(self) -> list[_Ready]:
        cached = self.__dict__.get("_ready_list")
        if cached is None:
            actions = frozenset(a for a in self.plan.place_action if a)
            cached = self.__dict__["_ready_list"] = [_Ready(t, actions) for t in
                                                     self.plan.transitions]
        return cached

    def _instance(self, name: str) -> Action:
        inst = self.instances.get(name)
        if inst is None:
            if self.library is not None and name in self.library:
                inst = SubPlan(self, name)
            else:
                try:
                    inst = self.registry.create(name)
                except PlanError as err:
                    raise err.located(file=self.plan.net.source, element=f"action {name}") from None
            self.instances[name] = inst
        return inst

    def _bind(self, t: _Ready) -> list[Callable[[], None]]:
        """The calls of a transition bound to this executor's action instances, once."""
        t.effects = [self._effect(name, fn) for name, fn in t.calls]
        return t.effects

    def _effect(self, name: str, fn: str) -> Callable[[], None]:
        inst = self._instance(name)
        method = getattr(inst, fn)
        if fn != "start" and self.log is None:
            return method
        return lambda: self._call(name, fn)

    def _call(self, name: str, fn: str) -> None:
        inst = self.instances.get(name) or self._instance(name)
        if fn == "start":
            inst.finished = inst.failed = False
            self.started_at[name] = self.clock()
        if self.log is not None:
            self._events.append((name, fn))
        getattr(inst, fn)()

    def _sampler(self, cache: dict[str, bool]) -> Callable[[str], bool]:
        resolvers = self._resolvers

        def sample(atom: str) -> bool:
            value = cache.get(atom)
            if value is None:
                resolve = resolvers.get(atom) or self._resolver(atom)
                value = cache[atom] = bool(resolve())
            return value
        return sample

    def _resolver(self, atom: str) -> Callable[[], bool]:
        """How to sample an atom, decided once: internal to an action of the plan, or not."""
        head, dot, _ = atom.rpartition(".")
        pnpgen_timeout = _PNPGEN_TIMEOUT.match(atom)
        if dot and head in self._plan_actions:
            resolve = lambda: self._atom(atom)  # noqa: E731
        elif pnpgen_timeout and self._matching(pnpgen_timeout[1]):
            names, seconds = self._matching(pnpgen_timeout[1]), pnpgen_timeout[2]
            resolve = lambda: any(self._atom(f"{a}.timeout_{seconds}")  # noqa: E731
                                  for a in names)
        else:
            resolve = lambda: self.external(atom)  # noqa: E731
        self._resolvers[atom] = resolve
        return resolve

    def _matching(self, name: str) -> list[str]:
        """Plan actions called `name` or whose name before its parameters is `name`."""
        return [a for a in self._plan_actions
                if a == name or a.rpartition("#")[2].split("_")[0] == name]

    def _atom(self, atom: str) -> bool:
        head, dot, cond = atom.rpartition(".")
        if dot and head in self.instances:
            inst = self.instances[head]
            if cond == "finished":
                return inst.finished
            if cond == "failed":
                return inst.failed
            timeout = _TIMEOUT.match(cond)
            if timeout:
                return self.clock() - self.started_at.get(head, self.clock()) >= float(timeout[1])
            return inst.condition(cond)
        if dot and head in self._plan_actions:
            return False            # an action of this plan that never started
        return self.external(atom)

    def external(self, atom: str) -> bool:
        """An external condition: the registry's first, then the executor's `conditions`."""
        fn = self._registered.get(atom)
        return fn() if fn is not None else self._lookup(atom)

    def _condition_lookup(self) -> Callable[[str], bool]:
        source = self.conditions
        if source is None:
            return lambda atom: False
        if callable(source) and not isinstance(source, Mapping):
            return source

        def lookup(atom: str) -> bool:
            value = source.get(atom, False)
            return value() if callable(value) else value
        return lookup

    # -- views -------------------------------------------------------------------------------
    @property
    def last_fired(self) -> list[str]:
        """Ids of the transitions fired by the last tick, in firing order."""
        return [t.id for t in self._fired]

    @property
    def active_actions(self) -> list[str]:
        return list(self._active_names)

    def marked(self) -> dict[str, int]:
        ids = self.plan.place_ids
        return {ids[p]: n for p, n in enumerate(self.marking) if n}

    def take_events(self) -> list[tuple[str, str]]:
        return list(self._events)


def _covers(marking: list[int], target: tuple[tuple[int, int], ...]) -> bool:
    for p, n in target:
        if marking[p] < n:
            return False
    return True


class _Ready:
    """A compiled transition with its guard compiled to a closure, for the hot loop."""

    __slots__ = ("index", "id", "pre", "post", "calls", "guard", "check", "flag", "effects")

    def __init__(self, t: CompiledTransition, actions: frozenset[str]) -> None:
        self.index, self.id, self.pre, self.post, self.calls = t.index, t.id, t.pre, t.post, t.calls
        atoms = list(t.guard.atoms())
        self.guard = t.guard if atoms else None
        self.check = t.guard.compile()
        self.effects: list | None = None   # bound calls, made by Executor._bind
        self.flag = None      # (action, attribute, atom) for a lone `a.finished`/`a.failed`
        if isinstance(t.guard, Atom):
            head, _, cond = t.guard.name.rpartition(".")
            if head in actions and cond in ("finished", "failed"):
                self.flag = (head, cond, t.guard.name)


class SubPlan(Action):
    """An exec place whose action is a plan of the library: ticked from the parent's step."""

    def __init__(self, parent: Executor, name: str) -> None:
        super().__init__()
        self.parent, self.name = parent, name
        self.child: Executor | None = None

    def start(self) -> None:
        p = self.parent
        self.child = Executor(p.library[self.name], p.registry, p.conditions, p.library,
                              p.clock, p.log, f"{p.path}/{self.name}")

    def step(self) -> None:
        if self.child is None:
            self.start()
        status = self.child.tick()
        self.finished = status is Status.GOAL
        self.failed = status is Status.FAIL

    def interrupt(self) -> None:
        if self.child is not None:
            self.child.stop()

    end = fail = interrupt
