"""The four beacons: a pink blob stacked on or under a yellow or skyblue one.

Which colour is on top names the beacon (`Field.beacons`). The distance comes from the bands'
height in the image (their edges are at 200, 300 and 400 mm above the carpet, FIELD.md), from
the two edges not cut by the image border in the column through the bands; with only one
band whole, from the junction and that band's far edge; with both cut, from the apparent
width of the cylinder. When the camera rolls (a pan with the neck pitched) the beacon slants
in the image and a column cuts its bands at the wrong rows: then, when nothing cuts them, the
bands' centroids (at 250 and 350 mm, on the beacon's axis) give it. The blobs used here are
the bands, so the goal detector must not take them for a goal.
"""

from __future__ import annotations

import math
import operator
from dataclasses import dataclass

import numpy as np

from spqr.field import FIELD, Field
from spqr.field.model import Color
from spqr.perception.projection import Projection, polar
from spqr.representations.camera import COLOR_CODE
from spqr.representations.perception import REGION_DTYPE, Blobs
from spqr.representations.percepts import BeaconPercept

BAND_COLORS = (Color.YELLOW, Color.SKYBLUE)


@dataclass(frozen=True, slots=True)
class BeaconParams:
    min_area: int = 6  # px per band
    overlap: float = 0.5  # side by side: centres apart at most (1 - overlap) of the wider
    gap: float = 2.0  # px the centres may be farther apart than the bands' heights say ...
    gap_ratio: float = 0.25  # ... plus this share of them
    max_width_ratio: float = 2.5  # the wider band at most this many times the narrower
    whole_ratio: float = 0.6  # a band smaller than this share of the other is partly hidden
    max_slant: float = 0.1  # sin of the beacon's slant in the image up to which its band
    # edges in one column give its range; beyond it (a rolled camera), the bands' centroids


@dataclass(slots=True)
class BeaconSighting:
    """The percept, the two band regions (indices into Blobs.regions) and what cut the
    view (top, bottom, side: by the image border)."""

    percept: BeaconPercept
    regions: tuple[int, int]
    cut: tuple[bool, bool, bool]


def _image_up(projection: Projection, u: float, v: float) -> tuple[float, float]:
    """Unit image direction (du, dv) of the world's up at pixel (u, v): not straight up the
    image when the camera rolls (a pan with the neck pitched rolls it by up to ~15 deg)."""
    foot = projection.position + 2000.0 * np.array(projection.ray(u, v))
    pu, pv, _ = projection.to_pixel(np.array([foot, foot + np.array([0.0, 0.0, 100.0])]))
    du, dv = float(pu[1] - pu[0]), float(pv[1] - pv[0])
    norm = math.hypot(du, dv)
    return (du / norm, dv / norm) if norm > 1e-9 else (0.0, -1.0)


def _stacked(top: tuple, bottom: tuple, up: tuple[float, float], params: BeaconParams
             ) -> bool:
    """Whether region `top` sits right above region `bottom` (along the image's `up`) as
    the two bands of a beacon do: about one band height apart, side by side, alike wide.
    Regions as `_bands` tuples."""
    if not _alike_wide(top, bottom, params):
        return False
    h_top, h_bottom = top[3] - top[2] + 1, bottom[3] - bottom[2] + 1
    du, dv = top[4] - bottom[4], top[5] - bottom[5]
    along = du * up[0] + dv * up[1]
    across = abs(du * up[1] - dv * up[0])
    reach = 0.5 * (h_top + h_bottom) * (1.0 + params.gap_ratio) + params.gap
    w_top, w_bottom = top[1] - top[0] + 1, bottom[1] - bottom[0] + 1
    return (0.5 * min(h_top, h_bottom) <= along <= reach
            and across <= (1.0 - params.overlap) * max(w_top, w_bottom) + 1.0)


def _alike_wide(a: tuple, b: tuple, params: BeaconParams) -> bool:
    """Whether two bands are alike wide (what `_stacked` asks first, whatever `up` is)."""
    w_a, w_b = a[1] - a[0] + 1, b[1] - b[0] + 1
    return max(w_a, w_b) <= params.max_width_ratio * min(w_a, w_b)


def _bands(regions: np.ndarray, keys: list[int]) -> dict[int, tuple]:
    """(u_min, u_max, v_min, v_max, cu, cv, area) of each region, Python numbers: the pair
    search reads each band's fields many times, and one `tolist` costs less than a few
    field reads of a structured row (~0.2 us each)."""
    return dict(zip(keys, map(_BAND_FIELDS, regions[keys].tolist()), strict=True))


_BAND_FIELDS = operator.itemgetter(*(REGION_DTYPE.names.index(n) for n in (
    "u_min", "u_max", "v_min", "v_max", "cu", "cv", "area")))


