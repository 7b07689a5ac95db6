"""``uavdsl simulate FILE``: run a mission plan in the simulated real world with one agent per UAV.

Exit codes (``docs/agents.md``): 0 the mission succeeded, 1 it failed (the base
lacks a picture at the horizon), 2 the simulation could not run (a mission file
with errors, an unreadable or malformed plan, no initial plan).
"""

from __future__ import annotations

import enum
import json
from pathlib import Path
from typing import Annotated

import typer
import yaml

from uavdsl.cli.app import app
from uavdsl.cli.common import CannotRun, exit_cannot_run, load_mission, load_plan
from uavdsl.model import Mission, Point
from uavdsl.plan import Metrics
from uavdsl.runtime.report import SimulationReport, StepRecord, trace_lines
from uavdsl.runtime.simulation import DEFAULT_TIME_LIMIT, PlanMismatch, simulate

__all__ = ["simulate_command", "format_report_text"]


class OutputFormat(enum.StrEnum):
    TEXT = "text"
    JSON = "json"
    YAML = "yaml"


class Strategy(enum.StrEnum):
    AWARE = "aware"
    OPTIMISTIC = "optimistic"
    UNAWARE = "unaware"


def _where(mission: Mission, p: Point) -> str:
    return mission.place_label(p)


def _step_lines(mission: Mission, rec: StepRecord, prev: StepRecord | None) -> list[str]:
    moves = []
    for u, s in rec.uavs.items():
        before = prev.uavs[u].at if prev is not None else s.at
        status = "" if s.status == "active" else f" [{s.status}]"
        if before != s.at:
            moves.append(f"{u} {_where(mission, before)} -> {_where(mission, s.at)}{status}")
        else:
            moves.append(f"{u} at {_where(mission, s.at)}{status}")
    lines = [f"step {rec.step}: " + ", ".join(moves)]
    for ev in rec.events:
        what = ", ".join(ev.subjects)
        if ev.place is not None:
            what += f" to {_where(mission, ev.place)}"
        if ev.pair is not None:
            what = f"{_where(mission, ev.pair[0])} -- {_where(mission, ev.pair[1])}"
        lines.append(f"  event: {ev.kind} {what}")
    for u in rec.refused:
        lines.append(f"  {u}'s move was refused (not a usable neighbour pair): it stayed")
    base_group = next(g for g in rec.contact if mission.base in g)
    others = [n for n in base_group if n != mission.base and n in mission.uavs]
    if others:
        lines.append(f"  in contact with the base: {', '.join(others)}")
    new = [t for t, s in rec.received.items() if s == rec.step]
    if new:
        lines.append(f"  the base receives {', '.join(new)}")
    for u, d in rec.agents.items():
        for obs in d.unexpected:
            lines.append(f"  {u}: unexpected {obs}")
        if d.explanation is not None:
            expl = ", ".join(d.explanation) if d.explanation else "nothing"
            lines.append(f"  {u}: explains it by {expl}")
        if d.note:
            lines.append(f"  {u}: {d.note}")
        if d.replanned and d.plan is not None:
            route = " -> ".join(_where(mission, p) for p in d.plan)
            lines.append(f"  {u}: new plan {route}")
    return lines


def _cell(m: Metrics, row: str, target: str | None = None) -> str:
    if row == "length":
        return "failed" if m.length is None else str(m.length)
    if row == "staleness":
        return "-" if m.staleness is None else str(m.staleness)
    t = m.targets.get(target or "")
    if t is None:
        return "-"
    return "/".join("-" if v is None else str(v) for v in (t.taken, t.received))


