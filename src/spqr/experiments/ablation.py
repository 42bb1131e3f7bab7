"""The ablations of the seed's ideas: the spqr team against itself with one idea switched off
per row; an idea's worth is the full team's goal difference against that copy, in goals per
match with its 95 % interval.

Each switched-off team is a team config of its own (`spqr/robot/teams/ablations/*.toml`,
`extends = "spqr"` plus one parameter or module; the segmentation rows play
`spqr_color_table`, the Variable Lighting Challenge's baseline), so `spqr match --teams`
plays it too and `spqr modules --team` shows what changed. The segmentation rows are about
seeing: they need camera perception (`spqr ablate --perception camera`).
"""

from __future__ import annotations

from dataclasses import dataclass

FULL_TEAM = "spqr"
CAMERA = "camera"
CHANGING_LIGHT = "combined"  # configs/lighting.toml: dimming, a bank off, warm, flicker, gain


@dataclass(frozen=True, slots=True)
class Ablation:
    """One row: `idea` replaced by `instead`, played by team `config` under `lighting`;
    `needs` a percept source (camera: the row is about seeing, oracle percepts cannot
    play it)."""

    idea: str
    instead: str
    config: str
    needs: str | None = None
    lighting: str = "constant"

    @property
    def slug(self) -> str:
        """Folder name of the row's tournament: its config's name (and its light)."""
        name = self.config.rsplit("/", 1)[-1]
        return name if self.lighting == "constant" else f"{name}-{self.lighting}"

    def playable(self, perception: str) -> bool:
        return self.needs is None or self.needs == perception


ABLATIONS: tuple[Ablation, ...] = (
    Ablation("dynamic segmentation (changing light)", "colour table calibrated under constant "
             f"light, played under the changing-light schedule '{CHANGING_LIGHT}'",
             "spqr_color_table", CAMERA, CHANGING_LIGHT),
    Ablation("dynamic segmentation (constant light)", "colour table calibrated under constant "
             "light, played under constant light", "spqr_color_table", CAMERA),
    Ablation("sensor resetting", "off", "ablations/spqr_no_resetting"),
    Ablation("goalkeeper pose", "normal gait", "ablations/spqr_normal_keeper_gait"),
    Ablation("dynamic roles", "fixed roles", "ablations/spqr_fixed_roles"),
    Ablation("Petri Net Plans", "the baseline's hand-written behaviour",
             "ablations/spqr_no_plans"),
    Ablation("team ball", "off", "ablations/spqr_no_team_ball"),
)


def select(names: list[str] | None) -> list[Ablation]:
    """The rows whose idea or config contains one of `names` (all rows without names)."""
    from spqr.experiments.errors import TournamentError

    if not names:
        return list(ABLATIONS)
    rows = [a for a in ABLATIONS
            if any(n.lower() in a.idea.lower() or n in a.config for n in names)]
    if not rows:
        known = "; ".join(a.idea for a in ABLATIONS)
        raise TournamentError(f"--only {', '.join(names)}: no ablation matches (known: {known})")
    return rows
