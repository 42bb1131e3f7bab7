"""Simulator parameters: hand-set defaults, the MuJoCo calibration, and override files."""

import pytest

from spqr.core import ConfigError, load_toml
from spqr.representations.motion import KickType
from spqr.sim.params import CALIBRATION, SimParams


def test_matches_walk_kick_and_block_as_measured_in_mujoco():
    measured = load_toml(CALIBRATION)
    params = SimParams.calibrated()
    for section in ("gaits", "kicks"):
        for name, table in measured[section].items():
            for key, value in table.items():
                assert getattr(getattr(params, section)[name], key) == pytest.approx(value)
    assert params.body.block_half_width == pytest.approx(measured["body"]["block_half_width"])
    assert set(measured["kicks"]) == {k.value for k in KickType}


def test_every_kick_type_has_a_hand_set_model_too():
    assert set(SimParams().kicks) == {k.value for k in KickType}


def test_an_override_file_goes_on_top_of_the_calibration(tmp_path):
    path = tmp_path / "fast.toml"
    path.write_text("[gaits.normal]\nmax_forward = 600\n[ball]\ndeceleration = 300\n")
    params = SimParams.load(path)
    assert params.gaits["normal"].max_forward == 600.0
    assert params.gaits["normal"].max_backward == SimParams.calibrated().gaits["normal"].max_backward
    assert params.ball.deceleration == 300.0


def test_bad_override_names_the_file_section_and_key(tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text("[gaits.normal]\nmax_fwd = 600\n")
    with pytest.raises(ConfigError, match=r"bad.toml: \[gaits.normal\]: unknown key 'max_fwd'"):
        SimParams.load(path)
    path.write_text("[kick]\n")
    with pytest.raises(ConfigError, match=r"bad.toml: unknown section \[kick\]"):
        SimParams.load(path)
