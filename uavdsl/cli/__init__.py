"""The command line: a thin Typer shell over the core API.

Each sub-command lives in its own module and registers itself on :data:`app`.
Nothing in the core imports this package.
"""

from __future__ import annotations

from uavdsl.cli.app import app, main

__all__ = ["app", "main"]
