"""``uavdsl export FILE --format qgc|wpl|geojson -o OUT``: a plan for autopilots and maps.

The plan is read from ``--plan PLAN`` or made on the fly with ``--strategy S``
(default: aware). ``qgc`` writes one QGroundControl ``.plan`` per UAV into the
directory OUT, ``wpl`` one QGC WPL 110 ``.waypoints`` file per UAV, and
``geojson`` one FeatureCollection to the file OUT (``-`` for stdout). The
formats are described in ``docs/export.md``.

Exit codes: 0 written, 1 no plan was found, 2 the export could not be made (a
mission with errors or without ``origin``, a bad plan file, an output that
would replace an input or cannot be written); every such problem is printed as
``file:line:col: CODE message``.

Outputs are written atomically (a temporary file in the same directory,
renamed into place) and never over an input file.
"""

from __future__ import annotations

import enum
import os
import sys
from pathlib import Path
from typing import Annotated

import typer

from uavdsl.cli import options
from uavdsl.cli.common import CannotRun, exit_cannot_run, render_diagnostics, write_output
from uavdsl.cli.root import app
from uavdsl.diagnostics import Diagnostic, Span

__all__ = ["export_command", "ExportFormat", "EndAction", "Firmware"]

EXIT_NO_PLAN = 1


class ExportFormat(enum.StrEnum):
    qgc = "qgc"
    wpl = "wpl"
    geojson = "geojson"


class EndAction(enum.StrEnum):
    loiter = "loiter"
    land = "land"
    rtl = "rtl"


class Firmware(enum.StrEnum):
    px4 = "px4"
    ardupilot = "ardupilot"
    generic = "generic"


SUFFIX = {ExportFormat.qgc: ".plan", ExportFormat.wpl: ".waypoints"}


def _problem(
    code: str, message: str, span: Span, help: str | None = None, sources=None
) -> CannotRun:
    return CannotRun(render_diagnostics([Diagnostic(code, message, span, help=help)], sources))


def _load(mission_file: Path):
    """The checked mission, its input files (real paths) and the span of its `mission` line."""
    from uavdsl.checks.resolve import check
    from uavdsl.grammar import ast
    from uavdsl.grammar.loader import load

    loaded = load(os.fspath(mission_file))
    result = check(loaded)
    if result.mission is None:
        raise CannotRun(render_diagnostics(result.errors, loaded.sources))
    inputs = {os.path.realpath(mission_file), *(os.path.realpath(f) for f in loaded.sources)}
    declared = next((s for s in loaded.statements if isinstance(s, ast.MissionDecl)), None)
    anchor = declared.span if declared else Span.point(loaded.root)
    return result.mission, inputs, anchor, loaded.sources


def _plan(mission, plan_file: Path | None, strategy: str, time_limit: float | None):
    from uavdsl.cli.common import load_plan
    from uavdsl.render.inputs import plan_problems

    if plan_file is not None:
        plan = load_plan(plan_file)
        problems = plan_problems(plan, mission, str(plan_file))
        if problems:
            raise CannotRun(render_diagnostics(problems))
        return plan
    from uavdsl.solve import NoPlan, plan_mission

    try:
        return plan_mission(mission, strategy, time_limit=time_limit).plan
    except NoPlan as exc:
        typer.echo(f"{mission.source}: no plan to export ({strategy}): {exc}", err=True)
        raise typer.Exit(EXIT_NO_PLAN) from None
    except ValueError as exc:
        raise CannotRun(f"{mission.source}: cannot plan: {exc}") from None


def _report(plan, written: list[str]) -> None:
    typer.echo(
        f"wrote {', '.join(written)}: {len(plan.flights)} UAV(s), {plan.steps} steps of "
        f"{plan.geo.step_duration:g} s, {plan.speed:.2f} m/s, end: {plan.end}",
        err=True,
    )
    if not plan.separated:
        typer.echo("vertical separation: not needed (no two UAVs share a location)", err=True)
    for s in plan.separated:
        why = (
            f"swaps places with {s.other} during step {s.step}"
            if s.swap
            else f"shares ({s.point[0]}, {s.point[1]}) with {s.other} at step {s.step}"
        )
        typer.echo(
            f"vertical separation: {s.uav} flies at {s.altitude:g} m (+{s.level} x "
            f"{plan.separation:g} m): it {why}",
            err=True,
        )


