"""The Typer application and its sub-commands."""

from __future__ import annotations

import importlib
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


# Sub-commands register themselves on `app` when their module is imported, one
# module per capability; the order here is the order of `uavdsl --help`.
COMMAND_MODULES = (
    "uavdsl.cli.lint",  # validate, lint
    "uavdsl.cli.plan",  # compile, plan
    "uavdsl.cli.check",  # check
    "uavdsl.cli.simulate",  # simulate
    "uavdsl.cli.render",  # render
    "uavdsl.cli.evaluate",  # generate, evaluate, report
)
for _module in COMMAND_MODULES:
    importlib.import_module(_module)
