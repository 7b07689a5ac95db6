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

from uavdsl import documents
from uavdsl.diagnostics import Diagnostic, MissionError, Span
from uavdsl.model import Mission
from uavdsl.plan import Plan, read_plan
from uavdsl.render.codes import BAD_TRACE, PLAN_MISMATCH
from uavdsl.render.trace import MAX_TRACE_BYTES, Trace, parse_trace
from uavdsl.world.check import structural_problems

__all__ = ["InputError", "read_plan", "read_trace", "plan_problems"]


class InputError(MissionError):
    """A plan or trace that cannot be drawn; ``sources`` maps file names to their text."""

    def __init__(self, diagnostics: list[Diagnostic], sources: Mapping[str, str] | None = None):
        super().__init__(diagnostics, sources)


def _read_text(path: str | os.PathLike[str], code: str, limit: int, what: str) -> str:
    """The text of a regular file of at most ``limit`` bytes (see :mod:`uavdsl.documents`)."""
    name = os.fspath(path)
    try:
        return documents.read_text(name, limit, what)
    except documents.DocumentError as exc:
        where = Span.point(name, exc.line, exc.column)
        raise InputError([Diagnostic(code, exc.message, where)]) from None


def plan_problems(
    plan: Plan, mission: Mission, file: str, *, structure: bool = False
) -> list[Diagnostic]:
    """Why ``plan`` cannot be drawn over ``mission`` (``E902``); empty when it can.

    A plan of another mission, or one that moves UAVs the mission does not
    have. With ``structure``, also a plan that ``check`` finds structurally
    broken (a missing UAV, a wrong start, a teleport, a location off the
    lattice, a path past the horizon:
    :func:`~uavdsl.world.check.structural_problems`), which cannot be run.
    """
    here = Span.point(file)
    if plan.mission != mission.name:
        return [
            Diagnostic(
                PLAN_MISMATCH,
                f"the plan is for mission {plan.mission!r}, not {mission.name!r}",
                here,
            )
        ]
    if structure:
        return [
            Diagnostic(PLAN_MISMATCH, f"{p.code} {p.name}: {p.message}", here)
            for p in structural_problems(mission, plan)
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
    text = _read_text(name, BAD_TRACE, MAX_TRACE_BYTES, "the trace")
    try:
        return parse_trace(text, name)
    except MissionError as exc:
        raise InputError(list(exc.diagnostics), {name: text}) from None
