"""The Typer application and its sub-commands."""

from __future__ import annotations

from typing import Annotated

import typer

from uavdsl import __version__

app = typer.Typer(
    name="uavdsl",
    help="Plan and simulate network-aware missions of UAV teams with Answer Set Programming.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)


def _version(value: bool) -> None:
    if value:
        typer.echo(f"uavdsl {__version__}")
        raise typer.Exit(0)


@app.callback()
def _root(
    version: Annotated[
        bool,
        typer.Option("--version", callback=_version, is_eager=True, help="Print the version."),
    ] = False,
) -> None:
    """uavdsl: missions -> ASP -> plans -> simulated agents."""


def main() -> None:
    app()


# Sub-commands register themselves on `app` when imported: one line per module,
# each module owned by one capability (lint/validate, compile/plan/check, simulate, render).
import uavdsl.cli.check  # noqa: E402,F401  (uavdsl check)
import uavdsl.cli.lint  # noqa: E402,F401  (uavdsl validate, uavdsl lint)
import uavdsl.cli.render  # noqa: E402,F401  (uavdsl render)
import uavdsl.cli.plan  # noqa: E402,F401  (uavdsl compile, uavdsl plan)
import uavdsl.cli.simulate  # noqa: E402,F401  (uavdsl simulate)
