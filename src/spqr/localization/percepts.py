"""This frame's percepts as the arrays the observation models and sensor resetting read."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from spqr.localization.field_map import FieldMap
from spqr.localization.params import MclParams
from spqr.representations.percepts import (
    LandmarkPercept,
    LinePercept,
    LineSegmentPercept,
    PostSide,
)

NO_MARKS = np.zeros((0, 7))
NO_LINES = np.zeros((0, 6))


@dataclass(frozen=True, slots=True)
class Observations:
    """`marks` and `lines` in the layout of `spqr.localization.observation`; `anchors` rows
    (landmark x, y, distance, bearing, distance sigma, bearing sigma) are the landmarks of
    known position and distance that sensor resetting can sample poses from."""

    marks: np.ndarray
    lines: np.ndarray
    anchors: np.ndarray

    @property
    def count(self) -> int:
        """Independent observations: marker groups (numbered 0, 1, ...) plus lines."""
        groups = int(self.marks[-1, 0]) + 1 if len(self.marks) else 0
        return groups + len(self.lines)


def observations(landmarks: LandmarkPercept, lines: LinePercept, field: FieldMap,
                 params: MclParams) -> Observations:
    """Beacons and posts (and a whole goal whose posts were not reported) as marker rows,
    line segments as line rows."""
    marks: list[tuple[float, ...]] = []
    anchors: list[tuple[float, ...]] = []
    group = 0
    for b in landmarks.beacons:
        if b.name not in field.beacons:
            continue
        x, y = field.beacons[b.name]
        marks.append((group, x, y, b.distance, b.bearing, params.beacon_bearing_sigma,
                      params.beacon_distance_sigma))
        anchors.append((x, y, b.distance, b.bearing, params.beacon_distance_sigma,
                        params.beacon_bearing_sigma))
        group += 1
    post_goals = set()
    for p in landmarks.posts:
        post_goals.add(p.goal)
        candidates = field.post_candidates(p.goal, p.side)
        for x, y in candidates:
            marks.append((group, x, y, p.distance, p.bearing, params.post_bearing_sigma,
                          params.post_distance_sigma))
        if p.side is not PostSide.UNKNOWN and params.post_distance_sigma > 0.0:
            x, y = candidates[0]
            anchors.append((x, y, p.distance, p.bearing, params.post_distance_sigma,
                            params.post_bearing_sigma))
        group += 1
    for g in landmarks.goals:
        if g.complete and g.color not in post_goals and g.color in field.goals:
            x, y = field.goals[g.color]
            marks.append((group, x, y, g.distance, g.bearing, params.post_bearing_sigma,
                          params.post_distance_sigma))
            group += 1
    line_rows = [_line_row(s, params) for s in lines.segments]
    return Observations(np.array(marks) if marks else NO_MARKS,
                        np.array(line_rows) if line_rows else NO_LINES,
                        np.array(anchors) if anchors else np.zeros((0, 6)))


def _line_row(s: LineSegmentPercept, params: MclParams) -> tuple[float, ...]:
    """theta, rho, midpoint and sigmas of one segment: its end points are off by about
    `line_endpoint_ratio` of their distance, which turns a short segment's direction by up
    to 2 x that error / its length and shifts its rho by about that error."""
    mx, my = 0.5 * (s.x1 + s.x2), 0.5 * (s.y1 + s.y2)
    error = params.line_endpoint_ratio * math.hypot(mx, my)
    length = max(math.hypot(s.x2 - s.x1, s.y2 - s.y1), 1.0)
    return (s.theta, s.rho, mx, my, math.hypot(params.line_theta_sigma, 2.0 * error / length),
            math.hypot(params.line_rho_sigma, error))
