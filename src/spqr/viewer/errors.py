"""Errors of the viewer: a replay, plan log or port it cannot use, named with the problem."""

from spqr.core.errors import SpqrError


class ViewerError(SpqrError):
    """The viewer cannot open what it was given (a file, a port); the message says what to do."""
