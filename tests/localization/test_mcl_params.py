"""Parameters: bound from the team TOML, and a bad value is a ConfigError that says which."""

from __future__ import annotations

import pytest

from spqr.core import ConfigError
from spqr.localization.params import MclParams
from spqr.robot.agent import build_manager


def team_file(tmp_path, params: str):
    path = tmp_path / "team.toml"
    path.write_text('[modules]\npose = "monte_carlo"\n\n[params.monte_carlo]\n' + params)
    return str(path)


def test_the_baseline_mcl_team_localizes_with_monte_carlo():
    manager = build_manager("baseline_mcl")
    assert "monte_carlo" in [m.name for m in manager.modules]
    assert "true_pose" not in [m.name for m in manager.modules]


def test_parameters_come_from_the_team_toml(tmp_path):
    manager = build_manager(team_file(tmp_path, "particles = 80\nline_rho_sigma = 90\n"))
    module = next(m for m in manager.modules if m.name == "monte_carlo")
    assert module.config.particles == 80 and module.config.line_rho_sigma == 90.0


@pytest.mark.parametrize("params, words", [
    ("particles = 3\n", "particles"),
    ("particlez = 100\n", "unknown key 'particlez'"),
    ("particles = 100.5\n", "particles: expected int"),
    ("beacon_bearing_sigma = 0\n", "beacon_bearing_sigma: must be > 0"),
    ("jitter_xy = -1.0\n", "jitter_xy: must be >= 0"),
    ("outlier = 1.5\n", "outlier: must be in [0, 1]"),
    ("alpha_slow = 0.5\nalpha_fast = 0.1\n", "alpha_slow"),
])
def test_a_bad_parameter_is_a_config_error_naming_it(tmp_path, params, words):
    with pytest.raises(ConfigError, match=words.replace("[", r"\[").replace("]", r"\]")):
        build_manager(team_file(tmp_path, params))


def test_defaults_are_valid():
    assert MclParams().particles == 150
