"""Errors of replay reading and writing."""

from spqr.core.errors import SpqrError


class ReplayError(SpqrError):
    """A replay file is missing, unreadable, or not an spqr replay."""
