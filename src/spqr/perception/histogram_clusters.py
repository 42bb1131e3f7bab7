"""Clustering of a 1-D colour distribution (a 256-bin histogram of Y or of hue).

Each occupied bin climbs the smoothed histogram to its local maximum; the bins that reach
one maximum form a cluster (1-D mean shift, the watershed of the histogram). Clusters with
less than `min_mass` pixels are dropped. Hue wraps around (256 == 0), Y does not.
"""

from __future__ import annotations

import numba
import numpy as np

BINS = 256


@numba.njit(cache=True, nogil=True)
def smooth(hist: np.ndarray, radius: int, circular: bool) -> np.ndarray:
    """Box filter of width 2 radius + 1 (wrapping when `circular`)."""
    n = hist.shape[0]
    out = np.zeros(n, dtype=np.float64)
    for i in range(n):
        total = 0.0
        for d in range(-radius, radius + 1):
            j = i + d  # wrapped by compares, not `%`: an integer division per bin costs
            if (j < 0 or j >= n) and not circular:  # more than the whole sum
                continue
            while j < 0:
                j += n
            while j >= n:
                j -= n
            total += hist[j]
        out[i] = total
    return out


@numba.njit(cache=True, nogil=True)
def _uphill(s: np.ndarray, circular: bool) -> np.ndarray:
    """The neighbour each bin climbs to (itself at a top): the higher one, ties going right,
    so that plateaus share a top."""
    n = s.shape[0]
    step = np.empty(n, dtype=np.int64)
    for j in range(n):
        left, right = j - 1, j + 1
        if circular:
            left = n - 1 if left < 0 else left
            right = 0 if right == n else right
        best = j
        if right < n and s[right] >= s[best] and right != j:
            best = right
        if left >= 0 and s[left] > s[best]:
            best = left
        step[j] = best
    return step


@numba.njit(cache=True, nogil=True)
def _tops(s: np.ndarray, hist: np.ndarray, circular: bool) -> np.ndarray:
    """The top each occupied bin climbs to on the smoothed histogram `s` (-1 for empty bins).

    Each path is walked once: the bins on it remember their top. Only a flat circle has no
    top; there a climb stops one bin before it would come back to its start."""
    n = s.shape[0]
    step = _uphill(s, circular)
    known = np.full(n, -1, dtype=np.int64)  # the top of each bin a climb went through
    top = np.full(n, -1, dtype=np.int64)
    for i in range(n):
        if hist[i] <= 0:
            continue
        j, steps = i, 0
        while step[j] != j and known[j] < 0 and steps < n:
            j, steps = step[j], steps + 1
        if steps >= n:  # once around a flat circle
            top[i] = (i - 1) % n
            continue
        peak = j if step[j] == j else known[j]
        k = i
        while k != j:
            known[k] = peak
            k = step[k]
        known[j] = peak
        top[i] = peak
    return top


@numba.njit(cache=True, nogil=True)
def clusters(hist: np.ndarray, radius: int, circular: bool, min_mass: float
             ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(cluster of each bin, -1 for none; peak bin of each cluster; mass of each cluster).

    Clusters are numbered by increasing peak bin."""
    n = hist.shape[0]
    top = _tops(smooth(hist, radius, circular), hist, circular)
    mass = np.zeros(n, dtype=np.float64)
    for i in range(n):
        if top[i] >= 0:
            mass[top[i]] += hist[i]
    index = np.full(n, -1, dtype=np.int64)
    count = 0
    for p in range(n):
        if mass[p] >= min_mass and mass[p] > 0:
            index[p] = count
            count += 1
    peaks = np.empty(count, dtype=np.int64)
    masses = np.empty(count, dtype=np.float64)
    for p in range(n):
        if index[p] >= 0:
            peaks[index[p]] = p
            masses[index[p]] = mass[p]
    label = np.full(n, -1, dtype=np.int64)
    for i in range(n):
        if top[i] >= 0:
            label[i] = index[top[i]]
    return label, peaks, masses
