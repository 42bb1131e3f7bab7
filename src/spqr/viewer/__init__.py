"""The local web viewer (`spqr view`): a small HTTP server on 127.0.0.1 and static pages that
draw a replay (match view), a plan log on its net (plan debugger), or a match as it runs
(live mode). Frames are served on demand so a 20-minute replay opens at once."""

from spqr.viewer.errors import ViewerError
from spqr.viewer.frames import ReplayFrames
from spqr.viewer.live import LiveFrames
from spqr.viewer.server import ViewerServer

__all__ = ["LiveFrames", "ReplayFrames", "ViewerError", "ViewerServer"]
