"""``uavdsl compile`` and ``uavdsl plan``: the ASP program of a mission, and its optimal plan.

Exit codes of ``plan``: 0 a plan was found (a plan that is not proven optimal,
because the time limit ran out, still exits 0 and says "not proven optimal"),
1 no plan was found, 2 the planner could not run (a mission file with errors,
an unreadable file, an output file that cannot be written).
"""

from __future__ import annotations

import enum
import json
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Annotated, Any

import typer
import yaml

from uavdsl.cli import options
from uavdsl.cli.common import CannotRun, check_output, exit_cannot_run, load_mission, write_output
from uavdsl.cli.root import app
from uavdsl.compile import STRATEGIES, compile_mission
from uavdsl.model import Mission
from uavdsl.plan import Metrics, Plan
from uavdsl.solve import NoPlan, PlanResult, Progress, plan_mission
from uavdsl.solve.budget import DEFAULT_BUDGET, Deadline
from uavdsl.world import evaluate

__all__ = [
    "compile_command",
    "plan_command",
    "format_plan_text",
    "format_comparison_text",
    "comparison_document",
]


class StrategyChoice(enum.StrEnum):
    AWARE = "aware"
    OPTIMISTIC = "optimistic"
    UNAWARE = "unaware"
    ALL = "all"


PLAN_EXTENSIONS = (".json", ".yaml", ".yml")
"""What ``plan -o`` writes: the plan document as JSON or YAML."""


class PlanFormat(enum.StrEnum):
    TEXT = "text"
    JSON = "json"
    YAML = "yaml"


@app.command("compile")
def compile_command(
    mission_file: Annotated[Path, typer.Argument(metavar="FILE", help="The .mission file.")],
    output: Annotated[
        Path | None,
        typer.Option(
            "-o",
            "--output",
            help="Write instance.lp, the modules and README.txt to this directory.",
        ),
    ] = None,
    strategy: Annotated[
        StrategyChoice, typer.Option("--strategy", help="Network model to compile for.")
    ] = StrategyChoice.AWARE,
) -> None:
    """Compile a mission to ASP: print the instance facts and the domain modules to load."""
    if strategy is StrategyChoice.ALL:
        exit_cannot_run("uavdsl compile: --strategy all is for 'plan'; pick one strategy")
    try:
        mission = load_mission(mission_file)
        program = compile_mission(mission, strategy.value)
    except CannotRun as exc:
        exit_cannot_run(exc)
    if output is None:
        typer.echo(program.facts, nl=False)
        typer.echo("% modules (load them with the facts above):")
        for module in program.modules:
            typer.echo(f"%   {module}")
        return
    command = program.clingo_command(str(output))
    files = {
        "instance.lp": program.facts,
        **{module.name: module.read_bytes() for module in program.modules},
        "README.txt": _readme(program.mission, program.strategy, command),
    }
    inputs = [*mission.files, *program.modules]
    try:
        for name in files:
            check_output(output / name, inputs=inputs)
        output.mkdir(parents=True, exist_ok=True)
        for name, data in files.items():
            write_output(output / name, data, inputs=inputs)
    except CannotRun as exc:
        exit_cannot_run(exc)
    except OSError as exc:
        exit_cannot_run(f"{output}: cannot write the program: {exc}")
    typer.echo(f"wrote {output}/instance.lp and {len(program.modules)} modules; run:\n  {command}")


def _readme(mission: str, strategy: str, command: str) -> str:
    return (
        f"ASP program of mission {mission}, strategy {strategy}, written by uavdsl compile.\n\n"
        "Reproduce the optimal plan with clingo (5.4 or later; incremental mode):\n\n"
        f"  {command}\n\n"
        "The answer shows h(at(U,L),S) (where each UAV is at each step), o(move(U,L),S),\n"
        "taken/2 and received/2; 'Optimization' lists the objectives by priority.\n"
        "The encoding is explained in docs/asp.md of the uavdsl project.\n"
    )


