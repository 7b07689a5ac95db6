"""uavdsl from Python: load, check, plan, simulate and render missions (``docs/api.md``).

A thin facade over the stages, for scripts (parameter sweeps, notebooks,
evaluations) that would otherwise call the command line. Every function takes
and returns the same plain data the command line uses -- a checked
:class:`~uavdsl.model.Mission`, a :class:`~uavdsl.plan.Plan`, a
:class:`~uavdsl.runtime.report.SimulationReport` -- and nothing here prints,
writes a file or exits::

    >>> from uavdsl import api
    >>> mission = api.load("missions/bridge.mission")
    >>> plan = api.plan(mission)
    >>> plan.metrics.length
    6
    >>> report = api.simulate(mission, plan)
    >>> report.success
    True

Problems are exceptions with the same located diagnostics the command line
shows: :class:`~uavdsl.diagnostics.MissionError` for a mission with errors,
:class:`~uavdsl.solve.NoPlan` when the planner finds no plan, and
:class:`~uavdsl.runtime.simulation.PlanMismatch` for a plan of another
mission. The stages are imported when first used, so ``import uavdsl.api`` is
cheap.

This is the last stage before the command line: it may import every other
stage, and only :mod:`uavdsl.cli` may import it.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:  # the stages are imported lazily, inside the functions
    from uavdsl.diagnostics import Diagnostic
    from uavdsl.model import Mission
    from uavdsl.plan import Plan
    from uavdsl.runtime.report import SimulationReport
    from uavdsl.runtime.story import StoryLine
    from uavdsl.world.check import PlanCheck

__all__ = [
    "load",
    "load_text",
    "check",
    "plan",
    "read_plan",
    "check_plan",
    "simulate",
    "story",
    "trace",
    "render_map",
    "render_replay",
]

PathLike = str | os.PathLike[str]


def load(path: PathLike) -> Mission:
    """The checked mission in the file at ``path`` (includes followed).

    Raises :class:`~uavdsl.diagnostics.MissionError` with every error found;
    its ``diagnostics`` are located (``file``, ``line``, ``column``) and
    :func:`uavdsl.checks.formats.text` renders them as the command line does.
    """
    from uavdsl.checks.files import load_checked

    return load_checked(path)


def load_text(text: str, name: str = "<text>.mission") -> Mission:
    """The checked mission written in ``text``; ``name`` is the file name in diagnostics.

    The text cannot ``include`` other files (E020): write it to a file and
    :func:`load` that.
    """
    from uavdsl.checks.files import CheckedMissionError
    from uavdsl.checks.resolve import check as check_mission
    from uavdsl.grammar.loader import load_text as load_source

    loaded = load_source(text, name)
    result = check_mission(loaded)
    if result.mission is None:
        raise CheckedMissionError(result.errors, loaded.sources)
    return result.mission


def check(path: PathLike, *, lint: bool = True) -> tuple[Diagnostic, ...]:
    """The diagnostics of the mission file at ``path``: ``uavdsl lint`` (or ``validate``).

    With ``lint=False`` only errors are reported. Never raises for problems in
    the mission: they are the result (an empty tuple means clean).
    """
    from uavdsl.checks.files import check_file

    return tuple(check_file(path, lint=lint).diagnostics)


def plan(mission: Mission, strategy: str = "aware", *, time_limit: float | None = None) -> Plan:
    """The optimal plan of ``mission`` under ``strategy`` (``aware``, ``optimistic``, ``unaware``).

    ``time_limit`` (seconds) bounds the search; when it runs out the best plan
    so far is returned with ``plan.optimal`` false. Raises
    :class:`~uavdsl.solve.NoPlan` (with ``causes`` and a ``suggestion``) when
    there is none. ``plan.to_dict()`` is the plan document of ``uavdsl plan``.
    """
    from uavdsl.solve import plan_mission

    return plan_mission(mission, strategy, time_limit=time_limit).plan


def read_plan(path: PathLike) -> Plan:
    """A plan document (JSON or YAML, ``docs/plan-format.md``) read from ``path``."""
    from uavdsl.plan import read_plan as read

    return read(path)


def check_plan(mission: Mission, plan: Plan) -> PlanCheck:
    """``uavdsl check``: is ``plan`` executable in ``mission``, and are its metrics true?

    ``result.valid`` is true when there is no problem; ``result.problems`` have
    the codes P1xx/P2xx of ``docs/diagnostics.md``.
    """
    from uavdsl.world.check import check_plan as check_it

    return check_it(mission, plan)


def simulate(
    mission: Mission,
    plan: Plan | None = None,
    *,
    strategy: str = "aware",
    replan: bool = True,
    seed: int = 0,
    time_limit: float | None = None,
    jobs: int | None = None,
    share_plans: bool | None = None,
    budget: int | None = None,
) -> SimulationReport:
    """Run ``plan`` (default: the ``strategy`` plan, made now) with one agent per UAV.

    ``replan=False`` executes the plan blindly. The same mission, plan and seed
    give the same report; ``report.success`` and ``report.metrics`` say how it
    went, ``report.to_dict()`` is the JSON report of ``uavdsl simulate``.
    ``jobs`` agents reason at the same time (default: one per core; pass 1 when
    you run several simulations in parallel yourself); it never changes the report.
    ``share_plans`` overrides the mission's ``share plans`` (``None``: as the file says).
    ``budget`` is the solver conflicts each reasoning call may use (default
    ``uavdsl.runtime.reasoning.CONFLICT_BUDGET``, 20 000; ``report.budget`` says which).
    ``time_limit`` (seconds) bounds the plan made now and is each reasoning call's
    safety net behind the budget (default: 30 s at the default budget, wider in
    proportion to a larger one).
    """
    from uavdsl.runtime.simulation import simulate as run
    from uavdsl.solve import plan_mission

    if plan is None:
        plan = plan_mission(mission, strategy, time_limit=time_limit).plan
    limits: dict[str, Any] = {} if budget is None else {"conflicts": budget}
    return run(
        mission,
        plan,
        replan=replan,
        seed=seed,
        time_limit=time_limit,
        jobs=jobs,
        share_plans=share_plans,
        **limits,
    )


def story(report: SimulationReport) -> tuple[StoryLine, ...]:
    """The story of a simulation as ``uavdsl simulate`` tells it, one line of data each.

    Each :class:`~uavdsl.runtime.story.StoryLine` has its ``step``, ``kind``,
    ``who`` and ``text``; ``details`` hold what ``-v`` adds.
    """
    from uavdsl.runtime.story import report_story

    return report_story(report)


def trace(report: SimulationReport) -> list[str]:
    """The JSON Lines trace of a simulation (``docs/trace-format.md``), one string per line."""
    from uavdsl.runtime.report import trace_lines

    return list(trace_lines(report))


def render_map(mission: Mission, plan: Plan | None = None) -> str:
    """The mission's map as an SVG document, with ``plan``'s paths when given."""
    from uavdsl.render import render_map as draw

    return draw(mission, plan=plan)


def render_replay(report: SimulationReport) -> str:
    """The self-contained HTML replay page of a simulation (``uavdsl render --simulate``)."""
    from uavdsl.render import parse_trace
    from uavdsl.render import render_replay as page

    lines: Sequence[str] = trace(report)
    text = "".join(line + "\n" for line in lines)
    return page(report.mission, parse_trace(text, f"<simulation of {report.mission.name}>"))
