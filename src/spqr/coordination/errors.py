"""Errors of the coordination package: bad configs and messages that cannot be built."""

from spqr.core.errors import ConfigError, SpqrError


class CoordinationError(SpqrError):
    """A coordination component was used wrongly (a message that does not fit, a bad role)."""


class CoordinationConfigError(ConfigError):
    """A coordination config value is out of range; the message names the key."""