def format_report_text(report: SimulationReport) -> str:
    """The narrative: step by step, then the real metrics next to the plan's predicted ones."""
    mission = report.mission
    mode = "replanning agents" if report.replan else "blind execution (--no-replan)"
    lines = [
        f"mission {mission.name}: simulating the {report.strategy} plan, {mode}, seed {report.seed}"
    ]
    prev = None
    for rec in report.steps:
        lines.extend(_step_lines(mission, rec, prev))
        prev = rec
    lines.append("")
    last = report.steps[-1].step
    if report.success:
        lines.append(
            f"mission succeeded: the base has every picture at step {report.metrics.length}"
        )
    else:
        missing = [t for t, m in report.metrics.targets.items() if m.received is None]
        lines.append(f"mission FAILED: at step {last} the base lacks {', '.join(missing)}")
    for u, a in report.agents.items():
        if report.replan:
            lines.append(
                f"  {u}: {len(a.explanations)} explanations, {a.replans} replans"
                + ("" if a.done_at is None else f", done at step {a.done_at}")
            )
    rows = [("length", "length", None), ("total staleness", "staleness", None)]
    rows += [(f"{t} taken/received", "target", t) for t in mission.targets]
    table = [["metrics", "plan (predicted)", "simulation (real)"]]
    table += [
        [label, _cell(report.predicted, r, t), _cell(report.metrics, r, t)] for label, r, t in rows
    ]
    widths = [max(len(r[i]) for r in table) for i in range(3)]
    lines.append("")
    lines.extend(
        "  ".join(c.ljust(w) for c, w in zip(r, widths, strict=True)).rstrip() for r in table
    )
    return "\n".join(lines)


@app.command("simulate")
def simulate_command(
    mission_file: Annotated[Path, typer.Argument(metavar="FILE", help="The .mission file.")],
    plan_file: Annotated[
        Path | None,
        typer.Option("--plan", metavar="PLAN", help="A plan document (JSON or YAML) to run."),
    ] = None,
    strategy: Annotated[
        Strategy, typer.Option("--strategy", help="Plan first with this strategy (no --plan).")
    ] = Strategy.AWARE,
    no_replan: Annotated[
        bool, typer.Option("--no-replan", help="Execute the plan blindly: agents never reason.")
    ] = False,
    seed: Annotated[int, typer.Option("--seed", help="Seed of the network and solver.")] = 0,
    output: Annotated[
        OutputFormat, typer.Option("--format", help="Report format.")
    ] = OutputFormat.TEXT,
    trace: Annotated[
        Path | None,
        typer.Option(
            "--trace", metavar="FILE", help="Write a JSON Lines trace (docs/trace-format.md)."
        ),
    ] = None,
    time_limit: Annotated[
        float | None,
        typer.Option(
            "--time-limit",
            min=0.01,
            help=f"Seconds allowed to each reasoning call (default {DEFAULT_TIME_LIMIT:g}),"
            " and to the first plan when given.",
        ),
    ] = None,
) -> None:
    """Simulate a mission: agents observe, explain surprises and replan (spec section 6)."""
    try:
        mission = load_mission(mission_file)
        if plan_file is not None:
            plan = load_plan(plan_file)
        else:
            from uavdsl.solve.planner import NoPlan, plan_mission

            try:
                # The first plan is one reasoning call too: the same limit bounds it.
                plan = plan_mission(mission, strategy.value, time_limit=time_limit).plan
            except NoPlan as exc:
                raise CannotRun(f"{mission_file}: no initial plan: {exc.message}") from None
        agent_limit = DEFAULT_TIME_LIMIT if time_limit is None else time_limit
        report = simulate(mission, plan, replan=not no_replan, seed=seed, time_limit=agent_limit)
    except CannotRun as exc:
        exit_cannot_run(exc)
    except PlanMismatch as exc:
        exit_cannot_run(f"{plan_file}: {exc}")
    if trace is not None:
        try:
            trace.write_text("".join(line + "\n" for line in trace_lines(report)), encoding="utf-8")
        except OSError as exc:
            exit_cannot_run(f"{trace}: cannot write the trace: {exc}")
    if output is OutputFormat.TEXT:
        typer.echo(format_report_text(report))
    elif output is OutputFormat.JSON:
        typer.echo(json.dumps(report.to_dict(), indent=2, sort_keys=True))
    else:
        typer.echo(
            yaml.safe_dump(report.to_dict(), sort_keys=True, default_flow_style=None), nl=False
        )
    raise typer.Exit(0 if report.success else 1)
