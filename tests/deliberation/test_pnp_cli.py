"""`spqr plan` commands through typer's runner: exit codes and one-line errors."""

from typer.testing import CliRunner

from spqr.deliberation.pnp.cli import app

runner = CliRunner()


def write(tmp_path, name: str, text: str) -> str:
    """A small input file (resources, condition script) for one command."""
    path = tmp_path / name
    path.write_text(text)
    return str(path)


def test_check_ok_plan_exits_0(data):
    result = runner.invoke(app, ["check", str(data / "sequence.pnml")])
    assert result.exit_code == 0 and "7 reachable markings, ok" in result.output


def test_check_plan_with_findings_exits_1_and_prints_the_counterexample(data):
    result = runner.invoke(app, ["check", str(data / "patrol_loop.pnml")])
    assert result.exit_code == 1 and "goal-unreachable" in result.output
    assert "firing sequence" in result.output


def test_check_resource_file_finds_conflicts(data, tmp_path):
    toml = write(tmp_path, "resources.toml",
                 '[resources]\ngotopose = ["legs"]\ntrackball = ["legs", "head"]\n')
    result = runner.invoke(app, ["check", str(data / "fork_join.pnml"), "--resources", toml])
    assert result.exit_code == 1 and "resource-conflict" in result.output


def test_unreadable_plan_exits_2_with_one_line_and_no_traceback(data):
    result = runner.invoke(app, ["check", str(data / "bad" / "dangling.pnml")])
    assert result.exit_code == 2
    assert result.output.strip().count("\n") == 0 and "Traceback" not in result.output
    assert "line 7: arc a2: refers to unknown node 'p9'" in result.output


def test_run_with_a_condition_script_reaches_the_goal_and_writes_a_log(data, tmp_path):
    script = write(tmp_path, "script.toml", 'ticks = 30\n[conditions]\nball_seen = [false, true]\n'
                   '[actions]\nkick = { ticks = 2 }\n')
    log = tmp_path / "run.jsonl"
    result = runner.invoke(app, ["run", str(data / "sensing.pnml"), "--conditions", script,
                                 "--log", str(log)])
    assert result.exit_code == 0, result.output
    assert "sensing: goal after" in result.output and "kick.start" in result.output
    debug = runner.invoke(app, ["debug", str(log), "--plan", str(data / "sensing.pnml")])
    assert debug.exit_code == 0 and "[goal]" in debug.output


def test_run_exits_1_when_the_plan_fails(data, tmp_path):
    script = write(tmp_path, "script.toml", '[actions]\ngrab = { ticks = 1, outcome = "failed" }\n')
    result = runner.invoke(app, ["run", str(data / "failing.pnml"), "--conditions", script])
    assert result.exit_code == 1 and "failing: fail after 2 ticks" in result.output


def test_run_with_a_subplan_library(data):
    result = runner.invoke(app, ["run", str(data / "attack.pnml"), "--library",
                                 str(data / "approach_ball.pnml"), "--quiet"])
    assert result.exit_code == 0 and "attack: goal" in result.output


def test_bad_condition_script_is_a_one_line_error(data, tmp_path):
    script = write(tmp_path, "script.toml", '[conditions]\nball_seen = "yes"\n')
    result = runner.invoke(app, ["run", str(data / "sensing.pnml"), "--conditions", script])
    assert result.exit_code == 2 and "condition 'ball_seen' must be true/false" in result.output


def test_show_writes_dot_without_graphviz_and_says_so(data, tmp_path, monkeypatch):
    monkeypatch.setattr("shutil.which", lambda name: None)
    result = runner.invoke(app, ["show", str(data / "plans" / "striker.plan"), "--out",
                                 str(tmp_path / "striker.svg")])
    assert result.exit_code == 0 and "Graphviz 'dot' not found" in result.output
    text = (tmp_path / "striker.dot").read_text()
    assert text.startswith('digraph "striker"') and "look_for_ball.exec" in text


def test_show_compiles_a_plan_text_to_pnml_that_checks_clean(data, tmp_path):
    out = tmp_path / "striker.pnml"
    assert runner.invoke(app, ["show", str(data / "plans" / "striker.plan"), "--out", str(out),
                               "--dialect", "iso"]).exit_code == 0
    assert runner.invoke(app, ["check", str(out)]).exit_code == 0


def test_debug_of_a_missing_log_is_a_one_line_error(tmp_path):
    result = runner.invoke(app, ["debug", str(tmp_path / "none.jsonl")])
    assert result.exit_code == 2 and "cannot read" in result.output


def test_every_command_reports_a_bad_plan_in_one_line(data, tmp_path):
    bad = str(data / "bad" / "place_to_place.pnml")
    for args in (["check", bad], ["show", bad, "--out", str(tmp_path / "x.dot")],
                 ["run", bad], ["debug", str(data / "sequence.pnml")]):
        result = runner.invoke(app, args)
        assert result.exit_code == 2, (args, result.output)
        assert result.output.startswith("error: ") and result.output.count("\n") == 1


def test_check_json_report_carries_the_counterexample(data):
    import json

    result = runner.invoke(app, ["check", str(data / "patrol_loop.pnml"), "--json"])
    assert result.exit_code == 1
    report = json.loads(result.output)
    assert report["plan"] == "patrol_loop" and report["markings"] == 4
    assert report["findings"][0]["kind"] == "goal-unreachable"
    assert report["findings"][0]["marking"] == {"p1": 1}
