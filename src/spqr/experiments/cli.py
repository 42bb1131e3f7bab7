"""`spqr tournament` and `spqr ablate`: many seeded matches on a process pool or a Ray
cluster, a live progress bar, a results file that resumes, a summary table and a figure."""

from __future__ import annotations

import json
import math
from collections.abc import Callable
from pathlib import Path
from typing import Annotated, Any

import typer
from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn
from rich.table import Table

from spqr.core.cli_errors import user_errors
from spqr.experiments.errors import TournamentError

console = Console()
err_console = Console(stderr=True)

Workers = Annotated[int, typer.Option(help="Local worker processes (one match each at a time).")]
RayAddress = Annotated[str | None, typer.Option(
    "--ray", help="Play on the Ray cluster at this address (HOST:PORT of `ray start --head`) "
                  "instead of local processes.")]
Duration = Annotated[float, typer.Option(help="Length of each half, in seconds of play.")]
Halves = Annotated[int, typer.Option(help="Number of halves.")]
Seeds = Annotated[str | None, typer.Option(
    help="Seed range A..B (default: the held-out tournament seeds, docs/experiments.md).")]
Perception = Annotated[str, typer.Option(help="oracle, or camera.")]
Lighting = Annotated[str, typer.Option(
    help="The light with --perception camera: a scenario or schedule of configs/lighting.toml.")]
AsJson = Annotated[bool, typer.Option("--json", help="Print the summary as JSON.")]


def backend_for(workers: int, ray: str | None):
    from spqr.experiments.tournament import pool_backend, ray_backend

    if ray is not None:
        return ray_backend(ray)
    if workers < 1:
        raise TournamentError(f"--workers {workers}: expected at least 1")
    return pool_backend(workers)


def seed_list(matches: int | None, seeds: str | None) -> tuple[int, ...]:
    from spqr.experiments.seeds import parse_seeds, tournament_seeds

    return tuple(tournament_seeds(matches, parse_seeds(seeds) if seeds else None))


def default_out(first: str, second: str, duration: float, halves: int, perception: str,
                lighting: str = "constant") -> Path:
    """Same options, same folder: running the command again resumes it."""
    light = "" if perception != "camera" or lighting == "constant" else f"-{lighting}"
    return (Path("tournaments") /
            f"{Path(first).stem}-v-{Path(second).stem}-{halves}x{duration:g}s-{perception}{light}")


def play_with_progress(tournament: Any, out: Path, backend: Any, label: str, quiet: bool
                       ) -> list[dict[str, Any]]:
    """Run a tournament under a rich progress bar of matches with the running W-D-L."""
    from spqr.experiments.summary import own_side
    from spqr.experiments.tournament import Callbacks, run_tournament

    tally = [0, 0, 0]
    columns = (TextColumn(f"[bold]{label}[/bold]"), BarColumn(), MofNCompleteColumn(),
               TextColumn("{task.fields[tally]}"), TimeElapsedColumn())
    with Progress(*columns, console=err_console, disable=quiet) as bar:
        task = bar.add_task(label, total=len(tournament.seeds), tally="")

        def count(row: dict[str, Any]) -> None:
            difference = row["score"][own_side(row, True)] - row["score"][own_side(row, False)]
            tally[0 if difference > 0 else 1 if difference == 0 else 2] += 1
            bar.update(task, advance=1, tally="W-D-L {}-{}-{}".format(*tally))

        def started(done: int, total: int) -> None:
            bar.update(task, completed=done)
            if done:
                err_console.print(f"{out}: {done} of {total} matches already played, "
                                  f"{total - done} to play")

        def lost(jobs: list[Any]) -> None:
            err_console.print("a worker died: playing again "
                              + ", ".join(job.describe() for job in jobs))

        rows = run_tournament(tournament, out, backend, Callbacks(started, count, lost))
    return rows


@user_errors
def tournament(
    red_config: Annotated[str, typer.Argument(help="First team config (red on even seeds).")],
    blue_config: Annotated[str, typer.Argument(help="Second team config (blue on even seeds).")],
    matches: Annotated[int | None, typer.Option(help="Number of matches (default: all --seeds).")]
    = None,
    duration: Duration = 600.0,
    halves: Halves = 2,
    seeds: Seeds = None,
    perception: Perception = "oracle",
    lighting: Lighting = "constant",
    workers: Workers = 2,
    ray: RayAddress = None,
    out: Annotated[Path | None, typer.Option(
        help="Folder for matches.jsonl (resumed if present), summary.json, tournament.png.")]
    = None,
    as_json: AsJson = False,
) -> None:
    """Play N seeded matches of one team config against another (sides swapped on odd seeds)
    and summarise them: wins, draws, losses, goal difference with its 95 % interval."""
    from spqr.experiments.summary import summarize
    from spqr.experiments.tournament import Tournament
    from spqr.experiments.tournament_plot import plot_tournament

    if matches is None and seeds is None:
        raise TournamentError("give --matches N (and/or --seeds A..B)")
    t = Tournament(red_config, blue_config, seed_list(matches, seeds), duration, halves,
                   perception, lighting)
    out = out or default_out(red_config, blue_config, duration, halves, perception, lighting)
    rows = play_with_progress(t, out, backend_for(workers, ray), "tournament", as_json)
    summary = summarize(rows, red_config, blue_config)
    figure = plot_tournament(rows, summary, out / "tournament.png")
    payload = summary.to_dict() | {"results": str(out / "matches.jsonl"), "figure": str(figure)}
    (out / "summary.json").write_text(json.dumps(payload, indent=2))
    if as_json:
        print(json.dumps(payload))
    else:
        print_summary(summary)
        console.print(f"matches: {out / 'matches.jsonl'}  figure: {figure}")


