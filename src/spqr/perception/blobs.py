"""Runs and blobs: run-length encoding of a class image and union-find over the runs.

CMVision's scheme (Bruce, Balch, Veloso 2000): each row becomes runs of equal class; a run
joins every run of the row above with the same class that overlaps it (4-connectivity);
union-find with path compression merges them into regions, whose area, bounding box and
centroid are summed over their runs. One numba pass; `blobs_reference` is the slow check.
"""

from __future__ import annotations

import functools
import sys
from collections.abc import Iterable

import numba
import numpy as np

from spqr.field.model import Color
from spqr.perception.errors import PerceptionError, check_classes
from spqr.representations.camera import COLOR_CLASSES, COLOR_CODE
from spqr.representations.perception import REGION_DTYPE, RUN_DTYPE, Blobs

DEFAULT_SKIPPED = (COLOR_CODE[Color.UNKNOWN],)


def find_blobs(classes: np.ndarray, skipped: Iterable[int] = DEFAULT_SKIPPED,
               time: float = 0.0) -> Blobs:
    """Runs and 4-connected regions of every colour class not in `skipped` (codes)."""
    check_classes(classes)
    skipped = tuple(sorted(int(c) for c in skipped))
    runs, regions = blob_kernel(np.ascontiguousarray(classes), _skip_mask(skipped))
    return Blobs(runs, regions, int(classes.shape[1]), int(classes.shape[0]), skipped, time)


@functools.cache
def _skip_mask(skipped: tuple[int, ...]) -> np.ndarray:
    """Per class code: has it no runs? (Made once per set of codes; never written.)"""
    skip = np.zeros(len(COLOR_CLASSES), dtype=np.bool_)
    skip[list(skipped)] = True
    return skip


