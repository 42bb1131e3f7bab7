"""RoboCupGameControlData: encode/decode and a UDP sender and receiver (port 3838)."""

from spqr.gamecontroller.data import PORT, RETURN_PORT, SIZE, decode, encode
from spqr.gamecontroller.errors import PacketError
from spqr.gamecontroller.udp import GameControlReceiver, GameControlSender

__all__ = ["PORT", "RETURN_PORT", "SIZE", "GameControlReceiver", "GameControlSender",
           "PacketError", "decode", "encode"]
