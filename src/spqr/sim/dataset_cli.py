"""`spqr dataset ...`: render camera datasets under a lighting scenario, and look at them."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated

import numpy as np
import typer
from rich.console import Console
from rich.markup import escape
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn
from rich.table import Table

from spqr.core.cli_errors import user_errors
from spqr.sim.camera import CameraRenderer
from spqr.sim.dataset import (
    random_views,
    render_dataset,
    replay_views,
    scenario_sheet,
    side_by_side,
)
from spqr.sim.lighting import LIGHTING_CONFIG, load_lighting

app = typer.Typer(help="Camera datasets: rendered ERS-7 images with pixel ground truth.",
                  no_args_is_help=True, pretty_exceptions_enable=False)
console = Console()


@app.command()
@user_errors
def render(
    out: Annotated[Path, typer.Option(help="Directory for the frames (PNG + .npz).")],
    scenario: Annotated[str, typer.Option(help="Lighting scenario in the lighting config.")
                        ] = "constant",
    frames: Annotated[int, typer.Option(min=1, help="Number of frames.")] = 100,
    seed: Annotated[int, typer.Option(help="Seed of the views and the sensor noise.")] = 1,
    seconds: Annotated[float, typer.Option(
        help="Scenario time spanned by random views (frame k at k * seconds / frames).")
                       ] = 60.0,
    replay: Annotated[Path | None, typer.Option(
        help="Take the views from this match replay instead of random scenes.")] = None,
    config: Annotated[Path, typer.Option(help="Lighting config (TOML).")] = LIGHTING_CONFIG,
    as_json: Annotated[bool, typer.Option("--json", help="Print the dataset description.")
                       ] = False,
) -> None:
    """Render FRAMES camera images under SCENARIO into OUT, with labels and object ids."""
    rng = np.random.default_rng(seed)
    renderer = CameraRenderer(load_lighting(scenario, config, seed))
    views = (replay_views(replay, rng, frames) if replay
             else random_views(rng, frames, seconds))
    meta = {"scenario": scenario, "seed": seed, "config": str(config),
            "source": str(replay) if replay else "random"}
    if as_json:
        print(json.dumps(render_dataset(renderer, views, out, meta), indent=2))
        return
    with Progress(TextColumn("[bold]render[/bold] " + escape(scenario)), BarColumn(),
                  MofNCompleteColumn(), TimeElapsedColumn(), console=console) as bar:
        task = bar.add_task("frames", total=frames)
        description = render_dataset(renderer, views, out, meta,
                                     lambda n: bar.update(task, completed=n))
    table = Table(title=f"{description['frames']} frames in {out}")
    table.add_column("colour class")
    table.add_column("share of pixels", justify="right")
    for name, share in description["label_share"].items():
        table.add_row(name, f"{100 * share:.2f} %")
    console.print(table)


@app.command()
@user_errors
def show(
    file: Annotated[Path, typer.Argument(help="A frame's .npz from `spqr dataset render`.")],
    out: Annotated[Path | None, typer.Option(help="PNG to write (default beside the frame).")
                   ] = None,
    scale: Annotated[int, typer.Option(min=1, max=8, help="Enlargement.")] = 2,
) -> None:
    """Write a side-by-side PNG of a frame: the image | its colour-class labels."""
    console.print(str(side_by_side(file, out, scale)))


@app.command()
@user_errors
def scenarios(
    out: Annotated[Path, typer.Option(help="PNG to write.")] = Path("scenarios.png"),
    config: Annotated[Path, typer.Option(help="Lighting config (TOML).")] = LIGHTING_CONFIG,
    times: Annotated[str, typer.Option(help="Comma-separated times (s) per scenario.")
                     ] = "0,6,30",
) -> None:
    """One view under every scenario of the config, at the given times: a contact sheet."""
    from spqr.sim.lighting import scenario_names

    at = [float(t) for t in times.split(",")]
    rows = [(name, at) for name in scenario_names(config)]
    console.print(str(scenario_sheet(lambda name: load_lighting(name, config), rows, out)))
