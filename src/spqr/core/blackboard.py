"""The blackboard: the current instance of every representation, read and written by type.

The manager gives each module a `ModuleView` of the robot's blackboard, built once: the
module reads what it `requires` (and what it `provides`) and writes what it `provides`,
anything else is a `ContractError` naming the module and the representation. Code outside
the module graph (the match runner, tests, viewers) uses the `Blackboard` itself.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import TypeVar

from spqr.core.errors import ContractError
from spqr.core.representation import Representation

R = TypeVar("R", bound=Representation)


class Blackboard:
    """Holds one instance per representation type for one robot (or for the world)."""

    __slots__ = ("_items",)

    def __init__(self) -> None:
        self._items: dict[type[Representation], Representation] = {}

    def __getitem__(self, kind: type[R]) -> R:
        try:
            return self._items[kind]  # type: ignore[return-value]
        except KeyError:
            raise KeyError(f"representation {kind.__name__} is not on the blackboard") from None

    def __setitem__(self, kind: type[R], value: R) -> None:
        if not isinstance(value, kind):
            raise TypeError(f"{kind.__name__} slot got a {type(value).__name__}")
        self._items[kind] = value

    def __contains__(self, kind: type[Representation]) -> bool:
        return kind in self._items

    def get(self, kind: type[R], default: R | None = None) -> R | None:
        return self._items.get(kind, default)  # type: ignore[return-value]

    def set(self, value: Representation) -> None:
        self[type(value)] = value

    def update(self, values: Iterable[Representation]) -> None:
        """Put several representations at once (a frame's sensor inputs); a plain loop: a
        generator fed to dict.update cost ~4 µs a call, every robot every frame."""
        items = self._items
        for value in values:
            items[type(value)] = value

    def snapshot(self, kinds: list[type[Representation]] | None = None) -> dict[str, dict]:
        """Serialised copies of the chosen representations (all if None), keyed by name."""
        chosen = kinds if kinds is not None else list(self._items)
        return {k.__name__: self._items[k].to_dict() for k in chosen if k in self._items}


class ModuleView(Blackboard):
    """One module's window on a blackboard (shares its storage): its contract, enforced.

    A check is one frozenset lookup per access, so the view costs about as much as the
    dictionary it wraps (benchmarks/blackboard.py).
    """

    __slots__ = ("module", "owner", "reads", "writes")

    def __init__(self, board: Blackboard, module: str, owner: str,
                 reads: Iterable[type[Representation]], writes: Iterable[type[Representation]]
                 ) -> None:
        self._items = board._items
        self.module, self.owner = module, owner
        self.writes = frozenset(writes)
        self.reads = frozenset(reads) | self.writes

    def __getitem__(self, kind: type[R]) -> R:
        if kind in self.reads:
            try:
                return self._items[kind]  # type: ignore[return-value]
            except KeyError:
                raise KeyError(f"representation {kind.__name__} is not on the blackboard") from None
        raise self._undeclared(kind, "reads", "requires")

    def __setitem__(self, kind: type[R], value: R) -> None:
        if kind in self.writes and isinstance(value, kind):
            self._items[kind] = value
        elif kind not in self.writes:
            raise self._undeclared(kind, "writes", "provides")
        else:
            raise TypeError(f"{kind.__name__} slot got a {type(value).__name__}")

    def __contains__(self, kind: type[Representation]) -> bool:
        if kind not in self.reads:
            raise self._undeclared(kind, "reads", "requires")
        return kind in self._items

    def get(self, kind: type[R], default: R | None = None) -> R | None:
        if kind not in self.reads:
            raise self._undeclared(kind, "reads", "requires")
        return self._items.get(kind, default)  # type: ignore[return-value]

    def update(self, values: Iterable[Representation]) -> None:
        for value in values:
            self[type(value)] = value

    def snapshot(self, kinds: list[type[Representation]] | None = None) -> dict[str, dict]:
        chosen = list(self.reads) if kinds is None else kinds
        return {k.__name__: self[k].to_dict() for k in chosen if k in self}

    def _undeclared(self, kind: type[Representation], verb: str, field: str) -> ContractError:
        return ContractError(
            f"module {self.module!r} {verb} {kind.__name__}, which it does not declare: add "
            f"{kind.__name__} to {self.owner}.{field}")