HEARTBEAT = 10.0
"""Seconds between progress lines of a long solve when progress is not asked for (not a tty)."""


def _progress_printer(enabled: bool | None) -> Callable[[Progress], None] | None:
    """Progress on stderr: every report (``True``), none (``False``), or, by default on a
    pipe (``None``), only once a solve has run for :data:`HEARTBEAT` seconds, then at most
    one line per :data:`HEARTBEAT` seconds (so that a long solve is never silent)."""
    if enabled is False:
        return None
    last = [0.0]

    def show(report: Progress) -> None:
        if enabled is None:
            if report.elapsed - last[0] < HEARTBEAT:
                return
            last[0] = report.elapsed
        typer.echo(progress_line(report), err=True)

    return show


def progress_line(report: Progress) -> str:
    """``horizon 14: improved cost [15, 3], lower bound 13 (gap 2 steps, 15.4%) (2.31s)``."""
    line = f"horizon {report.horizon}: {report.status}"
    if report.cost and report.status != "unsat":
        line += f" cost {list(report.cost)}"
    if report.lower_bound is not None and report.status != "unsat":
        line += f", lower bound {report.lower_bound}"
        gap = _gap((), report.lower_bound, length=report.length)
        if gap is not None:
            line += f" ({gap})"
    return f"{line} ({report.elapsed:.2f}s)"


def _gap(cost: tuple[int, ...] | list[int], lower: int, *, length: int | None = None) -> str | None:
    """The gap between a plan's length and the lower bound, in steps and percent."""
    value = length if length is not None else (cost[0] if cost else None)
    if value is None:
        return None
    steps = value - lower
    pct = 100.0 * steps / lower if lower > 0 else 0.0
    return f"gap {steps} step{'' if steps == 1 else 's'}, {pct:.1f}%"


@app.command("plan")
def plan_command(
    mission_file: Annotated[Path, typer.Argument(metavar="FILE", help="The .mission file.")],
    strategy: Annotated[
        StrategyChoice,
        typer.Option("--strategy", help="Network model to plan under; 'all' compares them."),
    ] = StrategyChoice.AWARE,
    time_limit: Annotated[
        float | None,
        typer.Option(
            "--time-limit",
            callback=options.time_limit,
            help="Seconds for the whole command, from its start: then the best plan so far"
            " (marked not reproducible).",
        ),
    ] = None,
    budget: Annotated[
        int,
        typer.Option(
            "--budget",
            min=0,
            metavar="CONFLICTS",
            help="Solver conflicts per strategy (deterministic: the same plan on every machine).",
        ),
    ] = DEFAULT_BUDGET,
    output_format: Annotated[
        PlanFormat, typer.Option("--format", help="Output format on stdout.")
    ] = PlanFormat.TEXT,
    output: Annotated[
        Path | None,
        typer.Option("-o", "--output", help="Write the plan document (.json, .yaml or .yml)."),
    ] = None,
    stats: Annotated[
        bool, typer.Option("--stats", help="Add solver statistics (times vary between runs).")
    ] = False,
    progress: Annotated[
        bool | None,
        typer.Option(
            "--progress/--no-progress",
            help="Report each horizon and better plan on stderr (default: on a tty;"
            " otherwise one line per 10 s of a long solve).",
        ),
    ] = None,
) -> None:
    """Find an optimal plan: minimal mission length, then staleness (or as the mission says).

    Exit 0: plan found (also when not proven optimal); 1: no plan; 2: cannot run.
    """
    deadline = Deadline(time_limit)  # one deadline for the whole command, from its start
    try:
        mission = load_mission(mission_file)
        if output is not None:
            check_output(output, inputs=mission.files, extensions=PLAN_EXTENSIONS)
    except CannotRun as exc:
        exit_cannot_run(exc)
    if progress is None and sys.stderr.isatty():
        progress = True
    show = _progress_printer(progress)
    strategies = STRATEGIES if strategy is StrategyChoice.ALL else (strategy.value,)
    results: dict[str, PlanResult | NoPlan] = {}
    for i, s in enumerate(strategies):
        share = deadline.share(len(strategies) - i) if len(strategies) > 1 else deadline
        try:
            results[s] = plan_mission(mission, s, deadline=share, budget=budget, progress=show)
        except NoPlan as exc:
            results[s] = exc
        deadline.fired = deadline.fired or share.fired
    if strategy is StrategyChoice.ALL:
        document = comparison_document(mission, results, stats=stats)
        text = format_comparison_text(mission, results, stats=stats)
    else:
        outcome = results[strategy.value]
        document = (
            _plan_document(outcome, stats)
            if isinstance(outcome, PlanResult)
            else _no_plan_document(mission, strategy.value, outcome, stats)
        )
        text = (
            format_plan_text(
                mission,
                outcome.plan,
                outcome.stats.to_dict() if stats else None,
                lower=outcome.stats.length_lower_bound,
            )
            if isinstance(outcome, PlanResult)
            else _no_plan_text(strategy.value, outcome)
        )
    if output is not None:
        fmt = _format_for(output, output_format)
        try:
            write_output(
                output, _serialize(document, fmt), inputs=mission.files, extensions=PLAN_EXTENSIONS
            )
        except CannotRun as exc:
            exit_cannot_run(exc)
    if output_format is PlanFormat.TEXT:
        typer.echo(text, nl=False)
    else:
        typer.echo(_serialize(document, output_format), nl=False)
    raise typer.Exit(1 if any(isinstance(r, NoPlan) for r in results.values()) else 0)


