"""Helpers for the coordination tests: a team of coordinators stepped over a network."""

from __future__ import annotations

import math
from collections.abc import Callable

from spqr.coordination import CoordinationParams, Coordinator, Role, RoleAssignment, Situation
from spqr.coordination.roles import ROLES

# Kick-off-like spots (team frame): keeper at its goal, 2 near the ball, 3 back, 4 wide.
SPOTS = {1: (-2500.0, 0.0), 2: (-300.0, 100.0), 3: (-1500.0, -300.0), 4: (-800.0, 700.0)}
FPS = 30


def ball_path(t: float) -> tuple[float, float]:
    """A ball rolling round the field at about 600 mm/s, as in play (mm, team frame)."""
    return 2000.0 * math.sin(0.25 * t), 1200.0 * math.sin(0.4 * t)


def seen(player: int, ball: tuple[float, float] = (0.0, 0.0), penalized: bool = False,
         spots: dict[int, tuple[float, float]] = SPOTS) -> Situation:
    x, y = spots[player]
    return Situation(x, y, 0.0, 50.0, ball[0], ball[1], 0.0, 0.0, 0.0, penalized=penalized)


class TeamRun:
    """Coordinators of one team stepped frame by frame over a `deliver` network. A robot in
    `dead` neither thinks nor sends (its process is gone); one in `penalized` says so, and
    with `referee` the referee's state tells every robot at once, as the GameController does."""

    def __init__(self, network, players=(1, 2, 3, 4), params: CoordinationParams | None = None,
                 team: int = 0, spots: dict[int, tuple[float, float]] = SPOTS,
                 referee: bool = False) -> None:
        self.network, self.params, self.team = network, params or CoordinationParams(), team
        self.referee = referee
        self.spots = spots
        self.coordinators = {p: Coordinator(team, p, self.params) for p in players}
        self.inbox: dict[int, list[bytes]] = {p: [] for p in players}
        self.dead: set[int] = set()
        self.penalized: set[int] = set()
        self.frame = 0
        self.last: dict[int, RoleAssignment] = {}

    @property
    def now(self) -> float:
        return self.frame / FPS

    def restart(self, player: int) -> None:
        """The robot comes back with a fresh process (its sequence numbers start again)."""
        self.dead.discard(player)
        self.coordinators[player] = Coordinator(self.team, player, self.params)

    def step(self, ball: tuple[float, float] = (0.0, 0.0)) -> dict[int, RoleAssignment]:
        out: dict[int, bytes | None] = {}
        self.last = {}
        for p, c in self.coordinators.items():
            if p in self.dead:
                out[(self.team, p)] = None
                continue
            situation = seen(p, ball, p in self.penalized, self.spots)
            listed = self.penalized - {p} if self.referee else set()
            self.last[p], out[(self.team, p)] = c.step(self.now, situation, self.inbox[p], listed)
        incoming = self.network.deliver(self.now, out)
        self.inbox = {p: incoming[(self.team, p)] for p in self.coordinators}
        self.frame += 1
        return self.last

    def run(self, seconds: float, **kw) -> None:
        for _ in range(round(seconds * FPS)):
            self.step(**kw)

    def run_until(self, condition: Callable[[], bool], seconds: float) -> float | None:
        """Simulated seconds until `condition` holds after a step, None if it never does."""
        start = self.now
        for _ in range(round(seconds * FPS)):
            self.step()
            if condition():
                return self.now - start
        return None

    def active(self) -> list[int]:
        return [p for p in self.coordinators if p not in self.dead | self.penalized]

    def consistent(self) -> bool:
        """No role duplicated or missing among the active robots."""
        return consistent(self.last, self.active(), self.params.keeper_fixed)

    def agree(self) -> bool:
        """Consistent, and every active robot's view of the whole team is the same."""
        return self.consistent() and len({tuple(self.last[p].team_roles) for p in self.active()}) == 1


def expected_roles(active: list[int], keeper_fixed: bool) -> set[Role]:
    field_roles = [r for r in ROLES if r is not Role.GOALKEEPER]
    if keeper_fixed:
        keeper = {Role.GOALKEEPER} if 1 in active else set()
        return keeper | set(field_roles[:len([p for p in active if p != 1])])
    return set(ROLES[:len(active)])


def consistent(assignments: dict[int, RoleAssignment], active: list[int], keeper_fixed: bool
               ) -> bool:
    roles = [assignments[p].role for p in active]
    return len(set(roles)) == len(roles) and set(roles) == expected_roles(active, keeper_fixed)
