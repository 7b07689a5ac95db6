"""Reading the plan and trace files that ``uavdsl render`` draws, with located diagnostics.

Everything a user can get wrong in these files becomes a
:class:`~uavdsl.diagnostics.MissionError` whose diagnostics point into the
file (``E901``/``E903`` for unreadable or malformed files, ``E902``/``E904``
for a plan or trace of another mission); the ``sources`` attribute carries the
file's text so that the CLI can show the offending line.
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from pathlib import Path

from uavdsl.diagnostics import Diagnostic, MissionError, Span
from uavdsl.model import Mission
from uavdsl.plan import Plan, read_plan
from uavdsl.render.codes import BAD_TRACE, PLAN_MISMATCH
from uavdsl.render.trace import MAX_TRACE_BYTES, Trace, parse_trace

__all__ = ["InputError", "read_plan", "read_trace", "plan_problems"]


class InputError(MissionError):
    """A plan or trace that cannot be drawn; ``sources`` maps file names to their text."""

    def __init__(self, diagnostics: list[Diagnostic], sources: Mapping[str, str] | None = None):
        super().__init__(diagnostics, sources)


def _read_text(path: str | os.PathLike[str], code: str, limit: int) -> str:
    name = os.fspath(path)
    try:
        size = Path(name).stat().st_size
        if size > limit:
            raise InputError(
                [Diagnostic(code, f"file too large ({size} bytes > {limit})", Span.point(name))]
            )
        data = Path(name).read_bytes()
    except OSError as exc:
        raise InputError(
            [Diagnostic(code, f"cannot read: {exc.strerror or exc}", Span.point(name))]
        ) from None
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data.count(b"\n", 0, exc.start) + 1
        column = exc.start - (data.rfind(b"\n", 0, exc.start) + 1) + 1
        raise InputError(
            [Diagnostic(code, "not UTF-8 text", Span.point(name, line, column))]
        ) from None


def plan_problems(plan: Plan, mission: Mission, file: str) -> list[Diagnostic]:
    """Why ``plan`` cannot be drawn over ``mission`` (``E902``); empty when it can."""
    here = Span.point(file)
    if plan.mission != mission.name:
        return [
            Diagnostic(
                PLAN_MISMATCH,
                f"the plan is for mission {plan.mission!r}, not {mission.name!r}",
                here,
            )
        ]
    unknown = sorted(set(plan.paths) - set(mission.uavs))
    if unknown:
        return [
            Diagnostic(
                PLAN_MISMATCH,
                f"the plan moves UAVs that the mission does not have: {unknown}",
                here,
            )
        ]
    return []


def read_trace(path: str | os.PathLike[str]) -> Trace:
    """A simulation trace (``docs/trace-format.md``), or ``E903`` at the line that is wrong."""
    name = os.fspath(path)
    text = _read_text(name, BAD_TRACE, MAX_TRACE_BYTES)
    try:
        return parse_trace(text, name)
    except MissionError as exc:
        raise InputError(list(exc.diagnostics), {name: text}) from None
