"""What a robot believes about itself and the ball, in its own team frame (DESIGN.md §4:
+x towards the opponent goal, +y left, mm, rad)."""

from __future__ import annotations

from dataclasses import dataclass

from spqr.core.representation import Representation
from spqr.representations.game import TeamColor


@dataclass(slots=True)
class PlayerIdentity(Representation):
    """Who this robot is: team colour and number (1 is the goalkeeper)."""

    team: TeamColor = TeamColor.RED
    number: int = 1

    @property
    def is_goalkeeper(self) -> bool:
        return self.number == 1


@dataclass(slots=True)
class FrameInfo(Representation):
    """The cognition frame: its index and simulator time (s)."""

    frame: int = 0
    time: float = 0.0


@dataclass(slots=True)
class RobotPose(Representation):
    """Pose estimate in the team frame; `deviation` is a 1-sigma position spread in mm."""

    x: float = 0.0
    y: float = 0.0
    theta: float = 0.0
    deviation: float = 0.0
    valid: bool = True


@dataclass(slots=True)
class BallModel(Representation):
    """Ball estimate in the team frame; `age` is seconds since it was last seen."""

    x: float = 0.0
    y: float = 0.0
    vx: float = 0.0
    vy: float = 0.0
    age: float = 1e6  # never seen: a large finite number keeps the replay valid JSON

    @property
    def known(self) -> bool:
        return self.age < 4.0


@dataclass(slots=True)
class GroundTruthPose(Representation):
    """The true pose in the team frame, which only a simulated robot can have.

    The baseline team plays with it; the SPQR stack never requires it (its localization
    provides `RobotPose`), but tests and benchmarks compare against it.
    """

    x: float = 0.0
    y: float = 0.0
    theta: float = 0.0
