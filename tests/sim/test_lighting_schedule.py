"""Lighting schedules: timed steps and ramps of the lighting model, seeded random ones,
loaded from any lighting TOML with errors that name the file, the schedule and the field."""

import numpy as np
import pytest

from spqr.core.errors import ConfigError
from spqr.field import Color
from spqr.representations.camera import COLOR_CODE
from spqr.sim.camera import CameraRenderer
from spqr.sim.lighting_schedule import load_schedule, schedule_names

BODY, HEAD = np.array([[-600.0, 900.0, 2.19]]), np.array([[0.0, 0.0, 0.1]])

OUTSIDE = """
[camera]
gain = 1.0
gamma = 2.2

[schedule.lab_evening]
description = "a user's own schedule, in a file of their own"
base = {intensity = 900.0}
changes = [{at = 10.0, ramp = 20.0, intensity = 300.0}, {at = 40.0, gain = 0.5, gamma = 1.8}]
"""


def green_y(lighting, t: float) -> float:
    img, truth = CameraRenderer(lighting).render(BODY, np.zeros(1), HEAD, (9e3, 9e3), 0, t)
    return float(img.yuv[truth.labels == COLOR_CODE[Color.GREEN], 0].mean())


def write(tmp_path, text: str):
    path = tmp_path / "my_lighting.toml"
    path.write_text(text)
    return path


def test_every_project_schedule_loads_and_constant_never_changes():
    names = schedule_names()
    assert {"constant", "dimming", "half_off", "flicker", "warm", "cold", "combined"} <= set(names)
    for name in names:
        load_schedule(name)
    constant = load_schedule("constant")
    assert constant.schedule.values(0.0) == constant.schedule.values(179.0)


def test_a_ramp_moves_linearly_from_where_it_started_and_a_step_at_once(tmp_path):
    lighting = load_schedule(f"{write(tmp_path, OUTSIDE)}:lab_evening")
    values = lighting.schedule.values
    assert values(9.9)["intensity"] == 900.0
    assert values(20.0)["intensity"] == pytest.approx(600.0)
    assert values(30.0)["intensity"] == pytest.approx(300.0)
    assert values(39.9)["gain"] == 1.0 and values(40.0)["gain"] == 0.5


def test_a_schedule_from_a_file_outside_the_project_renders_its_changes(tmp_path):
    lighting = load_schedule(f"{write(tmp_path, OUTSIDE)}:lab_evening", seed=4)
    before, dimmed, gain_down = (green_y(lighting, t) for t in (5.0, 35.0, 45.0))
    assert dimmed < 0.75 * before  # a third of the light through gamma 2.2
    assert gain_down < dimmed      # the camera response is scheduled too


def test_dimming_darkens_the_image_gradually():
    lighting = load_schedule("dimming", seed=2)
    ys = [green_y(lighting, t) for t in (0.0, 60.0, 100.0, 160.0)]
    assert ys == sorted(ys, reverse=True) and ys[-1] < 0.7 * ys[0]


def test_random_schedules_are_drawn_deterministically_from_their_seed():
    a, b, c = (load_schedule("random", seed=s).schedule for s in (7, 7, 8))
    assert a.events() == b.events() and a.dark_side == b.dark_side
    assert a.events() != c.events()
    assert load_schedule("random:7", seed=99).schedule.events() == a.events()
    for t in np.linspace(0.0, 180.0, 19):
        assert a.values(t) == b.values(t)
    assert 2 <= len(a.changes) <= 5 and all(10.0 <= ch.at <= 170.0 for ch in a.changes)


@pytest.mark.parametrize(("text", "expected"), [
    ("[schedule.x]\nchanges = [{at = 5.0, intensity = -3.0}]",
     "schedule.x.changes[0].intensity: out of range"),
    ("[schedule.x]\nchanges = [{at = 5.0, brightness = 3.0}]",
     "schedule.x.changes[0].brightness: not a lighting parameter"),
    ("[schedule.x]\nchanges = [{ramp = 5.0, intensity = 3.0}]",
     "schedule.x.changes[0].at: expected a time"),
    ("[schedule.x]\nchanges = [{at = 5.0}]", "schedule.x.changes[0]: changes no parameter"),
    ("[schedule.x]\ndark_side = \"up\"", "schedule.x.dark_side: 'up' is not one of"),
    ("[schedule.x]\nwhen = 3", "schedule.x: unknown key 'when'"),
    ("[schedule.x]\nbase = {gamma = \"high\"}", "schedule.x.base.gamma: expected a number"),
    ("[schedule.y]\n", "no schedule 'x' (known: y, or random)"),
    ("[schedule.x\n", "not valid TOML"),
])
def test_a_bad_schedule_file_is_a_clear_error_naming_file_schedule_and_field(
        tmp_path, text, expected):
    path = write(tmp_path, text)
    with pytest.raises(ConfigError) as err:
        load_schedule(f"{path}:x")
    assert str(path) in str(err.value) and expected in str(err.value)


def test_a_missing_file_or_a_file_without_a_name_is_a_clear_error(tmp_path):
    with pytest.raises(ConfigError, match="no such config file"):
        load_schedule(f"{tmp_path}/none.toml:x")
    with pytest.raises(ConfigError, match="FILE.toml:NAME"):
        load_schedule(str(write(tmp_path, OUTSIDE)))


def test_a_match_light_is_a_scenario_or_else_a_schedule_and_a_bad_name_lists_both():
    from spqr.sim.lighting import Lighting
    from spqr.sim.lighting_schedule import ScheduledLighting, match_lighting

    assert isinstance(match_lighting("constant"), Lighting)       # a scenario before a schedule
    assert isinstance(match_lighting("sudden_drop"), Lighting)
    combined = match_lighting("combined", seed=4)
    assert isinstance(combined, ScheduledLighting) and combined.seed == 4
    assert combined.level(100.0) < 0.7 * combined.level(0.0)      # the light does change
    with pytest.raises(ConfigError, match=r"'dusk'.*scenarios: .*slow_dimming.*schedules: "
                                          r".*combined"):
        match_lighting("dusk")
