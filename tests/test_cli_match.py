"""The `spqr` command end to end: a short match, its replay, and one-line errors (exit 2)."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

from spqr.replay import read_replay

SPQR = [sys.executable, "-m", "spqr.cli"]


def spqr(*args: str, cwd: Path | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([*SPQR, *args], capture_output=True, text=True, cwd=cwd, timeout=300)


def test_short_match_prints_json_and_writes_a_complete_replay(tmp_path):
    out = tmp_path / "m.jsonl.gz"
    run = spqr("match", "--seed", "5", "--duration", "20", "--halves", "1", "--out", str(out),
               "--json", "--profile")
    assert run.returncode == 0, run.stderr
    summary = json.loads(run.stdout)
    budget = summary["budget"]
    assert budget["robots"] == 8 and budget["frames"] == summary["frames"]
    assert {"oracle", "plans", "logging", "sim"} <= set(budget["us_per_robot_frame"])
    assert set(summary["score"]) == {"red", "blue"}
    assert len(summary["robots"]) == 8 and summary["replay"] == str(out)
    replay = read_replay(out)
    assert not replay.truncated and replay.summary["score"] == summary["score"]
    assert len(replay.frames) == summary["frames"] > 20 * 30  # READY and SET come on top of play
    assert replay.header["seed"] == 5 and len(replay.frames[0]["truth"]["robots"]) == 8


def test_same_seed_same_match(tmp_path):
    short = ("match", "--seed", "9", "--duration", "8", "--halves", "1", "--json", "--out")
    a = spqr(*short, str(tmp_path / "a.gz"))
    b = spqr(*short, str(tmp_path / "b.gz"))
    frames_a = read_replay(tmp_path / "a.gz").frames
    frames_b = read_replay(tmp_path / "b.gz").frames
    assert a.returncode == b.returncode == 0
    assert [f["truth"] for f in frames_a] == [f["truth"] for f in frames_b]


@pytest.mark.parametrize("args, message", [
    (("match", "--teams", "nobody", "baseline"), "unknown team 'nobody'"),
    (("match", "--perception", "sonar"), "--perception 'sonar'"),
    (("match", "--fidelity", "perfect"), "--fidelity 'perfect'"),
    (("match", "--players", "0", "2"), "--players 0 2: expected 1..4 players per team"),
    (("match", "--oracle", "missing.toml"), "missing.toml: no such config file"),
    (("replay", "missing.jsonl.gz"), "missing.jsonl.gz: no such replay"),
    (("match", "--processes", "--profile"), "--profile times the robot stacks"),
    (("modules", "--team", "nobody"), "unknown team 'nobody'"),
])
def test_bad_input_is_one_line_exit_2_no_traceback(tmp_path, args, message):
    run = spqr(*args, cwd=tmp_path)
    assert run.returncode == 2
    assert message in run.stderr and "Traceback" not in run.stderr
    assert len(run.stderr.strip().splitlines()) == 1


def test_bad_team_config_names_the_file_and_key(tmp_path):
    team = tmp_path / "team.toml"
    team.write_text('[modules]\nbehavior = "no_such_module"\n')
    run = spqr("modules", "--team", str(team))
    assert run.returncode == 2
    assert "team.toml: [modules] behavior = 'no_such_module': unknown module" in run.stderr


def test_modules_graph_prints_dot():
    run = spqr("modules", "--team", "baseline", "--graph")
    assert run.returncode == 0 and run.stdout.startswith("digraph")
    assert '"BallModel" -> "baseline_behavior"' in run.stdout


def test_replay_plot_draws_the_field_and_paths(tmp_path):
    out = tmp_path / "m.jsonl.gz"
    assert spqr("match", "--seed", "2", "--duration", "6", "--halves", "1", "--out", str(out),
                "--json").returncode == 0
    png = tmp_path / "paths.png"
    run = spqr("replay", str(out), "--plot", str(png), "--seconds", "30")
    assert run.returncode == 0, run.stderr
    import cv2

    image = cv2.imread(str(png))
    assert image is not None and image.shape[1] > 600
    carpet_green = (image[:, :, 1] > 120) & (image[:, :, 0] < 90) & (image[:, :, 2] < 90)
    assert carpet_green.mean() > 0.3  # the field fills most of the picture
    late = spqr("replay", str(out), "--plot", str(png), "--start", "5000")
    assert late.returncode == 2 and "no frames between 5000" in late.stderr


def test_summary_commands_come_out_whole_at_80_columns(tmp_path):
    """`make match` prints at the terminal's width: the commands it prints must still be one
    line each, whole, however long the replay's path, and `read it back` must run as printed."""
    import os
    import shlex

    deep = tmp_path / ("a-long-folder-name-" * 4) / "replays"
    out = deep / "match-with-a-long-name-seed4.jsonl.gz"
    run = subprocess.run([*SPQR, "match", "--seed", "4", "--duration", "2", "--halves", "1",
                          "--teams", "spqr", "baseline", "--out", str(out)],
                         capture_output=True, text=True, timeout=300,
                         env=os.environ | {"COLUMNS": "80"})
    assert run.returncode == 0, run.stderr
    lines = run.stdout.splitlines()
    watch = next(line for line in lines if line.startswith("watch it: "))
    assert watch.endswith(f" view {out} --open")
    debug = next(line for line in lines if line.startswith("debug one: "))
    assert debug.endswith(f"{out.name.removesuffix('.jsonl.gz')}.plans/red1.pnp.jsonl --open")
    assert "red: oracle percepts" in lines and "blue: oracle percepts" in lines
    read_back = next(line for line in lines if line.startswith("read it back: "))
    command = shlex.split(read_back.removeprefix("read it back: "))
    assert command[:2] == ["python", "-c"]
    again = subprocess.run([sys.executable, "-c", command[2]], capture_output=True, text=True,
                           timeout=60)
    assert again.returncode == 0, again.stderr
    assert again.stdout.split() == [str(len(read_replay(out).frames)), "frames"]


def test_real_time_factor_keeps_its_decimals_below_10x():
    """A camera match at 0.77x or 0.4x must not print "1x" or "0x" real time."""
    from spqr.cli import times_real_time

    assert [times_real_time(f) for f in (0.04, 0.4, 0.77, 1.0, 4.26, 9.96, 37.4)] == [
        "0.04x", "0.40x", "0.77x", "1.0x", "4.3x", "10x", "37x"]