def _format_for(path: Path, requested: PlanFormat) -> PlanFormat:
    """The document format of an output file: from its extension, else ``--format``, else JSON."""
    suffix = path.suffix.lower()
    if suffix in (".yaml", ".yml"):
        return PlanFormat.YAML
    if suffix == ".json":
        return PlanFormat.JSON
    return requested if requested is not PlanFormat.TEXT else PlanFormat.JSON


def _serialize(document: dict[str, Any], fmt: PlanFormat) -> str:
    if fmt is PlanFormat.YAML:
        return yaml.safe_dump(document, sort_keys=False, default_flow_style=None)
    return json.dumps(document, indent=2) + "\n"


def _plan_document(result: PlanResult, stats: bool) -> dict[str, Any]:
    doc = result.plan.to_dict()
    if stats:
        doc.setdefault("extra", {})["stats"] = result.stats.to_dict()
    return doc


def _no_plan_document(mission: Mission, strategy: str, exc: NoPlan, stats: bool) -> dict[str, Any]:
    doc: dict[str, Any] = {
        "format": "uavdsl-no-plan/1",
        "mission": mission.name,
        "strategy": strategy,
        "message": exc.message,
        "timed_out": exc.timed_out,
        **({"reproducible": False} if exc.timed_out else {}),
        "causes": list(exc.causes),
        "suggestion": exc.suggestion,
    }
    if stats:
        doc["stats"] = exc.stats.to_dict()
    return doc


def _no_plan_text(strategy: str, exc: NoPlan) -> str:
    lines = [f"strategy {strategy}: {exc.message}"]
    lines += [f"  cause: {c}" for c in exc.causes]
    if exc.suggestion:
        lines.append(f"  help: {exc.suggestion}")
    return "\n".join(lines) + "\n"


def _table(rows: list[list[str]]) -> list[str]:
    widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]))]
    return ["  ".join(c.ljust(w) for c, w in zip(r, widths, strict=True)).rstrip() for r in rows]


def _num(value: int | None) -> str:
    return "-" if value is None else str(value)


def _proof_lines(plan: Plan, lower: int | None) -> list[str]:
    """What is proven of a plan that is not proven optimal, and whether it is reproducible."""
    lines = []
    if not plan.optimal:
        proven = ", ".join(plan.proven or ()) or "none"
        lines.append(f"proven: {proven}")
        if lower is not None and plan.metrics.length is not None:
            gap = _gap((), lower, length=plan.metrics.length)
            lines.append(f"lower bound on length: {lower} ({gap})")
    if not plan.reproducible:
        lines.append("reproducible: no (stopped by the time limit; a --budget run is reproducible)")
    return lines


