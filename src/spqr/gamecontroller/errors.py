"""Errors of GameController packet decoding."""

from spqr.core.errors import SpqrError


class PacketError(SpqrError):
    """A datagram that is not a valid RoboCupGameControlData packet of our version."""
