"""The whole stack from pixels (issue 18, Done when 1): `spqr match --perception camera` with
the spqr team (its [camera] table: dynamic segmentation) keeper and striker against the
baseline keeper, one short seeded half. The spqr team localizes on what its cameras see and
scores, and the summary and the replay say how each robot saw."""

import json
import subprocess
import sys

import pytest

from spqr.replay import read_replay

SEED = 1801  # a development seed
# s of play: the goal came after ~22 s of a 40 s half with the filter of 1c92f2f, after
# ~49 s with the heavy-tailed filter of the next localization change (the match plays
# differently); ~62 s CPU for the 3 camera robots
HALF = 60
# benchmarks/localization.py's accuracy run, camera source: the spqr team's mean MCL
# position error while playing, 62.0 mm on fresh held-out seeds 150163-150168 (one 30 s half
# each, 780f433 + the goal detector's cut sides of 7af7fc4;
# benchmarks/results/localization_camera.json; 77.3 mm on seeds 150145-150150 before it);
# the test allows twice it: rerun it and tighten this.
CAMERA_BENCHMARK_MM = 62.0
SPQR, BASELINE = ("red 1", "red 2"), ("blue 1",)


@pytest.fixture(scope="module")
def played(tmp_path_factory) -> tuple[dict, object]:
    out = tmp_path_factory.mktemp("camera") / "camera.jsonl.gz"
    run = subprocess.run(
        [sys.executable, "-m", "spqr.cli", "match", "--seed", str(SEED), "--duration", str(HALF),
         "--halves", "1", "--teams", "spqr", "baseline", "--players", "2", "1",
         "--perception", "camera", "--out", str(out), "--json"],
        capture_output=True, text=True, timeout=1200)
    assert run.returncode == 0, run.stderr
    return json.loads(run.stdout), read_replay(out)


def test_spqr_team_scores_from_its_own_sight(played):
    summary, replay = played
    assert summary["score"]["red"] >= 1
    goals = [e["detail"] for f in replay.frames for e in f["events"] if e["kind"] == "goal"]
    assert any(g.startswith("red scores by red") for g in goals), goals


def test_spqr_team_localizes_within_twice_the_benchmark_error(played):
    """Mean over the spqr robots of each one's mean position error over its frames of play."""
    summary, _ = played
    errors = [r["loc_error_mm"] for r in summary["robots"] if r["robot"] in SPQR]
    assert len(errors) == 2 and None not in errors  # both estimate their pose: none reads truth
    assert sum(errors) / len(errors) <= 2 * CAMERA_BENCHMARK_MM


def test_summary_and_replay_record_each_robots_percepts_and_segmenter(played):
    summary, replay = played
    expected = {name: ("camera", "dynamic") for name in SPQR} | {
        name: ("camera", "color_table") for name in BASELINE}
    for rows in (summary["robots"], replay.summary["stats"]):
        assert {r["robot"]: (r["percepts"], r["segmenter"]) for r in rows} == expected
    assert [(r["team"], r["number"], r["percepts"], r["segmenter"])
            for r in replay.header["robots"]] == [
        ("red", 1, "camera", "dynamic"), ("red", 2, "camera", "dynamic"),
        ("blue", 1, "camera", "color_table")]
