"""One robot's coordination step: hear teammates, compute utilities, maybe broadcast, assign.

Every robot assigns roles from the utilities *announced* at `now - consensus_delay` (its own
included), not from values it has not told anyone yet, so that all robots run the greedy
algorithm on the same numbers whenever the packets of that instant reached everybody.

Hysteresis favours each robot's incumbent role: the role this robot's previous assignment
gave it, if that robot announced the same role at the consensus time and no other robot
announced it then. Incumbency must not be taken from the delayed announcements alone: a
decision would then be favoured again one delay later, and a single noisy switch would repeat
at that period forever. The checks against the announcements, which all robots share, make
robots that disagree drop the disputed incumbency and fall back to the utilities, on which
they agree; after a switch nobody is incumbent until the announcements have caught up.

A robot back in play (up after a fall, back from a penalty) is unable in every robot's bids
at the consensus time for one consensus delay more. Meanwhile it takes the most important
role nobody holds in its view (`vacant`): the others, who do not count it yet, hold the
other roles, so the team is complete at once without a duplicate (it waited in NONE for the
delay before: 0.43 s of a missing role per fall or penalty). At the consensus time all
robots count it, and the greedy assignment takes over as for any change.
"""

from __future__ import annotations

import math
from collections.abc import Collection

from spqr.coordination.assignment import Bid, by_number, greedy, vacant
from spqr.coordination.config import CoordinationParams
from spqr.coordination.message import BALL_SEEN, FALLEN, FLAG_SETS, PENALIZED, TeamMessage, encode
from spqr.coordination.plan_tokens import PlanTokens
from spqr.coordination.ratelimit import RateLimit
from spqr.coordination.receiver import TeamReceiver
from spqr.coordination.teammates import BidHistory, Teammates
from spqr.coordination.utility import UTILITY_SCALE, Situation, quantize, utilities
from spqr.modeling.ball_fusion import BallEstimate, estimate_sigma, fuse
from spqr.representations.coordination import Role, RoleAssignment, TeamBall