def blob_kernel(classes: np.ndarray, skip: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(runs, regions) structured arrays of a C-contiguous uint8 class image."""
    h, w = classes.shape
    raw = np.empty((h * w, 4), dtype=np.int32)
    n_runs = _encode(classes, _words(classes), skip, raw)
    if n_runs < 0:
        v, u = divmod(-1 - n_runs, w)
        raise PerceptionError(f"class image: code {classes[v, u]} at (u {u}, v {v}) is no "
                              f"colour class (0..{len(skip) - 1})")
    region_of = np.empty(n_runs, dtype=np.int32)
    stats = np.empty((n_runs, 8), dtype=np.int64)
    n_regions = _connect(raw, n_runs, region_of, stats)
    runs = np.empty(n_runs, dtype=RUN_DTYPE)
    regions = np.empty(n_regions, dtype=REGION_DTYPE)
    _fill(raw, n_runs, region_of, stats, n_regions, w * h, runs, regions)
    return runs, regions


def _words(classes: np.ndarray) -> np.ndarray:
    """The rows as little-endian 8-byte words, for `_encode` to pass over 8 equal pixels at
    once; no words (the byte loop alone) when a row is no whole number of them."""
    h, w = classes.shape
    if w % 8 or sys.byteorder != "little":
        return np.empty((h, 0), np.uint64)
    return classes.view(np.uint64)


ALL_BYTES = np.uint64(0x0101010101010101)
LOW_BYTE = np.uint64(0xFF)


@numba.njit(cache=True, nogil=True)
def _encode(classes: np.ndarray, words: np.ndarray, skip: np.ndarray, raw: np.ndarray) -> int:
    """Rows -> runs (v, u_start, u_end, colour) in raster order; returns their number, or
    -1 - the flat index of a pixel whose code is no class (a bad code starts a run)."""
    h, w = classes.shape
    whole = words.shape[1] * 8  # the columns the words cover
    n = 0
    for v in range(h):
        u = 0
        while u < w:
            c = classes[v, u]
            if c >= skip.shape[0]:
                return -1 - (v * w + u)
            start = u
            u += 1
            same = np.uint64(c) * ALL_BYTES
            while u < w:
                if u & 7 == 0 and u < whole:  # a whole word: 8 pixels in one compare
                    diff = words[v, u >> 3] ^ same
                    if diff == 0:
                        u += 8
                        continue
                    while diff & LOW_BYTE == 0:  # the first pixel is the lowest byte
                        diff >>= np.uint64(8)
                        u += 1
                    break
                if classes[v, u] != c:
                    break
                u += 1
            if not skip[c]:
                raw[n, 0] = v
                raw[n, 1] = start
                raw[n, 2] = u
                raw[n, 3] = c
                n += 1
    return n


@numba.njit(cache=True, nogil=True)
def _root(parent: np.ndarray, i: int) -> int:
    root = i
    while parent[root] != root:
        root = parent[root]
    while parent[i] != root:  # path compression
        nxt = parent[i]
        parent[i] = root
        i = nxt
    return root


@numba.njit(cache=True, nogil=True)
def _connect(raw: np.ndarray, n: int, region_of: np.ndarray, stats: np.ndarray) -> int:
    """Union-find over overlapping same-class runs of adjacent rows; region index per run
    (numbered in raster order of their first run) and per region: area, u/v min/max, sums
    of u and v pixel centres (x2, to stay integer). Returns the number of regions."""
    parent = np.arange(n)
    prev, cur = 0, 0  # first run of the row above / of this row
    while cur < n:
        v = raw[cur, 0]
        end = cur
        while end < n and raw[end, 0] == v:
            end += 1
        if prev < cur and raw[prev, 0] == v - 1:
            a, b = prev, cur
            while a < cur and b < end:
                if raw[a, 3] == raw[b, 3] and raw[a, 1] < raw[b, 2] and raw[b, 1] < raw[a, 2]:
                    ra, rb = _root(parent, a), _root(parent, b)
                    if ra < rb:
                        parent[rb] = ra
                    elif rb < ra:
                        parent[ra] = rb
                if raw[a, 2] < raw[b, 2]:
                    a += 1
                else:
                    b += 1
        prev, cur = cur, end
    regions = 0
    for i in range(n):
        r = _root(parent, i)
        if r == i:
            region_of[i] = regions
            stats[regions, 0] = 0
            stats[regions, 1] = raw[i, 1]
            stats[regions, 2] = raw[i, 2] - 1
            stats[regions, 3] = raw[i, 0]
            stats[regions, 4] = raw[i, 0]
            stats[regions, 5] = 0
            stats[regions, 6] = 0
            stats[regions, 7] = 0
            regions += 1
        else:
            region_of[i] = region_of[r]
        k = region_of[i]
        length = raw[i, 2] - raw[i, 1]
        stats[k, 0] += length
        stats[k, 1] = min(stats[k, 1], raw[i, 1])
        stats[k, 2] = max(stats[k, 2], raw[i, 2] - 1)
        stats[k, 4] = raw[i, 0]  # rows come in order: the last run is the lowest
        stats[k, 5] += length * (raw[i, 1] + raw[i, 2])  # 2 x sum of pixel-centre u
        stats[k, 6] += length * (2 * raw[i, 0] + 1)  # 2 x sum of pixel-centre v
        stats[k, 7] += 1
    return regions


@numba.njit(cache=True, nogil=True)
def _fill(raw: np.ndarray, n: int, region_of: np.ndarray, stats: np.ndarray, n_regions: int,
          pixels: int, runs: np.ndarray, regions: np.ndarray) -> None:
    """Sort regions by (colour, area descending, raster order), group runs by region."""
    colour = np.empty(n_regions, dtype=np.int64)
    for i in range(n):
        colour[region_of[i]] = raw[i, 3]
    key = np.empty(n_regions, dtype=np.int64)
    for k in range(n_regions):
        key[k] = (colour[k] * (pixels + 1) + (pixels - stats[k, 0])) * (n_regions + 1) + k
    order = np.argsort(key)
    rank = np.empty(n_regions, dtype=np.int64)
    first = 0
    for j in range(n_regions):
        k = order[j]
        rank[k] = j
        r = regions[j]
        r.color = colour[k]
        r.area = stats[k, 0]
        r.u_min = stats[k, 1]
        r.u_max = stats[k, 2]
        r.v_min = stats[k, 3]
        r.v_max = stats[k, 4]
        r.cu = stats[k, 5] / (2.0 * stats[k, 0])
        r.cv = stats[k, 6] / (2.0 * stats[k, 0])
        r.first_run = first
        r.run_count = stats[k, 7]
        first += stats[k, 7]
    fill = np.zeros(n_regions, dtype=np.int64)
    for i in range(n):
        j = rank[region_of[i]]
        slot = regions[j].first_run + fill[j]
        fill[j] += 1
        run = runs[slot]
        run.v = raw[i, 0]
        run.u_start = raw[i, 1]
        run.u_end = raw[i, 2]
        run.color = raw[i, 3]
        run.region = j
