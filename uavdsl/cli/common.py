"""What every CLI command does the same way: load a mission or a plan, or say why it cannot run.

Commands call :func:`load_mission` / :func:`load_plan`, which raise
:class:`CannotRun` with a message already worded for the user (the front end's
diagnostics rendered by :func:`render_diagnostics`, or the file problem), and
turn it into exit code 2 with :func:`exit_cannot_run`::

    try:
        mission = load_mission(path)
    except CannotRun as exc:
        exit_cannot_run(exc)

Every command that writes a file goes through :func:`write_output` (after
an early :func:`check_output`, so that a bad ``-o`` costs no planning): an
unknown extension, an output that is one of the command's inputs (the
mission, any file it includes, a plan or trace it reads) or a directory is
refused with a located ``E907``; the file is written atomically (a temporary
file in the same directory, then :func:`os.replace`), so an interrupted run
never leaves half a file and never truncates an input.

This module only formats and writes; it computes nothing (the front end
checks, the plan module parses).
"""

from __future__ import annotations

import contextlib
import os
import tempfile
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, NoReturn

import typer

# Re-exported: every command reaches them through this module.
from uavdsl.cli.streams import EXIT_CANNOT_RUN, OutputClosed, guarded  # noqa: E402
from uavdsl.diagnostics import Diagnostic, MissionError, Span
from uavdsl.model import Mission

if TYPE_CHECKING:  # the plan reader (yaml) and render's codes load only when used
    from uavdsl.plan import Plan

__all__ = [
    "EXIT_CANNOT_RUN",
    "CannotRun",
    "load_mission",
    "load_plan",
    "render_diagnostics",
    "exit_cannot_run",
    "check_output",
    "write_output",
    "OutputClosed",
    "guarded",
]


class CannotRun(Exception):
    """A reason a command cannot run, already worded for the user (one or more lines)."""


def render_diagnostics(
    diagnostics: Sequence[Diagnostic], sources: Mapping[str, str] | None = None
) -> str:
    """The front end's diagnostics as text (``file:line:col: CODE message`` plus context)."""
    from uavdsl.checks import formats

    return formats.text(diagnostics, sources).rstrip("\n")


def load_mission(path: Path) -> Mission:
    """The checked mission through the front end; its diagnostics become a :class:`CannotRun`."""
    from uavdsl.checks.files import load_checked

    try:
        return load_checked(path)
    except MissionError as exc:
        raise CannotRun(render_diagnostics(exc.diagnostics, exc.sources)) from None
    except (OSError, UnicodeDecodeError) as exc:
        raise CannotRun(f"{path}: cannot read the mission: {exc}") from None


def load_plan(path: Path, mission: Mission | None = None) -> Plan:
    """The plan document at ``path``; its located problem becomes a :class:`CannotRun`.

    With ``mission``, the plan must also be one that can run in it (``E902``:
    the same structural check as ``uavdsl check``), as ``simulate --plan`` needs.
    """
    try:
        from uavdsl.plan import read_plan

        plan = read_plan(path)
    except MissionError as exc:
        raise CannotRun(render_diagnostics(exc.diagnostics, exc.sources)) from None
    if mission is not None:
        from uavdsl.render.inputs import plan_problems

        problems = plan_problems(plan, mission, str(path), structure=True)
        if problems:
            raise CannotRun(render_diagnostics(problems))
    return plan


def exit_cannot_run(exc: CannotRun | str) -> NoReturn:
    """Print the reason on stderr (control characters shown escaped) and exit with 2."""
    from uavdsl.checks.formats import escape_controls

    typer.echo(escape_controls(str(exc)), err=True)
    raise typer.Exit(EXIT_CANNOT_RUN)


def _refuse(path: str, message: str) -> CannotRun:
    from uavdsl.render.codes import BAD_OUTPUT

    return CannotRun(render_diagnostics([Diagnostic(BAD_OUTPUT, message, Span.point(path))]))


def _same_file(a: str, b: str) -> bool:
    """Whether two names reach one file (one real path, or one inode: a hard link)."""
    if os.path.realpath(a) == os.path.realpath(b):
        return True
    try:
        return os.path.samefile(a, b)
    except (OSError, ValueError):
        return False


def check_output(
    path: str | os.PathLike[str],
    *,
    inputs: Iterable[str | os.PathLike[str]] = (),
    extensions: Iterable[str] | None = None,
) -> None:
    """Refuse (``E907``) an output with an unknown extension, that is an input, or a directory.

    ``inputs`` are every file the command reads (``Mission.files`` for a
    mission: the root and its includes); ``extensions`` the suffixes the
    command can write (``None``: any).
    """
    name = os.fspath(path)
    if extensions is not None:
        allowed = tuple(extensions)
        suffix = Path(name).suffix.lower()
        if suffix not in allowed:
            raise _refuse(
                name,
                f"cannot tell the format from {suffix or 'no extension'!r}: "
                f"write {', '.join(allowed[:-1])} or {allowed[-1]}"
                if len(allowed) > 1
                else f"the output must end in {allowed[0]}",
            )
    for source in inputs:
        if _same_file(name, os.fspath(source)):
            raise _refuse(
                name, f"refusing to overwrite {os.fspath(source)}, an input of this command"
            )
    if os.path.isdir(name):
        raise _refuse(name, "is a directory; give a file name")


def write_output(
    path: str | os.PathLike[str],
    data: str | bytes,
    *,
    inputs: Iterable[str | os.PathLike[str]] = (),
    extensions: Iterable[str] | None = None,
) -> None:
    """Write ``data`` to ``path`` atomically after :func:`check_output` (or :class:`CannotRun`)."""
    name = os.fspath(path)
    check_output(name, inputs=inputs, extensions=extensions)
    payload = data.encode("utf-8") if isinstance(data, str) else data
    directory = os.path.dirname(os.path.abspath(name))
    try:
        fd, temporary = tempfile.mkstemp(
            dir=directory, prefix=f".{os.path.basename(name)}.", suffix=".tmp"
        )
    except OSError as exc:
        raise _refuse(name, f"cannot write: {(exc.strerror or str(exc)).lower()}") from None
    try:
        with os.fdopen(fd, "wb") as handle:
            handle.write(payload)
        os.chmod(temporary, _mode_for(name))
        os.replace(temporary, name)
    except OSError as exc:
        with contextlib.suppress(OSError):
            os.unlink(temporary)
        raise _refuse(name, f"cannot write: {(exc.strerror or str(exc)).lower()}") from None


def _mode_for(name: str) -> int:
    """The permissions of the file being replaced, else those of a new file (umask applied)."""
    try:
        return os.stat(name).st_mode & 0o7777
    except OSError:
        umask = os.umask(0)
        os.umask(umask)
        return 0o666 & ~umask
