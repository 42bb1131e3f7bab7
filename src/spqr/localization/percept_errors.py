"""What the percepts localization reads are off by, against the true pose: the errors the
observation models' sigmas are fitted to (`spqr.experiments.localization_fit`) and that
`benchmarks/localization_percepts.py` reports.

Each percept is compared with what the true pose sees of the landmark it names: a beacon
with the beacon of its name, a post with the post of its goal and side (the nearer in
bearing of the two when the side is unknown; a known side that fits the other post better
counts as swapped), a line segment with the field line that explains it best among those
whose extent its midpoint lies on (within `gate`, as the line model associates).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from spqr.localization.field_map import FieldMap
from spqr.representations.modeling import GroundTruthPose
from spqr.representations.percepts import (
    LandmarkPercept,
    LinePercept,
    LineSegmentPercept,
    PostSide,
)

SWAP_MARGIN = 0.05  # rad: the other post must fit this much better to count as a swap


def wrap(a: float) -> float:
    return (a + math.pi) % (2.0 * math.pi) - math.pi


def seen_from(truth: GroundTruthPose, x: float, y: float) -> tuple[float, float]:
    """True distance (mm) and bearing (rad) of a field point from the true pose."""
    dx, dy = x - truth.x, y - truth.y
    return math.hypot(dx, dy), wrap(math.atan2(dy, dx) - truth.theta)


def line_error(truth: GroundTruthPose, seg: LineSegmentPercept, field_map: FieldMap,
               gate: float) -> tuple[float, float] | None:
    """(theta, rho) error of a segment against its best field line from the true pose; None
    when no field line's extent holds its midpoint (a false line)."""
    c, s = math.cos(truth.theta), math.sin(truth.theta)
    mx, my = 0.5 * (seg.x1 + seg.x2), 0.5 * (seg.y1 + seg.y2)
    gx, gy = truth.x + c * mx - s * my, truth.y + s * mx + c * my
    best, out = math.inf, None
    for nx, ny, cst, ax, ay, bx, by in field_map.lines:
        ux, uy = bx - ax, by - ay
        length = math.hypot(ux, uy)
        t = ((gx - ax) * ux + (gy - ay) * uy) / length
        if t < -gate or t > length + gate:
            continue
        theta = math.atan2(ny, nx) - truth.theta
        rho = cst - (nx * truth.x + ny * truth.y)
        for turn, sign in ((0.0, 1.0), (math.pi, -1.0)):
            dt, dr = wrap(seg.theta - theta - turn), seg.rho - sign * rho
            cost = (dt / 0.1) ** 2 + (dr / 100.0) ** 2
            if cost < best:
                best, out = cost, (dt, dr)
    return out


@dataclass
class PerceptErrors:
    """Errors of many frames' percepts, by kind (rad, log of measured / true distance, mm);
    lines with their midpoint's distance (mm); counts of posts by side verdict and of false
    lines."""

    beacon_bearing: list[float] = field(default_factory=list)
    beacon_log_distance: list[float] = field(default_factory=list)
    post_bearing: list[float] = field(default_factory=list)
    post_log_distance: list[float] = field(default_factory=list)
    line_theta: list[float] = field(default_factory=list)
    line_rho: list[float] = field(default_factory=list)
    line_distance: list[float] = field(default_factory=list)
    posts_sided: int = 0  # posts reported with a known side
    posts_swapped: int = 0  # ...of which the other post of the goal fits better
    lines_seen: int = 0
    lines_false: int = 0

    def add(self, truth: GroundTruthPose, marks: LandmarkPercept, lines: LinePercept,
            field_map: FieldMap, gate: float) -> None:
        """One frame's percepts of one robot whose true pose is `truth` (its team frame)."""
        for b in marks.beacons:
            if b.name in field_map.beacons:
                d, bearing = seen_from(truth, *field_map.beacons[b.name])
                self.beacon_bearing.append(wrap(b.bearing - bearing))
                self.beacon_log_distance.append(math.log(b.distance / d))
        for p in marks.posts:
            self._add_post(truth, p, field_map)
        for seg in lines.segments:
            self.lines_seen += 1
            e = line_error(truth, seg, field_map, gate)
            if e is None:
                self.lines_false += 1
                continue
            self.line_theta.append(e[0])
            self.line_rho.append(e[1])
            self.line_distance.append(math.hypot(0.5 * (seg.x1 + seg.x2), 0.5 * (seg.y1 + seg.y2)))

    def _add_post(self, truth: GroundTruthPose, p, field_map: FieldMap) -> None:
        both = [seen_from(truth, *xy) for xy in field_map.post_candidates(p.goal, PostSide.UNKNOWN)]
        if p.side is PostSide.UNKNOWN:
            d, bearing = min(both, key=lambda db: abs(wrap(p.bearing - db[1])))
        else:
            named = 0 if p.side is PostSide.LEFT else 1
            d, bearing = both[named]
            other = both[1 - named]
            self.posts_sided += 1
            if abs(wrap(p.bearing - other[1])) + SWAP_MARGIN < abs(wrap(p.bearing - bearing)):
                self.posts_swapped += 1
                d, bearing = other
        self.post_bearing.append(wrap(p.bearing - bearing))
        if p.distance > 0:
            self.post_log_distance.append(math.log(p.distance / d))
