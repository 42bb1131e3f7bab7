"""`spqr oracle ...`: fit the oracle's default rates to the camera pipeline."""

from __future__ import annotations

from typing import Annotated

import typer
from rich.console import Console

from spqr.core.cli_errors import user_errors

app = typer.Typer(help="The oracle percept model: calibrate its rates from camera perception.",
                  no_args_is_help=True, pretty_exceptions_enable=False)
console = Console()


@app.command()
@user_errors
def calibrate(refit: Annotated[bool, typer.Option(
        help="Only refit configs/oracle_calibration.toml from configs/oracle_measured.toml")]
        = False) -> None:
    """Measure the camera pipeline against the exact oracle (seeded matches, a few minutes)
    and write configs/oracle_measured.toml and the fitted configs/oracle_calibration.toml."""
    from spqr.experiments import oracle_calibration as oc

    if refit:
        table = oc.refit()
    else:
        table = oc.calibrate()
    console.print(f"wrote {oc.CALIBRATION}" + ("" if refit else f" and {oc.MEASURED}"))
    for key, value in table.items():
        console.print(f"  {key} = {value}")
