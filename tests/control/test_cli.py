"""`spqr gait` commands: errors are one line with exit 2; show and optimize write files."""

import tomllib

from typer.testing import CliRunner

from spqr.control.cli import app

runner = CliRunner()


def test_unknown_gait_is_one_line_error_with_exit_2():
    result = runner.invoke(app, ["show", "--gait", "sprint", "--plot"])
    assert result.exit_code == 2
    assert "sprint" in result.output


def test_show_plot_writes_the_foot_trajectories(tmp_path):
    out = tmp_path / "feet.png"
    result = runner.invoke(app, ["show", "--plot", "--out", str(out)])
    assert result.exit_code == 0, result.output
    assert out.stat().st_size > 1000


def test_optimize_writes_the_best_gait_and_the_learning_curve(tmp_path):
    out, plot = tmp_path / "opt.toml", tmp_path / "curve.png"
    result = runner.invoke(app, ["optimize", "--generations", "1", "--population", "2",
                                 "--request", "250", "--out", str(out), "--plot", str(plot)])
    assert result.exit_code == 0, result.output
    gaits = tomllib.loads(out.read_text())["gait"]
    assert "normal_handset_optimized" in gaits
    assert plot.stat().st_size > 1000


def test_validate_prints_json_rows_for_each_gait_and_direction():
    import json

    result = runner.invoke(app, ["validate", "--gait", "goalkeeper", "--seconds", "3", "--json"])
    assert result.exit_code == 0, result.output
    rows = json.loads(result.output)
    assert {r["direction"] for r in rows} == {"forward", "backward", "side", "turn"}