def _pairs(blobs: Blobs, projection: Projection, params: BeaconParams) -> list[tuple[int, int]]:
    """(top, bottom) region pairs of pink with a goal colour, the biggest pinks first, each
    region used once."""
    regions = blobs.regions
    big = regions["area"] >= params.min_area
    pinks = [int(k) for k in blobs.of_color(Color.PINK) if big[k]]
    bands = [int(k) for c in BAND_COLORS for k in blobs.of_color(c) if big[k]]
    if not pinks or not bands:
        return []
    seen = _bands(regions, pinks + bands)
    used: set[int] = set()
    pairs = []
    for p in pinks:
        pink = seen[p]
        if not any(b not in used and _alike_wide(seen[b], pink, params) for b in bands):
            continue  # no band to stack with whatever the image's up (not worth a ray)
        up = _image_up(projection, pink[4], pink[5])
        options = [(b, p) for b in bands
                   if b not in used and _stacked(seen[b], pink, up, params)]
        options += [(p, b) for b in bands
                    if b not in used and _stacked(pink, seen[b], up, params)]
        if options:
            top, bottom = max(options, key=lambda tb: seen[tb[0]][6] + seen[tb[1]][6])
            used.add(top if top != p else bottom)
            pairs.append((top, bottom))
    return pairs


def _horizontal_range(projection: Projection, u: float, v_edges: tuple[float, float, float],
                      cut: tuple[bool, bool], low: float, high: float) -> float:
    """Horizontal distance from the camera by the band edges at rows v_edges (top, junction,
    bottom) of column u, heights low..high; inf when both bands are cut."""
    v_top, v_mid, v_bottom = v_edges
    mid = 0.5 * (low + high)
    if not cut[0] and not cut[1]:
        return projection.range_between(u, v_top, v_bottom, high, low)
    if not cut[1]:
        return projection.range_between(u, v_mid, v_bottom, mid, low)
    if not cut[0]:
        return projection.range_between(u, v_top, v_mid, high, mid)
    return math.inf


def _hidden(top: np.void, bottom: np.void, params: BeaconParams) -> tuple[bool, bool]:
    """Whether the top (bottom) band is partly hidden (behind a robot, say): the bands are
    alike, so one much smaller than the other has lost its far edge and shifted centroid."""
    a_top, a_bottom = float(top["area"]), float(bottom["area"])
    return (a_top < params.whole_ratio * a_bottom, a_bottom < params.whole_ratio * a_top)


def _by_centres(projection: Projection, top: np.void, bottom: np.void, low: float,
                high: float) -> float:
    """Horizontal distance from the camera by the two bands' centroids, at the bands'
    middle heights (the bands span low..high): they lie on the beacon's axis however the
    camera rolls, where a column through the bands' boxes cuts a slanted beacon at the
    wrong rows; inf when they are not apart."""
    quarter = 0.25 * (high - low)
    return projection.range_of_points((float(top["cu"]), float(top["cv"])),
                                      (float(bottom["cu"]), float(bottom["cv"])),
                                      high - quarter, low + quarter)


def _by_width(projection: Projection, u0: float, u1: float, v: float, radius: float) -> float:
    """Horizontal distance from the camera to a cylinder's axis from its apparent width."""
    a, b = projection.ray(u0, v), projection.ray(u1, v)
    half = 0.5 * math.acos(min(1.0, max(-1.0, a[0] * b[0] + a[1] * b[1] + a[2] * b[2])))
    return radius / math.sin(half) if half > 1e-6 else math.inf


def detect_beacons(blobs: Blobs, projection: Projection, params: BeaconParams = BeaconParams(),
                   field: Field = FIELD) -> list[BeaconSighting]:
    """The beacons in view, robot frame (distance 0 when the image cannot tell it)."""
    names = {(b.top, b.bottom): b for b in field.beacons}
    regions, color_of = blobs.regions, {COLOR_CODE[c]: c for c in Color}
    out = []
    for top, bottom in _pairs(blobs, projection, params):
        t, b = regions[top], regions[bottom]
        beacon = names.get((color_of[int(t["color"])], color_of[int(b["color"])]))
        if beacon is None:
            continue
        u0 = max(int(t["u_min"]), int(b["u_min"]))
        u1 = min(int(t["u_max"]), int(b["u_max"])) + 1
        u = 0.5 * (u0 + u1)
        v_mid = 0.5 * (int(t["v_max"]) + 1 + int(b["v_min"]))
        cut = (int(t["v_min"]) == 0, int(b["v_max"]) == blobs.height - 1,
               u0 == 0 or u1 == blobs.width)
        hidden = _hidden(t, b, params)
        up = _image_up(projection, u, v_mid)
        if any(cut) or any(hidden) or abs(up[0]) < params.max_slant:
            reach = _horizontal_range(projection, u, (float(t["v_min"]), v_mid,
                                                      float(b["v_max"]) + 1),
                                      (cut[0] or hidden[0], cut[1] or hidden[1]),
                                      beacon.band_bottom, beacon.band_top)
        else:
            reach = _by_centres(projection, t, b, beacon.band_bottom, beacon.band_top)
        reach += beacon.radius  # the edges seen are on the near side of the cylinder
        if not math.isfinite(reach) and not cut[2]:
            reach = _by_width(projection, u0, u1, v_mid, beacon.radius)
        known = math.isfinite(reach)
        x, y = projection.along_ray(u, v_mid, reach if known else 2000.0)
        distance, bearing = polar(float(x), float(y))
        pixels = float(b["v_max"]) + 1 - float(t["v_min"])
        confidence = (min(1.0, pixels / 12.0) * (0.5 if any(cut) else 1.0)
                      * (1.0 if known else 0.3))
        out.append(BeaconSighting(
            BeaconPercept(beacon.name, beacon.top, beacon.bottom, distance if known else 0.0,
                          bearing, confidence), (top, bottom), cut))
    return out
