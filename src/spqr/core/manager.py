"""The module manager: checks the graph at start-up, orders modules, runs them each frame."""

from __future__ import annotations

from collections.abc import Collection, Iterable, Mapping
from dataclasses import dataclass
from graphlib import CycleError, TopologicalSorter

from spqr.core.blackboard import Blackboard, ModuleView
from spqr.core.errors import ConfigError, ModuleGraphError
from spqr.core.module import MODULES, Module
from spqr.core.representation import Representation


@dataclass(frozen=True, slots=True)
class Edge:
    """Representation `representation` flows from module `provider` to module `consumer`."""

    provider: str
    representation: str
    consumer: str


def module_class(name: str, where: str) -> type[Module]:
    """The registered module `name`; unknown names list the known ones and how to add one."""
    if not isinstance(name, str) or name not in MODULES:
        known = ", ".join(sorted(MODULES)) or "none registered"
        raise ModuleGraphError(
            f"{where}: unknown module (known: {known}; a module of your own package is known "
            f"once the team config imports it: import = [\"your_package.modules\"])")
    return MODULES[name]


def check_slot(slot: str, module: type[Module], where: str) -> None:
    """The slot key must be the slot of a representation the module provides."""
    slots = {kind.slot: kind for kind in module.provides}
    if slot not in slots:
        offers = ", ".join(f"{kind.__name__} (slot {kind.slot!r})" for kind in module.provides)
        raise ConfigError(
            f"{where}: module {module.name!r} does not fill slot {slot!r}: it provides "
            f"{offers or 'nothing'}; write {next(iter(slots), '?')} = {module.name!r}")


class ModuleManager:
    """Builds the module graph from a selection and runs it in topological order.

    `external` representations are put on the blackboard from outside (sensors, the game
    controller) and need no provider.
    """

    def __init__(self, modules: Iterable[Module],
                 external: Iterable[type[Representation]] = ()) -> None:
        self.modules = list(modules)
        self.external = tuple(external)
        self.providers = self._providers()
        self._check_requirements()
        self.order = self._order()
        self._board: Blackboard | None = None
        self._steps: list[tuple[Module, ModuleView]] = []

    @classmethod
    def from_selection(cls, selection: Mapping[str, str], params: Mapping[str, dict] | None = None,
                       external: Iterable[type[Representation]] = (), source: str = "config"
                       ) -> ModuleManager:
        """Modules chosen by name: `{slot: module_name}` as in a `[modules]` TOML table.

        A slot is named by a representation the module provides (`Representation.slot`):
        `pose = "monte_carlo"` is right because `monte_carlo` provides `RobotPose`, whose
        slot is `pose`; `ball = "true_pose"` is an error.
        """
        params = params or {}
        unknown = sorted(set(params) - set(selection.values()))
        if unknown:
            raise ConfigError(f"{source}: [params.{unknown[0]}]: no module {unknown[0]!r} in "
                              f"[modules] (selected: {', '.join(selection.values())})")
        chosen = []
        for slot, name in selection.items():
            module = module_class(name, f"{source}: [modules] {slot} = {name!r}")
            check_slot(slot, module, f"{source}: [modules] {slot} = {name!r}")
            chosen.append(module.from_table(params.get(name, {}), f"{source} [params.{name}]"))
        return cls(chosen, external)

    def _providers(self) -> dict[type[Representation], Module]:
        providers: dict[type[Representation], Module] = {}
        for kind in self.external:
            providers[kind] = None  # type: ignore[assignment]
        for module in self.modules:
            for kind in module.provides:
                if kind in providers:
                    other = providers[kind]
                    first = "external input" if other is None else f"module {other.name!r}"
                    raise ModuleGraphError(
                        f"representation {kind.__name__} is provided twice: by {first} "
                        f"and by module {module.name!r}"
                    )
                providers[kind] = module
        return providers

    def _check_requirements(self) -> None:
        missing: dict[str, list[str]] = {}
        for module in self.modules:
            for kind in module.requires:
                if kind not in self.providers:
                    missing.setdefault(kind.__name__, []).append(module.name)
        if missing:
            parts = [f"{rep} (required by {', '.join(mods)})" for rep, mods in sorted(missing.items())]
            raise ModuleGraphError("no module provides " + "; ".join(parts))

    def _order(self) -> list[Module]:
        graph = {m: {self.providers[k] for k in m.requires if self.providers[k] is not None}
                 for m in self.modules}
        try:
            return list(TopologicalSorter(graph).static_order())
        except CycleError as err:
            cycle = " -> ".join(m.name for m in err.args[1])
            raise ModuleGraphError(f"module graph has a cycle: {cycle}") from None

    def run(self, bb: Blackboard, part: Collection[Module] | None = None) -> None:
        """One frame: every module's update (or those in `part`), providers before their
        consumers, each on its own view of `bb` (built on the first frame of a blackboard,
        then kept)."""
        if bb is not self._board:
            self._steps = [(m, self.view(bb, m)) for m in self.order]
            self._board = bb
        for module, view in self._steps:
            if part is None or module in part:
                module.update(view)

    @staticmethod
    def view(bb: Blackboard, module: Module) -> ModuleView:
        """What `module` may read (requires, uses, provides) and write (provides) of `bb`."""
        return ModuleView(bb, module.name, type(module).__qualname__,
                          module.requires + module.uses, module.provides)

    def truth_readers(self) -> list[Module]:
        """The modules that declare a truth representation (`Representation.truth`)."""
        return [m for m in self.modules if m.reads_truth()]

    def edges(self) -> list[Edge]:
        out = []
        for module in self.order:
            for kind in module.requires:
                provider = self.providers[kind]
                out.append(Edge(provider.name if provider else "(external)", kind.__name__,
                                module.name))
        return out

    def to_text(self) -> str:
        lines = []
        for module in self.order:
            req = ", ".join(k.__name__ for k in module.requires) or "-"
            prov = ", ".join(k.__name__ for k in module.provides) or "-"
            uses = "".join(f"; uses {k.__name__} (last frame)" for k in module.uses)
            lines.append(f"{module.name}: requires {req}; provides {prov}{uses}")
        return "\n".join(lines)

    def to_dot(self) -> str:
        """Graphviz dot: modules as boxes, representations as ellipses."""
        lines = ["digraph modules {", "  rankdir=LR;"]
        for module in self.order:
            lines.append(f'  "{module.name}" [shape=box];')
            for kind in module.provides:
                lines.append(f'  "{kind.__name__}" [shape=ellipse];')
                lines.append(f'  "{module.name}" -> "{kind.__name__}";')
            for kind in module.requires:
                lines.append(f'  "{kind.__name__}" -> "{module.name}";')
            for kind in module.uses:  # last frame's value: no ordering edge, drawn dotted
                lines.append(f'  "{kind.__name__}" -> "{module.name}" [style=dotted, label="last frame"];')
        for kind in self.external:
            lines.append(f'  "{kind.__name__}" [shape=ellipse, style=dashed];')
        lines.append("}")
        return "\n".join(lines)
