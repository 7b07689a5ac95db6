"""The command line: a thin Typer shell over the core API.

Each sub-command lives in its own module and registers itself on :data:`app`
(:mod:`uavdsl.cli.root`). Importing this package imports neither Typer nor a
sub-command: ``app`` is loaded on first use, and :func:`main` answers
``uavdsl --version`` on its own. Nothing in the core imports this package.
"""

from __future__ import annotations

from typing import Any

__all__ = ["app", "main"]


def main() -> None:
    """The ``uavdsl`` script: the app, with a closed or full standard output as exit 2.

    ``uavdsl ... | head`` or ``> /dev/full`` must not end in a traceback or a
    message about a bug: the output stream is guarded (its ``OSError`` becomes
    ``OutputClosed``), flushed before exit, and a failure is one line on stderr.

    ``uavdsl --version`` alone is answered here, with the text Typer's eager
    option prints, before Typer is imported: it is what scripts and editors
    call to probe the installation, and Typer is most of its time.
    """
    import os
    import sys

    from uavdsl.cli.streams import EXIT_CANNOT_RUN, OutputClosed, guarded

    sys.stdout = guarded(sys.stdout)  # type: ignore[assignment]
    try:
        try:
            if sys.argv[1:] == ["--version"]:
                from uavdsl import __version__

                sys.stdout.write(f"uavdsl {__version__}\n")
            else:
                from uavdsl.cli.root import app

                app()
        finally:
            sys.stdout.flush()
    except OutputClosed as exc:
        # Nothing more can reach the reader; keep the interpreter's own final flush quiet.
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.__stdout__.fileno())
        sys.stderr.write(f"uavdsl: error: cannot write the output: {exc}\n")
        sys.exit(EXIT_CANNOT_RUN)


def __getattr__(name: str) -> Any:
    """``app``, the Typer application of :mod:`uavdsl.cli.root`, imported on first use."""
    if name == "app":
        from uavdsl.cli.root import app

        return app
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
