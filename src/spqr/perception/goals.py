"""The goals: the biggest yellow or skyblue blob that is no beacon band, and its posts.

A post is the goal blob's left or right edge where that edge is the post's own side: not
where the image border cuts the blob, nor where something in front of the goal does.
Not the blob's outermost column, though: the side walls reach beyond the posts in the image
(their top corners seen head-on, their outer faces seen from beside the goal), but they are
farther than the post and so shorter; the post is the outermost column about as tall as the
tallest one of its half of the blob.
Its distance comes from the post's height in the columns just inside that edge (0 to 300 mm,
FIELD.md) and from where its foot meets the ground, fused (`ranging`), each only when that
end of the post is seen against what surrounds a goal: its top against the hall (or carpet),
its foot on the carpet or on the goal line (no more rows of white below it than the line
takes at that distance: a robot's body is taller), neither cut by the border. The edge is
the post's outer side: its centre lies one post radius further in.
What is no post: an edge with neither end seen (the slanted cut of a side or back wall seen
from close by, the top and bottom beyond the image), a blob whose size and foot disagree
on its distance (`_consistent`: a beacon band whose pink is hidden behind a robot is a third
of a goal's height, above the ground), and an edge with a robot's colours (white, jersey)
beside it above the post's foot, where only the hall, the floor and the carpet beyond the
goal line can be: a robot before the goal ends the blob there (camera matches, development
seeds 60-61: such edges were most of the posts beyond 3 m off by more than 0.03 rad, and
read 6 % far). Each still counts for the goal's extent, and a goal with a cut side is not
complete.
Looking into a goal from the field, its left post is the blob's left edge; a lone post with
no goal colour beside it cannot tell which it is.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numba
import numpy as np

from spqr.field import FIELD, Field
from spqr.field.model import Color
from spqr.perception.projection import Projection, polar
from spqr.perception.ranging import Estimate, by_ground, by_height, fuse
from spqr.representations.camera import COLOR_CODE
from spqr.representations.perception import Blobs
from spqr.representations.percepts import GoalPercept, GoalPostPercept, PostSide

GOAL_COLORS = (Color.YELLOW, Color.SKYBLUE)
GREEN, WHITE, UNKNOWN = (COLOR_CODE[c] for c in (Color.GREEN, Color.WHITE, Color.UNKNOWN))
SURROUND = frozenset((GREEN, UNKNOWN))
"""What is seen above a goal's top: the hall, or the carpet from a camera above the goal."""
OCCLUDERS = np.array([COLOR_CODE[c] for c in (Color.WHITE, Color.RED, Color.BLUE)], np.uint8)
"""What is in front of a goal where it touches a post's side or top: a robot (white body and
head, team jersey). Beside a post above its foot, and above its top, there are only the hall,
the floor and the carpet beyond the goal line."""


@dataclass(frozen=True, slots=True)
class GoalParams:
    min_area: int = 30  # px
    join: float = 0.1  # blobs of the goal colour at least this share of the biggest join it
    post_slack: float = 0.04  # columns this much shorter than the tallest are the post too
    post_columns: int = 2  # columns inside an edge whose extent gives the post's height
    probe: float = 100.0  # mm: goal colour this far inside a post tells which post it is
    pixel_sigma: float = 0.7  # px
    angle_sigma: float = 0.03  # rad
    unknown_distance: float = 2000.0  # mm: where a post of unknown distance is placed for its bearing
    agreement: float = 3.0  # sigmas (+ 10 %) by which height and foot may disagree on the range
    max_distance: float = 7500.0  # mm: farther than the carpet's diagonal is no post
    cut_columns: int = 3  # columns beside a post's side where a robot's colours cut it
    line_width: float = FIELD.line_width  # mm: the goal line under the posts


@dataclass(slots=True)
class GoalSighting:
    """A goal's percept, its posts, and its regions (Blobs.regions)."""

    goal: GoalPercept
    posts: list[GoalPostPercept]
    regions: list[int]


def _goal_columns(blobs: Blobs, color: Color, excluded: set[int], params: GoalParams
                  ) -> tuple[np.ndarray, np.ndarray, int, list[int]] | None:
    """Per image column the top and bottom row of the goal's blobs (the biggest not
    excluded, and those of its colour beside it; H and -1 in columns without them), their
    area, and the regions; or None."""
    regions = blobs.regions
    own = [int(k) for k in blobs.of_color(color)
           if int(k) not in excluded and regions["area"][k] >= params.min_area]
    if not own:
        return None
    main = regions[own[0]]
    chosen = [k for k in own if regions["area"][k] >= params.join * main["area"]
              and regions["v_min"][k] <= main["v_max"] and regions["v_max"][k] >= main["v_min"]]
    sel, runs = regions[chosen], blobs.runs
    top, bottom = _column_extents(sel["first_run"].astype(np.int64),
                                  sel["run_count"].astype(np.int64), runs["v"], runs["u_start"],
                                  runs["u_end"], blobs.width, blobs.height)
    return top, bottom, int(sel["area"].sum()), chosen


