"""The team ball: the robots' ball estimates fused by their covariance and age.

A teammate's packet carries its ball (position, velocity, age) and its pose deviation but no
ball covariance (the 2005 packet layout, `spqr.coordination.message`), so each estimate's
variance is modelled from what is known of it: the observer's pose deviation, the percept
error at the observer's distance to the ball, and how far the ball may have rolled since it
was seen (`age_growth` per second). The estimate of least variance anchors the fusion; those
consistent with it (within the gate) are averaged with inverse-variance weights, and those
that are not (a teammate's false ball, a stale sighting, a badly localized teammate) are
left out instead of pulling the team ball between two places.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from operator import itemgetter
from typing import NamedTuple

from spqr.representations.modeling import BALL_MEMORY


class BallEstimate(NamedTuple):
    """One robot's ball (team frame, mm), its 1-sigma spread (mm) and age (s); a named
    tuple, as every robot builds one per live teammate and frame."""

    x: float
    y: float
    sigma: float
    age: float
    player: int


_SIGMA = itemgetter(2)  # BallEstimate.sigma, read in C when sorting


@dataclass(frozen=True, slots=True)
class FusionParams:
    distance_ratio: float = 0.12   # percept error / distance, for an estimate without its own
    min_sigma: float = 40.0        # mm: no estimate is better than this
    age_growth: float = 400.0      # mm of spread per second unseen
    gate: float = 9.2              # squared normalised distance to the anchor (chi^2 2 dof, 99 %)


def estimate_sigma(observer_x: float, observer_y: float, pose_deviation: float, ball_x: float,
                   ball_y: float, ball_deviation: float, age: float,
                   p: FusionParams = FusionParams()) -> float:
    """1-sigma spread of a ball estimate: its own deviation if its filter gave one, else the
    percept error at the observer's distance, with the pose deviation; growing with age."""
    seen = ball_deviation if ball_deviation > 0.0 else \
        p.distance_ratio * math.hypot(ball_x - observer_x, ball_y - observer_y)
    return math.sqrt(max(seen, p.min_sigma) ** 2 + pose_deviation ** 2 + (p.age_growth * age) ** 2)


def fuse(estimates: list[BallEstimate], p: FusionParams = FusionParams()) -> BallEstimate | None:
    """The fused team ball of the estimates younger than `BALL_MEMORY`, or None if none is;
    its `player` is the anchor's (the most certain estimate), its age the youngest fused."""
    live = sorted([e for e in estimates if e.age < BALL_MEMORY], key=_SIGMA)
    if not live:
        return None
    anchor_x, anchor_y, anchor_sigma, age, anchor_player = live[0]
    anchor_var, gate = anchor_sigma ** 2, p.gate
    wx = wy = wsum = 0.0
    for x, y, sigma, e_age, _ in live:  # unpacked: a robot fuses ~4 estimates a frame
        var = sigma ** 2
        if ((x - anchor_x) ** 2 + (y - anchor_y) ** 2) / (var + anchor_var) <= gate:
            w = 1.0 / var
            wx, wy, wsum = wx + w * x, wy + w * y, wsum + w
            if e_age < age:  # min(age, e_age)
                age = e_age
    return BallEstimate(wx / wsum, wy / wsum, math.sqrt(1.0 / wsum), age, anchor_player)
