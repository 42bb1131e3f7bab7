"""What segmentation makes of a camera image: a colour class per pixel, then runs and blobs.

`SegmentedImage.classes` uses the codes of `spqr.representations.camera.COLOR_CLASSES`, the
same codes `PixelTruth.labels` uses, so a segmentation is scored against the truth by `==`.
`Blobs` holds the run-length encoding of that image and its connected regions (CMVision
style) as numpy structured arrays, built by `spqr.perception.blobs.find_blobs`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from spqr.core.representation import Representation
from spqr.field.model import Color
from spqr.representations.camera import COLOR_CLASSES, COLOR_CODE

RUN_DTYPE = np.dtype([
    ("v", np.int16),        # image row
    ("u_start", np.int16),  # first column of the run
    ("u_end", np.int16),    # one past its last column (the run covers [u_start, u_end))
    ("color", np.uint8),    # colour-class code
    ("region", np.int32),   # index of its region in Blobs.regions
])
"""One horizontal run of equal colour class."""

REGION_DTYPE = np.dtype([
    ("color", np.uint8),     # colour-class code
    ("area", np.int32),      # pixels
    ("u_min", np.int16), ("u_max", np.int16),  # bounding box, inclusive (pixels)
    ("v_min", np.int16), ("v_max", np.int16),
    ("cu", np.float32), ("cv", np.float32),    # centroid (pixel centres at i + 0.5)
    ("first_run", np.int32),  # its runs are Blobs.runs[first_run : first_run + run_count]
    ("run_count", np.int32),
])
"""One 4-connected region of one colour class."""

CONFIDENCE_SIZE = len(COLOR_CLASSES)


def _empty_classes() -> np.ndarray:
    return np.full((160, 208), COLOR_CODE[Color.UNKNOWN], dtype=np.uint8)


@dataclass(slots=True)
class SegmentedImage(Representation):
    """The colour class of every pixel (H x W uint8 codes into COLOR_CLASSES).

    `segmenter` names the module that made it (`color_table`, `dynamic`); `confidence` holds
    one value in 0..1 per colour class (same order), how sure the segmenter is of that class
    in this frame (1 for a fixed table, 0 for a class it could not place).
    """

    slot = "segmentation"  # [modules] segmentation = "<module providing SegmentedImage>"

    classes: np.ndarray = field(default_factory=_empty_classes)
    segmenter: str = ""
    time: float = 0.0
    confidence: np.ndarray = field(default_factory=lambda: np.zeros(CONFIDENCE_SIZE, np.float32))

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> SegmentedImage:
        return cls(np.asarray(data.get("classes", _empty_classes()), dtype=np.uint8),
                   str(data.get("segmenter", "")), float(data.get("time", 0.0)),
                   np.asarray(data.get("confidence", np.zeros(CONFIDENCE_SIZE)), np.float32))


def _structured(rows: Any, dtype: np.dtype) -> np.ndarray:
    """A structured array back from `tolist()` rows (a replay's JSON)."""
    return np.array([tuple(r) for r in rows], dtype=dtype)


@dataclass(slots=True)
class Blobs(Representation):
    """Runs and regions of a `SegmentedImage` (image `width` x `height` pixels).

    `runs` (RUN_DTYPE) are grouped by region, each region's runs in raster order;
    `regions` (REGION_DTYPE) are sorted by colour code, then by area, largest first. Classes
    listed in `skipped` (by default `unknown`) have no runs and no regions.
    """

    runs: np.ndarray = field(default_factory=lambda: np.zeros(0, RUN_DTYPE))
    regions: np.ndarray = field(default_factory=lambda: np.zeros(0, REGION_DTYPE))
    width: int = 208
    height: int = 160
    skipped: tuple[int, ...] = (COLOR_CODE[Color.UNKNOWN],)
    time: float = 0.0

    def of_color(self, color: Color | int) -> np.ndarray:
        """Indices into `regions` of one colour class, largest first."""
        code = COLOR_CODE[color] if isinstance(color, Color) else int(color)
        return (self.regions["color"] == code).nonzero()[0]  # flatnonzero's ravel: ~4 us

    def runs_of(self, region: int) -> np.ndarray:
        """The runs of one region (a view into `runs`)."""
        r = self.regions[region]
        return self.runs[r["first_run"]:r["first_run"] + r["run_count"]]

    def pixels_of(self, region: int) -> tuple[np.ndarray, np.ndarray]:
        """(u, v) integer coordinates of every pixel of one region."""
        runs = self.runs_of(region)
        lengths = (runs["u_end"] - runs["u_start"]).astype(np.int64)
        v = np.repeat(runs["v"].astype(np.int64), lengths)
        starts = np.repeat(runs["u_start"].astype(np.int64) - np.cumsum(lengths) + lengths, lengths)
        return starts + np.arange(int(lengths.sum())), v

    def mask_of(self, region: int) -> np.ndarray:
        """Boolean H x W mask of one region."""
        mask = np.zeros((self.height, self.width), dtype=bool)
        u, v = self.pixels_of(region)
        mask[v, u] = True
        return mask

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> Blobs:
        return cls(_structured(data.get("runs", []), RUN_DTYPE),
                   _structured(data.get("regions", []), REGION_DTYPE),
                   int(data.get("width", 208)), int(data.get("height", 160)),
                   tuple(int(c) for c in data.get("skipped", (COLOR_CODE[Color.UNKNOWN],))),
                   float(data.get("time", 0.0)))
