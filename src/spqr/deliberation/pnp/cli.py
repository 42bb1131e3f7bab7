"""`spqr plan ...`: check, show, run and debug Petri Net Plans from the command line."""

from __future__ import annotations

import tomllib
from pathlib import Path
from typing import Annotated

import typer
from rich.console import Console

from .errors import PNPError
from .net import PetriNet

app = typer.Typer(help="Petri Net Plans: check, show, run and debug plans (PNML or .plan).",
                  no_args_is_help=True, add_completion=False,
                  pretty_exceptions_enable=False)
console = Console(highlight=False, soft_wrap=True)


@app.callback()
def plan() -> None:
    """Petri Net Plans: check, show, run and debug plans (PNML or .plan)."""


def _fail(message: str) -> typer.Exit:
    """One line on stderr, exit code 2, no traceback."""
    typer.echo(f"error: {message}", err=True)
    return typer.Exit(2)


def _read_plan(path: Path) -> PetriNet:
    from .pnml import load

    if path.suffix == ".plan":
        from .language import compile_text

        try:
            text = path.read_text(encoding="utf-8")
        except OSError as err:
            raise _fail(f"{path}: cannot read: {err.strerror}") from None
        return compile_text(text, path.stem, str(path))
    return load(path)


def _read_toml(path: Path | None, what: str) -> dict:
    if path is None:
        return {}
    try:
        return tomllib.loads(path.read_text(encoding="utf-8"))
    except (OSError, tomllib.TOMLDecodeError) as err:
        raise _fail(f"{path}: cannot read {what}: {err}") from None


@app.command()
def check(
    file: Annotated[Path, typer.Argument(help="plan file (.pnml or .plan)")],
    resources: Annotated[Path | None, typer.Option(help="TOML: [resources] action = [parts]")] = None,
    max_states: Annotated[int, typer.Option(help="stop exploring after this many markings")] = 2_000_000,
) -> None:
    """Verify a plan: safeness, deadlocks, goal reachability, dead transitions,
    well-formedness, sensing coverage, resource conflicts. Exit 0 ok, 1 findings, 2 unreadable."""
    from .verify import verify

    try:
        net = _read_plan(file)
        uses = {k: frozenset(v) for k, v in _read_toml(resources, "resources")
                .get("resources", {}).items()}
        report = verify(net, uses, max_states=max_states)
    except PNPError as err:
        raise _fail(str(err)) from None
    for finding in report.findings:
        console.print(str(finding), markup=False)
    verdict = "ok" if report.ok else f"{len(report.findings)} finding(s)"
    console.print(f"{net.name}: {report.markings} reachable markings, {verdict}", markup=False)
    raise typer.Exit(0 if report.ok else 1)
