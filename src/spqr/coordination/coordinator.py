"""One robot's coordination step: hear teammates, compute utilities, maybe broadcast, assign.

Every robot assigns roles from the bids *announced* at `now - consensus_delay` (its own
included), not from values it has not told anyone yet, so that all robots run the greedy
algorithm on the same numbers whenever the packets of that instant reached everybody.
"""

from __future__ import annotations

from dataclasses import dataclass

from spqr.coordination.assignment import Bid, greedy
from spqr.coordination.config import CoordinationParams
from spqr.coordination.message import Flags, TeamMessage, encode
from spqr.coordination.plan_tokens import PlanTokens
from spqr.coordination.ratelimit import RateLimit
from spqr.coordination.receiver import TeamReceiver
from spqr.coordination.roles import ROLES
from spqr.coordination.teammates import BidHistory, Teammates
from spqr.coordination.utility import UTILITY_SCALE, Situation, utilities
from spqr.representations.coordination import Role, RoleAssignment


@dataclass(frozen=True, slots=True)
class Observation:
    """This frame's inputs: own pose and ball in the team frame (mm, rad, s) and body state."""

    x: float
    y: float
    theta: float
    deviation: float
    ball_x: float
    ball_y: float
    ball_vx: float
    ball_vy: float
    ball_age: float
    pose_valid: bool = True
    penalized: bool = False
    fallen: bool = False


class Coordinator:
    def __init__(self, team: int, player: int, params: CoordinationParams | None = None,
                 plan: PlanTokens | None = None) -> None:
        self.params = params or CoordinationParams()
        self.team, self.player, self.plan = team, player, plan
        self.order = self.params.roles
        self.receiver = TeamReceiver(team, self.params.key, player, self.params.max_skew,
                                     self.params.restart_after)
        self.teammates = Teammates(self.params.timeout, self.params.consensus_delay)
        self.announced_history = BidHistory()
        self.rate = RateLimit(self.params.send_rate, self.params.burst)
        self.role = Role.NONE
        self.seq = 0
        self.announced: Bid | None = None

    def step(self, now: float, seen: Observation, packets: list[bytes]
             ) -> tuple[RoleAssignment, bytes | None]:
        for data in packets:
            message = self.receiver.accept(data, now)
            if message is not None:
                self.teammates.hear(message, now)
                if self.plan is not None:
                    self.plan.hear(message)
        live = self.teammates.live(now)
        situation = self.situation(seen, live, now)
        mine = utilities(situation, self.params.utility)
        packet = self.broadcast(now, seen, mine, situation.able)
        if not situation.able:
            own = Bid(self.player, (0,) * len(ROLES), self.role)
        elif self.announced_history.bids:
            own = self.announced_history.at(now - self.params.consensus_delay)
        else:
            own = Bid(self.player, mine, self.role)
        bids = [own] + self.teammates.bids(now)
        assignment = greedy(bids, self.order, self.params.hysteresis, self.params.keeper_fixed)
        self.role = assignment[self.player]
        return RoleAssignment(self.role, sorted(assignment.items()),
                              [u / UTILITY_SCALE for u in mine],
                              sorted(assignment)), packet

    def situation(self, seen: Observation, live: list[TeamMessage], now: float) -> Situation:
        """Own pose with the freshest ball of the team (own, or a teammate's if fresher)."""
        ball = (seen.ball_age, seen.ball_x, seen.ball_y)
        for m in live:
            age = m.ball_age + max(0.0, now - m.time)
            if age < ball[0]:
                ball = (age, m.ball_x, m.ball_y)
        able = seen.pose_valid and not seen.penalized and not seen.fallen
        return Situation(seen.x, seen.y, seen.theta, seen.deviation, ball[1], ball[2], ball[0], able)

    def broadcast(self, now: float, seen: Observation, mine: tuple[int, ...], able: bool
                  ) -> bytes | None:
        """The packet of this frame if the rate limit allows it; a change between able and
        unable (a penalty, a fall, getting up) is announced at once."""
        changed = self.announced is not None and any(self.announced.utilities) != able
        if not (self.rate.allow(now) or changed):
            return None
        flags = (Flags.PENALIZED if seen.penalized else Flags(0)) | \
            (Flags.FALLEN if seen.fallen else Flags(0)) | \
            (Flags.BALL_SEEN if seen.ball_age == 0.0 else Flags(0))
        self.seq += 1
        tokens = self.plan.take() if self.plan is not None else ()
        message = TeamMessage(self.team, self.player, self.seq, now, seen.x, seen.y, seen.theta,
                              seen.deviation, seen.ball_x, seen.ball_y, seen.ball_vx, seen.ball_vy,
                              min(seen.ball_age, 655.0), mine, self.role, flags, tokens)
        self.announced = Bid(self.player, mine, self.role)
        self.announced_history.add(now, self.announced)
        return encode(message, self.params.key)
