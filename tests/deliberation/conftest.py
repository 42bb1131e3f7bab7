"""Shared fixtures for the Petri Net Plans tests: the PNML plans under tests/data/pnp."""

from pathlib import Path

import pytest

DATA = Path(__file__).resolve().parents[1] / "data" / "pnp"


@pytest.fixture
def data() -> Path:
    return DATA
