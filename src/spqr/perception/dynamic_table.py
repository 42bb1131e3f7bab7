"""The dynamic colour table: what one image's Y and hue distributions say each colour is.

From the statistics of an image (hue histogram of its chromatic pixels, Y histogram of its
achromatic ones, the carpet's Y), `build_table` clusters both distributions and maps
  - each hue cluster to the league colour whose prototype hue is nearest its peak (within
    a tolerance; else unknown): the hue ranges of the known colour set;
  - achromatic pixels to white when brighter than `ratio` x the carpet's Y (the valley
    under the brightest Y cluster sets the ratio), else unknown; dark pixels are unknown.
The table is this factorised form (a 256-entry hue lookup and two numbers), so it can be
rebuilt every frame; `materialize` expands it into a 128^3 `ColorTable` as the seed did.
"""

from __future__ import annotations

from dataclasses import dataclass

import numba
import numpy as np

from spqr.field.model import Color
from spqr.perception.color_table import CELLS, ColorTable
from spqr.perception.dynamic_params import DynamicParams
from spqr.perception.histogram_clusters import BINS, clusters
from spqr.perception.hsv import pixel_hsv
from spqr.representations.camera import COLOR_CLASSES, COLOR_CODE

GREEN, WHITE, UNKNOWN = COLOR_CODE[Color.GREEN], COLOR_CODE[Color.WHITE], COLOR_CODE[Color.UNKNOWN]
PINK, RED = COLOR_CODE[Color.PINK], COLOR_CODE[Color.RED]
ACHROMATIC = 255  # placeholder classes until the brightness rules decide: white or unknown,
RED_OR_PINK = 254  # red or pink (neighbours in hue; pink is brighter and more saturated)


@dataclass(slots=True)
class Statistics:
    """One image's distributions: hue histogram (chromatic pixels) with the sum of their Y
    per hue bin, and Y histogram of the achromatic pixels."""

    hue: np.ndarray  # (256,) float64 pixel counts
    hue_y: np.ndarray  # (256,) float64 sum of Y
    y: np.ndarray  # (256,) float64 pixel counts
    y_uv: np.ndarray  # (256, 2) float64 sums of U and V of the achromatic pixels per Y

    @classmethod
    def empty(cls) -> Statistics:
        return cls(np.zeros(BINS), np.zeros(BINS), np.zeros(BINS), np.zeros((BINS, 2)))


@dataclass(slots=True)
class DynamicTable:
    """Hue bin -> class code, the white ratio and the carpet's Y, confidence per class."""

    hue_class: np.ndarray  # (256,) uint8
    white_ratio: float
    green_y: float
    confidence: np.ndarray  # (len(COLOR_CLASSES),) float32
    hue_labels: np.ndarray  # (256,) int64 cluster of each hue bin (-1 none), for display
    y_labels: np.ndarray  # (256,) int64 cluster of each Y level (-1 none)
    y_threshold: float  # Y above which an achromatic pixel is white at green_y
    white_rgb: np.ndarray  # (3,) mean R, G, B of the white pixels (zeros when none)


@numba.njit(cache=True, nogil=True)
def _nearest(hue: int, hues: np.ndarray, codes: np.ndarray, tolerances: np.ndarray
             ) -> tuple[int, float]:
    """(class, distance / its tolerance) of the prototype nearest `hue`; unknown beyond
    its tolerance."""
    best, dist, tol = UNKNOWN, BINS, 1
    for k in range(hues.shape[0]):
        d = abs(hue - hues[k]) % BINS
        d = min(d, BINS - d)
        if d < dist:
            best, dist, tol = codes[k], d, tolerances[k]
    return (best if dist <= tol else UNKNOWN), dist / (tol + 1.0)


