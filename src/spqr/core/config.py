"""TOML config loading with errors that name the file, the key and the problem."""

from __future__ import annotations

import dataclasses
import math
import tomllib
from collections.abc import Callable
from pathlib import Path
from typing import Any, TypeVar

from spqr.core.errors import ConfigError

C = TypeVar("C")

# The repository's configs/ (DESIGN.md §2), beside src/: found from a source checkout or an
# editable install, which is how spqr is installed (`make`).
CONFIG_DIR = Path(__file__).resolve().parents[3] / "configs"


def load_toml(path: str | Path) -> dict[str, Any]:
    path = Path(path)
    try:
        with path.open("rb") as f:
            return tomllib.load(f)
    except FileNotFoundError:
        raise ConfigError(f"{path}: no such config file") from None
    except tomllib.TOMLDecodeError as err:
        raise ConfigError(f"{path}: not valid TOML: {err}") from None


def bind(cls: type[C], table: dict[str, Any], where: str) -> C:
    """Build dataclass `cls` from a TOML table; unknown keys and wrong types are errors."""
    fields = {f.name: f for f in dataclasses.fields(cls)}  # type: ignore[arg-type]
    for key in table:
        if key not in fields:
            raise ConfigError(f"{where}: unknown key {key!r} (known: {', '.join(sorted(fields))})")
    values = {}
    for key, value in table.items():
        default = fields[key].default
        if isinstance(default, float) and isinstance(value, int) and not isinstance(value, bool):
            value = float(value)
        typed = default is not dataclasses.MISSING and default is not None
        if typed and not isinstance(value, type(default)):
            raise ConfigError(
                f"{where}.{key}: expected {type(default).__name__}, got {type(value).__name__} "
                f"{value!r}"
            )
        values[key] = value
    return cls(**values)


def toml_value(v: object, number: Callable[[float], float]) -> str:
    """One TOML value: strings, booleans, ints, lists of them, floats through `number`
    (rounding; nan when not finite)."""
    if isinstance(v, str):
        return f'"{v}"'
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, list | tuple):
        return "[" + ", ".join(toml_value(x, number) for x in v) + "]"
    if isinstance(v, int) or type(v).__name__.startswith("int"):
        return str(int(v))
    return repr(number(float(v))) if math.isfinite(float(v)) else "nan"

