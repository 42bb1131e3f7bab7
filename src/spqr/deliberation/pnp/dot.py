"""Graphviz export: places as circles (exec places show their action, goal/fail doubled,
marked ones filled with their tokens), transitions as bars with their label."""

from __future__ import annotations

import shutil
import subprocess
from collections.abc import Mapping
from pathlib import Path

from .net import PetriNet


def _quote(text: str) -> str:
    escaped = text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n")
    return f'"{escaped}"'


def to_dot(net: PetriNet, marking: Mapping[str, int] | None = None) -> str:
    marking = marking if marking is not None else net.initial_marking
    lines = [f"digraph {_quote(net.name)} {{", "  rankdir=LR;", "  node [fontsize=10];"]
    for p in net.places.values():
        tokens = marking.get(p.id, 0)
        shape = "doublecircle" if p.parsed.goal or p.parsed.fail else "circle"
        color = "red" if p.parsed.fail else ("darkgreen" if p.parsed.goal else "black")
        text = p.label.strip() or p.id
        if tokens:
            text += "\n" + ("●" * tokens if tokens <= 3 else f"● x{tokens}")
        style = ', style=filled, fillcolor="#ffe08a"' if tokens else ""
        lines.append(f"  {_quote(p.id)} [shape={shape}, color={color}, "
                     f"label={_quote(text)}{style}];")
    for t in net.transitions.values():
        lines.append(f"  {_quote(t.id)} [shape=box, height=0.15, style=filled, "
                     f"fillcolor=gray80, label={_quote(t.label.strip() or t.id)}];")
    for a in net.arcs.values():
        weight = f" [label={a.weight}]" if a.weight != 1 else ""
        lines.append(f"  {_quote(a.source)} -> {_quote(a.target)}{weight};")
    lines.append("}")
    return "\n".join(lines) + "\n"


def render(net: PetriNet, out: Path) -> tuple[Path, bool]:
    """Write `out` with Graphviz if `dot` is installed; otherwise write `out` with suffix
    .dot. Returns the path written and whether Graphviz was used."""
    text = to_dot(net)
    if out.suffix == ".dot":
        out.write_text(text, encoding="utf-8")
        return out, False
    dot = shutil.which("dot")
    if dot is None:
        fallback = out.with_suffix(".dot")
        fallback.write_text(text, encoding="utf-8")
        return fallback, False
    subprocess.run([dot, f"-T{out.suffix.lstrip('.') or 'svg'}", "-o", str(out)],
                   input=text.encode(), check=True)
    return out, True
