"""Registry of actions and conditions by name: the only link between plans and robot code."""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping

from .action import Action, StepFunction
from .errors import PlanError
from .label import ActionName

ActionFactory = Callable[..., Action]


class Registry:
    """Actions (classes) and external conditions (functions) known by name.

    `gotopose_6_2_0` is matched against registered names by longest `_`-separated prefix,
    so `gotopose` receives the parameters ("6", "2", "0") and `go_home` can be registered
    whole. A robot prefix (`robot_0#`) is not part of the lookup.
    """

    def __init__(self, default: ActionFactory | None = None) -> None:
        self._actions: dict[str, ActionFactory] = {}
        self._conditions: dict[str, Callable[[], bool]] = {}
        self.default = default

    def action(self, name: str, factory: ActionFactory | None = None):
        """Register an Action class (or factory) under `name`; usable as a decorator."""
        def register(f: ActionFactory) -> ActionFactory:
            self._actions[name] = f
            return f
        return register(factory) if factory is not None else register

    def step_function(self, name: str, resources: frozenset[str] = frozenset()):
        """Decorator: `fn(action, *params) -> True|False|None` becomes an action."""
        def register(fn: Callable[..., bool | None]):
            cls = type(f"StepFunction_{name}", (StepFunction,),
                       {"function": staticmethod(fn), "resources": frozenset(resources)})
            self._actions[name] = cls
            return fn
        return register

    def condition(self, name: str, fn: Callable[[], bool] | None = None):
        """Register an external condition; usable as a decorator."""
        def register(f: Callable[[], bool]):
            self._conditions[name] = f
            return f
        return register(fn) if fn is not None else register

    def conditions(self) -> Mapping[str, Callable[[], bool]]:
        return self._conditions

    def lookup(self, full_name: str) -> tuple[ActionFactory | None, tuple[str, ...]]:
        """The factory and the parameters for an action name, or (None, ()) if unknown."""
        name = ActionName.parse(full_name).name
        parts = name.split("_")
        for cut in range(len(parts), 0, -1):
            factory = self._actions.get("_".join(parts[:cut]))
            if factory is not None:
                return factory, tuple(parts[cut:])
        return None, ()

    def create(self, full_name: str) -> Action:
        factory, params = self.lookup(full_name)
        if factory is None:
            if self.default is None:
                raise PlanError(f"no action registered for {full_name!r} "
                                f"(known: {', '.join(sorted(self._actions)) or 'none'})")
            factory, params = self.default, ActionName.parse(full_name).params
        return factory(*params)

    def resources(self, full_name: str) -> frozenset[str]:
        factory, _ = self.lookup(full_name)
        return frozenset(getattr(factory, "resources", ()))

    def resource_map(self, actions: Iterable[str]) -> dict[str, frozenset[str]]:
        """Action name → resources of its registered class, the input `verify` wants."""
        return {a: r for a in actions if (r := self.resources(a))}