@numba.njit(cache=True, nogil=True)
def _column_extents(firsts, counts, run_v, run_start, run_end, width, height):
    """(top, bottom) row of the regions' pixels in every column (H, -1 where none)."""
    top = np.full(width, height, dtype=np.int64)
    bottom = np.full(width, -1, dtype=np.int64)
    for k in range(firsts.shape[0]):
        for i in range(firsts[k], firsts[k] + counts[k]):
            v = np.int64(run_v[i])
            for u in range(run_start[i], run_end[i]):
                top[u] = min(top[u], v)
                bottom[u] = max(bottom[u], v)
    return top, bottom


@numba.njit(cache=True, nogil=True)
def _post_columns(top, bottom, slack):
    """(first, last + 1) column with goal colour, and (left post, right post + 1): in each
    half of those columns the outermost one at least (1 - slack) as tall as its half's
    tallest, less a pixel."""
    first, last = -1, -1
    for u in range(bottom.shape[0]):
        if bottom[u] >= 0:
            if first < 0:
                first = u
            last = u + 1
    middle = (first + last) // 2
    lo, hi = first, max(middle, first + 1)
    threshold = _tallest(top, bottom, lo, hi) * (1.0 - slack) - 1
    left = lo
    while _extent(top, bottom, left) < threshold:
        left += 1
    lo, hi = min(middle, last - 1), last
    threshold = _tallest(top, bottom, lo, hi) * (1.0 - slack) - 1
    right = hi - 1
    while _extent(top, bottom, right) < threshold:
        right -= 1
    return first, last, left, right + 1


@numba.njit(cache=True, nogil=True, inline="always")
def _extent(top, bottom, u):
    """Rows of goal colour in column u (0 without any)."""
    return bottom[u] - top[u] + 1 if bottom[u] >= 0 else 0


@numba.njit(cache=True, nogil=True)
def _tallest(top, bottom, lo, hi):
    tallest = 0
    for u in range(lo, hi):
        tallest = max(tallest, _extent(top, bottom, u))
    return tallest


def _post_range(projection: Projection, classes: np.ndarray, columns: tuple[np.ndarray, np.ndarray],
                u0: int, u1: int, outward: int, height: float, params: GoalParams
                ) -> tuple[Estimate | None, float, bool, bool, bool]:
    """Horizontal distance from the camera to the post seen in columns u0..u1-1, the row
    of its middle, whether its height and its foot agree on it, whether either end is seen,
    and whether something in front cuts it beside its `outward` side (-1: left)."""
    top, bottom = int(columns[0][u0:u1].min()), int(columns[1][u0:u1].max()) + 1
    h = classes.shape[0]
    u = 0.5 * (u0 + u1)
    column = int(u)
    top_seen = top > 0 and int(classes[top - 1, column]) in SURROUND
    foot = by_ground(projection, u, bottom, 0.0, params.angle_sigma) if bottom < h else None
    line = _line_rows(projection, foot, params)
    foot_seen = foot is not None and _stands(classes, column, bottom, line)
    if not foot_seen:
        foot = None
    size = by_height(projection, u, top, bottom, height, 0.0, params.pixel_sigma) \
        if top_seen and foot_seen else None
    reach = fuse([size, foot])
    agree = _consistent(size, foot, params) and (
        reach is None or reach.distance <= params.max_distance)
    # beside the post above its foot (and its line) only the hall and the floor are seen
    side = (u0 - params.cut_columns, u0) if outward < 0 else (u1, u1 + params.cut_columns)
    cut = _occluded(classes, max(side[0], 0), min(side[1], classes.shape[1]), top,
                    bottom - int(line) if foot_seen else bottom)
    return reach, 0.5 * (top + bottom), agree, bool(top_seen or foot_seen), cut


def _line_rows(projection: Projection, foot: Estimate | None, params: GoalParams) -> float:
    """Rows the goal line under a post's foot may take in the image (its width seen at the
    foot's distance, and a pixel of blur each side)."""
    if foot is None:
        return 0.0
    return 2.0 + projection.intrinsics.fv * projection.height * params.line_width \
        / max(foot.distance, 1.0) ** 2


@numba.njit(cache=True, nogil=True)
def _stands(classes, column, bottom, line_rows):
    """Whether the post ending at row `bottom` stands on the carpet: below it at most
    `line_rows` rows of line white, then carpet (a robot's white body is taller)."""
    h = classes.shape[0]
    v = bottom
    while v < h and classes[v, column] == WHITE:
        v += 1
    return v - bottom <= line_rows and (v == h or classes[v, column] == GREEN)


