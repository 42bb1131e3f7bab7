"""This frame's percepts as the arrays the observation models and sensor resetting read."""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from spqr.localization.field_map import FieldMap
from spqr.localization.params import MclParams
from spqr.representations.percepts import (
    GoalPostPercept,
    LandmarkPercept,
    LinePercept,
    LineSegmentPercept,
    PostSide,
)

NO_MARKS = np.zeros((0, 8))
NO_LINES = np.zeros((0, 6))
NO_ANCHORS = np.zeros((0, 6))


@dataclass(frozen=True, slots=True)
class Observations:
    """`marks` and `lines` in the layout of `spqr.localization.observation`; `anchors` rows
    (landmark x, y, distance, bearing, distance sigma, bearing sigma) are the landmarks of
    known position and distance that sensor resetting can sample poses from; `fallback`
    rows, in the same layout, those it samples from only when lost and without an anchor:
    each goal in view by its centre, or by its posts of a side perception may have swapped
    (a re-seed that is wrong 13 % of the time beats none: a lost robot that saw only a goal
    stayed lost for seconds). Neither holds a post or goal of unknown distance (0): a donut of
    radius 0 would put the robot on the post."""

    marks: np.ndarray
    lines: np.ndarray
    anchors: np.ndarray
    fallback: np.ndarray = dataclasses.field(default_factory=lambda: NO_ANCHORS)

    @property
    def count(self) -> int:
        """Independent observations: marker groups (numbered 0, 1, ...) plus lines."""
        groups = int(self.marks[-1, 0]) + 1 if len(self.marks) else 0
        return groups + len(self.lines)


def observations(landmarks: LandmarkPercept, lines: LinePercept, field: FieldMap,
                 params: MclParams) -> Observations:
    """Beacons and posts (and a whole goal whose posts were not reported) as marker rows,
    line segments as line rows. A post of known side has the goal's other post as an
    alternative at the odds `post_side_swap` (perception swaps sides that often)."""
    marks: list[tuple[float, ...]] = []
    anchors: list[tuple[float, ...]] = []
    fallback: dict[object, list[tuple[float, ...]]] = {}  # by goal colour
    group = 0
    for b in landmarks.beacons:
        if b.name not in field.beacons:
            continue
        x, y = field.beacons[b.name]
        marks.append((group, x, y, b.distance, b.bearing, params.beacon_bearing_sigma,
                      params.beacon_distance_sigma, 0.0))
        anchors.append((x, y, b.distance, b.bearing, params.beacon_distance_sigma,
                        params.beacon_bearing_sigma))
        group += 1
    post_goals = set()
    for p in landmarks.posts:
        post_goals.add(p.goal)
        candidates = field.post_candidates(p.goal, p.side)
        for x, y, prior in _alternatives(candidates, field, p, params):
            marks.append((group, x, y, p.distance, p.bearing, params.post_bearing_sigma,
                          params.post_distance_sigma, prior))
        # of unknown distance (0: the foot not seen) a post is only a bearing, no donut
        if p.side is not PostSide.UNKNOWN and p.distance > 0.0 and params.post_distance_sigma:
            x, y = candidates[0]  # a post that may be the other is no sure anchor
            (anchors if params.post_side_swap == 0.0 else fallback.setdefault(p.goal, [])
             ).append((x, y, p.distance, p.bearing, params.post_distance_sigma,
                       params.post_bearing_sigma))
        group += 1
    for g in landmarks.goals:
        if not g.complete or g.color not in field.goals:
            continue
        x, y = field.goals[g.color]
        if g.distance > 0.0 and params.post_distance_sigma > 0.0:  # the centre, not two posts
            fallback[g.color] = [(x, y, g.distance, g.bearing, params.post_distance_sigma,
                                  params.post_bearing_sigma)]
        if g.color not in post_goals:
            marks.append((group, x, y, g.distance, g.bearing, params.post_bearing_sigma,
                          params.post_distance_sigma, 0.0))
            group += 1
    line_rows = [_line_row(s, params) for s in lines.segments]
    return Observations(np.array(marks) if marks else NO_MARKS,
                        np.array(line_rows) if line_rows else NO_LINES,
                        np.array(anchors) if anchors else NO_ANCHORS,
                        np.array([row for rows in fallback.values() for row in rows])
                        if fallback else NO_ANCHORS)


def _alternatives(candidates: list[tuple[float, float]], field: FieldMap, post: GoalPostPercept,
                  params: MclParams) -> list[tuple[float, float, float]]:
    """(x, y, prior cost) of each post the percept may be: its candidates, and for a post of
    known side the goal's other post at the cost -log(swap odds) (not when `post_side_swap`
    is 0: the side is trusted)."""
    out = [(x, y, 0.0) for x, y in candidates]
    swap = params.post_side_swap
    if post.side is PostSide.UNKNOWN or swap <= 0.0:
        return out
    other = PostSide.RIGHT if post.side is PostSide.LEFT else PostSide.LEFT
    return [*out, (*field.posts[(post.goal, other)], -math.log(swap / (1.0 - swap)))]


def _line_row(s: LineSegmentPercept, params: MclParams) -> tuple[float, ...]:
    """theta, rho, midpoint and sigmas of one segment: the farther its midpoint, the less
    certain both (the walk's sway pitches the camera the robot projects through):
    sigma^2 = base^2 + (growth x distance)^2, `line_endpoint_ratio` for rho and
    `line_theta_growth` for theta."""
    mx, my = 0.5 * (s.x1 + s.x2), 0.5 * (s.y1 + s.y2)
    distance = math.hypot(mx, my)
    return (s.theta, s.rho, mx, my,
            math.hypot(params.line_theta_sigma, params.line_theta_growth * distance),
            math.hypot(params.line_rho_sigma, params.line_endpoint_ratio * distance))