def format_plan_text(
    mission: Mission,
    plan: Plan,
    stats: dict[str, Any] | None = None,
    *,
    lower: int | None = None,
) -> str:
    """Per-step table (UAV locations by label, who is in contact with the base), then metrics."""
    evaluation = evaluate(mission, plan.paths, plan.strategy, until=plan.steps, stop_at_goal=False)
    header = f"mission {mission.name}, strategy {plan.strategy}: {plan.steps} steps"
    rows = [["step", *mission.uavs, "in contact with base"]]
    for state in evaluation.states:
        contacts = [u for u in mission.uavs if u in state.base_contacts]
        rows.append(
            [
                str(state.step),
                *(mission.place_label(plan.location(u, state.step)) for u in mission.uavs),
                " ".join(contacts) or "-",
            ]
        )
    lines = [header, "", *_table(rows), ""]
    lines += _metrics_lines(plan.metrics)
    lines.append(f"optimal: {'yes' if plan.optimal else 'no (not proven optimal)'}")
    lines += _proof_lines(plan, lower)
    if stats:
        lines.append("")
        lines += [f"{k}: {v}" for k, v in stats.items()]
    return "\n".join(lines) + "\n"


def _metrics_lines(metrics: Metrics) -> list[str]:
    rows = [["target", "taken", "received", "staleness"]]
    for t, m in metrics.targets.items():
        rows.append([t, _num(m.taken), _num(m.received), _num(m.staleness)])
    return [
        *_table(rows),
        "",
        f"length: {_num(metrics.length) if metrics.success else 'failed'}",
        f"total staleness: {_num(metrics.staleness)}",
    ]


def _real(mission: Mission, plan: Plan) -> Metrics:
    """The plan executed in the real world (docs/world-model.md: execution is always ``aware``)."""
    return evaluate(mission, plan.paths, "aware").metrics


def comparison_document(
    mission: Mission, results: dict[str, PlanResult | NoPlan], *, stats: bool = False
) -> dict[str, Any]:
    """``--strategy all`` as a document: each strategy's plan (or why none) and its real metrics."""
    entries: dict[str, Any] = {}
    for s, r in results.items():
        if isinstance(r, PlanResult):
            entries[s] = {
                "plan": _plan_document(r, stats),
                "real": _real(mission, r.plan).to_dict(),
            }
        else:
            entries[s] = {"no_plan": _no_plan_document(mission, s, r, stats)}
    return {"format": "uavdsl-plan-comparison/1", "mission": mission.name, "strategies": entries}


def format_comparison_text(
    mission: Mission, results: dict[str, PlanResult | NoPlan], *, stats: bool = False
) -> str:
    """Side by side: the planner's prediction and the real-world evaluation of each plan."""
    rows = [
        [
            "strategy",
            "pred. length",
            "pred. staleness",
            "real length",
            "real staleness",
            "success",
            "optimal",
        ]
    ]
    notes = []
    for s, r in results.items():
        if isinstance(r, NoPlan):
            rows.append([s, "-", "-", "-", "-", "no plan", "-"])
            notes.append(f"{s}: {r.message}")
            continue
        real = _real(mission, r.plan)
        pred = r.plan.metrics
        rows.append(
            [
                s,
                _num(pred.length),
                _num(pred.staleness),
                _num(real.length) if real.success else "failed",
                _num(real.staleness),
                "yes" if real.success else "no",
                "yes" if r.plan.optimal else "no",
            ]
        )
        if not r.plan.reproducible:
            notes.append(f"{s}: not reproducible (the time limit stopped the search)")
        if stats:
            notes.append(f"{s}: {r.stats.to_dict()}")
    lines = [f"mission {mission.name}: plans by strategy, executed in the real world", ""]
    lines += _table(rows)
    if notes:
        lines += ["", *notes]
    return "\n".join(lines) + "\n"
