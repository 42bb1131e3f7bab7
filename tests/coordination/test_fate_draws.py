"""The compiled draws of a broadcast are the radio's counter-based hashes, word for word:
the in-process channel (one compiled call per broadcast) and a robot's UDP endpoint (one
link at a time, hashed in Python) must lose and delay the very same copies."""

import numpy as np
from hypothesis import given
from hypothesis import strategies as st

from spqr.coordination.channel import ChannelParams
from spqr.coordination.draws import FATE_COLUMNS, fate_draws, fate_row
from spqr.coordination.radio import Radio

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
        together = radio.fates(("red", 1), receivers, now)
        alone = Radio(radio.loss, radio.delay, radio.jitter, radio.reorder, radio.reorder_delay,
                      radio.duplicate, radio.seed)
        assert together == [(alone.copies(("red", 1), r, now), alone.arrivals(("red", 1), r, now))
                            for r in receivers]
        sent += sum(copies for copies, _ in together)
        arrived += sum(len(dues) for _, dues in together)
    links = 91 * len(receivers)
    assert links < sent < 1.5 * links and 0.5 * sent < arrived < 0.85 * sent  # dup 30 %, loss
