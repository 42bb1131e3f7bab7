"""The dynamic colour segmentation (seed report §3.1): no calibration, a table per image.

`DynamicSegmenter(params).segment(yuv)` gathers the image's statistics, rebuilds the
dynamic table on the schedule of its parameters and classifies every pixel. Under the
`seed` preset it works as the AIBO afforded: statistics on a half-resolution image every 15
frames, expanded into a 128^3 colour table used until the next rebuild. Under `improved` it
rebuilds from every full-resolution frame, smooths the hue histogram over frames, balances
white from the white pixels it found and takes white against the carpet around each pixel.
"""

from __future__ import annotations

import numpy as np

from spqr.perception.color_table import ColorTable, lookup
from spqr.perception.dynamic_kernels import classify, feature_histograms, pixel_features
from spqr.perception.dynamic_params import DynamicParams
from spqr.perception.dynamic_table import (
    DynamicTable,
    Statistics,
    build_table,
    materialize,
    prototype_bins,
)
from spqr.perception.errors import check_yuv

DEFAULT_CARPET_Y = 95.0  # the carpet's Y under the nominal light, until one is seen
GAIN_LIMITS = (0.6, 1.6)  # a white balance beyond these is a misread, not a light


class DynamicSegmenter:
    """Stateful (schedule, smoothed hue histogram, white balance): one per robot camera."""

    def __init__(self, params: DynamicParams | None = None) -> None:
        self.params = params or DynamicParams()
        self.frame = 0
        self.table: DynamicTable | None = None
        self.color_table: ColorTable | None = None  # the seed schedule's expanded table
        self.stats = Statistics.empty()  # the statistics of the last rebuild
        self.hue_hist: np.ndarray | None = None  # the smoothed hue histogram clustered
        self.gains = np.ones(3)  # R, G, B white balance applied before HSV
        self.gains_used = self.gains  # those the last statistics (and classes) were made with
        self._pink_split = np.asarray(self.params.pink_split, np.float64)
        self._prototypes = prototype_bins(self.params)
        self._buffers = np.empty((2, 0, 0), np.uint8)  # hue and kind of every pixel

    @property
    def expands(self) -> bool:
        """The seed's schedule: a 128^3 table, rebuilt every `every` frames, used between."""
        return self.params.every > 1

    def segment(self, yuv: np.ndarray) -> np.ndarray:
        """H x W class codes of one YUV image (and one step of the schedule)."""
        check_yuv(yuv)
        yuv = np.ascontiguousarray(yuv)
        first = self.table is None
        rebuild = first or self.frame % self.params.every == 0
        self.frame += 1
        out = np.empty(yuv.shape[:2], dtype=np.uint8)
        keep = not self.expands
        if rebuild:
            self._rebuild(self._statistics(yuv, keep))
            if first and self.params.white_balance > 0:  # balance before the first table
                self.hue_hist = None
                self._rebuild(self._statistics(yuv, keep))
        if self.expands:
            lookup(yuv, self.color_table.cells, out)
            return out
        t, p = self.table, self.params
        hue, kind = self._buffers
        classify(hue, kind, yuv, self.gains_used, t.hue_class, t.white_ratio, t.green_y,
                 p.block, p.local_white, self._pink_split, out)
        return out

    def _statistics(self, yuv: np.ndarray, keep: bool) -> Statistics:
        """The histograms of every `stats_step`-th row and column; with `keep` every pixel's
        hue and kind stay in the buffers for `classify`, else only the sample's are made."""
        p, step = self.params, self.params.stats_step
        sample = yuv if keep or step == 1 else np.ascontiguousarray(yuv[::step, ::step])
        if self._buffers.shape[1:] != sample.shape[:2]:
            self._buffers = np.empty((2, *sample.shape[:2]), np.uint8)
        hue, kind = self._buffers
        self.gains_used = self.gains
        pixel_features(sample.reshape(-1), p.chroma_saturation, p.min_chroma, p.dark_value,
                       self.gains, hue.reshape(-1), kind.reshape(-1))
        if sample is yuv and step > 1:  # every pixel's features, the histograms of a sample
            sample, hue, kind = (np.ascontiguousarray(a[::step, ::step]) for a in (yuv, hue, kind))
        stats = self.stats
        feature_histograms(sample.reshape(-1), hue.reshape(-1), kind.reshape(-1), stats.hue,
                           stats.hue_y, stats.y, stats.y_uv)
        return stats

    def _rebuild(self, stats: Statistics) -> None:
        p = self.params
        if self.hue_hist is None or p.smoothing >= 1.0:
            self.hue_hist = stats.hue.copy()
        else:  # in place: the previous array is this segmenter's own
            self.hue_hist *= 1.0 - p.smoothing
            self.hue_hist += p.smoothing * stats.hue
        table = build_table(stats, p, self.hue_hist, self._prototypes)
        if table.green_y <= 0.0:  # no carpet in view: keep the last brightness reference
            table.green_y = self.table.green_y if self.table is not None else DEFAULT_CARPET_Y
            table.y_threshold = table.white_ratio * table.green_y
        self._balance(table.white_rgb)
        self.table, self.stats = table, stats
        if self.expands:
            self.color_table = materialize(table, p, self.gains_used)

    def _balance(self, white_rgb: np.ndarray) -> None:
        """Move the gains towards those that make the white pixels grey (in Python floats:
        numpy on three numbers cost more than the table)."""
        weight = self.params.white_balance
        rgb = white_rgb.tolist()
        if weight <= 0.0 or min(rgb) <= 1.0:
            return
        total, (lo, hi) = rgb[0] + rgb[1] + rgb[2], GAIN_LIMITS
        self.gains = np.array([(1.0 - weight) * gain + weight * min(hi, max(lo, total / (3.0 * c)))
                               for gain, c in zip(self.gains.tolist(), rgb, strict=True)])
