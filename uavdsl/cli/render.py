"""``uavdsl render FILE -o OUT``: the mission map, plan paths, a step snapshot, or the HTML replay.

The output's extension picks the picture: ``.svg`` (also ``-o -`` or no
``-o``: SVG on stdout), ``.png`` (the SVG rasterized), ``.html`` (the replay
of a simulation trace). Exit codes: 0 the picture was written, 2 it could not
be made (a mission with errors, a bad plan or trace, a step out of range, no
PNG backend, an option combination that makes no picture); every such
problem is printed as ``file:line:col: CODE message``, never as a traceback.
"""

from __future__ import annotations

import enum
import sys
from pathlib import Path
from typing import Annotated

import typer

from uavdsl.cli import options
from uavdsl.cli.common import CannotRun, check_output, exit_cannot_run, write_output
from uavdsl.cli.root import app
from uavdsl.diagnostics import Diagnostic, MissionError, Span
from uavdsl.model import Mission
from uavdsl.plan import Plan
from uavdsl.render import codes
from uavdsl.render.inputs import plan_problems, read_plan, read_trace
from uavdsl.render.mapview import render_map
from uavdsl.render.png import PngBackendUnavailable, svg_to_png
from uavdsl.render.replay import render_replay
from uavdsl.render.snapshot import Snapshot, snapshot_from_plan, snapshot_from_trace
from uavdsl.render.trace import Trace, parse_trace, trace_problems

__all__ = ["render_command", "PngBackend"]

EXIT_OK, EXIT_CANNOT_RUN = 0, 2
KINDS = {".svg": "svg", ".png": "png", ".html": "html", ".htm": "html"}


class PngBackend(enum.StrEnum):
    auto = "auto"
    cairosvg = "cairosvg"
    chromium = "chromium"


class _Stop(Exception):
    """Diagnostics that stop the command (exit 2), with the sources to quote."""

    def __init__(self, diagnostics: list[Diagnostic], sources: dict[str, str] | None = None):
        self.diagnostics = diagnostics
        self.sources = sources or {}


def _stop(code: str, message: str, file: str) -> _Stop:
    return _Stop([Diagnostic(code, message, Span.point(file))])


def _load_mission(path: Path) -> Mission:
    from uavdsl.checks.files import load_checked

    try:
        return load_checked(path)
    except MissionError as exc:
        raise _Stop(list(exc.diagnostics), exc.sources) from None


def _plan_on_the_fly(mission: Mission, strategy: str, time_limit: float | None) -> Plan:
    from uavdsl.solve.planner import NoPlan, plan_mission

    try:
        return plan_mission(mission, strategy, time_limit=time_limit).plan
    except NoPlan as exc:
        raise _stop(codes.NO_PLANNER, f"no plan to draw: {exc}", mission.source) from None
    except ValueError as exc:
        raise _stop(codes.NO_PLANNER, f"cannot plan: {exc}", mission.source) from None


def _simulate(mission: Mission, plan: Plan, seed: int, time_limit: float | None) -> Trace:
    """Run the simulator on ``plan`` and read back its trace (docs/trace-format.md)."""
    from uavdsl.runtime.report import trace_lines
    from uavdsl.runtime.simulation import PlanMismatch, simulate

    try:
        report = simulate(mission, plan, seed=seed, time_limit=time_limit)
    except PlanMismatch as exc:
        raise _stop(codes.PLAN_MISMATCH, str(exc), mission.source) from None
    text = "".join(line + "\n" for line in trace_lines(report))
    return parse_trace(text, f"<simulation of {mission.name}>")


def _output_kind(output: str | None) -> str:
    if output in (None, "-"):
        return "svg"
    kind = KINDS.get(Path(output).suffix.lower())
    if kind is None:
        raise _stop(
            codes.BAD_OUTPUT,
            f"cannot tell the picture from {Path(output).suffix or 'no extension'!r}: "
            "write .svg, .png or .html",
            output,
        )
    return kind


def _check_options(
    kind: str, output: str, *, plan: bool, strategy: bool, trace: bool, simulate: bool, step: bool
) -> None:
    def bad(message: str) -> _Stop:
        return _stop(codes.BAD_OUTPUT, message, output)

    if plan and strategy:
        raise bad("give either --plan or --strategy, not both")
    if trace and simulate:
        raise bad("give either --trace or --simulate, not both")
    if kind == "html":
        if not (trace or simulate):
            raise bad("an HTML replay needs --trace RUN.jsonl or --simulate")
        if step:
            raise bad("a replay shows every step; open it at replay.html#step=N instead of --step")
        if (plan or strategy) and not simulate:
            raise bad("a replay draws the plan recorded in the trace; leave out --plan/--strategy")
    elif (trace or simulate) and not step:
        raise bad("a picture of a simulation shows one step: add --step N (or write .html)")
    elif step and not (plan or strategy or trace or simulate):
        raise bad("--step needs something that moves: --plan, --strategy, --trace or --simulate")


def _write(output: str | None, data: str | bytes, inputs: list[str | Path]) -> None:
    if output in (None, "-"):
        if isinstance(data, bytes):
            sys.stdout.buffer.write(data)
            sys.stdout.buffer.flush()
        else:
            typer.echo(data, nl=False)
        return
    write_output(output, data, inputs=inputs, extensions=KINDS)


