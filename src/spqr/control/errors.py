"""Errors of the control package; messages name the gait, joint or file and the problem."""

from __future__ import annotations

from spqr.core.errors import ConfigError, SpqrError


class ControlError(SpqrError):
    """Base of every control error (the CLI prints it on one line, exit 2)."""


class GaitConfigError(ControlError, ConfigError):
    """A motion config names an unknown gait, key, joint or action, or has a bad value."""


class UnreachableError(ControlError):
    """A foot or gaze target lies outside the leg's or head's workspace."""
