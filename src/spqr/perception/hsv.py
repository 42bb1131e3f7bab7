"""YUV -> HSV per pixel, as OpenCV's YUV2RGB then RGB2HSV_FULL (all in 0..255).

The dynamic segmentation clusters HSV hue: on these images hue and saturation do not change
with the light's intensity (the camera's gamma scales R, G and B alike), Y does.
"""

from __future__ import annotations

import numba
import numpy as np

from spqr.perception.errors import check_yuv


@numba.njit(inline="always", nogil=True)
def pixel_hsv(y: int, u: int, v: int, gains: np.ndarray) -> tuple[int, int, int, int]:
    """(hue 0..255, saturation 0..255, value 0..255, chroma max-min) of one YUV pixel, its
    R, G, B first multiplied by `gains` (a white balance; ones for none)."""
    du, dv = u - 128.0, v - 128.0
    # BT.601 YUV (U = 0.492 (B - Y), V = 0.877 (R - Y)), as the renderer and OpenCV
    r = min(255.0, max(0.0, (y + 1.140 * dv) * gains[0]))
    g = min(255.0, max(0.0, (y - 0.395 * du - 0.581 * dv) * gains[1]))
    b = min(255.0, max(0.0, (y + 2.032 * du) * gains[2]))
    mx = max(r, max(g, b))
    mn = min(r, min(g, b))
    c = mx - mn
    if c <= 0.0:
        return 0, 0, int(mx + 0.5), 0
    if mx == r:
        h = (g - b) / c
    elif mx == g:
        h = 2.0 + (b - r) / c
    else:
        h = 4.0 + (r - g) / c
    hue = int(h * (256.0 / 6.0) + 256.5) % 256
    return hue, int(255.0 * c / mx + 0.5), int(mx + 0.5), int(c + 0.5)


@numba.njit(cache=True, nogil=True)
def _hsv_image(yuv: np.ndarray, gains: np.ndarray, out: np.ndarray) -> None:
    h, w, _ = yuv.shape
    for r in range(h):
        for col in range(w):
            hue, sat, val, chroma = pixel_hsv(yuv[r, col, 0], yuv[r, col, 1], yuv[r, col, 2], gains)
            out[r, col, 0] = hue
            out[r, col, 1] = sat
            out[r, col, 2] = val
            out[r, col, 3] = chroma


NO_GAINS = np.ones(3)


def hsv_image(yuv: np.ndarray, gains: np.ndarray = NO_GAINS) -> np.ndarray:
    """H x W x 4 uint8: hue, saturation, value, chroma of every pixel."""
    check_yuv(yuv)
    out = np.empty(yuv.shape[:2] + (4,), dtype=np.uint8)
    _hsv_image(np.ascontiguousarray(yuv), np.asarray(gains, np.float64), out)
    return out


F32 = np.float32


@numba.njit(inline="always", nogil=True, error_model="numpy")
def pixel_kind_hue(y: np.float32, du: np.float32, dv: np.float32, g0: np.float32,
                   g1: np.float32, g2: np.float32, dark_value: np.float32,
                   saturation_limit: np.float32, min_chroma: np.float32) -> tuple[int, int]:
    """(kind, hue) of one pixel (Y, U - 128, V - 128, R, G, B gains, thresholds: all
    float32), the hot path of `pixel_hsv`: kind 0 dark (value below `dark_value`), 1
    achromatic (saturation below `saturation_limit` + 0.5, as `pixel_hsv` rounds it, or
    chroma below `min_chroma`, tested without a division), 2 chromatic; hue only for
    chromatic pixels, else 0.

    Branch-free (every case computed, one selected) so that a loop over pixels vectorizes;
    a division by a zero chroma gives inf there, never selected. float32, not `pixel_hsv`'s
    float64: twice the pixels per AVX2 instruction (0.13 -> 0.06 ms a frame); int32, as
    AVX2 converts to int32 in one instruction and to int64 one lane at a time."""
    r = min(F32(255.0), max(F32(0.0), (y + F32(1.140) * dv) * g0))
    g = min(F32(255.0), max(F32(0.0), (y - F32(0.395) * du - F32(0.581) * dv) * g1))
    b = min(F32(255.0), max(F32(0.0), (y + F32(2.032) * du) * g2))
    mx = max(r, max(g, b))
    c = mx - min(r, min(g, b))
    inv = F32(1.0) / c
    h = (g - b) * inv if mx == r else ((F32(2.0) + (b - r) * inv) if mx == g
                                       else (F32(4.0) + (r - g) * inv))
    grey = (c + F32(0.5) < min_chroma) | (F32(255.0) * c < saturation_limit * mx)
    kind = 0 if mx + F32(0.5) < dark_value else (1 if grey else 2)
    return kind, (np.int32(h * F32(256.0 / 6.0) + F32(256.5)) & 255) if kind == 2 else 0