def percent(share: float | None) -> str:
    return "-" if share is None else f"{100 * share:.0f} %"


def millimetres(error: float | None) -> str:
    return "truth" if error is None else f"{error:.0f} mm"


def print_summary(summary: Any) -> None:
    first, second = summary.first, summary.second
    table = Table(title=f"{summary.matches} matches of {summary.halves} x {summary.half_duration:g} s",
                  box=None)
    table.add_column("")
    table.add_column(Path(first.config).stem, justify="right")
    table.add_column(Path(second.config).stem, justify="right")
    rows: list[tuple[str, Callable[[Any], str]]] = [
        ("goals per match", lambda s: f"{s.goals:.2f}"),
        ("possession", lambda s: percent(s.possession)),
        ("localization error", lambda s: millimetres(s.loc_error_mm)),
        ("penalties per match", lambda s: f"{s.penalties:.2f}"),
        ("penalized s per match", lambda s: f"{s.penalized_s:.0f}"),
    ]
    table.add_row("won / drawn / lost", f"{summary.wins} / {summary.draws} / {summary.losses}",
                  f"{summary.losses} / {summary.draws} / {summary.wins}")
    for name, cell in rows:
        table.add_row(name, cell(first), cell(second))
    console.print(table)
    gd = summary.goal_difference
    console.print(f"goal difference per match (95 % CI): [bold]{gd.text()}[/bold]"
                  + ("" if math.isclose(summary.match_minutes, 20.0) else
                     f"  per 20 min of play: {summary.goal_difference_20min.text()}"))


@user_errors
def ablate(
    matches: Annotated[int | None, typer.Option(
        help="Matches per row (default: all --seeds).")] = None,
    duration: Duration = 600.0,
    halves: Halves = 2,
    seeds: Seeds = None,
    perception: Annotated[str, typer.Option(
        help="oracle (the segmentation rows are not played), or camera (every row, the "
             "segmentation rows too).")] = "oracle",
    workers: Workers = 2,
    ray: RayAddress = None,
    only: Annotated[list[str] | None, typer.Option(
        help="Play only the rows whose idea (or config) contains this; repeatable.")] = None,
    out: Annotated[Path | None, typer.Option(
        help="Folder with one tournament folder per row (resumed if present).")] = None,
    list_rows: Annotated[bool, typer.Option("--list", help="List the rows and their team "
                                                           "configs; play nothing.")] = False,
    as_json: AsJson = False,
) -> None:
    """The spqr team against itself with one seed idea switched off per row: each idea's worth
    in goals per match (the full team's goal difference), with its 95 % interval."""
    from spqr.experiments.ablation import FULL_TEAM, select
    from spqr.experiments.summary import summarize
    from spqr.experiments.tournament import Tournament
    from spqr.experiments.tournament_plot import plot_tournament
    from spqr.robot.team import team_config_path

    rows = select(only)
    if list_rows:
        for row in rows:
            needs = f" (needs --perception {row.needs})" if row.needs else ""
            light = f", lighting {row.lighting}" if row.lighting != "constant" else ""
            console.print(f"{row.idea} -> {row.instead}: {team_config_path(row.config)}"
                          f"{light}{needs}")
        return
    if matches is None and seeds is None:
        raise TournamentError("give --matches N (and/or --seeds A..B)")
    seed_tuple = seed_list(matches, seeds)
    out = out or Path("ablations") / f"{halves}x{duration:g}s-{perception}"
    backend = backend_for(workers, ray)
    results = []
    for row in rows:
        head = {"idea": row.idea, "instead": row.instead, "config": row.config,
                "lighting": row.lighting}
        if not row.playable(perception):
            results.append(head | {"waits_for": f"--perception {row.needs}"})
            continue
        t = Tournament(FULL_TEAM, row.config, seed_tuple, duration, halves, perception,
                       row.lighting)
        played = play_with_progress(t, out / row.slug, backend, row.idea, as_json)
        summary = summarize(played, FULL_TEAM, row.config)
        plot_tournament(played, summary, out / row.slug / "tournament.png")
        (out / row.slug / "summary.json").write_text(json.dumps(summary.to_dict(), indent=2))
        results.append(head | {"perception": perception,
                               "results": str(out / row.slug / "matches.jsonl")}
                       | summary.to_dict())
    (out / "ablations.json").write_text(json.dumps(results, indent=2))
    if as_json:
        print(json.dumps(results))
    else:
        print_ablations(results)
        console.print(f"per row: {out}/<config>/matches.jsonl, summary.json, tournament.png")


def print_ablations(results: list[dict[str, Any]]) -> None:
    from spqr.experiments.summary import Interval

    table = Table(title="what each idea is worth: the spqr team's goal difference per match "
                        "against itself with the idea off (95 % CI)")
    for col in ("idea", "instead", "matches", "match", "worth (goals)", "per 20 min", "W-D-L"):
        table.add_column(col, justify="left" if col in ("idea", "instead") else "right")
    for r in results:
        if "waits_for" in r:
            table.add_row(r["idea"], r["instead"], "-", "-", f"needs {r['waits_for']}", "", "")
            continue
        worth, per20 = (Interval.from_dict(r[k])
                        for k in ("goal_difference", "goal_difference_20min"))
        table.add_row(r["idea"], r["instead"], str(r["matches"]),
                      f"{r['halves']} x {r['half_duration']:g} s", worth.text(), per20.text(),
                      f"{r['wins']}-{r['draws']}-{r['losses']}")
    console.print(table)
