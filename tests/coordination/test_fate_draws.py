"""The compiled draws of a broadcast are the radio's counter-based hashes, word for word:
the in-process channel (one compiled call per broadcast) and a robot's UDP endpoint (one
link at a time, hashed in Python) must lose and delay the very same copies."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from spqr.coordination.channel import ChannelParams
from spqr.coordination.draws import FATE_COLUMNS, fate_draws, fate_row
from spqr.coordination.radio import Radio, outside_spells

WORDS = st.lists(st.integers(0, 2**64 - 1), min_size=1, max_size=8)


@given(WORDS, st.integers(0, 2**40))
def test_every_column_is_the_python_hash_chain(links, ms):
    draws = fate_draws(np.array(links, dtype=np.uint64), ms)
    assert draws.shape == (len(links), FATE_COLUMNS)
    assert draws.tolist() == [fate_row(link, ms) for link in links]


def test_a_broadcast_has_the_fates_of_its_links_asked_one_by_one():
    radio = ChannelParams(loss=0.3, delay=0.05, jitter=0.03, reorder=0.2, duplicate=0.3,
                          burst_fraction=0.2).radio(seed=4)
    receivers = tuple(("blue", n) for n in range(1, 5)) + (("red", 2), ("red", 3))
    sent = arrived = 0
    for ms in range(0, 3000, 33):
        now = ms / 1000.0
        copies, arrivals = radio.frame_fates(((("red", 1), receivers),), now)
        alone = Radio(radio.loss, radio.delay, radio.jitter, radio.reorder, radio.reorder_delay,
                      radio.duplicate, radio.seed)
        assert copies == [alone.copies(("red", 1), r, now) for r in receivers]
        assert arrivals == [(k, due) for k, r in enumerate(receivers)
                            for due in alone.arrivals(("red", 1), r, now)]
        sent += sum(copies)
        arrived += len(arrivals)
    links = 91 * len(receivers)
    assert links < sent < 1.5 * links and 0.5 * sent < arrived < 0.85 * sent  # dup 30 %, loss


@pytest.mark.parametrize("bursts", [0.0, 0.2])
def test_a_frame_of_broadcasts_has_the_fates_of_its_links_asked_one_by_one(bursts):
    """Several senders in one call, times going back as well as forward (a spell kept from
    one call must not answer for a time outside it)."""
    radio = ChannelParams(loss=0.1, delay=0.01, jitter=0.03, reorder=0.1, duplicate=0.2,
                          burst_fraction=bursts, burst_length=0.3).radio(seed=9)
    robots = [(team, n) for team in ("red", "blue") for n in range(1, 5)]
    frame = tuple((s, tuple(r for r in robots if r != s)) for s in robots[:5])
    times = np.random.default_rng(3).uniform(0.0, 20.0, 200).round(3).tolist()
    for now in sorted(times[:150]) + times[150:]:
        alone = Radio(radio.loss, radio.delay, radio.jitter, radio.reorder, radio.reorder_delay,
                      radio.duplicate, radio.seed)
        links = [(s, r) for s, receivers in frame for r in receivers]
        assert radio.frame_fates(frame, now) == (
            [alone.copies(s, r, now) for s, r in links],
            [(k, due) for k, (s, r) in enumerate(links) for due in alone.arrivals(s, r, now)])


def test_the_links_outside_their_spell_are_the_array_expressions():
    rng = np.random.default_rng(11)
    for _ in range(200):
        start = rng.choice([0.0, 1.0, 2.5], 12) + rng.uniform(0, 1, 12)
        end = start + rng.choice([0.0, 0.5, np.inf], 12)
        never, fresh = rng.uniform(size=12) < 0.2, rng.uniform(size=12) < 0.2  # as FrameLinks
        start[never], end[never], start[fresh], end[fresh] = -np.inf, np.inf, np.inf, -np.inf
        now = float(rng.uniform(-0.5, 4.0))
        assert outside_spells(start, end, now).tolist() == \
            np.flatnonzero((now < start) | (now >= end)).tolist()
