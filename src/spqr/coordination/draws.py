"""Counter-based random draws: uniforms as a pure function of integer words (SplitMix64).

The radio's impairments must be the same whichever process draws them (the in-process channel,
a robot process's UDP endpoint, the simulator counting what a robot must have heard), so a
packet's fate cannot come from a stream whose state depends on what was drawn before. Each
draw hashes (match seed, link, send time in ms, purpose) instead.
"""

from __future__ import annotations

import zlib
from collections.abc import Hashable
from functools import lru_cache

import numpy as np
from numba import njit

MASK = (1 << 64) - 1
GOLDEN = 0x9E3779B97F4A7C15
_TO_UNIT = 2.0 ** -32


def mix(x: int) -> int:
    """SplitMix64's finaliser: a bijection of 64-bit words that scatters every input bit."""
    x = (x + GOLDEN) & MASK
    x = ((x ^ (x >> 30)) * 0xBF58476D1CE4E5B9) & MASK
    x = ((x ^ (x >> 27)) * 0x94D049BB133111EB) & MASK
    return x ^ (x >> 31)


@lru_cache(maxsize=4096)
def key_word(key: Hashable) -> int:
    """A 64-bit word for a robot or link key, the same in every process (Python's `hash` of a
    string is salted per process; the CRC of its repr is not)."""
    text = repr(key).encode()
    return mix(zlib.crc32(text) | (zlib.adler32(text) << 32))


def word(*parts: int) -> int:
    """One 64-bit word from several (seed, link, counter...)."""
    return extend(0, *parts)


def extend(h: int, *parts: int) -> int:
    """`word(*prefix, *parts)` from `h = word(*prefix)`: a prefix that stays (seed, link)
    is hashed once."""
    for p in parts:
        h = mix(h ^ (p & MASK))
    return h


def halves(h: int) -> tuple[float, float]:
    """Two uniforms in [0, 1) from one word (32 bits each)."""
    return (h >> 32) * _TO_UNIT, (h & 0xFFFFFFFF) * _TO_UNIT


FATE_COLUMNS = 7
"""A packet's fate draws on one link: the duplicate draw, then (loss, jitter, reorder) of
copies 0 and 1."""


def fate_row(link_word: int, ms: int) -> list[float]:
    """Every uniform the radio may need for a packet sent at `ms` on a link whose
    `word(seed, link, FATE)` is `link_word`: base = extend(link, ms); the duplicate draw
    halves(extend(base, 7))[1]; copy c's loss and jitter halves(word(base, c)), its reorder
    halves(word(that))[0]. `fate_draws` is the same for many links in one compiled call."""
    base = extend(link_word, ms)
    row = [halves(extend(base, 7))[1]]
    for copy in range(2):
        h = word(base, copy)
        row += [*halves(h), halves(word(h))[0]]
    return row


_GOLDEN64, _MUL1, _MUL2 = np.uint64(GOLDEN), np.uint64(0xBF58476D1CE4E5B9), np.uint64(0x94D049BB133111EB)
_LOW32 = np.uint64(0xFFFFFFFF)


@njit(cache=True)
def _mix64(x: np.uint64) -> np.uint64:
    """`mix` on numba's wrapping uint64 arithmetic (the same words)."""
    x = x + _GOLDEN64
    x = (x ^ (x >> np.uint64(30))) * _MUL1
    x = (x ^ (x >> np.uint64(27))) * _MUL2
    return x ^ (x >> np.uint64(31))


@njit(cache=True)
def fate_draws(link_words: np.ndarray, ms: int) -> np.ndarray:
    """`fate_row` of every link of a broadcast (its link words), one row each: the same
    words on numba's wrapping uint64 arithmetic."""
    out = np.empty((link_words.shape[0], FATE_COLUMNS))
    for i in range(link_words.shape[0]):
        base = _mix64(link_words[i] ^ np.uint64(ms))
        out[i, 0] = (_mix64(base ^ np.uint64(7)) & _LOW32) * _TO_UNIT
        mixed = _mix64(base)
        for copy in range(2):
            h = _mix64(mixed ^ np.uint64(copy))
            out[i, 1 + 3 * copy] = (h >> np.uint64(32)) * _TO_UNIT
            out[i, 2 + 3 * copy] = (h & _LOW32) * _TO_UNIT
            out[i, 3 + 3 * copy] = (_mix64(h) >> np.uint64(32)) * _TO_UNIT
    return out
