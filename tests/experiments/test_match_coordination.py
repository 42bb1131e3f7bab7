"""A coordinated team in a match: roles over the simulated radio, recorded in the replay."""

from collections import Counter
from pathlib import Path

import pytest

from spqr.experiments.match import Match, MatchConfig
from spqr.representations.coordination import RoleAssignment
from spqr.representations.motion import MotionInfo, Posture

CONFIGS = Path(__file__).parents[2] / "configs"
LOSSY = CONFIGS / "coordination_lossy.toml"  # 30 % loss, independent, 100-300 ms delays
IDEAL = CONFIGS / "coordination_ideal.toml"  # the perfect radio


def all_able(match: Match) -> bool:
    return all(a.blackboard[MotionInfo].posture not in (Posture.FALLEN, Posture.PENALIZED)
               for a in match.agents[:4])


# The default radio (None: configs/coordination.toml) loses in bursts, 8 % of the time for
# 0.5 s at 90 %: the team then disagrees longer than under 30 % of independent loss (seed 5:
# consistent 84 % of the frames, against > 90 % for the other two).
@pytest.mark.parametrize("radio, share", [(IDEAL, 0.9), (LOSSY, 0.9), (None, 0.8)])
def test_every_role_is_held_once_and_all_robots_agree(radio, share):
    match = Match(MatchConfig(seed=5, half_duration=40.0, halves=1, radio=radio,
                              teams=("coordinated", "baseline")))
    consistent = frames = 0
    while not match.referee.finished:
        record = match.step()
        if record["game"]["phase"] != "playing" or not all_able(match):
            continue  # a fallen or penalized robot holds no role, by design
        frames += 1
        held = Counter(view.get("role") for view in record["robots"][:4])
        beliefs = {tuple(agent.blackboard[RoleAssignment].team_roles) for agent in match.agents[:4]}
        consistent += all(n == 1 for n in held.values()) and len(held) == 4 and len(beliefs) == 1
    assert match.network is not None and frames > 800
    assert consistent / frames > share  # transients after role changes are short


def test_baseline_teams_have_no_radio():
    assert Match(MatchConfig(seed=1, half_duration=1.0, halves=1)).network is None