def _echo_stop(stop: _Stop) -> None:
    from uavdsl.checks import formats as diagnostics_render

    typer.echo(diagnostics_render.text(stop.diagnostics, stop.sources).rstrip("\n"), err=True)


@app.command("render")
def render_command(
    mission_file: Annotated[Path, typer.Argument(metavar="FILE", help="The .mission file.")],
    output: Annotated[
        str | None,
        typer.Option(
            "-o",
            "--output",
            metavar="OUT",
            help="map.svg, map.png or replay.html; '-' or none: SVG on stdout.",
        ),
    ] = None,
    plan_file: Annotated[
        Path | None,
        typer.Option("--plan", metavar="PLAN", help="Draw this plan document's paths."),
    ] = None,
    strategy: Annotated[
        str | None,
        typer.Option(
            "--strategy",
            metavar="S",
            help="Plan on the fly (aware, optimistic, unaware) and draw the paths; "
            "with --simulate: the mission plan's strategy (default aware).",
        ),
    ] = None,
    step: Annotated[
        int | None,
        typer.Option(
            "--step",
            metavar="N",
            callback=options.step,
            help="A snapshot of step N (needs a plan or a trace).",
        ),
    ] = None,
    trace_file: Annotated[
        Path | None,
        typer.Option("--trace", metavar="RUN", help="A simulation trace (uavdsl-trace/1 JSONL)."),
    ] = None,
    simulate: Annotated[
        bool,
        typer.Option(
            "--simulate", help="Simulate the plan (--plan, or planned with --strategy) and draw it."
        ),
    ] = False,
    seed: Annotated[
        int, typer.Option("--seed", callback=options.seed, help="Seed of the simulation.")
    ] = 0,
    time_limit: Annotated[
        float | None,
        typer.Option(
            "--time-limit",
            metavar="S",
            callback=options.time_limit,
            help="Seconds for the planner and each agent.",
        ),
    ] = None,
    png_backend: Annotated[
        PngBackend, typer.Option("--png-backend", help="How to rasterize a .png.")
    ] = PngBackend.auto,
) -> None:
    """Draw a mission to scale: map, plan paths (--plan/--strategy), a step (--step), a replay.

    Exit 0: written; 2: the picture could not be made (the reason is printed
    as a located diagnostic).
    """
    try:
        kind = _output_kind(output)
        _check_options(
            kind,
            output or "-",
            plan=plan_file is not None,
            strategy=strategy is not None,
            trace=trace_file is not None,
            simulate=simulate,
            step=step is not None,
        )
        mission = _load_mission(mission_file)
        inputs = [*mission.files, *(f for f in (plan_file, trace_file) if f is not None)]
        if output not in (None, "-"):
            check_output(output, inputs=inputs, extensions=KINDS)
        data = _picture(
            mission,
            kind,
            output or "-",
            plan_file=plan_file,
            strategy=strategy,
            step=step,
            trace_file=trace_file,
            simulate=simulate,
            seed=seed,
            time_limit=time_limit,
            png_backend=png_backend.value,
        )
        _write(output, data, inputs)
    except CannotRun as exc:
        exit_cannot_run(exc)
    except MissionError as exc:
        _echo_stop(_Stop(list(exc.diagnostics), exc.sources))
        raise typer.Exit(EXIT_CANNOT_RUN) from None
    except _Stop as stop:
        _echo_stop(stop)
        raise typer.Exit(EXIT_CANNOT_RUN) from None
    if output not in (None, "-"):
        typer.echo(f"wrote {output}", err=True)


def _picture(
    mission: Mission,
    kind: str,
    output: str,
    *,
    plan_file: Path | None,
    strategy: str | None,
    step: int | None,
    trace_file: Path | None,
    simulate: bool,
    seed: int,
    time_limit: float | None,
    png_backend: str,
) -> str | bytes:
    """The picture's bytes or text; every problem is raised as :class:`_Stop` or ``InputError``."""
    plan: Plan | None = None
    if plan_file is not None:
        plan = read_plan(plan_file)
        problems = plan_problems(plan, mission, str(plan_file), structure=True)
        if problems:
            raise _Stop(problems)
    elif strategy is not None or simulate:
        plan = _plan_on_the_fly(mission, strategy or "aware", time_limit)
    trace: Trace | None = None
    if trace_file is not None:
        trace = read_trace(trace_file)
    elif simulate and plan is not None:
        trace = _simulate(mission, plan, seed, time_limit)
    if trace is not None:
        problems = trace_problems(trace, mission)
        if problems:
            raise _Stop(problems)
    if kind == "html" and trace is not None:  # _check_options makes sure there is a trace
        return render_replay(mission, trace)
    snapshot: Snapshot | None = None
    if step is not None:
        if trace is not None:
            snapshot = snapshot_from_trace(trace, step)
        elif plan is not None:
            snapshot = snapshot_from_plan(mission, plan, step, file=str(plan_file or output))
    svg = render_map(mission, plan=plan, snapshot=snapshot)
    if kind == "svg":
        return svg
    try:
        return svg_to_png(svg, backend=png_backend)
    except PngBackendUnavailable as exc:
        raise _stop(codes.NO_PNG_BACKEND, str(exc), output) from None
