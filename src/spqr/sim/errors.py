"""Errors of the simulator."""

from spqr.core.errors import SpqrError


class SimError(SpqrError):
    """A bad simulator request or setup (unknown robot, gait, scenario)."""
