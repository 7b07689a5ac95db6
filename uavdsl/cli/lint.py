"""``uavdsl validate`` and ``uavdsl lint``: a thin shell over :func:`uavdsl.checks.files.analyze`.

Exit codes (the convention of linters such as sqlfluff and ruff):
0 nothing found (for ``lint``: no error, and no warning with ``--strict``),
1 problems found, 2 the tool could not do its job (a path that does not exist,
cannot be read, is no file or directory, a directory without ``.mission`` files,
a bad option, or an internal error). An ``include`` of a directory or of an
unreadable file is a problem in the mission (E024 at the include line, exit 1).
"""

from __future__ import annotations

import enum
from typing import Annotated

import typer

from uavdsl.checks.files import Report, analyze
from uavdsl.checks.formats import RENDERERS, escape_controls
from uavdsl.cli.common import OutputClosed
from uavdsl.cli.root import app

__all__ = ["OutputFormat", "validate", "lint", "exit_code", "summary"]

EXIT_CLEAN, EXIT_PROBLEMS, EXIT_CANNOT_RUN = 0, 1, 2


class OutputFormat(enum.StrEnum):
    text = "text"
    json = "json"
    github = "github"
    sarif = "sarif"


PathsArg = Annotated[
    list[str],
    typer.Argument(
        metavar="PATH", help="Mission files, or directories searched recursively for *.mission."
    ),
]
FormatOpt = Annotated[
    OutputFormat,
    typer.Option("--format", "-f", help="Output format: text, json, github or sarif."),
]


def _plural(n: int, word: str) -> str:
    return f"{n} {word}{'' if n == 1 else 's'}"


def summary(report: Report, *, linted: bool = True) -> str:
    """The one-line count shown on stderr after text output.

    ``validate`` does not look for warnings, so it does not count them (a "0
    warnings" there would claim a file is free of them): it says where they are.
    """
    files = _plural(report.file_count, "file")
    if not linted:
        return f"{_plural(report.error_count, 'error')} in {files} (run `uavdsl lint` for warnings)"
    return (
        f"{_plural(report.error_count, 'error')}, {_plural(report.warning_count, 'warning')} "
        f"in {files}"
    )


def exit_code(report: Report, *, strict: bool = False) -> int:
    """0 clean, 1 problems found, 2 the tool could not run on some path."""
    if report.problems:
        return EXIT_CANNOT_RUN
    if report.error_count or (strict and report.warning_count):
        return EXIT_PROBLEMS
    return EXIT_CLEAN


def _run(paths: list[str], fmt: OutputFormat, *, with_lint: bool, strict: bool) -> int:
    report = analyze(paths, lint=with_lint)
    for problem in report.problems:
        typer.echo(escape_controls(f"uavdsl: error: {problem.path}: {problem.reason}"), err=True)
    typer.echo(RENDERERS[fmt.value](report.diagnostics, report.sources), nl=False)
    if fmt is OutputFormat.text and report.files:
        typer.echo(summary(report, linted=with_lint), err=True)
    return exit_code(report, strict=strict)


def _guarded(paths: list[str], fmt: OutputFormat, *, with_lint: bool, strict: bool) -> None:
    """Run, turning any unexpected exception into exit 2 with a one-line message."""
    try:
        code = _run(paths, fmt, with_lint=with_lint, strict=strict)
    except OutputClosed:
        raise  # a closed or full stdout is not a bug: main() says so in one line
    except Exception as exc:  # noqa: BLE001 - the last line of defence, by design
        typer.echo(f"uavdsl: internal error: {type(exc).__name__}: {exc}", err=True)
        typer.echo(
            "uavdsl: this is a bug in uavdsl; please report it with the input that caused it",
            err=True,
        )
        code = EXIT_CANNOT_RUN
    raise typer.Exit(code)


@app.command("validate")
def validate(paths: PathsArg, fmt: FormatOpt = OutputFormat.text) -> None:
    """Check mission files for errors (syntax and semantics); warnings are not shown."""
    _guarded(paths, fmt, with_lint=False, strict=False)


@app.command("lint")
def lint(
    paths: PathsArg,
    fmt: FormatOpt = OutputFormat.text,
    strict: Annotated[
        bool, typer.Option("--strict", help="Fail (exit 1) on warnings too, not only errors.")
    ] = False,
) -> None:
    """Check mission files for errors and warnings (likely mistakes in a legal mission)."""
    _guarded(paths, fmt, with_lint=True, strict=strict)
