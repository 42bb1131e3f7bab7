"""A goal seen as a one-column sliver at either image border is a goal, not a crash.

A camera-perception match stopped on an IndexError: the columns just inside a post's edge
ran past the image's last column when the goal blob was one column wide at the border.
"""

import numpy as np
import pytest

from spqr.field.model import Color
from spqr.perception.blobs import find_blobs
from spqr.perception.goals import detect_goal
from spqr.perception.projection import Projection
from spqr.representations.camera import COLOR_CODE

HEIGHT, WIDTH = 160, 208


@pytest.mark.parametrize("column", [0, WIDTH - 1], ids=["left border", "right border"])
def test_a_goal_sliver_at_the_border_is_an_incomplete_goal(column):
    classes = np.full((HEIGHT, WIDTH), COLOR_CODE[Color.GREEN], dtype=np.uint8)
    classes[:40] = COLOR_CODE[Color.UNKNOWN]
    classes[50:110, column] = COLOR_CODE[Color.YELLOW]
    sighting = detect_goal(classes, find_blobs(classes), Projection.from_joints(0.0, 0.0, 0.0),
                           Color.YELLOW)
    assert sighting is not None and sighting.goal.color is Color.YELLOW
    assert not sighting.goal.complete
    # the border cuts the sliver's outer side: only its inner edge can be a post
    assert len(sighting.posts) <= 1
