"""Oracle parameters: defaults, the exact mode and loading from TOML."""

import pytest

from spqr.core.errors import ConfigError
from spqr.sim.oracle_config import KINDS, OracleConfig, PerceptNoise


def test_defaults_are_honest_noise_misses_tails_ghosts_confusions():
    """The calibrated defaults (configs/oracle_calibration.toml, measured from the camera):
    every kind has noise, misses and a tail; some persist or come in bursts."""
    cfg = OracleConfig()
    for kind in KINDS:
        noise = getattr(cfg, kind)
        assert noise.distance_ratio > 0 and noise.bearing_sigma > 0
        assert 0 < max(noise.miss_near, noise.miss_far) < 1
        assert 0 < noise.outlier_share < 1
    assert any(getattr(cfg, k).correlation_time > 0 for k in KINDS)
    assert any(getattr(cfg, k).burst_fraction > 0 for k in KINDS)
    assert cfg.ball_false_positive_rate > 0
    assert cfg.persistent and cfg.confused and cfg.outliers


def test_ideal_oracle_is_the_old_one_independent_frames_and_no_confusions():
    ideal = OracleConfig.ideal()
    assert not ideal.persistent and not ideal.confused
    assert ideal.ball_false_positive_rate == 0.0
    assert ideal.ball == PerceptNoise(3500.0, 0.08, 0.02, 0.02, 0.4, 0.0, 0.0, 0.25)


def test_exact_mode_has_no_noise_and_no_misses_but_keeps_the_ranges():
    exact, default = OracleConfig.exact(), OracleConfig()
    for kind in KINDS:
        base = getattr(default, kind)
        assert getattr(exact, kind) == PerceptNoise(base.max_range, 0.0, 0.0, 0.0, 0.0, 0.0,
                                                    0.0, base.burst_length)
    assert exact.partial_power == 0.0 and not exact.persistent and not exact.confused


def test_toml_overrides_single_fields_and_keeps_the_other_defaults(tmp_path):
    path = tmp_path / "oracle.toml"
    path.write_text("[oracle]\nball_false_positive_rate = 0.01\n"
                    "[oracle.ball]\nmax_range = 3000\n")
    cfg = OracleConfig.load(path)
    assert cfg.ball_false_positive_rate == 0.01
    assert cfg.ball.max_range == 3000.0
    assert cfg.ball.distance_ratio == OracleConfig().ball.distance_ratio
    assert cfg.beacon == OracleConfig().beacon


def test_unknown_keys_are_errors_that_name_file_and_key(tmp_path):
    path = tmp_path / "oracle.toml"
    path.write_text("[oracle.ball]\nmax_rnage = 3000\n")
    with pytest.raises(ConfigError, match=r"oracle.toml.*max_rnage"):
        OracleConfig.load(path)
    path.write_text("[oracle]\nnoise = 1.0\n")
    with pytest.raises(ConfigError, match="noise"):
        OracleConfig.load(path)
    path.write_text("[oracle.lines]\nmax_range = 1.0\n")
    with pytest.raises(ConfigError, match="lines"):
        OracleConfig.load(path)


@pytest.mark.parametrize("text, key", [
    ("[oracle]\nred_as_ball = 1.5\n", "red_as_ball"),
    ("[oracle.ball]\nburst_fraction = 1.0\n", "burst_fraction"),
    ("[oracle.line]\ncorrelation_time = -0.1\n", "correlation_time"),
])
def test_out_of_range_rates_are_errors_that_name_the_key(tmp_path, text, key):
    path = tmp_path / "oracle.toml"
    path.write_text(text)
    with pytest.raises(ConfigError, match=rf"oracle.toml.*{key}"):
        OracleConfig.load(path)


def test_wrong_types_are_errors(tmp_path):
    path = tmp_path / "oracle.toml"
    path.write_text('[oracle.robot]\nmax_range = "far"\n')
    with pytest.raises(ConfigError, match="max_range"):
        OracleConfig.load(path)
