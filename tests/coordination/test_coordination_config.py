"""Coordination parameters: from team configs and configs/coordination*.toml, errors named."""

from pathlib import Path

import pytest

from spqr.coordination import CoordinationConfigError, coordination_params, load_channel, load_params
from spqr.coordination.ratelimit import RateLimit
from spqr.core import ConfigError


def test_parameters_come_from_the_team_config_table():
    params = coordination_params({"hysteresis": 500, "utility": {"turn_cost": 100}})
    assert params.hysteresis == 500 and params.utility.turn_cost == 100.0


@pytest.mark.parametrize("table, match", [
    ({"hysteresys": 1}, "unknown key 'hysteresys'"),
    ({"utility": {"turn": 1.0}}, "utility: unknown key 'turn'"),
    ({"order": ["goalkeeper", "striker", "striker", "supporter"]}, "exactly once"),
    ({"order": ["goalie"]}, "unknown role"),
    ({"timeout": 0.0}, "timeout: must be > 0"),
])
def test_bad_parameters_are_errors_that_name_the_key(table, match):
    with pytest.raises(ConfigError, match=match):
        coordination_params(table)


def test_config_errors_are_coordination_config_errors():
    with pytest.raises(CoordinationConfigError):
        coordination_params({"send_rate": -1.0})


def test_the_shipped_configs_load():
    configs = Path(__file__).resolve().parents[2] / "configs"
    assert load_params(configs / "coordination.toml") == coordination_params({})
    assert load_channel(configs / "coordination_lossy.toml").loss == 0.3


def test_the_rate_limit_keeps_the_average_and_allows_a_short_burst():
    limit = RateLimit(rate=15.0, burst=2.0)
    sent = sum(limit.allow(k / 30) for k in range(300))  # 10 s of 30 Hz frames
    assert 148 <= sent <= 152
    quiet = RateLimit(rate=1.0, burst=2.0)
    quiet.allow(0.0)
    assert quiet.allow(5.0) and quiet.allow(5.0) and not quiet.allow(5.0)
