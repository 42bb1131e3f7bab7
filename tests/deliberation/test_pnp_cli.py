"""`spqr plan` commands through typer's runner: exit codes and one-line errors."""

from typer.testing import CliRunner

from spqr.deliberation.pnp.cli import app

runner = CliRunner()


def test_check_ok_plan_exits_0(data):
    result = runner.invoke(app, ["check", str(data / "sequence.pnml")])
    assert result.exit_code == 0 and "7 reachable markings, ok" in result.output


def test_check_plan_with_findings_exits_1_and_prints_the_counterexample(data):
    result = runner.invoke(app, ["check", str(data / "patrol_loop.pnml")])
    assert result.exit_code == 1 and "goal-unreachable" in result.output
    assert "firing sequence" in result.output


def test_check_resource_file_finds_conflicts(data, tmp_path):
    toml = tmp_path / "resources.toml"
    toml.write_text('[resources]\ngotopose = ["legs"]\ntrackball = ["legs", "head"]\n')
    result = runner.invoke(app, ["check", str(data / "fork_join.pnml"), "--resources", str(toml)])
    assert result.exit_code == 1 and "resource-conflict" in result.output


def test_unreadable_plan_exits_2_with_one_line_and_no_traceback(data):
    result = runner.invoke(app, ["check", str(data / "bad" / "dangling.pnml")])
    assert result.exit_code == 2
    assert result.output.strip().count("\n") == 0 and "Traceback" not in result.output
    assert "line 7: arc a2: refers to unknown node 'p9'" in result.output
