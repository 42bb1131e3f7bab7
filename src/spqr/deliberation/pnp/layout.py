"""Automatic layout for generated nets: columns by breadth-first distance from the marked
places, rows in discovery order, so a sequence reads left to right and branches stack."""

from __future__ import annotations

from collections import defaultdict, deque
from dataclasses import replace

from .net import PetriNet

COLUMN, ROW, MARGIN = 70.0, 80.0, 40.0


def layout(net: PetriNet, keep: bool = True) -> None:
    """Give every node a position (only those without one when `keep`)."""
    succ: dict[str, list[str]] = defaultdict(list)
    for arc in net.arcs.values():
        succ[arc.source].append(arc.target)
    roots = [p for p, place in net.places.items() if place.initial] or list(net.places)[:1]
    depth = {r: 0 for r in roots}
    queue = deque(roots)
    while queue:
        node = queue.popleft()
        for nxt in succ[node]:
            if nxt not in depth:
                depth[nxt] = depth[node] + 1
                queue.append(nxt)
    for node in [*net.places, *net.transitions]:   # unreachable nodes go in a last column
        depth.setdefault(node, max(depth.values(), default=0) + 1)
    rows: dict[int, int] = defaultdict(int)
    for node, d in sorted(depth.items(), key=lambda kv: kv[1]):
        table = net.places if node in net.places else net.transitions
        if keep and table[node].position is not None:
            continue
        table[node] = replace(table[node], position=(MARGIN + d * COLUMN, MARGIN + rows[d] * ROW))
        rows[d] += 1
