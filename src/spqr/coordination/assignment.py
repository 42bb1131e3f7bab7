"""Role assignment from every live robot's bid: the seed's ordered greedy algorithm and, for
comparison, the optimal assignment (Hungarian method).

Every robot runs `greedy` on the same bids and so reaches the same assignment. Ties are broken
by the lower player number; `hysteresis` (in utility quanta) is added to the utility of the
role a robot announced it plays, so that two robots with close utilities do not swap roles at
every frame.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from operator import itemgetter
from typing import NamedTuple

import numpy as np
from scipy.optimize import linear_sum_assignment

from spqr.coordination.roles import NUMBER_ROLE, ROLES
from spqr.representations.coordination import Role

KEEPER_NUMBER = 1
ROLE_INDEX = {role: i for i, role in enumerate(ROLES)}
_PLAYER = itemgetter(0)  # Bid.player, read in C when sorting


class Bid(NamedTuple):
    """One robot's offer: its quantized utilities in `ROLES` order and the role it plays now
    (a named tuple: every robot builds a dozen a frame)."""

    player: int
    utilities: tuple[int, ...]
    role: Role = Role.NONE

    @property
    def able(self) -> bool:
        return any(self.utilities)

    def utility(self, role: Role) -> int:
        return self.utilities[ROLES.index(role)]


def keeper_split(bids: Iterable[Bid], order: Sequence[Role], keeper_fixed: bool
                 ) -> tuple[dict[int, Role], list[Bid], list[Role]]:
    """With a fixed goalkeeper, player 1 keeps the goal (when able) and nobody else may: the
    rest is assigned among the others. Returns (fixed part, remaining bids, remaining roles)."""
    able = sorted([b for b in bids if any(b.utilities)], key=_PLAYER)
    if not keeper_fixed:
        return {}, able, list(order)
    fixed = {b.player: Role.GOALKEEPER for b in able if b.player == KEEPER_NUMBER}
    return fixed, [b for b in able if b.player != KEEPER_NUMBER], \
        [r for r in order if r is not Role.GOALKEEPER]


def greedy(bids: Iterable[Bid], order: Sequence[Role], hysteresis: int = 0,
           keeper_fixed: bool = True) -> dict[int, Role]:
    """Roles in order of importance, each to the free able robot that bids most for it
    (ties: lower number). Robots left over, and unable robots, get `Role.NONE`."""
    bids = list(bids)
    result, free, roles = keeper_split(bids, order, keeper_fixed)
    for role in roles:
        if not free:
            break
        i = ROLE_INDEX[role]
        best, most = free[0], None
        for b in free:  # by player number: the first of equal bids is the lower number
            bid = b.utilities[i] + hysteresis if b.role is role else b.utilities[i]
            if most is None or bid > most:
                best, most = b, bid
        result[best.player] = role
        free.remove(best)
    for b in bids:
        result.setdefault(b.player, Role.NONE)
    return result


def by_number(bids: Iterable[Bid]) -> dict[int, Role]:
    """Fixed roles, as the baseline plays: each able robot its number's role (1 goalkeeper,
    2 striker, 3 defender, 4 supporter), whatever the utilities; the ablation of `greedy`."""
    return {b.player: NUMBER_ROLE.get(b.player, Role.NONE) if b.able else Role.NONE for b in bids}


def vacant(assignment: Mapping[int, Role], player: int, order: Sequence[Role],
           keeper_fixed: bool = True, dynamic_roles: bool = True) -> Role:
    """The role `player` may take that nobody holds in `assignment`: the most important one
    (with fixed roles, its number's role; a fixed keeper only the goal), NONE if all are held."""
    held = {role for p, role in assignment.items() if p != player}
    if not dynamic_roles:
        candidates = [NUMBER_ROLE.get(player, Role.NONE)]
    elif keeper_fixed:
        candidates = ([Role.GOALKEEPER] if player == KEEPER_NUMBER else
                      [r for r in order if r is not Role.GOALKEEPER])
    else:
        candidates = list(order)
    return next((r for r in candidates if r is not Role.NONE and r not in held), Role.NONE)


def optimal(bids: Iterable[Bid], order: Sequence[Role], keeper_fixed: bool = True
            ) -> dict[int, Role]:
    """The assignment of the same roles greedy fills (the most important ones, one per able
    robot) that maximises the total utility (scipy's Hungarian method)."""
    bids = list(bids)
    result, free, roles = keeper_split(bids, order, keeper_fixed)
    roles = roles[:len(free)]
    if free and roles:
        gain = np.array([[b.utility(r) for r in roles] for b in free], dtype=float)
        rows, cols = linear_sum_assignment(gain, maximize=True)
        result.update((free[i].player, roles[j]) for i, j in zip(rows, cols, strict=True))
    for b in bids:
        result.setdefault(b.player, Role.NONE)
    return result


def total_utility(bids: Iterable[Bid], assignment: Mapping[int, Role]) -> int:
    """Sum of the utilities of the assigned roles (hysteresis not counted)."""
    return sum(b.utility(assignment[b.player]) for b in bids
               if assignment.get(b.player, Role.NONE) is not Role.NONE)
