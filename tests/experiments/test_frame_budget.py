"""`spqr match --profile`: the frame budget times every stage of a real match."""

import math

from spqr.experiments.budget import FrameBudget, module_stage
from spqr.experiments.match import Match, MatchConfig
from spqr.robot.agent import build_manager


def test_each_spqr_module_counts_to_its_stage():
    stages = {m.name: module_stage(m) for m in build_manager("spqr", "camera").modules}
    assert stages == {"dynamic": "perception", "camera_matrix": "perception",
                      "object_perception": "perception", "monte_carlo": "localization",
                      "ball_filter": "ball", "role_assignment": "coordination",
                      "plan_behavior": "plans"}


def test_budget_of_an_oracle_match_covers_its_wall_time(tmp_path):
    match = Match(MatchConfig(seed=2, half_duration=3.0, halves=1, teams=("spqr", "baseline"),
                              out=tmp_path / "m.jsonl.gz"))
    budget = FrameBudget().attach(match)
    result = match.run()
    rows = {r.stage: r for r in budget.rows(result.frames, result.wall_seconds)}
    assert {"oracle", "localization", "ball", "coordination", "plans", "logging", "sim",
            "other"} <= set(rows)
    assert "render" not in rows and "perception" not in rows
    assert all(r.us_per_robot_frame > 0 for r in rows.values())
    assert math.isclose(sum(r.share for r in rows.values()), 1.0, rel_tol=1e-6)
    table = budget.to_dict(result.frames, result.wall_seconds)
    assert table["robots"] == 8 and table["frames"] == result.frames
    assert math.isclose(sum(table["us_per_robot_frame"].values()),
                        table["total_us_per_robot_frame"], rel_tol=0.01)


def test_camera_match_budget_has_render_and_perception():
    match = Match(MatchConfig(seed=2, half_duration=0.5, halves=1, perception="camera",
                              teams=("spqr", "baseline"), players_per_team=1))
    budget = FrameBudget().attach(match)
    result = match.run()
    rows = budget.rows(result.frames, result.wall_seconds)
    assert {"render", "perception", "localization"} <= {r.stage for r in rows}
    assert "oracle" not in {r.stage for r in rows}
    # on two sight threads the perception row is the phase's wall time, not the sum of the
    # threads' module times: the rows still add up to the match's wall time
    assert math.isclose(sum(r.share for r in rows), 1.0, rel_tol=1e-6)

