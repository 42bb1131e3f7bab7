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
from spqr.perception.hsv import F32, pixel_hsv, pixel_kind_hue

DARK, GREY, CHROMATIC = 0, 1, 2  # pixel kinds


@numba.njit(cache=True, nogil=True, error_model="numpy")
def pixel_features(flat: np.ndarray, chroma_saturation: int, min_chroma: int, dark_value: int,
                   gains: np.ndarray, hue_buf: np.ndarray, kind_buf: np.ndarray) -> None:
    """Every pixel's hue and kind (flat Y, U, V bytes in, one byte per pixel out): one
    vectorized float32 pass, no histogram in it (a scatter would keep the loop scalar)."""
    g0, g1, g2 = F32(gains[0]), F32(gains[1]), F32(gains[2])
    limit, dark, chroma = F32(chroma_saturation - 0.5), F32(dark_value), F32(min_chroma)
    for k in range(hue_buf.shape[0]):
        kind, hue = pixel_kind_hue(F32(flat[3 * k]), F32(flat[3 * k + 1]) - F32(128.0),
                                   F32(flat[3 * k + 2]) - F32(128.0), g0, g1, g2, dark, limit,
                                   chroma)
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


@numba.njit(cache=True, nogil=True)
def _hue_classes(hue_buf: np.ndarray, kind_buf: np.ndarray, yuv: np.ndarray,
                 hue_class: np.ndarray, block: int, out: np.ndarray
                 ) -> tuple[np.ndarray, np.ndarray]:
    """Each pixel's class as far as kind and hue say (placeholders for achromatic and
    red-or-pink ones), and the (sum of Y, count) of the carpet pixels of each block.

    One lookup in a (kind, hue) table, no branch per pixel; the sums go per column first
    and into their blocks once per block row (summing into the block at each pixel made
    each add wait for the previous one)."""
    h, w = out.shape
    by_feature = np.empty(3 * 256, np.uint8)  # kind * 256 + hue -> class
    by_feature[DARK * 256:(DARK + 1) * 256] = UNKNOWN
    by_feature[GREY * 256:(GREY + 1) * 256] = ACHROMATIC
    by_feature[CHROMATIC * 256:] = hue_class
    kinds, hues, codes, flat = kind_buf.reshape(-1), hue_buf.reshape(-1), out.reshape(-1), yuv.reshape(-1)
    total = np.zeros(((h + block - 1) // block, (w + block - 1) // block), np.int64)
    count = np.zeros_like(total)
    column_y, column_n = np.zeros(w, np.int64), np.zeros(w, np.int64)
    col_block = np.arange(w) // block  # no integer division per pixel: it costs ~40 cycles
    for r in range(h):
        for c in range(w):
            q = r * w + c
            code = by_feature[(np.int64(kinds[q]) << 8) | np.int64(hues[q])]
            codes[q] = code
            green = code == GREEN
            column_y[c] += np.int64(flat[3 * q]) if green else 0
            column_n[c] += 1 if green else 0
        if (r + 1) % block == 0 or r == h - 1:
            rb = r // block
            for c in range(w):
                total[rb, col_block[c]] += column_y[c]
                count[rb, col_block[c]] += column_n[c]
                column_y[c], column_n[c] = 0, 0
    return total, count


@numba.njit(cache=True, nogil=True, error_model="numpy")
def classify(hue_buf: np.ndarray, kind_buf: np.ndarray, yuv: np.ndarray, gains: np.ndarray,
             hue_class: np.ndarray, ratio: float, green_y: float, block: int, local: bool,
             pink_split: np.ndarray, out: np.ndarray) -> None:
    """Class of every pixel from the stored hue and kind."""
    h, w = out.shape
    total, count = _hue_classes(hue_buf, kind_buf, yuv, hue_class, block, out)
    carpet = _block_carpet(total, count, green_y, block, local)
    bh, bw = carpet.shape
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
                brightness = yuv[r, c, 0] / carpet[rb, c // block]  # rare: a division
                sat = pixel_hsv(yuv[r, c, 0], yuv[r, c, 1], yuv[r, c, 2], gains)[1]
                score = pink_split[0] * sat + pink_split[1] * brightness
                out[r, c] = PINK if score >= pink_split[2] else RED
