"""Field lines, the point helpers and expected landmarks in view."""

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from spqr.field import FIELD, Color, Pose2D

HL, HW = 2700.0, 1800.0


def _lines():
    return {ln.name: ln.segment for ln in FIELD.lines}


def _ends(seg):
    return {(seg.x1, seg.y1), (seg.x2, seg.y2)}


def test_every_line_is_25_wide_and_named_once():
    names = [ln.name for ln in FIELD.lines]
    assert len(names) == len(set(names)) == 11
    assert all(ln.width == 25.0 for ln in FIELD.lines)


def test_side_and_goal_lines_form_the_5400_by_3600_rectangle():
    lines = _lines()
    corners = {(sx * HL, sy * HW) for sx in (-1, 1) for sy in (-1, 1)}
    rect = ["side-left", "side-right", "goal-line-yellow", "goal-line-skyblue"]
    assert set().union(*(_ends(lines[n]) for n in rect)) == corners
    assert lines["side-left"].length == lines["side-right"].length == 5400.0
    assert lines["goal-line-yellow"].length == lines["goal-line-skyblue"].length == 3600.0


def test_halfway_line_crosses_the_field_at_x_zero():
    assert _ends(_lines()["halfway"]) == {(0.0, -HW), (0.0, HW)}


@pytest.mark.parametrize(("name", "sign"), [("yellow", -1), ("skyblue", 1)])
def test_penalty_box_lines_close_the_box_on_the_goal_line(name, sign):
    lines = _lines()
    front_x = sign * (HL - 650.0)
    assert _ends(lines[f"penalty-front-{name}"]) == {(front_x, -650.0), (front_x, 650.0)}
    sides = _ends(lines[f"penalty-left-{name}"]) | _ends(lines[f"penalty-right-{name}"])
    assert sides == {(sign * HL, 650.0), (front_x, 650.0), (sign * HL, -650.0),
                     (front_x, -650.0)}


def test_inside_field_is_the_playing_area_with_an_optional_margin():
    assert FIELD.inside_field(0.0, 0.0)
    assert FIELD.inside_field(HL, HW)
    assert not FIELD.inside_field(HL + 1.0, 0.0)
    assert not FIELD.inside_field(0.0, -HW - 1.0)
    assert FIELD.inside_field(HL + 50.0, 0.0, margin=100.0)
    assert not FIELD.inside_field(HL - 50.0, 0.0, margin=-100.0)


def test_nearest_line_names_the_line_and_its_distance():
    line, dist = FIELD.nearest_line(1000.0, 1700.0)
    assert line.name == "side-left" and dist == pytest.approx(100.0)
    line, dist = FIELD.nearest_line(2600.0, 0.0)
    assert line.name == "goal-line-skyblue" and dist == pytest.approx(100.0)
    line, dist = FIELD.nearest_line(-2000.0, 300.0)
    assert line.name == "penalty-front-yellow" and dist == pytest.approx(50.0)


def test_nearest_line_is_the_centre_circle_near_the_centre_spot():
    line, dist = FIELD.nearest_line(100.0, 100.0)
    assert line is None and dist == pytest.approx(180.0 - math.hypot(100.0, 100.0))


@settings(derandomize=True)
@given(st.floats(-3000, 3000), st.floats(-2000, 2000))
def test_nearest_line_distance_is_the_minimum_over_all_lines(x, y):
    _, dist = FIELD.nearest_line(x, y)
    every = [ln.segment.distance_to(x, y) for ln in FIELD.lines]
    every.append(abs(math.hypot(x, y) - FIELD.center_circle_radius))
    assert dist == pytest.approx(min(every))


def test_landmarks_in_view_from_the_centre_facing_the_skyblue_goal():
    seen = {name: (d, b) for name, d, b in FIELD.landmarks_in_view(Pose2D(0, 0, 0),
                                                                     math.radians(56.9))}
    assert set(seen) == {"skyblue-post-left", "skyblue-post-right"}
    d, b = seen["skyblue-post-left"]
    assert d == pytest.approx(math.hypot(2700, 400))
    assert b == pytest.approx(math.atan2(400, 2700))
    assert seen["skyblue-post-right"][1] == pytest.approx(-b)


def test_landmarks_in_view_facing_a_beacon_and_respecting_range():
    pose = Pose2D(1350.0, 0.0, math.pi / 2)
    seen = FIELD.landmarks_in_view(pose, math.radians(56.9))
    assert [name for name, _, _ in seen] == ["skyblue-pink"]
    assert seen[0][1] == pytest.approx(1950.0) and seen[0][2] == pytest.approx(0.0)
    assert FIELD.landmarks_in_view(pose, math.radians(56.9), max_range=1000.0) == []


def test_landmarks_in_view_names_both_goals_posts_by_colour():
    seen = FIELD.landmarks_in_view(Pose2D(0, 0, math.pi), math.radians(56.9))
    assert {name for name, _, _ in seen} == {"yellow-post-left", "yellow-post-right"}
    bearings = dict((name, b) for name, _, b in seen)
    assert bearings["yellow-post-left"] > 0 > bearings["yellow-post-right"]
    assert Color.YELLOW in FIELD.goals