@app.command("export")
def export_command(
    mission_file: Annotated[Path, typer.Argument(metavar="FILE", help="The .mission file.")],
    output_format: Annotated[
        ExportFormat, typer.Option("--format", help="qgc (.plan), wpl (QGC WPL 110), geojson.")
    ],
    output: Annotated[
        str,
        typer.Option(
            "-o",
            "--output",
            metavar="OUT",
            help="A directory for qgc and wpl (one file per UAV); a file or '-' for geojson.",
        ),
    ],
    plan_file: Annotated[
        Path | None, typer.Option("--plan", metavar="PLAN", help="Export this plan document.")
    ] = None,
    strategy: Annotated[
        str | None,
        typer.Option(
            "--strategy", metavar="S", help="Plan on the fly: aware (default), optimistic, unaware."
        ),
    ] = None,
    end: Annotated[
        EndAction, typer.Option("--end", help="After the last waypoint: loiter, land or rtl.")
    ] = EndAction.loiter,
    separation: Annotated[
        float,
        typer.Option(
            "--separation",
            metavar="N",
            min=0.1,
            help="Metres between the altitudes of UAVs that share a location.",
        ),
    ] = 10.0,
    firmware: Annotated[
        Firmware,
        typer.Option(
            "--firmware", help="firmwareType of the .plan files; ardupilot: whole-second holds."
        ),
    ] = Firmware.px4,
    time_limit: Annotated[
        float | None,
        typer.Option(
            "--time-limit",
            metavar="S",
            callback=options.time_limit,
            help="Seconds for the whole command, from its start: then the best plan so far.",
        ),
    ] = None,
) -> None:
    """Export a plan for autopilots: QGroundControl .plan, QGC WPL 110, or GeoJSON.

    Exit 0: written; 1: no plan found; 2: the export could not be made.
    """
    from uavdsl.export.codes import BAD_EXPORT_OUTPUT, NOT_GEO_REFERENCED

    try:
        if plan_file is not None and strategy is not None:
            raise _problem(
                BAD_EXPORT_OUTPUT,
                "give either --plan or --strategy, not both",
                Span.point(str(plan_file)),
            )
        mission, inputs, anchor, sources = _load(mission_file)
        if plan_file is not None:
            inputs.add(os.path.realpath(plan_file))
        if mission.geo is None:
            raise _problem(
                NOT_GEO_REFERENCED,
                f"mission `{mission.name}` has no `origin`, so it cannot be placed on Earth",
                anchor,
                help="add `origin LATITUDE, LONGITUDE` and `cell N m` to the mission, "
                "for example `origin 47.397742, 8.545594` and `cell 25 m`",
                sources=sources,
            )
        plan = _plan(mission, plan_file, strategy or "aware", time_limit)
        flights, written = _export(
            mission, plan, output_format, output, end.value, separation, firmware.value, inputs
        )
    except CannotRun as exc:
        exit_cannot_run(exc)
    _report(flights, written)


def _export(mission, plan, fmt, output, end, separation, firmware, inputs):
    from uavdsl.export import plan_flights
    from uavdsl.export.codes import BAD_EXPORT_OUTPUT

    # ArduPilot keeps a waypoint's delay in whole seconds (AP_Mission stores param 1
    # in a 16-bit integer): round there, against the plan's clock, so nothing drifts.
    resolution = 1.0 if firmware == "ardupilot" else 0.1
    flights = plan_flights(
        mission, plan, end=end, separation=separation, hold_resolution=resolution
    )
    frozen = frozenset(inputs)
    if fmt is ExportFormat.geojson:
        from uavdsl.export.geojson import geojson_text

        text = geojson_text(mission, flights)
        if output == "-":
            sys.stdout.write(text)
            sys.stdout.flush()
            return flights, ["<stdout>"]
        write_output(output, text, inputs=frozen, extensions=(".geojson", ".json"))
        return flights, [output]
    directory = Path(output)
    if output == "-" or (directory.exists() and not directory.is_dir()):
        raise _problem(
            BAD_EXPORT_OUTPUT,
            f"--format {fmt.value} writes one file per UAV: OUT must be a directory",
            Span.point(output),
            help="for example `-o export/`",
        )
    try:
        directory.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise _problem(
            BAD_EXPORT_OUTPUT,
            f"cannot create the directory: {exc.strerror or exc}",
            Span.point(output),
        ) from None
    if fmt is ExportFormat.qgc:
        from uavdsl.export.qgc import plan_text

        texts = {f.uav: plan_text(flights, f, firmware) for f in flights.flights}
    else:
        from uavdsl.export.wpl import wpl_text

        texts = {f.uav: wpl_text(flights, f) for f in flights.flights}
    written = []
    for uav, text in texts.items():
        path = directory / f"{uav}{SUFFIX[fmt]}"
        write_output(path, text, inputs=frozen)
        written.append(str(path))
    return flights, written
