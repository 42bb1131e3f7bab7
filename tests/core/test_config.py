"""Config errors name the file, the key and the problem."""

from dataclasses import dataclass

import pytest

from spqr.core import ConfigError, bind, load_toml


@dataclass(frozen=True, slots=True)
class Gait:
    speed: float = 300.0
    name: str = "normal"


def test_bind_accepts_ints_for_floats():
    assert bind(Gait, {"speed": 250}, "f.toml").speed == 250.0


def test_unknown_key_is_named_with_the_known_ones():
    with pytest.raises(ConfigError, match=r"f.toml \[gait\]: unknown key 'sped' \(known: name, speed\)"):
        bind(Gait, {"sped": 1.0}, "f.toml [gait]")


def test_wrong_type_is_named():
    with pytest.raises(ConfigError, match="f.toml.speed: expected float, got str 'fast'"):
        bind(Gait, {"speed": "fast"}, "f.toml")


def test_bad_toml_names_the_file(tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text("[modules\n")
    with pytest.raises(ConfigError, match="bad.toml: not valid TOML"):
        load_toml(path)
    with pytest.raises(ConfigError, match="no such config file"):
        load_toml(tmp_path / "missing.toml")
