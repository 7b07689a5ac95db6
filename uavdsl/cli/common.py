"""What every CLI command does the same way: load a mission or a plan, or say why it cannot run.

Commands call :func:`load_mission` / :func:`load_plan`, which raise
:class:`CannotRun` with a message already worded for the user (the front end's
diagnostics rendered by :func:`render_diagnostics`, or the file problem), and
turn it into exit code 2 with :func:`exit_cannot_run`::

    try:
        mission = load_mission(path)
    except CannotRun as exc:
        exit_cannot_run(exc)

This module only formats; it computes nothing (the front end checks, the
plan module parses).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import NoReturn

import typer

from uavdsl.diagnostics import Diagnostic, MissionError
from uavdsl.model import Mission
from uavdsl.plan import Plan, read_plan

__all__ = [
    "EXIT_CANNOT_RUN",
    "CannotRun",
    "load_mission",
    "load_plan",
    "render_diagnostics",
    "exit_cannot_run",
]

EXIT_CANNOT_RUN = 2
"""Exit code of every command that cannot run (bad mission file, unreadable input or output)."""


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
    from uavdsl.checks.api import load_checked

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
    """Print the reason on stderr and exit with :data:`EXIT_CANNOT_RUN`."""
    typer.echo(str(exc), err=True)
    raise typer.Exit(EXIT_CANNOT_RUN)
