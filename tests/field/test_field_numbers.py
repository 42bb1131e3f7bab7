"""The field model against the tables of shared/FIELD.md, number by number."""

import math

import pytest

from spqr.field import FIELD, Color

# (attribute, FIELD.md value in mm)
FIELD_TABLE = [
    ("length", 5400.0),
    ("width", 3600.0),
    ("carpet_length", 6000.0),
    ("carpet_width", 4000.0),
    ("line_width", 25.0),
    ("goal_width", 800.0),
    ("goal_depth", 300.0),
    ("goal_height", 300.0),
    ("penalty_area_width", 1300.0),
    ("penalty_area_depth", 650.0),
    ("center_circle_radius", 360.0 / 2),
    ("beacon_x", 1350.0),
    ("beacon_y", 1950.0),
    ("dropin_from_goal_line", 400.0),
    ("dropin_from_side_line", 1000.0),
    ("ball_radius", 84.0 / 2),
]


@pytest.mark.parametrize(("name", "value"), FIELD_TABLE)
def test_field_number_matches_field_md(name, value):
    assert getattr(FIELD, name) == value


def test_carpet_extends_300_beyond_goal_lines_and_200_beyond_side_lines():
    assert FIELD.carpet.x_max - FIELD.playing_area.x_max == 300.0
    assert FIELD.playing_area.x_min - FIELD.carpet.x_min == 300.0
    assert FIELD.carpet.y_max - FIELD.playing_area.y_max == 200.0
    assert FIELD.playing_area.y_min - FIELD.carpet.y_min == 200.0


# FIELD.md beacon table: position -> (top band, bottom band)
BEACON_TABLE = {
    (1350.0, 1950.0): (Color.SKYBLUE, Color.PINK),
    (1350.0, -1950.0): (Color.PINK, Color.SKYBLUE),
    (-1350.0, 1950.0): (Color.YELLOW, Color.PINK),
    (-1350.0, -1950.0): (Color.PINK, Color.YELLOW),
}


def test_beacons_match_the_colour_table():
    assert {(b.x, b.y): (b.top, b.bottom) for b in FIELD.beacons} == BEACON_TABLE


def test_beacon_names_are_unique_and_spell_top_then_bottom():
    names = [b.name for b in FIELD.beacons]
    assert len(set(names)) == 4
    for b in FIELD.beacons:
        assert b.name == f"{b.top.value}-{b.bottom.value}"


def test_beacon_rule_left_carries_nearer_goal_colour_on_top_right_carries_pink():
    for b in FIELD.beacons:
        nearer_goal = Color.SKYBLUE if b.x > 0 else Color.YELLOW
        if b.y > 0:  # left, looking from the yellow goal towards the skyblue goal
            assert (b.top, b.bottom) == (nearer_goal, Color.PINK)
        else:
            assert (b.top, b.bottom) == (Color.PINK, nearer_goal)


def test_beacon_cylinders_stand_150_outside_the_side_line_with_bands_200_to_400():
    for b in FIELD.beacons:
        assert abs(b.y) - FIELD.half_width == 150.0
        assert b.radius * 2 == 100.0
        assert (b.band_bottom, b.band_top) == (200.0, 400.0)
        assert (b.band_bottom + b.band_top) / 2 == 300.0


def test_yellow_goal_at_minus_x_skyblue_goal_at_plus_x():
    yellow, skyblue = FIELD.goals[Color.YELLOW], FIELD.goals[Color.SKYBLUE]
    assert (yellow.line_x, skyblue.line_x) == (-2700.0, 2700.0)
    assert (yellow.sign, skyblue.sign) == (-1, 1)
    for goal in (yellow, skyblue):
        assert (goal.width, goal.depth, goal.height) == (800.0, 300.0, 300.0)
        assert goal.center == (goal.line_x, 0.0)


def test_goal_posts_are_400_either_side_of_the_centre_left_as_seen_from_the_field():
    skyblue, yellow = FIELD.goals[Color.SKYBLUE], FIELD.goals[Color.YELLOW]
    # Looking at the skyblue goal (+x) from the field, left is +y; at the yellow goal, -y.
    assert skyblue.posts == ((2700.0, 400.0), (2700.0, -400.0))
    assert yellow.posts == ((-2700.0, -400.0), (-2700.0, 400.0))


def test_goal_interior_lies_behind_the_goal_line():
    for goal in FIELD.goals.values():
        box = goal.interior
        assert box.x_max - box.x_min == 300.0 and box.y_max - box.y_min == 800.0
        assert box.contains(goal.line_x + goal.sign * 150.0, 0.0)
        assert not box.contains(goal.line_x - goal.sign * 150.0, 0.0)


@pytest.mark.parametrize("color", [Color.YELLOW, Color.SKYBLUE])
def test_penalty_area_is_1300_wide_650_deep_against_its_goal_line(color):
    box, goal = FIELD.penalty_area(color), FIELD.goals[color]
    assert (box.y_min, box.y_max) == (-650.0, 650.0)
    assert box.x_max - box.x_min == 650.0
    assert goal.line_x in (box.x_min, box.x_max)
    assert box.contains(goal.line_x - goal.sign * 300.0, 0.0)


def test_throw_in_points_are_400_from_a_goal_line_and_1000_from_a_side_line():
    points = FIELD.throw_in_points
    assert len(set(points)) == 4
    for x, y in points:
        assert FIELD.half_length - abs(x) == 400.0
        assert FIELD.half_width - abs(y) == 1000.0
    assert {(math.copysign(1, x), math.copysign(1, y)) for x, y in points} == {
        (1, 1), (1, -1), (-1, 1), (-1, -1)}
