"""Helpers for the coordination tests: a team of coordinators stepped over a network."""

from __future__ import annotations

from collections.abc import Callable

import pytest

from spqr.coordination import Coordinator, CoordinationParams, Observation, Role, RoleAssignment
from spqr.coordination.roles import ROLES

# Kick-off-like spots (team frame): keeper at its goal, 2 near the ball, 3 back, 4 wide.
SPOTS = {1: (-2500.0, 0.0), 2: (-300.0, 100.0), 3: (-1500.0, -300.0), 4: (-800.0, 700.0)}
FPS = 30


def seen(player: int, ball: tuple[float, float] = (0.0, 0.0), penalized: bool = False
         ) -> Observation:
    x, y = SPOTS[player]
    return Observation(x, y, 0.0, 50.0, ball[0], ball[1], 0.0, 0.0, 0.0, penalized=penalized)


class TeamRun:
    """Coordinators of one team stepped frame by frame over a `deliver` network. A robot in
    `dead` neither thinks nor sends (its process is gone); one in `penalized` says so."""

    def __init__(self, network, players=(1, 2, 3, 4), params: CoordinationParams | None = None,
                 team: int = 0) -> None:
        self.network, self.params, self.team = network, params or CoordinationParams(), team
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
                out[p] = None
                continue
            self.last[p], out[p] = c.step(self.now, seen(p, ball, p in self.penalized), self.inbox[p])
        self.inbox = self.network.deliver(self.now, out)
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
        """Every active robot plays a distinct role, the expected roles are all filled, and
        every active robot's view of the team is the same."""
        return consistent(self.last, self.active(), self.params.keeper_fixed)


def expected_roles(active: list[int], keeper_fixed: bool) -> set[Role]:
    field_roles = [r for r in ROLES if r is not Role.GOALKEEPER]
    if keeper_fixed:
        keeper = {Role.GOALKEEPER} if 1 in active else set()
        return keeper | set(field_roles[:len([p for p in active if p != 1])])
    return set(ROLES[:len(active)])


def consistent(assignments: dict[int, RoleAssignment], active: list[int], keeper_fixed: bool
               ) -> bool:
    roles = [assignments[p].role for p in active]
    views = {tuple(assignments[p].team_roles) for p in active}
    return (len(set(roles)) == len(roles) and set(roles) == expected_roles(active, keeper_fixed)
            and len(views) == 1)


@pytest.fixture
def team_run() -> type[TeamRun]:
    return TeamRun
