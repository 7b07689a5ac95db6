"""``uavdsl fmt``: rewrite mission files in the canonical layout (:mod:`uavdsl.fmt`).

Exit codes (those of ``uavdsl lint``): 0 every file is (now) formatted; 1 a
file would change (``--check``, ``--diff``) or has a syntax error, which is
shown and the file left untouched; 2 the tool could not run (a path that does
not exist or cannot be read, a directory without ``.mission`` files).
"""

from __future__ import annotations

import difflib
import os
import stat
import tempfile
from pathlib import Path
from typing import Annotated

import typer

from uavdsl.cli.root import app

__all__ = ["fmt"]

EXIT_CLEAN, EXIT_PROBLEMS, EXIT_CANNOT_RUN = 0, 1, 2
_BOM = b"\xef\xbb\xbf"


def _mission_files(paths: list[str]) -> tuple[list[Path], list[str]]:
    """The files to format (directories searched for ``*.mission``), and unusable paths."""
    found: list[Path] = []
    problems: list[str] = []
    for raw in paths:
        path = Path(raw)
        try:
            mode = path.stat().st_mode
        except OSError as exc:
            problems.append(f"{raw}: {exc.strerror or 'cannot be read'}")
            continue
        if stat.S_ISDIR(mode):
            below = sorted(p for p in path.rglob("*.mission") if p.is_file())
            if not below:
                problems.append(f"{raw}: no .mission file in this directory")
            found += below
        elif stat.S_ISREG(mode):
            found.append(path)
        else:
            problems.append(f"{raw}: not a regular file or a directory")
    unique = {os.path.realpath(p): p for p in reversed(found)}
    return [p for p in found if unique.get(os.path.realpath(p)) is p], problems


def _write(path: Path, data: bytes) -> None:
    """Replace ``path`` atomically (a temporary file in its directory), keeping its mode."""
    mode = stat.S_IMODE(path.stat().st_mode)
    handle, temporary = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(handle, "wb") as out:
            out.write(data)
        os.chmod(temporary, mode)
        os.replace(temporary, path)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise


def _formatted(data: bytes, shown: str) -> tuple[str | None, str | None, str]:
    """``(source, formatted, "")`` for a mission's bytes, or ``(None, None, errors shown)``."""
    from uavdsl import limits
    from uavdsl.checks.formats import text as render
    from uavdsl.diagnostics import MissionError
    from uavdsl.fmt import format_source
    from uavdsl.grammar.loader import decode_source

    if len(data) > limits.MAX_FILE_BYTES:
        return None, None, f"{shown}: the file is larger than {limits.MAX_FILE_BYTES} bytes"
    source, problem = decode_source(data, shown)
    if problem is not None:
        return None, None, render([problem], {shown: source} if source else {}).rstrip("\n")
    try:
        return source, format_source(source, shown), ""
    except MissionError as exc:
        return None, None, render(exc.diagnostics, {shown: source}).rstrip("\n")


def _format_one(path: Path, *, check: bool, diff: bool) -> tuple[str, str | None]:
    """``("same"|"changed"|"error", output)`` for one file; writes it unless checking."""
    from uavdsl import limits

    shown = str(path)
    with path.open("rb") as handle:
        data = handle.read(limits.MAX_FILE_BYTES + 1)
    source, formatted, errors = _formatted(data, shown)
    if source is None or formatted is None:
        return "error", errors
    if formatted == source:
        return "same", None
    if diff:
        lines = difflib.unified_diff(
            source.splitlines(keepends=True),
            formatted.splitlines(keepends=True),
            fromfile=f"{shown} (original)",
            tofile=f"{shown} (formatted)",
        )
        return "changed", "".join(line if line.endswith("\n") else line + "\n" for line in lines)
    if not check:
        bom = _BOM if data.startswith(_BOM) else b""
        _write(path, bom + formatted.encode("utf-8"))
    return "changed", None


def _format_stdin(*, check: bool) -> int:
    """Format stdin to stdout (for editors' format-on-save); nothing on stdout on an error."""
    import sys

    from uavdsl import limits

    data = sys.stdin.buffer.read(limits.MAX_FILE_BYTES + 1)
    source, formatted, errors = _formatted(data, "<stdin>")
    if source is None or formatted is None:
        typer.echo(errors, err=True)
        return EXIT_PROBLEMS
    if check:
        return EXIT_PROBLEMS if formatted != source else EXIT_CLEAN
    typer.echo(formatted, nl=False)
    return EXIT_CLEAN


@app.command("fmt")
def fmt(
    paths: Annotated[
        list[str],
        typer.Argument(
            metavar="PATH",
            help="Mission files, or directories searched recursively for *.mission.",
        ),
    ],
    check: Annotated[
        bool,
        typer.Option("--check", help="Write nothing; list the files that would change (exit 1)."),
    ] = False,
    diff: Annotated[
        bool,
        typer.Option("--diff", help="Write nothing; print a unified diff of the changes (exit 1)."),
    ] = False,
) -> None:
    """Rewrite mission files in the canonical layout (spacing, alignment, blank lines).

    With PATH `-`, the mission is read from stdin and written, formatted, to stdout.
    """
    if paths == ["-"]:
        raise typer.Exit(_format_stdin(check=check))
    files, problems = _mission_files(paths)
    for problem in problems:
        typer.echo(f"uavdsl: error: {problem}", err=True)
    changed = errors = 0
    for path in files:
        try:
            outcome, output = _format_one(path, check=check, diff=diff)
        except Exception as exc:  # noqa: BLE001 - one file's failure must not stop the others
            typer.echo(f"uavdsl: error: {path}: {type(exc).__name__}: {exc}", err=True)
            problems.append(str(path))
            continue
        if outcome == "error":
            errors += 1
            typer.echo(output, err=True)
        elif outcome == "changed":
            changed += 1
            if diff:
                typer.echo(output, nl=False)
            elif check:
                typer.echo(f"would reformat {path}")
            else:
                typer.echo(f"reformatted {path}", err=True)
    verb = "would be reformatted" if check or diff else "reformatted"
    unchanged = len(files) - changed - errors
    summary = f"{changed} {'file' if changed == 1 else 'files'} {verb}, {unchanged} unchanged"
    typer.echo(summary + (f", {errors} with errors left untouched" if errors else ""), err=True)
    if problems:
        raise typer.Exit(EXIT_CANNOT_RUN)
    if errors or ((check or diff) and changed):
        raise typer.Exit(EXIT_PROBLEMS)
    raise typer.Exit(EXIT_CLEAN)
