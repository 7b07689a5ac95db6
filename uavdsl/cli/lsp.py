"""``uavdsl lsp``: the language server over stdio (see docs/editors.md).

pygls is imported only when the command runs, so the rest of the command line
starts without it and works where it is not installed.
"""

from __future__ import annotations

from typing import Annotated

import typer

from uavdsl.cli.root import app

__all__ = ["lsp"]


@app.command("lsp")
def lsp(
    stdio: Annotated[
        bool,
        typer.Option("--stdio", help="Accepted for editors that pass it: stdio is the transport."),
    ] = False,
) -> None:
    """Run the language server for editors (diagnostics, hover, completion, formatting)."""
    try:
        from uavdsl.lsp.server import create_server
    except ImportError as exc:
        typer.echo(
            f"uavdsl: error: the language server needs pygls ({exc}); "
            "install it with: pip install 'uavdsl[lsp]'",
            err=True,
        )
        raise typer.Exit(2) from None
    create_server().start_io()
