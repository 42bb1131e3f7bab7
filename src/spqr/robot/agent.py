"""One robot: a blackboard, the module graph chosen by its team config, one cognition step."""

from __future__ import annotations

from collections.abc import Iterable

from spqr.core import Blackboard, ConfigError, Module, ModuleManager, Representation
from spqr.core.discovery import import_packages, load_entry_points
from spqr.representations.camera import CameraImage
from spqr.representations.coordination import TeamMessages
from spqr.representations.deliberation import PlanLogDirectory
from spqr.representations.game import GameState
from spqr.representations.modeling import FrameInfo, GroundTruthPose, PlayerIdentity
from spqr.representations.motion import JointAngles, MotionInfo, MotionRequest, OdometryData
from spqr.representations.percepts import BallPercept, LandmarkPercept, LinePercept, RobotPercept
from spqr.robot.team import TeamConfig, load_team

PERCEPTS: tuple[type[Representation], ...] = (BallPercept, LandmarkPercept, LinePercept,
                                              RobotPercept)
# What the body and the world put on every robot's blackboard each cognition frame: with
# oracle perception the percepts too; with camera perception the joint angles instead, and
# the team's [camera] modules make the percepts from the image.
BODY_INPUTS: tuple[type[Representation], ...] = (
    GameState, FrameInfo, PlayerIdentity, OdometryData, MotionInfo, GroundTruthPose,
    TeamMessages, CameraImage,
)
SENSOR_INPUTS = BODY_INPUTS + PERCEPTS
CAMERA_INPUTS = BODY_INPUTS + (JointAngles,)
SIGHT_INPUTS: tuple[type[Representation], ...] = (CameraImage, JointAngles)
"""What the sight modules (`sight_modules`) may read: the camera image and the joint angles."""
PERCEPTION_SOURCES = ("oracle", "camera")
DEFAULT_CAMERA_MODULES = {"segmentation": "color_table", "camera_matrix": "camera_matrix",
                          "objects": "object_perception"}
"""What sees for a team whose config has no [camera] table."""
# What whoever runs the robot may put on its blackboard once (a module reads it with `get`).
RUN_INPUTS: tuple[type[Representation], ...] = (PlanLogDirectory,)

# Packages whose import registers modules (each module registers itself by name).
MODULE_PACKAGES = ("spqr.modeling", "spqr.robot.baseline.modules", "spqr.coordination.modules",
                   "spqr.deliberation.soccer.module", "spqr.localization.module",
                   "spqr.perception.modules", "spqr.perception.percept_modules")


def register_modules(team: TeamConfig | None = None) -> None:
    """Import every source of modules: spqr's own packages, installed plug-ins (entry
    points of the group `spqr.modules`) and the team's `import = [...]`."""
    import_packages(MODULE_PACKAGES, "spqr.robot.agent.MODULE_PACKAGES")
    load_entry_points()
    if team is not None:
        team.import_modules()


def team_modules(config: TeamConfig, perception: str = "oracle") -> dict[str, str]:
    """The `[modules]` selection; with camera perception also the `[camera]` table's modules
    (or DEFAULT_CAMERA_MODULES when the team has none)."""
    if perception not in PERCEPTION_SOURCES:
        raise ConfigError(f"perception {perception!r}: expected one of "
                          f"{', '.join(PERCEPTION_SOURCES)}")
    if perception != "camera":
        return config.modules
    camera = config.camera if config.camera is not None else DEFAULT_CAMERA_MODULES
    if not camera:
        raise ConfigError(f"{config.path}: [camera] table empty")
    clash = sorted(set(camera) & set(config.modules))
    if clash:
        raise ConfigError(f"{config.path}: [camera] slot(s) {', '.join(clash)} also in [modules]")
    return config.modules | camera


def build_manager(team: str, perception: str = "oracle") -> ModuleManager:
    """The module graph of a team config (a name in spqr/robot/teams or a .toml path); with
    `camera` perception the percepts are made by its perception modules from the camera
    image and joint angles, not given."""
    config = load_team(team)
    register_modules(config)
    inputs = (CAMERA_INPUTS if perception == "camera" else SENSOR_INPUTS) + RUN_INPUTS
    return ModuleManager.from_selection(team_modules(config, perception), config.params, inputs,
                                        source=str(config.path))


def sight_modules(manager: ModuleManager) -> frozenset[Module]:
    """The modules that see: those that need nothing but the camera image, the joint angles
    and each other's outputs (segmentation, blobs, camera matrix, object percepts), and read
    no earlier frame. A robot's sight depends on nothing else of its stack or of any other
    robot, so a match may run every robot's at once, on several threads."""
    sight: set[Module] = set()
    made: set[type[Representation]] = set(SIGHT_INPUTS)
    grew = True
    while grew:
        grew = False
        for module in manager.order:
            if (module not in sight and module.requires and not module.uses
                    and set(module.requires) <= made):
                sight.add(module)
                made.update(module.provides)
                grew = True
    return frozenset(sight)


class Agent:
    """The robot stack of one player, stepped once per cognition frame."""

    def __init__(self, team: str, identity: PlayerIdentity, perception: str = "oracle") -> None:
        self.manager = build_manager(team, perception)
        self.blackboard = Blackboard()
        self.blackboard[PlayerIdentity] = identity
        self.sight = sight_modules(self.manager) if perception == "camera" else frozenset()
        self._thought = frozenset(self.manager.modules) - self.sight
        self._seen = False  # `see` ran this frame's sight modules

    def see(self, inputs: Iterable[Representation]) -> None:
        """Put this frame's sensor inputs on the blackboard and run the sight modules only;
        `think` then runs the others."""
        self.blackboard.update(inputs)
        self.manager.run(self.blackboard, self.sight)
        self._seen = True

    def think(self, inputs: Iterable[Representation]) -> MotionRequest:
        """Put this frame's sensor inputs on the blackboard, run every module (those `see`
        has not run this frame), return the request."""
        bb = self.blackboard
        bb.update(inputs)
        self.manager.run(bb, self._thought if self._seen else None)
        self._seen = False
        return bb[MotionRequest]
