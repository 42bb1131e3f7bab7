"""`spqr ablate`: the rows of the seed's ideas, played as tournaments of the spqr team against
its ablated copy (one tiny match here: one 5 s half, seed 4)."""

import json
import subprocess
import sys

SPQR = [sys.executable, "-c", "from spqr.cli import app; app(prog_name='spqr')"]


def strict_json(constant: str) -> None:
    raise ValueError(f"{constant} is not JSON")


def test_ablate_plays_the_chosen_row_and_says_the_camera_rows_need_camera_perception(tmp_path):
    run = subprocess.run(SPQR + ["ablate", "--only", "team ball", "--only", "segmentation",
                                 "--seeds", "4..4", "--duration", "5", "--halves", "1",
                                 "--workers", "1", "--out", str(tmp_path), "--json"],
                         capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr[-3000:]
    rows = json.loads(run.stdout, parse_constant=strict_json)  # no NaN: strict JSON
    assert [r["idea"] for r in rows] == ["dynamic segmentation (changing light)",
                                         "dynamic segmentation (constant light)", "team ball"]
    assert [(r["config"], r["waits_for"]) for r in rows[:2]] == [
        ("spqr_color_table", "--perception camera")] * 2
    assert [r["lighting"] for r in rows[:2]] == ["combined", "constant"]
    played = rows[2]
    assert played["config"] == "ablations/spqr_no_team_ball" and played["matches"] == 1
    assert played["goal_difference"]["half_width"] is None   # one match: no interval
    match = json.loads((tmp_path / "spqr_no_team_ball" / "matches.jsonl").read_text())
    assert (match["seed"], match["red"], match["blue"]) == (4, "spqr", "ablations/spqr_no_team_ball")
    full = match["score"]["red"] - match["score"]["blue"]
    assert played["goal_difference"]["mean"] == full
    assert json.loads((tmp_path / "ablations.json").read_text()) == rows


def test_the_changing_light_row_renders_both_teams_under_its_schedule():
    from spqr.experiments.ablation import ABLATIONS, CHANGING_LIGHT
    from spqr.experiments.match import Match, MatchConfig
    from spqr.experiments.tournament import Tournament
    from spqr.sim.lighting_schedule import ScheduledLighting

    row = next(a for a in ABLATIONS if a.lighting == CHANGING_LIGHT)
    assert (row.config, row.needs, row.slug) == ("spqr_color_table", "camera",
                                                 "spqr_color_table-combined")
    assert not row.playable("oracle") and row.playable("camera")
    job = Tournament("spqr", row.config, (4, 5), 5.0, 1, "camera", row.lighting).job(5)
    assert (job.red, job.blue, job.lighting) == ("spqr_color_table", "spqr", CHANGING_LIGHT)
    match = Match(MatchConfig(seed=job.seed, half_duration=job.half_duration, halves=1,
                              teams=(job.red, job.blue), perception=job.perception,
                              lighting=job.lighting))
    light = match.camera.lighting
    assert isinstance(light, ScheduledLighting) and light.schedule.name == CHANGING_LIGHT
    assert light.level(100.0) < 0.7 * light.level(0.0)
