"""Damaged PNML never crashes deeper inside: reading gives a plan or a PNPError, and a plan
that reads also compiles, verifies and runs or fails with a PNPError."""

from pathlib import Path

from hypothesis import given, settings
from hypothesis import strategies as st

from spqr.deliberation.pnp import Executor, Instant, PNPError, Registry, loads
from spqr.deliberation.pnp.verify import verify

DATA = Path(__file__).resolve().parents[1] / "data" / "pnp"
SOURCES = [(DATA / f"{name}.pnml").read_bytes() for name in
           ("sequence", "sensing", "interrupt", "iso_sequence", "weighted")]
FRAGMENTS = [b"<", b">", b"/", b'"', b"=", b" ", b"[", b"]", b"(", b")", b"0", b"-1", b"x",
             b".end", b".exec", b"goal(", b"<arc/>", b'source="p9"', b"&", b"Default,"]


@st.composite
def damaged(draw):
    data = bytearray(draw(st.sampled_from(SOURCES)))
    for _ in range(draw(st.integers(1, 4))):
        at = draw(st.integers(0, len(data)))
        if draw(st.booleans()):
            data[at:at] = draw(st.sampled_from(FRAGMENTS))
        else:
            del data[at:at + draw(st.integers(1, 12))]
    return bytes(data)


@settings(max_examples=150, deadline=None, derandomize=True)
@given(damaged())
def test_damaged_files_read_or_fail_with_a_pnp_error(data):
    try:
        net = loads(data, "damaged.pnml")
        verify(net, max_states=2000)
        Executor(net, Registry(default=Instant), {"ball_seen": True}).run(20)
    except PNPError as err:
        assert "\n" not in str(err)
