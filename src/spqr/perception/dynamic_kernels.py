"""numba passes of the dynamic segmentation: statistics of an image, and classification.

`pixel_features` stores each pixel's hue and kind (one vectorized pass) so that `classify`
needs no second HSV conversion (but for red-or-pink pixels, which need their saturation);
`feature_histograms` histograms them (hue of the chromatic ones with their Y, Y of the
achromatic ones with their U and V sums). `classify` maps chromatic pixels through the hue
lookup, sums the carpet's Y per block, then decides the pixels the hue cannot: achromatic
ones are white when brighter than `ratio` x the carpet's Y of their block (or of the whole
image), red-or-pink ones by saturation and brightness.
"""

from __future__ import annotations

import numba
import numpy as np

from spqr.perception.dynamic_table import ACHROMATIC, GREEN, PINK, RED, RED_OR_PINK, UNKNOWN, WHITE
from spqr.perception.hsv import pixel_hsv, pixel_kind_hue

DARK, GREY, CHROMATIC = 0, 1, 2  # pixel kinds


@numba.njit(cache=True, nogil=True, error_model="numpy")
def pixel_features(flat: np.ndarray, chroma_saturation: int, min_chroma: int, dark_value: int,
                   gains: np.ndarray, hue_buf: np.ndarray, kind_buf: np.ndarray) -> None:
    """Every pixel's hue and kind (flat Y, U, V bytes in, one byte per pixel out): one
    vectorized pass, no histogram in it (a scatter would keep the loop scalar)."""
    g0, g1, g2 = gains[0], gains[1], gains[2]
    limit = chroma_saturation - 0.5
    for k in range(hue_buf.shape[0]):
        kind, hue = pixel_kind_hue(np.float64(flat[3 * k]), flat[3 * k + 1] - 128.0,
                                   flat[3 * k + 2] - 128.0, g0, g1, g2, dark_value, limit,
                                   min_chroma)
        hue_buf[k] = hue
        kind_buf[k] = kind


@numba.njit(cache=True, nogil=True)
def feature_histograms(flat: np.ndarray, hue_buf: np.ndarray, kind_buf: np.ndarray,
                       hue_hist: np.ndarray, hue_y: np.ndarray, y_hist: np.ndarray,
                       y_uv: np.ndarray) -> None:
    """The histograms (overwritten) of the stored kinds and hues: hue (and Y) of the
    chromatic pixels, Y (and U, V) of the achromatic ones.

    Counted in integers (exact, as float sums of integers are, and faster), over flat
    arrays in one loop (2-D indices or a stride cost 1.2-1.5x here)."""
    hue_n, hue_sum = np.zeros(256, np.int64), np.zeros(256, np.int64)
    y_n, u_sum, v_sum = np.zeros(256, np.int64), np.zeros(256, np.int64), np.zeros(256, np.int64)
    for k in range(kind_buf.shape[0]):
        kind, y = kind_buf[k], flat[3 * k]
        if kind == GREY:
            y_n[y] += 1
            u_sum[y] += flat[3 * k + 1]
            v_sum[y] += flat[3 * k + 2]
        elif kind == CHROMATIC:
            hue = hue_buf[k]
            hue_n[hue] += 1
            hue_sum[hue] += y
    for b in range(256):
        hue_hist[b], hue_y[b] = hue_n[b], hue_sum[b]
        y_hist[b], y_uv[b, 0], y_uv[b, 1] = y_n[b], u_sum[b], v_sum[b]


@numba.njit(cache=True, nogil=True, error_model="numpy")
def _white_from(carpet: float, ratio: float) -> int:
    """The least Y (0..255; 256 for none) with Y / carpet >= ratio: the same test per pixel
    as a compare instead of a division (Y / carpet grows with Y, so a bisection finds it)."""
    lo, hi = 0, 256
    while lo < hi:
        mid = (lo + hi) // 2
        if mid / carpet >= ratio:
            hi = mid
        else:
            lo = mid + 1
    return lo


@numba.njit(cache=True, nogil=True, error_model="numpy")
def _block_carpet(total: np.ndarray, count: np.ndarray, green_y: float, block: int,
                  local: bool) -> np.ndarray:
    """The carpet's Y of each block: its own mean where it shows enough carpet, else that of
    the nearest such block below it (a beacon or a goal stands on the ground its column
    shows lower down), else the whole image's; the image's for all when not `local`."""
    bh, bw = total.shape
    carpet = np.full((bh, bw), green_y)
    if local:
        for j in range(bw):
            below = green_y
            for i in range(bh - 1, -1, -1):
                if count[i, j] >= block:  # enough carpet in the block to trust its mean
                    below = total[i, j] / count[i, j]
                carpet[i, j] = below
    return carpet


@numba.njit(cache=True, nogil=True, error_model="numpy")
def classify(hue_buf: np.ndarray, kind_buf: np.ndarray, yuv: np.ndarray, gains: np.ndarray,
             hue_class: np.ndarray, ratio: float, green_y: float, block: int, local: bool,
             pink_split: np.ndarray, out: np.ndarray) -> None:
    """Class of every pixel from the stored hue and kind."""
    h, w = out.shape
    bh, bw = (h + block - 1) // block, (w + block - 1) // block
    col_block = np.arange(w) // block  # no division per pixel
    total = np.zeros((bh, bw), np.int64)
    count = np.zeros((bh, bw), np.int64)
    for r in range(h):
        rb = r // block
        for c in range(w):
            kind = kind_buf[r, c]
            if kind == DARK:
                out[r, c] = UNKNOWN
            elif kind == GREY:
                out[r, c] = ACHROMATIC
            else:
                k = hue_class[hue_buf[r, c]]
                out[r, c] = k
                if k == GREEN:
                    total[rb, col_block[c]] += yuv[r, c, 0]
                    count[rb, col_block[c]] += 1
    carpet = _block_carpet(total, count, green_y, block, local)
    white_from = np.empty((bh, w), np.int64)  # per block row and column
    for i in range(bh):
        for j in range(bw):
            least = _white_from(carpet[i, j], ratio)
            for c in range(j * block, min(w, (j + 1) * block)):
                white_from[i, c] = least
    for r in range(h):
        rb = r // block
        for c in range(w):
            k = out[r, c]
            if k == ACHROMATIC:
                out[r, c] = WHITE if yuv[r, c, 0] >= white_from[rb, c] else UNKNOWN
            elif k == RED_OR_PINK:
                brightness = yuv[r, c, 0] / carpet[rb, col_block[c]]
                sat = pixel_hsv(yuv[r, c, 0], yuv[r, c, 1], yuv[r, c, 2], gains)[1]
                score = pink_split[0] * sat + pink_split[1] * brightness
                out[r, c] = PINK if score >= pink_split[2] else RED
