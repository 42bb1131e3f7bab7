"""Reachability graph of a plan with guards as free choices (any enabled transition may fire);
goal and fail markings are not expanded, since the executor stops there.

Markings are encoded compactly: for nets whose arcs all have weight 1 and whose initial
marking is 0/1, a marking is one Python int with one bit per place (enabling and firing are
three bit operations); as soon as a firing would put a second token in a place the search
restarts with markings as tuples of counts. Parents are kept per marking, so every marking
has a shortest firing sequence from the initial one: the counterexamples of `verify`.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

from .compiled import CompiledPlan


@dataclass
class StateSpace:
    plan: CompiledPlan
    markings: list                       # encoded markings, index = state number
    parent: list[int]                    # -1 for the initial marking
    via: list[int]                       # transition index that led here
    edges: list[tuple[int, int]]         # (from state, to state)
    enabled: list[int]                   # number of enabled transitions per state
    ever_enabled: set[int]
    bitmask: bool
    complete: bool = True
    overflow: tuple[int, int] | None = None   # (state, place) where tokens exceeded the bound
    first_unsafe: tuple[int, int] | None = None
    decode: Callable[[object], tuple[int, ...]] = field(repr=False, default=tuple)
    masks: tuple[int, int] = (0, 0)          # goal and fail bit masks (bitmask encoding)

    def trace(self, state: int) -> list[str]:
        """Transition ids of the shortest firing sequence from the initial marking."""
        steps = []
        while self.parent[state] >= 0:
            steps.append(self.plan.transitions[self.via[state]].id)
            state = self.parent[state]
        return steps[::-1]

    def counts(self, state: int) -> tuple[int, ...]:
        return self.decode(self.markings[state])

    def tokens(self, state: int, place: int) -> int:
        m = self.markings[state]
        return (m >> place) & 1 if self.bitmask else m[place]

    def terminal(self, state: int) -> bool:
        """Goal or fail marking (where the executor stops)."""
        if self.bitmask:
            m = self.markings[state]
            return any(mask and m & mask == mask for mask in self.masks)
        m = self.markings[state]
        return self.plan.is_goal(m) or self.plan.is_fail(m)

    def marking_dict(self, state: int) -> dict[str, int]:
        ids = self.plan.place_ids
        return {ids[p]: n for p, n in enumerate(self.counts(state)) if n}

    def __len__(self) -> int:
        return len(self.markings)


def _safe_candidate(plan: CompiledPlan) -> bool:
    return all(n <= 1 for n in plan.initial) and all(
        w == 1 for t in plan.transitions for _, w in (*t.pre, *t.post))


def explore(plan: CompiledPlan, max_states: int = 2_000_000, bound: int = 64,
            counts: bool = False) -> StateSpace:
    """Breadth-first reachability; stops at `max_states` markings or `bound` tokens.
    `counts` forces the tuple encoding (the baseline of the benchmark)."""
    if not counts and _safe_candidate(plan):
        space = _explore_bits(plan, max_states)
        if space is not None:
            return space
    return _explore_counts(plan, max_states, bound)


def _explore_bits(plan: CompiledPlan, max_states: int) -> StateSpace | None:
    n_places = len(plan.place_ids)
    table = []
    for t in plan.transitions:
        if not t.pre:
            continue            # never fires: the executor only looks at marked places
        pre = sum(1 << p for p, _ in t.pre)
        post = sum(1 << p for p, _ in t.post)
        table.append((t.index, pre, ~pre, post))
    start = sum(1 << p for p, n in enumerate(plan.initial) if n)
    goal = _bit_target(plan.goal)
    fail = _bit_target(plan.fail)
    index = {start: 0}
    markings, parent, via, edges, enabled = [start], [-1], [-1], [], []
    ever = set()
    append_edge = edges.append
    head, cut = 0, False
    while head < len(markings) and not cut:
        m = markings[head]
        count = 0
        if (goal and m & goal == goal) or (fail and m & fail == fail):
            enabled.append(0)        # the plan stops at its goal or fail marking
            head += 1
            continue
        for t, pre, keep, post in table:
            if m & pre == pre:
                count += 1
                rest = m & keep
                if rest & post:
                    return None          # a second token: not 1-safe, use counts instead
                n = rest | post
                j = index.get(n)
                if j is None:
                    if len(markings) >= max_states:
                        cut = True       # this marking is not fully expanded: stop here
                        break
                    j = index[n] = len(markings)
                    markings.append(n)
                    parent.append(head)
                    via.append(t)
                append_edge((head, j))
                ever.add(t)
        enabled.append(count)
        head += 1
    complete = not cut
    if not complete:
        enabled.extend([1] * (len(markings) - len(enabled)))

    def decode(m: int) -> tuple[int, ...]:
        return tuple((m >> p) & 1 for p in range(n_places))

    return StateSpace(plan, markings, parent, via, edges, enabled, ever, True, complete,
                      decode=decode, masks=(goal, fail))


def _bit_target(target: tuple[tuple[int, int], ...]) -> int:
    """Bit mask of a goal/fail marking; 0 if none or if it needs 2+ tokens (never, when safe)."""
    if not target or any(n != 1 for _, n in target):
        return 0
    return sum(1 << p for p, _ in target)


def _explore_counts(plan: CompiledPlan, max_states: int, bound: int) -> StateSpace:
    table = [(t.index, t.pre, t.post) for t in plan.transitions if t.pre]
    start = tuple(plan.initial)
    index = {start: 0}
    markings, parent, via, edges, enabled = [start], [-1], [-1], [], []
    ever, overflow, unsafe = set(), None, None
    if any(n > 1 for n in start):
        unsafe = (0, next(p for p, n in enumerate(start) if n > 1))
    head, complete = 0, True
    while head < len(markings) and overflow is None:
        m = markings[head]
        count = 0
        if plan.is_goal(m) or plan.is_fail(m):
            enabled.append(0)
            head += 1
            continue
        for t, pre, post in table:
            if all(m[p] >= w for p, w in pre):
                count += 1
                n = list(m)
                for p, w in pre:
                    n[p] -= w
                for p, w in post:
                    n[p] += w
                n = tuple(n)
                j = index.get(n)
                if j is None:
                    if len(markings) >= max_states:
                        complete = False
                        break
                    j = index[n] = len(markings)
                    markings.append(n)
                    parent.append(head)
                    via.append(t)
                    big = max(range(len(n)), key=n.__getitem__)
                    if unsafe is None and n[big] > 1:
                        unsafe = (j, big)
                    if n[big] > bound:
                        overflow = (j, big)
                        complete = False
                edges.append((head, j))
                ever.add(t)
        enabled.append(count)
        head += 1
        if not complete:
            break
    enabled.extend([1] * (len(markings) - len(enabled)))
    return StateSpace(plan, markings, parent, via, edges, enabled, ever, False, complete,
                      overflow, unsafe)
