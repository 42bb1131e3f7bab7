"""docs/pnp-tutorial.md runs: its Python blocks in order, its file blocks written, its
`spqr plan` commands run with their output checked."""

import contextlib
import io
import os
import re
import shlex
from pathlib import Path

from typer.testing import CliRunner

from spqr.deliberation.pnp.cli import app

TUTORIAL = Path(__file__).resolve().parents[2] / "docs" / "pnp-tutorial.md"
BLOCK = re.compile(r"^```(\w+)[ \t]*(\S*)\n(.*?)^```", re.M | re.S)


def test_the_tutorial_runs_as_written(tmp_path):
    blocks = BLOCK.findall(TUTORIAL.read_text(encoding="utf-8"))
    assert [lang for lang, _, _ in blocks].count("python") >= 5
    namespace: dict = {"__name__": "tutorial"}
    old = os.getcwd()
    os.chdir(tmp_path)
    try:
        for lang, name, body in blocks:
            if lang == "python":
                with contextlib.redirect_stdout(io.StringIO()):
                    exec(compile(body, f"{TUTORIAL.name}:{lang}", "exec"), namespace)
            elif name:
                Path(name).write_text(body, encoding="utf-8")
            elif lang == "console":
                run_console(body)
    finally:
        os.chdir(old)


def run_console(body: str) -> None:
    runner = CliRunner()
    commands = re.split(r"^\$ ", body, flags=re.M)[1:]
    for chunk in commands:
        line, *expected = chunk.splitlines()
        args = shlex.split(line)
        assert args[:2] == ["spqr", "plan"], line
        result = runner.invoke(app, args[2:])
        assert result.exit_code == 0, (line, result.output)
        for want in filter(None, (e.strip() for e in expected)):
            assert want in result.output, (line, want, result.output)