@numba.njit(cache=True, nogil=True)
def _nearest_bins(hues: np.ndarray, codes: np.ndarray, tolerances: np.ndarray,
                  classes: np.ndarray, offsets: np.ndarray) -> None:
    for b in range(BINS):
        classes[b], offsets[b] = _nearest(b, hues, codes, tolerances)


def prototype_bins(params: DynamicParams) -> tuple[np.ndarray, np.ndarray]:
    """(class, distance / tolerance) of the prototype nearest each hue bin (unknown beyond
    its tolerance): fixed by the parameters, so a segmenter computes it once."""
    names = sorted(params.prototypes)
    classes, offsets = np.empty(BINS, dtype=np.int64), np.empty(BINS)
    _nearest_bins(np.array([params.prototypes[n] for n in names], dtype=np.int64),
                  np.array([COLOR_CODE[Color(n)] for n in names], dtype=np.int64),
                  np.array([params.tolerances.get(n, params.hue_tolerance) for n in names],
                           dtype=np.int64), classes, offsets)
    return classes, offsets


@numba.njit(cache=True, nogil=True)
def hue_lookup(label: np.ndarray, peaks: np.ndarray, masses: np.ndarray,
               nearest: np.ndarray, offsets: np.ndarray, confidence_mass: float,
               out: np.ndarray, confidence: np.ndarray) -> None:
    """Hue bin -> class: nearest prototype, then each cluster's bins take its peak's class;
    confidence per class from the best cluster's mass and its peak's offset."""
    for b in range(BINS):
        code = nearest[b]
        out[b] = RED_OR_PINK if code == RED or code == PINK else code
    cluster_class = np.empty(peaks.shape[0], dtype=np.int64)
    for c in range(peaks.shape[0]):
        code = nearest[peaks[c]]
        cluster_class[c] = code
        if code != UNKNOWN:
            conf = min(1.0, masses[c] / confidence_mass) * (1.0 - offsets[peaks[c]])
            confidence[code] = max(confidence[code], conf)
    for b in range(BINS):
        if label[b] >= 0:
            code = cluster_class[label[b]]
            out[b] = RED_OR_PINK if code == RED or code == PINK else code


@numba.njit(cache=True, nogil=True)
def white_threshold(y_hist: np.ndarray, green_y: float, radius: int, min_mass: float,
                    ratio: float, lo: float, hi: float, confidence_mass: float
                    ) -> tuple[float, np.ndarray, float]:
    """(ratio, Y cluster of each level, confidence): the lower edge of the brightest Y
    cluster above the carpet, as a ratio to the carpet's Y, held within [lo, hi]."""
    label, peaks, masses = clusters(y_hist, radius, False, min_mass)
    confidence = 0.0
    top = -1
    for c in range(peaks.shape[0]):
        if peaks[c] >= lo * green_y:
            top = c
    if top >= 0 and green_y > 0:
        edge = 0
        while label[edge] != top:
            edge += 1
        ratio = min(hi, max(lo, edge / green_y))
        confidence = min(1.0, masses[top] / confidence_mass)
    return ratio, label, confidence


