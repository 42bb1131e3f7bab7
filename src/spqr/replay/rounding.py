"""Python's `round(value, digits)` of a whole array at once, or of one float, to the same bits.

Replays record rounded floats (particle headings, say), and `round` with digits costs ~0.5-1
µs a value (a correctly rounded decimal conversion and back). The nearest multiple of 10^-digits
to a float x is k / 10^digits, k the integer nearest to the exact product x * 10^digits, and
the division is correctly rounded as `round`'s decimal parse is. The computed product differs
from the exact one by at most half an ulp, so the two round to different integers only when
the computed one lies exactly halfway between two: those values (and any too large or not
finite) go to `round` itself.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

EXACT_BELOW = 2.0**52  # |product| below this: its fraction is exact
SCALES = tuple(10.0**digits for digits in range(16))


@njit(cache=True)
def _nearest(values: np.ndarray, scale: float, out: np.ndarray) -> int:
    """out[i] = values[i] rounded to a multiple of 1 / scale, NaN where that is in doubt;
    returns how many are."""
    doubtful = 0
    for i in range(values.shape[0]):
        y = values[i] * scale
        if not abs(y) < EXACT_BELOW:
            out[i] = math.nan
            doubtful += 1
            continue
        k = np.floor(y)
        fraction = y - k
        if fraction == 0.5:
            out[i] = math.nan
            doubtful += 1
            continue
        if fraction > 0.5:
            k += 1.0
        out[i] = (k if k != 0.0 else math.copysign(0.0, y)) / scale  # round(-0.004, 2) is -0.0
    return doubtful


def rounded(values: np.ndarray, digits: int) -> list[float]:
    """[round(v, digits) for v in values], the same floats (signed zeros included)."""
    if not 0 <= digits <= 15:
        raise ValueError(f"rounded: digits {digits}: expected 0..15")
    values = np.ascontiguousarray(values, dtype=np.float64)
    out = np.empty_like(values)
    if _nearest(values, 10.0**digits, out) == 0:
        return out.tolist()
    result = out.tolist()
    for i in np.flatnonzero(np.isnan(out)).tolist():
        result[i] = round(float(values[i]), digits)
    return result


def round_value(value: float, digits: int) -> float:
    """round(value, digits), the same result (~0.28 against ~0.5 µs a call: a baseline frame
    rounds ~35 values of its records); what is not a plain float goes to `round` itself (an
    int stays an int, a numpy float rounds as numpy rounds)."""
    if type(value) is float:
        scale = SCALES[digits]
        y = value * scale
        if -EXACT_BELOW < y < EXACT_BELOW:
            k = math.floor(y)
            fraction = y - k
            if fraction != 0.5:
                if fraction > 0.5:
                    k += 1
                return k / scale if k else math.copysign(0.0, y)
    return round(value, digits)
