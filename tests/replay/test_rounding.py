"""`rounded` is Python's round(value, digits) on every element, to the last bit."""

import struct

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from spqr.replay.rounding import round_value, rounded


def bits(values: list[float]) -> list[bytes]:
    return [struct.pack("<d", v) for v in values]


@pytest.mark.parametrize("digits", [0, 1, 2, 3])
def test_halfway_decimals_and_their_neighbours_round_as_python_rounds(digits):
    rng = np.random.default_rng(170301)
    halves = (rng.integers(-10**6, 10**6, 20000) + 0.5) / 10**digits
    values = np.concatenate((halves, np.nextafter(halves, np.inf), np.nextafter(halves, -np.inf),
                             rng.uniform(-4.0, 4.0, 20000), rng.uniform(-0.01, 0.01, 5000)))
    assert bits(rounded(values, digits)) == bits([round(float(v), digits) for v in values])
    assert bits([round_value(v, digits) for v in values.tolist()]) == bits(
        [round(float(v), digits) for v in values])


def test_signed_zeros_huge_and_not_finite_values_as_python():
    values = np.array([0.0, -0.0, -0.004, 0.004, 2.675, 1e300, -1e300, 2.0**52, 2.0**53 + 2,
                       np.inf, -np.inf, 5e-324])
    assert bits(rounded(values, 2)) == bits([round(float(v), 2) for v in values])
    assert np.isnan(rounded(np.array([np.nan]), 2)[0])
    assert bits([round_value(v, 2) for v in values.tolist()]) == bits(
        [round(float(v), 2) for v in values])
    assert np.isnan(round_value(np.nan, 2))


def test_a_value_that_is_not_a_plain_float_rounds_as_round_rounds_it():
    for value in (0, -3, True, np.float64(2.675), np.float64(-0.125)):
        assert type(round_value(value, 2)) is type(round(value, 2))
        assert round_value(value, 2) == round(value, 2)


@settings(max_examples=300, deadline=None)
@given(st.lists(st.floats(allow_nan=False, width=64), max_size=40), st.integers(0, 6))
def test_any_floats(values, digits):
    assert bits(rounded(np.array(values, dtype=np.float64), digits)) == bits(
        [round(v, digits) for v in values])
    assert bits([round_value(v, digits) for v in values]) == bits(
        [round(v, digits) for v in values])


def test_digits_out_of_range_is_a_clear_error():
    with pytest.raises(ValueError, match="digits 16"):
        rounded(np.zeros(2), 16)
