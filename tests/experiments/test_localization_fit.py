"""The observation sigmas fitted to camera perception: the committed fit is what the fitting
code gives on the committed measurement, and it is what the filter runs with."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from spqr.core.config import load_toml
from spqr.experiments import localization_fit as lf
from spqr.localization.params import MclParams


def test_the_committed_fit_is_what_the_committed_measurement_gives():
    fitted = load_toml(lf.FITTED)["params"]["monte_carlo"]
    assert lf.fit(load_toml(lf.MEASURED)) == fitted


def test_the_filter_defaults_are_the_committed_fit():
    fitted = load_toml(lf.FITTED)["params"]["monte_carlo"]
    defaults = dataclasses.asdict(MclParams())
    assert {k: defaults[k] for k in fitted} == fitted
    assert set(fitted) >= {"beacon_bearing_sigma", "post_side_swap", "line_rho_sigma",
                           "line_endpoint_ratio", "line_theta_sigma", "line_theta_growth"}


def test_refit_writes_the_table_it_returns(tmp_path):
    out = tmp_path / "fit.toml"
    table = lf.write_fit(load_toml(lf.MEASURED), out)
    assert load_toml(out)["params"]["monte_carlo"] == table


@given(st.floats(lf.MIN_RHO, 150.0), st.floats(0.01, 0.15))
def test_the_line_fit_recovers_the_widening_of_rho_with_distance(base, ratio):
    d = np.array([300.0, 800.0, 1300.0, 1800.0, 2500.0])
    bands = {"distance": d.tolist(), "rho_sigma": np.hypot(base, ratio * d).tolist(),
             "theta_sigma": np.hypot(0.02, 1e-4 * d).tolist(), "count": [100, 200, 300, 300, 500]}
    rho0, fitted_ratio, theta0, growth = lf.fit_lines(bands)
    assert rho0 == pytest.approx(base, rel=1e-3, abs=0.5)
    assert fitted_ratio == pytest.approx(ratio, rel=1e-3)
    assert (theta0, growth) == (pytest.approx(0.02, rel=1e-3), pytest.approx(1e-4, rel=1e-3))


def test_marker_sigmas_are_not_sharper_than_the_particles_resolve():
    measured = load_toml(lf.MEASURED)
    sharp = {**measured, "beacon_bearing": {**measured["beacon_bearing"], "robust_sigma": 1e-4}}
    assert lf.fit(sharp)["beacon_bearing_sigma"] == lf.FLOOR["beacon_bearing_sigma"]


def test_the_line_rho_sigma_is_not_sharper_than_the_particles_resolve():
    d = np.array([400.0, 750.0, 1300.0, 1700.0, 2500.0])
    bands = {"distance": d.tolist(), "rho_sigma": (0.04 * d).tolist(),
             "theta_sigma": np.hypot(0.02, 1e-4 * d).tolist(), "count": [100, 200, 300, 300, 500]}
    rho0, ratio, _, _ = lf.fit_lines(bands)
    assert rho0 == lf.MIN_RHO
    assert ratio == pytest.approx(0.04, rel=1e-3)