@numba.njit(cache=True, nogil=True)
def _build(hue_hist: np.ndarray, hue: np.ndarray, hue_y: np.ndarray, y_hist: np.ndarray,
           y_uv: np.ndarray, nearest: np.ndarray, offsets: np.ndarray, hue_radius: int,
           y_radius: int, min_mass: float, confidence_mass: float, ratio: float, lo: float,
           hi: float, hue_class: np.ndarray, confidence: np.ndarray, white_rgb: np.ndarray
           ) -> tuple[float, float, np.ndarray, np.ndarray]:
    """The table in one call: (ratio, carpet Y, hue clusters, Y clusters); fills
    hue_class, confidence and the white pixels' mean R, G, B."""
    label, peaks, masses = clusters(hue_hist, hue_radius, True, min_mass)
    hue_lookup(label, peaks, masses, nearest, offsets, confidence_mass, hue_class, confidence)
    count, total = 0.0, 0.0
    for b in range(BINS):
        if hue_class[b] == GREEN:
            count += hue[b]
            total += hue_y[b]
    green_y = total / count if count > 0 else 0.0
    ratio, y_label, white_conf = white_threshold(y_hist, green_y, y_radius, min_mass, ratio, lo,
                                                 hi, confidence_mass)
    confidence[WHITE] = white_conf
    confidence[UNKNOWN] = 1.0
    n, sy, su, sv = 0.0, 0.0, 0.0, 0.0
    for level in range(BINS):
        if level >= ratio * green_y:
            n += y_hist[level]
            sy += level * y_hist[level]
            su += y_uv[level, 0]
            sv += y_uv[level, 1]
    if n > 0:  # R, G, B are linear in Y, U, V: the mean colour from the mean Y, U, V
        y, du, dv = sy / n, su / n - 128.0, sv / n - 128.0
        white_rgb[0] = y + 1.140 * dv
        white_rgb[1] = y - 0.395 * du - 0.581 * dv
        white_rgb[2] = y + 2.032 * du
    return ratio, green_y, label, y_label


def build_table(stats: Statistics, params: DynamicParams, hue_hist: np.ndarray | None = None,
                prototypes: tuple[np.ndarray, np.ndarray] | None = None) -> DynamicTable:
    """Cluster the hue (`hue_hist`, default the image's own) and Y distributions and map the
    clusters to colour classes; the carpet's Y is the image's own. `prototypes` is
    `prototype_bins(params)`, given to skip building it again."""
    nearest, offsets = prototypes or prototype_bins(params)
    hue_class = np.empty(BINS, dtype=np.uint8)
    confidence = np.zeros(len(COLOR_CLASSES), dtype=np.float32)
    white_rgb = np.zeros(3)
    lo, hi = params.white_ratio_range
    ratio, green_y, label, y_label = _build(
        stats.hue if hue_hist is None else hue_hist, stats.hue, stats.hue_y, stats.y,
        stats.y_uv, nearest, offsets, params.hue_radius, params.y_radius,
        params.min_mass, params.confidence_mass, params.white_ratio, lo, hi, hue_class,
        confidence, white_rgb)
    return DynamicTable(hue_class, ratio, green_y, confidence, label, y_label, ratio * green_y,
                        white_rgb)


@numba.njit(cache=True, nogil=True)
def _materialize(hue_class: np.ndarray, chroma_saturation: int, min_chroma: int,
                 dark_value: int, gains: np.ndarray, ratio: float, green_y: float,
                 pink_split: np.ndarray, cells: np.ndarray) -> None:
    """Every cell's centre through the rules of `dynamic_kernels` (one carpet Y for all)."""
    for i in range(CELLS):
        y = 2 * i + 1
        brightness = y / green_y
        for j in range(CELLS):
            for k in range(CELLS):
                hue, sat, val, chroma = pixel_hsv(y, 2 * j + 1, 2 * k + 1, gains)
                if val < dark_value:
                    c = UNKNOWN
                elif sat < chroma_saturation or chroma < min_chroma:
                    c = WHITE if brightness >= ratio else UNKNOWN
                else:
                    c = hue_class[hue]
                    if c == RED_OR_PINK:
                        score = pink_split[0] * sat + pink_split[1] * brightness
                        c = PINK if score >= pink_split[2] else RED
                cells[i, j, k] = c


def materialize(table: DynamicTable, params: DynamicParams, gains: np.ndarray) -> ColorTable:
    """The 128^3 colour table of the dynamic table (the carpet's Y fixed at build time)."""
    cells = np.empty((CELLS,) * 3, dtype=np.uint8)
    _materialize(table.hue_class, params.chroma_saturation, params.min_chroma,
                 params.dark_value, gains, table.white_ratio, table.green_y,
                 np.asarray(params.pink_split, np.float64), cells)
    return ColorTable(cells)
