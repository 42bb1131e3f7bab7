"""The skills' tuning: margins inside the kick windows, approach distances, the keeper's arc (mm, rad, s)."""

from __future__ import annotations

from dataclasses import dataclass

from spqr.skills.windows import CALIBRATION, kick_windows


@dataclass(frozen=True, slots=True)
class SkillParams:
    """Distances in mm, angles in rad; every behaviour module binds its `[params.X]` table
    to these."""

    approach_distance: float = 260.0  # ball centre to robot centre where the final approach starts
    # The kick windows come from this calibration file (`spqr.skills.windows`: measured in
    # MuJoCo, played by the simulator too); the margins keep each kick inside its window with
    # room for the body's drift until contact. The power kick is the one-paw kick of the paw
    # nearer the ball (forward_left / forward_right: x 110-160, y +-50..80, 1.07 m/s: kicked
    # at x 120-145 within 8 mm of y +-65). `centred_power` takes the centred chest kick
    # instead (forward: x 130-160, y -50..50, 0.92 m/s: kicked at x 138-155 within 30 mm of
    # the axis, like the short kick near the opponent goal; it scored 4.0 goals per 2 x 10 min
    # baseline match against 9.5 for the faster, less straight paw kicks, seeds 1-6).
    calibration: str = str(CALIBRATION)
    centred_power: bool = False
    paw_margin_near: float = 10.0  # mm inside a one-paw kick window's x_min
    paw_margin_far: float = 15.0  # mm inside its x_max
    paw_margin_side: float = 7.0  # mm inside its y_min and y_max
    centred_margin_near: float = 8.0  # the same for the centred kicks (forward, short)
    centred_margin_far: float = 5.0
    centred_margin_side: float = 20.0
    kick_memory: float = 1.5  # s: kick only at a ball seen this recently
    kick_alignment: float = 0.25  # heading error to the goal accepted for a kick
    approach_lateral: float = 60.0  # ball offset from the kicking line the final approach fixes
    keeper_radius: float = 350.0  # goalkeeper's arc around its goal centre
    keeper_clear_distance: float = 400.0  # ball this close to the keeper: clear it
    block_distance: float = 700.0  # a fast ball this close: block
    block_speed: float = 600.0  # mm/s towards the goal that counts as a shot
    box_margin: float = 220.0  # field players keep this far out of their own penalty area
    line_margin: float = 120.0  # and this far inside the field lines
    # The keeper's walk in play: the seed's goalkeeper pose (wide, low front legs; in MuJoCo it
    # steps sideways faster than the normal gait and its odometry drifts less), or "normal"
    # (the ablation).
    keeper_gait: str = "goalkeeper"
    # Active localization (`skills.head.glance`): while the pose is invalid, or no landmark
    # was seen for glance_blind s, the head sweeps the horizon for landmarks `lost_share` of
    # the time; while its deviation exceeds
    # glance_deviation it glances at a landmark for glance_time s every glance_period s;
    # never while a known ball is nearer than glance_ball_distance (the robot is playing it).
    glance_deviation: float = 120.0
    glance_period: float = 2.5
    glance_time: float = 0.5
    lost_share: float = 0.6
    glance_ball_distance: float = 600.0
    glance_blind: float = 3.0

    def __post_init__(self) -> None:
        """The calibration is read (and a bad one reported) when the team loads, not at the
        first kick."""
        kick_windows(self.calibration)


DEFAULT_SKILLS = SkillParams()
