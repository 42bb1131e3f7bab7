"""Replays: gzip JSON Lines written frame by frame during a match, and read back."""

from spqr.replay.errors import ReplayError
from spqr.replay.reader import Replay, read_replay
from spqr.replay.writer import ReplayWriter

__all__ = ["Replay", "ReplayError", "ReplayWriter", "read_replay"]
