"""docs/guide.md's walk-throughs, run as written: the module file and the team files are
taken from the guide's code blocks (`# file: ...`), then checked and played."""

import re
from pathlib import Path

import pytest
from typer.testing import CliRunner

from spqr.cli import app
from spqr.experiments.match import Match, MatchConfig
from spqr.representations.modeling import BallModel
from spqr.robot.agent import build_manager

GUIDE = Path(__file__).parents[2] / "docs" / "guide.md"
BLOCK = re.compile(r"```(?:python|toml)\n# file: (\S+)\n(.*?)```", re.S)


@pytest.fixture(scope="module")
def walkthrough(tmp_path_factory) -> Path:
    """The guide's files, written where it says (a package folder beside the team files)."""
    root = tmp_path_factory.mktemp("guide")
    files = dict(BLOCK.findall(GUIDE.read_text(encoding="utf-8")))
    assert set(files) == {"my_team/modules.py", "my_team.toml", "coordinated_mcl.toml"}
    for name, text in files.items():
        (root / name).parent.mkdir(parents=True, exist_ok=True)
        (root / name).write_text(text)
    return root


def test_the_new_module_fills_the_ball_slot_with_the_teams_parameters(walkthrough):
    manager = build_manager(str(walkthrough / "my_team.toml"))
    ball = next(m for m in manager.modules if m.name == "last_seen_ball")
    assert ball.params.smoothing == 0.3
    assert [m.name for m in manager.order] == ["true_pose", "last_seen_ball", "baseline_behavior"]


def test_the_modules_command_shows_it_and_its_parameters(walkthrough):
    team = str(walkthrough / "my_team.toml")
    graph = CliRunner().invoke(app, ["modules", "--team", team])
    assert graph.exit_code == 0
    assert "last_seen_ball: requires BallPercept, RobotPose, FrameInfo; provides BallModel" in graph.output
    params = CliRunner().invoke(app, ["modules", "--team", team, "--params"])
    assert "smoothing = 0.3  # default 0.0" in params.output


def test_the_new_team_plays_a_match_with_its_module(walkthrough):
    kicks = touches = 0
    for seed in (1, 2):    # the guide's command plays 60 s
        config = MatchConfig(seed=seed, half_duration=60.0, halves=1, players_per_team=2,
                             teams=(str(walkthrough / "my_team.toml"), "baseline"))
        match = Match(config)
        result = match.run()
        assert match.agents[1].manager.providers[BallModel].name == "last_seen_ball"
        assert result.frames > 60.0 * 30
        kicks += int(result.stats.kicks[:2].sum())
        touches += int(result.stats.touches[:2].sum())   # a kick is a touch too
    # the red robots find the ball with the new model: they reach it, play it and kick it.
    # Two robots, seeds 1-5, 60 s each, measured 5/4/1/2/3 kicks and 6/8/3/3/5 touches; the
    # bounds are about half of seeds 1 + 2 (9 kicks, 14 touches). The former 20 s of seed 2
    # had one kick, lost at b8dacde (body sway on, which the hand-set oracle counted twice)
    # and back with the measured oracle (fba6fa4): too few to tell a regression from chance
    assert kicks >= 4 and touches >= 7


def test_the_new_team_of_shipped_modules_plays_with_its_own_localization(walkthrough):
    config = MatchConfig(seed=2, half_duration=5.0, halves=1, players_per_team=2,
                         teams=(str(walkthrough / "coordinated_mcl.toml"), "baseline"))
    rows = Match(config).run().stats.rows()
    assert all(r["loc_error_mm"] is not None and r["truth"] == [] for r in rows[:2])
    assert all(r["role"] for r in rows[:2])