class Coordinator:
    """The coordination of robot `player` of team `team`: `step` once per cognition frame with
    the packets received since the previous one; returns the assignment and the packet to send."""

    def __init__(self, team: int, player: int, params: CoordinationParams | None = None,
                 plan: PlanTokens | None = None) -> None:
        self.params = params or CoordinationParams()
        self.team, self.player, self.plan = team, player, plan
        self.order = self.params.roles
        self.receiver = TeamReceiver(team, self.params.key, player, self.params.max_skew,
                                     self.params.restart_after)
        self.teammates = Teammates(self.params.timeout, self.params.consensus_delay)
        self.rate = RateLimit(self.params.send_rate, self.params.burst)
        self.announced = BidHistory()
        self.previous: dict[int, Role] = {}
        self.smoothed: tuple[float, ...] | None = None
        self.last_time: float | None = None
        self.role = Role.NONE
        self.seq = 0
        self.key = self.params.key       # the receiver's too
        self.team_ball = TeamBall()      # the freshest ball of the last step

    def step(self, now: float, seen: Situation, packets: list[bytes],
             penalized: Collection[int] = ()) -> tuple[RoleAssignment, bytes | None]:
        """`penalized`: the teammates the referee's state lists as penalized (player numbers):
        out of the assignment in this frame, not one radio latency later."""
        self.hear(packets, now)
        live = self.teammates.live(now)
        situation = self.situation(seen, live, now)
        able = situation.able
        mine = quantize(self.smooth(utilities(situation, self.params.utility), now), able)
        packet = self.broadcast(now, seen, mine)
        own = (self.announced.at(now - self.params.consensus_delay) if able and self.announced.bids
               else Bid(self.player, mine, self.role))
        bids = self.with_incumbents([own] + self.teammates.bids(now, penalized, live))
        assignment = (greedy(bids, self.order, self.params.hysteresis, self.params.keeper_fixed)
                      if self.params.dynamic_roles else by_number(bids))
        if able and not own.able:  # back in play before the consensus time
            assignment[self.player] = vacant(assignment, self.player, self.order,
                                             self.params.keeper_fixed, self.params.dynamic_roles)
        self.previous, self.role = assignment, assignment[self.player]
        me = self.player
        on_field = [(m.player, m.x, m.y, m.fallen) for m in live
                    if m.player != me and m.player not in penalized and not m.penalized]
        return RoleAssignment(self.role, sorted(assignment.items()),
                              [u / UTILITY_SCALE for u in mine], sorted(assignment),
                              on_field), packet

    def hear(self, packets: list[bytes], now: float) -> None:
        accept, hear, plan = self.receiver.accept, self.teammates.hear, self.plan
        for data in packets:
            message = accept(data, now)
            if message is not None:
                hear(message)
                if plan is not None:
                    plan.hear(message)

    def with_incumbents(self, bids: list[Bid]) -> list[Bid]:
        """Each bid's announced role replaced by its incumbent role, or NONE (see the module
        docstring)."""
        announced = {b.player: b.role for b in bids}
        claims: dict[Role, int] = {}
        for role in announced.values():
            claims[role] = claims.get(role, 0) + 1
        previous, none = self.previous, Role.NONE
        out = []
        for bid in bids:
            player, offer, role = bid
            held = previous.get(player, none)
            keep = held is not none and announced[player] is held and claims[held] == 1
            out.append(bid if role is (held if keep else none) else Bid(player, offer, none))
        return out

    def smooth(self, values: tuple[float, ...], now: float) -> tuple[float, ...]:
        """Exponential smoothing over `utility_smoothing` s: percept noise must not flip roles.
        Becoming unable (all zero) is not smoothed: a penalty is announced at once."""
        tau = self.params.utility_smoothing
        if self.smoothed is None or self.last_time is None or not any(values) or tau <= 0:
            self.smoothed = values
        else:
            alpha = 1.0 - math.exp(-max(now - self.last_time, 0.0) / tau)
            self.smoothed = tuple([s + alpha * (v - s) for s, v in zip(self.smoothed, values, strict=True)])
        self.last_time = now
        return self.smoothed

    def situation(self, seen: Situation, live: list[TeamMessage], now: float) -> Situation:
        """Own pose with the team ball: the own ball fused with the teammates' by covariance
        and age (`spqr.modeling.ball_fusion`) when `team_ball` is on, kept as `team_ball`."""
        own = BallEstimate(seen.ball_x, seen.ball_y,
                           estimate_sigma(seen.x, seen.y, seen.deviation, seen.ball_x, seen.ball_y,
                                          seen.ball_deviation, seen.ball_age),
                           seen.ball_age, self.player)
        estimates = [own]
        for m in live if self.params.team_ball else ():
            age = m.ball_age + max(0.0, now - m.time)
            estimates.append(BallEstimate(m.ball_x, m.ball_y,
                                          estimate_sigma(m.x, m.y, m.deviation, m.ball_x,
                                                         m.ball_y, 0.0, age), age, m.player))
        ball = fuse(estimates) or own
        self.team_ball = TeamBall(ball.x, ball.y, ball.age, ball.player, ball.sigma)
        return seen.with_ball(ball.x, ball.y, ball.age)

    def broadcast(self, now: float, seen: Situation, mine: tuple[int, ...]) -> bytes | None:
        """The packet of this frame if the rate limit allows it; a change between able and
        unable (a penalty, a fall, getting up) is announced at once."""
        last = self.announced.bids[-1][1] if self.announced.bids else None
        changed = last is not None and any(last.utilities) != any(mine)
        if not (self.rate.allow(now) or changed):
            return None
        flags = FLAG_SETS[(PENALIZED if seen.penalized else 0) | (FALLEN if seen.fallen else 0)
                          | (BALL_SEEN if seen.ball_age == 0.0 else 0)]
        self.seq += 1
        tokens = self.plan.take() if self.plan is not None else ()
        stamp, previous = self.announced.bids[-1] if self.announced.bids else (now, Bid(self.player, ()))
        message = TeamMessage(self.team, self.player, self.seq, now, seen.x, seen.y, seen.theta,
                              seen.deviation, seen.ball_x, seen.ball_y, seen.ball_vx, seen.ball_vy,
                              min(seen.ball_age, 655.0), mine, self.role, flags, tokens,
                              previous.utilities, previous.role, now - stamp)
        self.announced.add(now, Bid(self.player, mine, self.role))
        return encode(message, self.key)