@numba.njit(cache=True, nogil=True)
def _occluded(classes, u0, u1, v0, v1):
    """Whether any pixel of the window [u0, u1) x [v0, v1) is a robot's (OCCLUDERS)."""
    for v in range(max(v0, 0), min(v1, classes.shape[0])):
        for u in range(u0, u1):
            c = classes[v, u]
            for o in OCCLUDERS:
                if c == o:
                    return True
    return False


def _consistent(size: Estimate | None, foot: Estimate | None, params: GoalParams) -> bool:
    """Whether two estimates of a post's range agree (true when there are not two)."""
    if size is None or foot is None:
        return True
    gap = abs(size.distance - foot.distance)
    return gap <= params.agreement * math.hypot(size.sigma, foot.sigma) + 0.1 * foot.distance


def _post(projection: Projection, color: Color, side: PostSide, edge: float, v: float,
          reach: Estimate | None, inward: float, field: Field, params: GoalParams
          ) -> tuple[GoalPostPercept, float]:
    """The post's percept from the ray at its outer edge (column `edge`, row v), moved one
    post radius `inward` (+1: to the right in the image) to its centre; and the bearing of
    the edge itself (for the goal's extent)."""
    goal = field.goals[color]
    distance = reach.distance if reach is not None else params.unknown_distance
    ex, ey = projection.along_ray(edge, v, distance)
    # the centre is a post radius behind the edge ray, towards the goal's inside
    rx, ry, _ = projection.ray(edge, v)
    norm = max(math.hypot(rx, ry), 1e-9)
    fx, fy = rx / norm, ry / norm  # along the ray; image right (fy, -fx) is the robot's right
    cx = ex + goal.post_radius * (fx + inward * fy)
    cy = ey + goal.post_radius * (fy - inward * fx)
    d, b = polar(cx, cy)
    confidence = 0.3 if reach is None else 1.0 / (1.0 + 5.0 * reach.sigma / reach.distance)
    return (GoalPostPercept(color, side, d if reach is not None else 0.0, b, confidence),
            polar(ex, ey)[1])


def detect_goal(classes: np.ndarray, blobs: Blobs, projection: Projection, color: Color,
                excluded: set[int] = frozenset(), params: GoalParams = GoalParams(),
                field: Field = FIELD) -> GoalSighting | None:
    """The goal of one colour, robot frame; `excluded` regions are beacon bands."""
    found = _goal_columns(blobs, color, excluded, params)
    if found is None:
        return None
    top, bottom, area, chosen = found
    first, last, u_min, u_max = _post_columns(top, bottom, params.post_slack)
    goal = field.goals[color]
    k = params.post_columns
    left, right = first > 0, last < blobs.width  # not cut by the border
    # the columns just inside each edge, within the image (a sliver at the border is narrower)
    reach_l, v_l, agree_l, ends_l, cut_l = _post_range(
        projection, classes, (top, bottom), u_min, min(u_min + k, blobs.width), -1,
        goal.height, params)
    reach_r, v_r, agree_r, ends_r, cut_r = _post_range(
        projection, classes, (top, bottom), max(u_max - k, 0), u_max, 1, goal.height, params)
    edges_seen = int(left) + int(right)
    left = left and agree_l and ends_l and not cut_l
    right = right and agree_r and ends_r and not cut_r
    near = [r for r, seen in ((reach_l, left), (reach_r, right)) if seen and r is not None]
    # pixels of a post's radius and of the probe at the nearer post (2 m when unknown)
    scale = projection.intrinsics.fu / min([r.distance for r in near] or [params.unknown_distance])
    # the goal colour well inside a post says which post it is
    inner = (last - u_min, u_max - first)
    posts, edges = [], []
    for seen, side, edge, v, reach, inward, beside in (
            (left, PostSide.LEFT, u_min, v_l, reach_l, 1.0, inner[0]),
            (right, PostSide.RIGHT, u_max, v_r, reach_r, -1.0, inner[1])):
        known = (left and right) or beside >= (goal.post_radius + params.probe) * scale
        post, edge_bearing = _post(projection, color, side if known else PostSide.UNKNOWN,
                                   float(edge), v, reach, inward, field, params)
        edges.append(edge_bearing)
        if seen:
            posts.append(post)
    distances = [p.distance for p in posts if p.distance > 0.0]
    distance = sum(distances) / len(distances) if distances else 0.0
    left_bearing, right_bearing = edges
    confidence = min(1.0, area / 400.0) * (0.5 + 0.25 * edges_seen)
    return GoalSighting(GoalPercept(color, distance, 0.5 * (left_bearing + right_bearing),
                                    left_bearing, right_bearing, left and right,
                                    float(confidence)), posts, chosen)
