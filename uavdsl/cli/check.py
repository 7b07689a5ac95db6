"""``uavdsl check FILE PLAN``: verify a plan against its mission with the plain-Python world model.

Exit codes follow the linters' convention: 0 the plan is valid and reaches the
goal in the real world, 1 it has problems, 2 the check could not run (a mission
file with errors, an unreadable or malformed plan document).
"""

from __future__ import annotations

import enum
import json
from pathlib import Path
from typing import Annotated, Any

import typer

from uavdsl.cli.common import CannotRun, exit_cannot_run, load_mission, load_plan
from uavdsl.cli.root import app
from uavdsl.plan import Metrics
from uavdsl.world.check import PlanCheck, check_plan

__all__ = ["check_command", "format_check_text"]


class OutputFormat(enum.StrEnum):
    TEXT = "text"
    JSON = "json"


def _cell(metrics: Metrics | None, row: str, target: str | None) -> str:
    """One cell of the metrics table; ``row`` is ``length``, ``staleness`` or ``target``."""
    if metrics is None:
        return "-"
    if row == "length":
        return "failed" if metrics.length is None else str(metrics.length)
    if row == "staleness":
        failed = metrics.length is None or metrics.staleness is None
        return "-" if failed else str(metrics.staleness)
    m = metrics.targets.get(target or "")
    if m is None:
        return "-"
    return "/".join("-" if v is None else str(v) for v in (m.taken, m.received))


def format_check_text(check: PlanCheck, plan_path: str) -> str:
    """The human report: verdict, problems, and claimed / predicted / real metrics side by side."""
    verdict = "valid" if check.valid else f"INVALID ({len(check.problems)} problems)"
    lines = [f"{plan_path}: plan for mission {check.mission}, strategy {check.strategy}: {verdict}"]
    for p in check.problems:
        where = "" if p.step is None else f" [step {p.step}]"
        lines.append(f"  {p.code} {p.name}{where}: {p.message}")
    rows: list[tuple[str, str, str | None]] = [
        ("length", "length", None),
        ("total staleness", "staleness", None),
        *((f"{t} taken/received", "target", t) for t in check.real.targets),
    ]
    measured = (check.claimed, check.predicted, check.real)
    header = ["metrics", "claimed", f"predicted ({check.strategy})", "real (aware)"]
    table = [header, *([label, *(_cell(m, row, t) for m in measured)] for label, row, t in rows)]
    widths = [max(len(r[i]) for r in table) for i in range(len(header))]
    lines.append("")
    for r in table:
        lines.append("  ".join(c.ljust(w) for c, w in zip(r, widths, strict=True)).rstrip())
    return "\n".join(lines)


def _json_report(check: PlanCheck, plan_path: str) -> dict[str, Any]:
    return {"plan": plan_path, **check.to_dict()}


@app.command("check")
def check_command(
    mission_file: Annotated[
        Path, typer.Argument(metavar="FILE", help="The .mission file the plan is for.")
    ],
    plan_file: Annotated[
        Path, typer.Argument(metavar="PLAN", help="The plan document (JSON or YAML).")
    ],
    output_format: Annotated[
        OutputFormat, typer.Option("--format", help="Report format.")
    ] = OutputFormat.TEXT,
) -> None:
    """Check that a plan is executable and that its metrics are what the world model computes.

    Exit 0: valid plan that reaches the goal in the real world; 1: problems
    found; 2: the check could not run.
    """
    try:
        mission = load_mission(mission_file)
        plan = load_plan(plan_file)
    except CannotRun as exc:
        exit_cannot_run(exc)
    check = check_plan(mission, plan)
    if output_format is OutputFormat.JSON:
        typer.echo(json.dumps(_json_report(check, str(plan_file)), indent=2))
    else:
        typer.echo(format_check_text(check, str(plan_file)))
    raise typer.Exit(0 if check.valid else 1)
