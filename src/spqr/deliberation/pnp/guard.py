"""Guards: the conditions in `[...]` on transitions, in the PetriNetPlans prefix form.

Grammar (keywords case-insensitive, as in the PetriNetPlans condition scanner)::

    guard  := ""                       -- always true ("[]" in PNPgen output)
            | inner
    inner  := ("and" | "or") cond cond+ | "not" cond | cond
    cond   := "(" inner ")" | ATOM
    ATOM   := [a-zA-Z][-@a-zA-Z0-9._#{,}<>"+^/]*

An atom with a dot (`gotopose.finished`) is an internal condition of the action named before
the last dot; an atom without a dot is an external condition (world knowledge).
"""

from __future__ import annotations

import re
from abc import ABC, abstractmethod
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import ClassVar

from .errors import GuardSyntaxError

ATOM_RE = re.compile(r'[a-zA-Z][-@a-zA-Z0-9._#{,}<>"+^/]*')
_TOKEN_RE = re.compile(r'\s*(\(|\)|[a-zA-Z][-@a-zA-Z0-9._#{,}<>"+^/]*)')
KEYWORDS = frozenset({"and", "or", "not"})

Sample = Callable[[str], bool]


class Guard(ABC):
    """A boolean condition over atoms; immutable and comparable."""

    __slots__ = ()

    @abstractmethod
    def evaluate(self, sample: Sample) -> bool:
        """The guard's value with each atom's value taken from `sample`."""

    @abstractmethod
    def atoms(self) -> Iterator[str]:
        """The condition names the guard reads, in order of appearance."""

    @abstractmethod
    def compile(self) -> Callable[[Sample], bool]:
        """A closure equivalent to `evaluate`, faster in the executor's tick."""

    def __str__(self) -> str:
        return format_guard(self)


@dataclass(frozen=True, slots=True)
class TrueGuard(Guard):
    def evaluate(self, sample: Sample) -> bool:
        return True

    def atoms(self) -> Iterator[str]:
        return iter(())

    def compile(self) -> Callable[[Sample], bool]:
        return lambda sample: True


@dataclass(frozen=True, slots=True)
class Atom(Guard):
    name: str

    def evaluate(self, sample: Sample) -> bool:
        return bool(sample(self.name))

    def atoms(self) -> Iterator[str]:
        yield self.name

    def compile(self) -> Callable[[Sample], bool]:
        name = self.name
        return lambda sample: sample(name)


@dataclass(frozen=True, slots=True)
class Not(Guard):
    operand: Guard

    def evaluate(self, sample: Sample) -> bool:
        return not self.operand.evaluate(sample)

    def atoms(self) -> Iterator[str]:
        return self.operand.atoms()

    def compile(self) -> Callable[[Sample], bool]:
        inner = self.operand.compile()
        return lambda sample: not inner(sample)


class _Junction(Guard):
    """What `and` and `or` share: a tuple of operands folded with all/any."""

    operands: tuple[Guard, ...]
    fold: ClassVar[Callable[[Iterator[bool]], bool]]

    def evaluate(self, sample: Sample) -> bool:
        return type(self).fold(op.evaluate(sample) for op in self.operands)

    def atoms(self) -> Iterator[str]:
        for op in self.operands:
            yield from op.atoms()

    def compile(self) -> Callable[[Sample], bool]:
        parts, fold = tuple(op.compile() for op in self.operands), type(self).fold
        return lambda sample: fold(p(sample) for p in parts)


@dataclass(frozen=True, slots=True)
class And(_Junction):
    operands: tuple[Guard, ...]
    fold: ClassVar = all


@dataclass(frozen=True, slots=True)
class Or(_Junction):
    operands: tuple[Guard, ...]
    fold: ClassVar = any


TRUE = TrueGuard()


def _tokens(text: str) -> list[str]:
    tokens, pos = [], 0
    while pos < len(text):
        if text[pos:].strip() == "":
            break
        m = _TOKEN_RE.match(text, pos)
        if not m:
            bad = text[pos:].strip()[0]
            raise GuardSyntaxError(f"guard [{text}]: unexpected character {bad!r}")
        tokens.append(m.group(1))
        pos = m.end()
    return tokens


class _Parser:
    def __init__(self, text: str) -> None:
        self.text, self.tokens, self.i = text, _tokens(text), 0

    def fail(self, why: str) -> GuardSyntaxError:
        return GuardSyntaxError(f"guard [{self.text}]: {why}")

    def peek(self) -> str | None:
        return self.tokens[self.i] if self.i < len(self.tokens) else None

    def take(self) -> str:
        tok = self.peek()
        if tok is None:
            raise self.fail("unexpected end")
        self.i += 1
        return tok

    def inner(self) -> Guard:
        tok = self.peek()
        low = tok.lower() if tok else None
        if low in ("and", "or"):
            self.take()
            ops = [self.cond()]
            if self.peek() in (None, ")"):
                raise self.fail(f"'{tok}' needs at least two conditions")
            ops.append(self.cond())
            while self.peek() not in (None, ")"):
                ops.append(self.cond())
            return And(tuple(ops)) if low == "and" else Or(tuple(ops))
        if low == "not":
            self.take()
            return Not(self.cond())
        return self.cond()

    def cond(self) -> Guard:
        tok = self.take()
        if tok == "(":
            inner = self.inner()
            if self.take() != ")":
                raise self.fail("expected ')'")
            return inner
        if tok == ")":
            raise self.fail("unexpected ')'")
        if tok.lower() in KEYWORDS:
            raise self.fail(f"'{tok}' needs parentheses here, e.g. ({tok} ...)")
        return Atom(tok)


def parse_guard(text: str) -> Guard:
    """Parse the text between `[` and `]`; raises GuardSyntaxError naming the guard."""
    if text.strip() == "":
        return TRUE
    parser = _Parser(text)
    guard = parser.inner()
    if parser.peek() is not None:
        raise parser.fail(f"unexpected {parser.peek()!r} after a complete condition")
    return guard


def _format_cond(guard: Guard) -> str:
    return guard.name if isinstance(guard, Atom) else f"({format_guard(guard)})"


def format_guard(guard: Guard) -> str:
    """Canonical prefix text (without brackets); `parse_guard(format_guard(g)) == g`."""
    if isinstance(guard, TrueGuard):
        return ""
    if isinstance(guard, Atom):
        return guard.name
    if isinstance(guard, Not):
        return f"not {_format_cond(guard.operand)}"
    word = "and" if isinstance(guard, And) else "or"
    return f"{word} " + " ".join(_format_cond(op) for op in guard.operands)


def conjoin(*guards: Guard) -> Guard:
    """The conjunction of guards, dropping TRUE ones."""
    parts = tuple(g for g in guards if not isinstance(g, TrueGuard))
    if not parts:
        return TRUE
    return parts[0] if len(parts) == 1 else And(parts)


def negate(guard: Guard) -> Guard:
    return guard.operand if isinstance(guard, Not) else Not(guard)
