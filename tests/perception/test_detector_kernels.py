"""The detectors' compiled shortcuts give what the plain readings of their rules give."""

from __future__ import annotations

import math

import numpy as np

from spqr.perception.ball import BallParams, _ball_regions
from spqr.perception.goals import _post_columns
from spqr.perception.hough import HoughParams, _vote, _vote_all
from spqr.perception.robots import GREEN, foot_row
from spqr.representations.perception import REGION_DTYPE, Blobs


def _accumulator(points: np.ndarray, params: HoughParams) -> tuple[np.ndarray, tuple]:
    theta = (np.arange(params.angles) + 0.5) * math.pi / params.angles
    offset = math.hypot(208, 160) + 1.0
    acc = np.zeros((params.angles, int(2.0 * offset) + 2), dtype=np.int32)
    return acc, (np.cos(theta), np.sin(theta), offset)


def test_hough_strong_cells_are_those_a_scan_of_the_accumulator_finds() -> None:
    rng = np.random.default_rng(1801)
    params = HoughParams()
    for _ in range(20):
        n = int(rng.integers(0, 400))
        # a few lines through the image plus scattered points, at pixel centres
        along = rng.uniform(0, 1, n)
        start, end = rng.uniform([0, 0], [208, 160], (2, 4, 2))
        line = rng.integers(0, 4, n)
        points = np.floor(start[line] + along[:, None] * (end[line] - start[line])) + 0.5
        points[: n // 3] = np.floor(rng.uniform([0, 0], [208, 160], (n // 3, 2))) + 0.5
        acc, (cos_t, sin_t, offset) = _accumulator(points, params)
        cells = _vote_all(points, cos_t, sin_t, offset, acc, params.min_points)
        plain, _ = _accumulator(points, params)
        _vote(points, np.ones(n, dtype=np.bool_), cos_t, sin_t, offset, plain, 1)
        assert np.array_equal(acc, plain)
        assert np.array_equal(cells, np.flatnonzero(plain.reshape(-1) >= params.min_points))


def _plain_foot_row(classes: np.ndarray, u0: int, u1: int, v0: int) -> int | None:
    """The numpy reading: per column the first carpet row below v0, the lowest of them."""
    below = classes[v0:, u0:u1]
    if not len(below):
        return None
    field = below == GREEN
    first = np.where(field.any(axis=0), field.argmax(axis=0), below.shape[0])
    lowest = int(first.max())
    return None if lowest >= below.shape[0] else v0 + lowest


def test_foot_row_is_where_the_last_column_reaches_the_carpet() -> None:
    rng = np.random.default_rng(1802)
    for _ in range(300):
        classes = rng.choice(np.array([GREEN, 1, 6, 8], dtype=np.uint8), (160, 208),
                             p=[0.05, 0.45, 0.25, 0.25])
        u0 = int(rng.integers(0, 207))
        u1 = int(rng.integers(u0 + 1, 209))
        v0 = int(rng.integers(0, 161))
        assert foot_row(classes, u0, u1, v0) == _plain_foot_row(classes, u0, u1, v0)


def _plain_post_edges(top: np.ndarray, bottom: np.ndarray, slack: float) -> tuple[int, ...]:
    """The numpy reading: in each half of the goal's columns the outermost one about as
    tall as the tallest of that half."""
    present = bottom >= 0
    cols = np.flatnonzero(present)
    first, last = int(cols[0]), int(cols[-1]) + 1
    extent = np.where(present, bottom - top + 1, 0)
    middle = (first + last) // 2
    edges = []
    for lo, hi, pick in ((first, max(middle, first + 1), 0), (min(middle, last - 1), last, -1)):
        half = extent[lo:hi]
        edges.append(lo + int(np.flatnonzero(half >= half.max() * (1.0 - slack) - 1)[pick]))
    return first, last, edges[0], edges[1] + 1


def test_post_columns_are_the_outermost_tall_columns_of_each_half() -> None:
    rng = np.random.default_rng(1803)
    for _ in range(300):
        width = int(rng.integers(1, 209))
        top = rng.integers(0, 160, width).astype(np.int64)
        bottom = np.minimum(top + rng.integers(0, 60, width), 159)
        gaps = rng.uniform(0, 1, width) < rng.uniform(0, 0.6)
        gaps[int(rng.integers(0, width))] = False  # some goal colour in view
        top[gaps], bottom[gaps] = 160, -1
        assert _post_columns(top, bottom, 0.04) == _plain_post_edges(top, bottom, 0.04)


def test_ball_group_is_the_orange_blobs_within_reach_of_the_main_one() -> None:
    rng = np.random.default_rng(1804)
    params = BallParams()
    for _ in range(200):
        n = int(rng.integers(1, 12))
        regions = np.zeros(n, REGION_DTYPE)
        regions["u_min"] = rng.integers(0, 200, n)
        regions["v_min"] = rng.integers(0, 150, n)
        regions["u_max"] = np.minimum(regions["u_min"] + rng.integers(0, 30, n), 207)
        regions["v_max"] = np.minimum(regions["v_min"] + rng.integers(0, 30, n), 159)
        blobs = Blobs(regions=regions)
        orange = np.flatnonzero(rng.uniform(0, 1, n) < 0.8)
        if not len(orange):
            continue
        main = int(orange[int(rng.integers(0, len(orange)))])
        first = regions[main]
        size = max(int(first["u_max"] - first["u_min"]), int(first["v_max"] - first["v_min"])) + 1
        reach = params.join * 2 * size + 2
        r = regions[orange]
        near = ((r["u_min"] <= first["u_max"] + reach) & (r["u_max"] >= first["u_min"] - reach)
                & (r["v_min"] <= first["v_max"] + reach) & (r["v_max"] >= first["v_min"] - reach))
        sel = regions[orange[near]]
        crop = (max(0, int(sel["u_min"].min()) - size), max(0, int(sel["v_min"].min()) - size),
                min(208, int(sel["u_max"].max()) + size + 1),
                min(160, int(sel["v_max"].max()) + size + 1))
        group, found = _ball_regions(blobs, orange, main, params)
        assert np.array_equal(group, orange[near]) and found == crop
