"""The blackboard: the current instance of every representation, read and written by type."""

from __future__ import annotations

from collections.abc import Iterable
from typing import TypeVar

from spqr.core.representation import Representation

R = TypeVar("R", bound=Representation)


class Blackboard:
    """Holds one instance per representation type for one robot (or for the world)."""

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
        self._items[type(value)] = value

    def update(self, values: Iterable[Representation]) -> None:
        """Put several representations at once (a frame's sensor inputs)."""
        self._items.update((type(v), v) for v in values)

    def snapshot(self, kinds: list[type[Representation]] | None = None) -> dict[str, dict]:
        """Serialised copies of the chosen representations (all if None), keyed by name."""
        chosen = kinds if kinds is not None else list(self._items)
        return {k.__name__: self._items[k].to_dict() for k in chosen if k in self._items}
