"""Runs and blobs: the union-find over runs finds the regions scipy's labelling finds."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from spqr.field import Color
from spqr.perception.blobs import find_blobs
from spqr.perception.blobs_reference import reference_regions
from spqr.perception.errors import PerceptionError
from spqr.representations.camera import COLOR_CODE
from spqr.representations.perception import Blobs

FIELDS = ("color", "area", "u_min", "u_max", "v_min", "v_max")


def assert_same_regions(classes):
    blobs = find_blobs(classes)
    ref = reference_regions(classes)
    assert len(blobs.regions) == len(ref)
    for name in FIELDS:
        np.testing.assert_array_equal(blobs.regions[name], ref[name], err_msg=name)
    np.testing.assert_allclose(blobs.regions["cu"], ref["cu"], atol=1e-3)
    np.testing.assert_allclose(blobs.regions["cv"], ref["cv"], atol=1e-3)
    return blobs


def test_regions_of_rendered_segmentations_match_scipy_labelling(constant_frames):
    for _, truth in constant_frames:
        assert_same_regions(truth.labels)


@given(arrays(np.uint8, st.tuples(st.integers(1, 12), st.integers(1, 15)),
              elements=st.integers(0, 8)))
def test_regions_match_scipy_labelling_on_any_image(classes):
    assert_same_regions(classes)


@given(arrays(np.uint8, st.tuples(st.integers(1, 6), st.sampled_from([8, 16, 40])),
              elements=st.sampled_from([0, 0, 0, 1, 8])))
def test_regions_match_scipy_labelling_when_runs_span_whole_words(classes):
    """Rows a multiple of 8 wide are scanned 8 pixels at a time: long runs cross words."""
    assert_same_regions(classes)


def test_each_region_owns_its_runs_and_pixels(constant_frames):
    _, truth = constant_frames[0]
    blobs = find_blobs(truth.labels)
    covered = np.zeros(truth.labels.shape, dtype=int)
    for i, region in enumerate(blobs.regions):
        runs = blobs.runs_of(i)
        assert (runs["region"] == i).all() and (runs["color"] == region["color"]).all()
        assert np.all(np.diff(runs["v"].astype(int) * 1000 + runs["u_start"]) > 0)  # raster order
        mask = blobs.mask_of(i)
        assert mask.sum() == region["area"]
        assert (truth.labels[mask] == region["color"]).all()
        covered += mask
    unknown = truth.labels == COLOR_CODE[Color.UNKNOWN]
    np.testing.assert_array_equal(covered, (~unknown).astype(int))  # each pixel once


def test_regions_are_sorted_by_colour_then_largest_first(constant_frames):
    blobs = find_blobs(constant_frames[0][1].labels)
    key = blobs.regions["color"].astype(np.int64) * 10**6 - blobs.regions["area"]
    assert np.all(np.diff(key) >= 0)
    ball = blobs.of_color(Color.ORANGE)
    assert len(ball) >= 1 and blobs.regions[ball[0]]["area"] > 20


def test_blobs_survive_a_replay_round_trip(constant_frames):
    blobs = find_blobs(constant_frames[0][1].labels)
    back = Blobs.from_dict(blobs.to_dict())
    assert back.regions.dtype == blobs.regions.dtype
    np.testing.assert_array_equal(back.regions, blobs.regions)
    np.testing.assert_array_equal(back.runs, blobs.runs)


@pytest.mark.parametrize("bad, problem", [
    (np.zeros((4, 5), np.int32), "dtype int32"),
    (np.zeros((4, 5, 3), np.uint8), "shape (4, 5, 3)"),
    (np.full((4, 5), 9, np.uint8), "code 9"),
    (np.pad(np.full((1, 1), 12, np.uint8), ((1, 0), (11, 4))), "code 12 at (u 11, v 1)"),
    ([[0, 1]], "numpy array"),
])
def test_bad_class_images_are_clear_errors(bad, problem):
    with pytest.raises(PerceptionError, match=problem.replace("(", r"\(").replace(")", r"\)")):
        find_blobs(bad)
