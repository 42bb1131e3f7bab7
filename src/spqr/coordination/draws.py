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
