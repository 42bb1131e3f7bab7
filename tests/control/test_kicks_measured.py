"""The kicks do in MuJoCo what the calibration says, and matches use those figures.

Each kick is shot at its window's centre and two opposite corners (`configs/motion_actions.toml`
windows, measured by `spqr gait calibrate` into `configs/motion_calibration.toml`).
"""

import math

import numpy as np
import pytest

from spqr.control.action_search import KickSpace
from spqr.control.actions import BallWindow, load_actions
from spqr.control.gait import load_gait
from spqr.control.mujoco.trials import WindowScan, kick_shot
from spqr.core import load_toml
from spqr.representations.motion import KickType
from spqr.sim.params import CALIBRATION, KickModel, SimParams

ACTIONS = load_actions()
MEASURED = load_toml(CALIBRATION)["kicks"]
NORMAL = load_gait("normal")


def placements(kick: str) -> list[tuple[float, float]]:
    w = ACTIONS["kick", kick].window
    inset = 0.2  # of the window's size: corners of the measured grid, not beyond it
    (x0, x1), (y0, y1) = w.x, w.y
    dx, dy = inset * (x1 - x0), inset * (y1 - y0)
    return [w.centre, (x0 + dx, y0 + dy), (x1 - dx, y1 - dy)]


@pytest.mark.parametrize("kick", [k.value for k in KickType])
def test_each_kick_connects_in_its_window_at_its_measured_speed_and_direction(kick):
    table = MEASURED[kick]
    for ball in placements(kick):
        shot = kick_shot(ACTIONS["kick", kick], ball, NORMAL)
        assert shot.hit and not shot.fell, (kick, ball)
        assert shot.speed == pytest.approx(table["speed"], abs=2 * table["speed_std"] + 100), ball
        error = math.remainder(shot.direction - table["direction"], math.tau)
        assert abs(error) < 1.5 * table["direction_std"] + math.radians(5), (kick, ball)


@pytest.mark.parametrize("kick", [k.value for k in KickType])
def test_the_calibrated_simulator_kicks_are_the_calibration_file(kick):
    model = SimParams.calibrated().kicks[kick]
    assert model == KickModel(**MEASURED[kick])


def test_the_centred_kicks_have_wide_windows_and_go_straight():
    for kick in ("forward", "short"):
        table = MEASURED[kick]
        assert table["y_min"] == -table["y_max"] and table["y_max"] - table["y_min"] >= 60.0
        assert abs(table["direction"]) < math.radians(2) and table["direction_std"] < math.radians(5)
    assert MEASURED["forward"]["speed"] > 1.2 * MEASURED["short"]["speed"]


def test_the_one_paw_kicks_mirror_each_other_and_are_the_fastest():
    left, right = MEASURED["forward_left"], MEASURED["forward_right"]
    assert left["direction"] == pytest.approx(-right["direction"])
    assert left["speed"] == pytest.approx(right["speed"]) and left["speed"] > MEASURED["forward"]["speed"]
    assert abs(left["direction"]) < math.radians(20) and left["y_min"] > 0.0


def test_side_kicks_send_the_ball_sideways_each_way():
    assert MEASURED["side_left"]["direction"] > math.radians(45)
    assert MEASURED["side_right"]["direction"] == pytest.approx(-MEASURED["side_left"]["direction"])


def test_window_is_the_largest_rectangle_of_fast_shots_with_one_direction():
    xs, ys = np.array([100.0, 110.0, 120.0, 130.0]), np.array([0.0, 10.0, 20.0])
    speed = np.array([[900, 900, 100], [900, 900, 900], [900, 900, 900], [0, 900, 900]], float)
    direction = np.zeros((4, 3))
    direction[:, 0] = -40.0  # the ball glances off one edge of the paw
    scan = WindowScan(xs, ys, speed, direction, np.zeros((4, 3), bool))
    assert scan.window(0.6, 30.0) == ((110.0, 130.0), (10.0, 20.0))
    assert scan.window(0.6, 60.0) == ((100.0, 120.0), (0.0, 10.0))
    assert scan.window(0.6, 60.0, containing=BallWindow((100.0, 100.0), (20.0, 20.0))) is None
    assert scan.window(0.6, 60.0, containing=BallWindow((120.0, 130.0), (10.0, 10.0))) == (
        (110.0, 130.0), (10.0, 20.0))
    assert WindowScan(xs, ys, speed, direction, np.ones((4, 3), bool)).window() is None


def test_a_symmetric_kick_search_keeps_the_right_legs_on_the_left_ones():
    short = ACTIONS["kick", "short"]
    space = KickSpace(short, symmetric=True)
    assert all(name[:2] not in ("rf", "rh") for _, name in space.slots)
    kick = space.decode(np.random.default_rng(2).random(space.size))
    for frame in kick.motion.frames[1:-1]:
        for name, angle in frame.joints.items():
            if name.startswith(("lf_", "lh_")):
                assert frame.joints["r" + name[1:]] == angle
