"""From surfaces to the ERS-7's YUV image: exposure under the illuminant, optional motion
blur, gamma, YUV encoding, saturation and sensor noise (`spqr.sim.lighting` has the model and
the layout of the light array).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from spqr.sim.lighting import (
    L_B,
    L_BLUR_U,
    L_BLUR_V,
    L_DARK,
    L_FRAME,
    L_GAIN,
    L_GX,
    L_GY,
    L_INTENSITY,
    L_INV_SOFT,
    L_NOISE_UV,
    L_NOISE_Y,
    L_NX,
    L_NY,
    L_R,
    L_SAT,
    L_SEED,
)

# splitmix64 constants (Steele et al. 2014): one 64-bit hash per pixel feeds its noise
GOLDEN = np.uint64(0x9E3779B97F4A7C15)
MIX1 = np.uint64(0xBF58476D1CE4E5B9)
MIX2 = np.uint64(0x94D049BB133111EB)
BYTE_LANES = np.uint64(0x00FF00FF00FF00FF)  # the low byte of each 16-bit lane
LANE = np.uint64(0xFFFF)
SUM4_STD = 147.80  # std of the sum of four uniform bytes
SUM2_STD = 104.51  # std of the sum of two


@njit(cache=True, inline='always')
def mix64(z: np.uint64) -> np.uint64:
    """The splitmix64 finaliser: a well-mixed 64-bit hash of z."""
    z = (z ^ (z >> np.uint64(30))) * MIX1
    z = (z ^ (z >> np.uint64(27))) * MIX2
    return z ^ (z >> np.uint64(31))


@njit(cache=True, inline='always')
def illuminance(x, y, intensity, gx, gy, dark, nx, ny, inv_soft, spots) -> float:
    """Illuminance relative to E_REF at a point (mm), `spqr.sim.lighting.illuminance` with
    the light array's entries passed as scalars (hoisted out of the pixel loop)."""
    ramp = max(0.05, 1.0 + gx * x + gy * y)
    s = min(1.0, max(0.0, 0.5 + (nx * x + ny * y) * inv_soft))
    e = intensity * ramp * (1.0 - (1.0 - dark) * s * s * (3.0 - 2.0 * s))
    for k in range(spots.shape[0]):
        ddx, ddy = x - spots[k, 0], y - spots[k, 1]
        if abs(ddx) < spots[k, 4] and abs(ddy) < spots[k, 4]:  # inside the spot's square
            q = max(0.0, 1.0 - (ddx * ddx + ddy * ddy) * spots[k, 2])
            e += spots[k, 3] * q * q
    return e


@njit(cache=True)
def expose(material, shade, hitx, hity, reflectance, light, spots, vignette, linear, j0, j1
           ) -> None:
    """Linear camera signal of rows [j0, j1): gain * reflectance * shading * illuminance *
    colour * vignette."""
    gain, intensity, gx, gy = light[L_GAIN], light[L_INTENSITY], light[L_GX], light[L_GY]
    dark, nx, ny, inv_soft = light[L_DARK], light[L_NX], light[L_NY], light[L_INV_SOFT]
    cr, cg, cb = light[L_R], light[L_R + 1], light[L_B]
    for j in range(j0, j1):
        for i in range(material.shape[1]):
            m = material[j, i]
            k = gain * shade[j, i] * illuminance(hitx[j, i], hity[j, i], intensity, gx, gy,
                                                 dark, nx, ny, inv_soft, spots)
            linear[j, i, 0] = reflectance[m, 0] * k * cr * vignette[j, i, 0]
            linear[j, i, 1] = reflectance[m, 1] * k * cg * vignette[j, i, 1]
            linear[j, i, 2] = reflectance[m, 2] * k * cb * vignette[j, i, 2]


@njit(cache=True)
def motion_blur(linear, light, out) -> None:
    """Average along the image motion (L_BLUR_U, L_BLUR_V px) during the exposure."""
    h, w = linear.shape[0], linear.shape[1]
    bu, bv = light[L_BLUR_U], light[L_BLUR_V]
    n = int(math.sqrt(bu * bu + bv * bv)) + 1
    for j in range(h):
        for i in range(w):
            for ch in range(3):
                out[j, i, ch] = 0.0
            for k in range(n):
                f = (k + 0.5) / n - 0.5
                ii = min(w - 1, max(0, int(i + 0.5 + f * bu)))
                jj = min(h - 1, max(0, int(j + 0.5 + f * bv)))
                for ch in range(3):
                    out[j, i, ch] += linear[jj, ii, ch] / n


@njit(cache=True, inline='always')
def byte_pair_sums(h: np.uint64) -> tuple[float, float, float]:
    """(sum of bytes 0-3, of bytes 4-5, of bytes 6-7) of h, each byte uniform 0..255: the
    neighbouring bytes added in 16-bit lanes at once (SWAR), exact integer sums."""
    pairs = (h & BYTE_LANES) + ((h >> np.uint64(8)) & BYTE_LANES)  # b0+b1, b2+b3, b4+b5, b6+b7
    low = (pairs & LANE) + ((pairs >> np.uint64(16)) & LANE)
    return float(low), float((pairs >> np.uint64(32)) & LANE), float(pairs >> np.uint64(48))


@njit(cache=True, inline='always')
def noise_key(light: np.ndarray) -> np.uint64:
    """The frame's hash key from the lighting seed and the frame number."""
    return mix64(np.uint64(int(light[L_SEED])) * GOLDEN + np.uint64(int(light[L_FRAME])))


@njit(cache=True, inline='always')
def encode_pixel(r, g, b, j, i, width, key, sat, noise_y, noise_uv, table, yuv) -> None:
    """Linear RGB of pixel (j, i) -> gamma (table over [0, 1]), BT.601 YUV as OpenCV, saturation, noise."""
    top = table.shape[0] - 1
    r = table[int(min(1.0, max(0.0, r)) * top + 0.5)]
    g = table[int(min(1.0, max(0.0, g)) * top + 0.5)]
    b = table[int(min(1.0, max(0.0, b)) * top + 0.5)]
    y = 0.299 * r + 0.587 * g + 0.114 * b
    u = 0.492 * sat * (b - y)
    v = 0.877 * sat * (r - y)
    y_sum, u_sum, v_sum = byte_pair_sums(mix64(key + np.uint64(j * width + i)))
    y += noise_y * (y_sum - 510.0)
    u += noise_uv * (u_sum - 255.0)
    v += noise_uv * (v_sum - 255.0)
    yuv[j, i, 0] = int(min(255.0, max(0.0, y)) + 0.5)
    yuv[j, i, 1] = int(min(255.0, max(0.0, u + 128.0)) + 0.5)
    yuv[j, i, 2] = int(min(255.0, max(0.0, v + 128.0)) + 0.5)


@njit(cache=True)
def encode(linear, material, light, table, material_label, yuv, labels, j0, j1) -> None:
    """The YUV image of a linear signal, and each pixel's colour-class label, rows [j0, j1)."""
    key = noise_key(light)
    sat, noise_y, noise_uv = light[L_SAT], light[L_NOISE_Y] / SUM4_STD, light[L_NOISE_UV] / SUM2_STD
    w = material.shape[1]
    for j in range(j0, j1):
        for i in range(w):
            encode_pixel(linear[j, i, 0], linear[j, i, 1], linear[j, i, 2], j, i, w, key, sat,
                         noise_y, noise_uv, table, yuv)
            labels[j, i] = material_label[material[j, i]]
