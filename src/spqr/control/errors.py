"""Errors of the control package; messages name the gait, joint or file and the problem."""

from __future__ import annotations

try:  # the shared base lets `spqr` print any control error on one line, exit 2
    from spqr.core.errors import SpqrError as _Base
except ImportError:  # pragma: no cover - core not present yet
    _Base = Exception


class ControlError(_Base):
    """Base of every control error."""


class GaitConfigError(ControlError):
    """A motion config file is unreadable or names an unknown gait, key or joint."""


class UnreachableError(ControlError):
    """A foot or gaze target lies outside the leg's or head's workspace."""
