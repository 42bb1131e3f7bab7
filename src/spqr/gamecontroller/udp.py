"""GameController packets over UDP: a broadcaster (the referee's side) and a receiver (a
robot's side). Bound to 127.0.0.1 by default, as every spqr server is."""

from __future__ import annotations

import socket

from spqr.gamecontroller.data import PORT, decode, encode
from spqr.gamecontroller.errors import PacketError
from spqr.representations.game import GameState


class GameControlSender:
    """Sends the game state to one address (the loopback address by default)."""

    def __init__(self, host: str = "127.0.0.1", port: int = PORT) -> None:
        self.address = (host, port)
        self.socket = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)

    def send(self, state: GameState, team_numbers: tuple[int, int] = (1, 2)) -> None:
        self.socket.sendto(encode(state, team_numbers), self.address)

    def close(self) -> None:
        self.socket.close()


class GameControlReceiver:
    """Receives packets; bad ones are counted with their reason, never raised."""

    def __init__(self, host: str = "127.0.0.1", port: int = PORT) -> None:
        self.socket = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.socket.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        self.socket.bind((host, port))
        self.port = self.socket.getsockname()[1]
        self.rejected: list[str] = []

    def receive(self, timeout: float = 1.0) -> GameState | None:
        """The next valid state within `timeout` seconds, or None."""
        self.socket.settimeout(timeout)
        while True:
            try:
                packet, _ = self.socket.recvfrom(4096)
            except TimeoutError:
                return None
            try:
                return decode(packet)[0]
            except PacketError as err:
                self.rejected.append(str(err))

    def close(self) -> None:
        self.socket.close()
