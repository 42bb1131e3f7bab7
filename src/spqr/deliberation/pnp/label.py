"""Place and transition labels of the PetriNetPlans grammar (see docs/pnp.md).

Place labels: `name.exec` / `name.ex` / legacy `ex.name`, plus `goal`, `goal(n)`, `fail`,
`fail(n)`; anything else (`P1`, `init`, ` `) is a free name. Transition labels: `a.start`,
`a.end`, `a.interrupt`/`a.interr`, `a.fail`, `a.resume`/`a.res`, bare functions resolved from
the neighbouring exec places, at most one guard `[cond]` anywhere in the label; other words
without a dot (`T1`, `fork`) are free names.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from .errors import LabelError
from .guard import TRUE, Guard, parse_guard

FUNCTIONS = {"start": "start", "end": "end", "resume": "resume", "res": "resume",
             "interrupt": "interrupt", "interr": "interrupt", "fail": "fail"}
# Functions resolved from output exec places (the action begins), the others from input ones.
FAN_OUT_FUNCTIONS = frozenset({"start", "resume"})
_MARK_RE = re.compile(r"^(goal|fail)(?:\((\d+)\))?$")
_IDENT_RE = re.compile(r"^[A-Za-z][A-Za-z0-9_]*$")


def split_tokens(label: str) -> list[str]:
    """Split on spaces outside brackets and parentheses (PetriNetPlans `tokenize2`)."""
    tokens, current, depth = [], "", 0
    for ch in label:
        if ch in "([":
            depth += 1
        elif ch in ")]":
            depth -= 1
            if depth < 0:
                raise LabelError(f"label {label!r}: unbalanced {ch!r}")
        if ch.isspace() and depth == 0:
            if current:
                tokens.append(current)
            current = ""
        else:
            current += ch
    if depth:
        raise LabelError(f"label {label!r}: unclosed bracket")
    if current:
        tokens.append(current)
    return tokens


@dataclass(frozen=True, slots=True)
class ActionName:
    """`robot_0#gotopose_6_2_0` → robot `robot_0`, name `gotopose_6_2_0`."""

    robot: str | None
    name: str

    @classmethod
    def parse(cls, text: str) -> ActionName:
        robot, sep, name = text.rpartition("#")
        return cls(robot if sep else None, name)

    @property
    def base(self) -> str:
        """The name before its parameters (`gotopose`); registries may match longer prefixes."""
        return self.name.split("_", 1)[0]

    @property
    def params(self) -> tuple[str, ...]:
        return tuple(self.name.split("_")[1:])

    def __str__(self) -> str:
        return f"{self.robot}#{self.name}" if self.robot else self.name


@dataclass(frozen=True, slots=True)
class PlaceLabel:
    action: str | None = None   # full action name of an exec place (with robot prefix)
    goal: int | None = None     # tokens required here for the goal marking
    fail: int | None = None     # tokens required here for the fail marking


@dataclass(frozen=True, slots=True)
class TransitionLabel:
    calls: tuple[tuple[str, str], ...] = ()   # (action, function), explicit in the label
    bare: tuple[str, ...] = ()                # functions to resolve from exec neighbours
    guard: Guard = TRUE
    has_guard: bool = False                   # "[]" counts: it is an explicit guard


def _mark_count(token: str, label: str) -> tuple[str, int] | None:
    m = _MARK_RE.match(token)
    if m:
        return m.group(1), int(m.group(2) or 1)
    if token.startswith(("goal(", "fail(")):
        raise LabelError(f"place label {label!r}: malformed {token!r}, expected e.g. goal(2)")
    return None


def parse_place_label(label: str) -> PlaceLabel:
    action = goal = fail = None
    for token in split_tokens(label):
        mark = _mark_count(token, label)
        if mark:
            goal, fail = (mark[1], fail) if mark[0] == "goal" else (goal, mark[1])
            continue
        if token.startswith("ex.") and len(token) > 3:   # legacy legged format ex.name[.goal]
            rest = token[3:]
            head, _, tail = rest.rpartition(".")
            if head and _mark_count(tail, label):
                goal = _mark_count(tail, label)[1]
                rest = head
            found = rest
        else:
            head, dot, fn = token.rpartition(".")
            if not dot or not head:
                continue
            if fn in ("ex", "exec"):
                found = head
            elif _IDENT_RE.match(fn):
                raise LabelError(f"place label {label!r}: unknown label function {fn!r} "
                                 "(places know .exec, .ex, goal, fail)")
            else:
                continue
        if action is not None:
            raise LabelError(f"place label {label!r}: more than one action (one exec per place)")
        action = found
    return PlaceLabel(action, goal, fail)


def parse_transition_label(label: str) -> TransitionLabel:
    calls, bare, guard, has_guard = [], [], TRUE, False
    for token in split_tokens(label):
        if token.startswith("["):
            if has_guard:
                raise LabelError(f"transition label {label!r}: more than one guard")
            if not token.endswith("]"):
                raise LabelError(f"transition label {label!r}: guard must end with ']'")
            guard, has_guard = parse_guard(token[1:-1]), True
        elif token in FUNCTIONS:
            bare.append(FUNCTIONS[token])
        else:
            head, dot, fn = token.rpartition(".")
            if not dot:
                continue   # a free name such as T1 or fork
            if fn not in FUNCTIONS:
                raise LabelError(f"transition label {label!r}: unknown label function {fn!r} "
                                 f"(known: {', '.join(sorted(set(FUNCTIONS)))})")
            if not head:
                raise LabelError(f"transition label {label!r}: {token!r} has no action name")
            calls.append((head, FUNCTIONS[fn]))
    return TransitionLabel(tuple(calls), tuple(bare), guard, has_guard)
