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

from uavdsl.cli import options
from uavdsl.cli.common import (
    CannotRun,
    check_output,
    exit_cannot_run,
    load_mission,
    load_plan,
    render_diagnostics,
    write_output,
)
from uavdsl.cli.network_text import network_step_lines, network_summary_lines
from uavdsl.cli.root import app
from uavdsl.diagnostics import MissionError
from uavdsl.plan import Metrics
from uavdsl.runtime.report import SimulationReport, trace_lines
from uavdsl.runtime.simulation import (
    DEFAULT_CONFLICTS,
    DEFAULT_TIME_LIMIT,
    PlanMismatch,
    simulate,
)
from uavdsl.runtime.story import calls_text, report_story

__all__ = ["simulate_command", "format_report_text"]


TRACE_EXTENSIONS = (".jsonl", ".ndjson")
"""What ``--trace`` writes: JSON Lines (docs/trace-format.md)."""


class OutputFormat(enum.StrEnum):
    TEXT = "text"
    JSON = "json"
    YAML = "yaml"


class NetworkChoice(enum.StrEnum):
    IDEAL = "ideal"
    UNRELIABLE = "unreliable"


class Strategy(enum.StrEnum):
    AWARE = "aware"
    OPTIMISTIC = "optimistic"
    UNAWARE = "unaware"


def _cell(m: Metrics, row: str, target: str | None = None) -> str:
    if row == "length":
        return "failed" if m.length is None else str(m.length)
    if row == "staleness":
        return "-" if m.staleness is None else str(m.staleness)
    t = m.targets.get(target or "")
    if t is None:
        return "-"
    return "/".join("-" if v is None else str(v) for v in (t.taken, t.received))


WIDTH = 120
"""What the agent noticed and how it explains it share a line when it fits in this width."""

WORLD_FACTS = ("event", "take", "handover", "delivery")
"""Story lines told on their step's line, after where the UAVs are."""


def _outcome(report: SimulationReport) -> str:
    m = report.metrics
    if report.success:
        plan = report.predicted.length
        versus = "" if plan is None else f" (the plan promised {plan})"
        return f"mission succeeded: the base has every picture at step {m.length}{versus}"
    missing = [t for t, tm in m.targets.items() if tm.received is None]
    return f"mission FAILED: at step {report.steps[-1].step} the base lacks {', '.join(missing)}"


def _outcome_line(report: SimulationReport) -> str:
    """The outcome, marked when a wall-clock limit stopped a reasoning call (the run then
    depends on the machine's speed: ``SimulationReport.reproducible``)."""
    line = _outcome(report)
    if not report.reproducible:
        line += "; NOT REPRODUCIBLE: a reasoning call hit its wall-clock limit"
    return line


def _budget_lines(report: SimulationReport) -> list[str]:
    """How many reasoning calls their conflict budget stopped, and the ways out."""
    stopped = sum(a.budget_hits for a in report.agents.values())
    if not stopped:
        return []
    budget = report.budget
    calls = "1 reasoning call" if stopped == 1 else f"{stopped} reasoning calls"
    their = "its" if stopped == 1 else "their"
    conflicts = "1 conflict" if budget == 1 else f"{budget} conflicts"
    ways = "a larger --budget lets them finish"
    if not report.share_plans:
        ways += "; shared plans (--share-plans) often avoid them"
    steps = "its step" if stopped == 1 else "their steps"
    told = f"{calls} stopped at {their} budget of {conflicts}, told at {steps}:"
    return [told, f"  {ways}"]


def _calls_at(report: SimulationReport, first: int, last: int) -> list[str]:
    """``-v``: every reasoning call of every agent in steps ``first``-``last``."""
    lines = []
    for u, a in report.agents.items():
        by_step: dict[int, list] = {}
        for c in a.calls:
            if first <= c.step <= last:
                by_step.setdefault(c.step, []).append(c)
        for step, calls in sorted(by_step.items()):
            lines.append(f"    {u} calls at step {step}: {calls_text(calls)}")
    return lines


def _story_text(report: SimulationReport, verbose: bool) -> list[str]:
    lines: list[str] = []
    block: tuple[int, int] | None = None
    previous = None

    def close() -> None:
        if verbose and block is not None:
            lines.extend(_calls_at(report, *block))
            for rec in report.steps[block[0] : block[1] + 1]:
                lines.extend(
                    f"  step {rec.step} {text.strip()}" for text in network_step_lines(rec.network)
                )

    for line in report_story(report):
        if line.kind in ("step", "quiet"):
            close()
            block = (line.step, line.step if line.last is None else line.last)
            lines.append(f"{line.steps}: {line.text}")
        elif line.kind in WORLD_FACTS and lines and not lines[-1].startswith(" "):
            lines[-1] += f"; {line.text}"
        elif (
            line.kind == "explanation"
            and previous is not None
            and previous.kind == "unexpected"
            and previous.who == line.who
            and len(lines[-1]) + len(line.text) < WIDTH
            and not verbose
        ):
            lines[-1] += "; " + line.text.removeprefix(line.who + " ")
        else:
            lines.append(f"  {line.text}")
            if verbose:
                lines.extend(f"    {d}" for d in line.details)
        previous = line
    close()
    return lines


def format_report_text(
    report: SimulationReport, *, verbose: bool = False, quiet: bool = False
) -> str:
    """The story of the simulation (``uavdsl.runtime.story``), then the metrics next to the plan's.

    ``quiet``: the outcome line only. ``verbose``: the raw observations under
    what each agent noticed, every new plan's full path, and every reasoning
    call's statistics.
    """
    if quiet:
        return _outcome_line(report)
    mission = report.mission
    mode = "replanning agents" if report.replan else "blind execution (--no-replan)"
    if report.share_plans:
        mode += " sharing their plans"
    predicted = report.predicted
    promise = (
        "which fails"
        if predicted.length is None
        else f"length {predicted.length}, staleness {predicted.staleness}"
    )
    head = f"mission {mission.name}: the {report.strategy} plan ({promise})"
    lines = [f"{head}, {mode}, seed {report.seed}"]
    lines.extend(_story_text(report, verbose))
    lines.append("")
    lines.append(_outcome_line(report))
    lines.extend(_budget_lines(report))
    if verbose:
        for u, a in report.agents.items():
            if report.replan:
                lines.append(
                    f"  {u}: {len(a.explanations)} explanations, {a.replans} replans, "
                    f"{len(a.calls)} reasoning calls"
                    + ("" if a.done_at is None else f", done at step {a.done_at}")
                )
    lines.extend(network_summary_lines(report.network))
    rows = [("length", "length", None), ("total staleness", "staleness", None)]
    rows += [(f"{t} taken/received", "target", t) for t in mission.targets]
    table = [["metrics", "plan (predicted)", "simulation (real)"]]
    table += [
        [label, _cell(report.predicted, r, t), _cell(report.metrics, r, t)] for label, r, t in rows
    ]
    widths = [max(len(r[i]) for r in table) for i in range(3)]
    lines.extend(
        "  ".join(c.ljust(w) for c, w in zip(r, widths, strict=True)).rstrip() for r in table
    )
    return "\n".join(lines)


def _mismatch(plan_file: Path | None, reason: str) -> str:
    """A plan of another mission: the same located ``E902`` as ``uavdsl render`` gives."""
    from uavdsl.diagnostics import Diagnostic, Span
    from uavdsl.render.codes import PLAN_MISMATCH

    where = Span.point(str(plan_file) if plan_file is not None else "<plan>")
    return render_diagnostics([Diagnostic(PLAN_MISMATCH, reason, where)])


@app.command("simulate")
def simulate_command(
    mission_file: Annotated[Path, typer.Argument(metavar="FILE", help="The .mission file.")],
    plan_file: Annotated[
        Path | None,
        typer.Option("--plan", metavar="PLAN", help="A plan document (JSON or YAML) to run."),
    ] = None,
    strategy: Annotated[
        Strategy | None,
        typer.Option(
            "--strategy", help="Plan first with this strategy (default aware; not with --plan)."
        ),
    ] = None,
    no_replan: Annotated[
        bool, typer.Option("--no-replan", help="Execute the plan blindly: agents never reason.")
    ] = False,
    seed: Annotated[
        int,
        typer.Option("--seed", callback=options.seed, help="Seed of the network's random draws."),
    ] = 0,
    output: Annotated[
        OutputFormat, typer.Option("--format", help="Report format.")
    ] = OutputFormat.TEXT,
    trace: Annotated[
        Path | None,
        typer.Option(
            "--trace", metavar="FILE", help="Write a JSON Lines trace (docs/trace-format.md)."
        ),
    ] = None,
    budget: Annotated[
        int,
        typer.Option(
            "--budget",
            callback=options.budget,
            metavar="CONFLICTS",
            help="Solver conflicts each reasoning call may use (deterministic: the same "
            "report on every machine).",
        ),
    ] = DEFAULT_CONFLICTS,
    time_limit: Annotated[
        float | None,
        typer.Option(
            "--time-limit",
            callback=options.time_limit,
            help="Safety net: seconds allowed to each reasoning call (default "
            f"{DEFAULT_TIME_LIMIT:g} at the default budget, wider in proportion to a larger "
            "--budget; the conflict budget bounds them first), and to the first plan when "
            "given. A call it stops marks the run not reproducible.",
        ),
    ] = None,
    verbose: Annotated[
        bool,
        typer.Option(
            "--verbose",
            "-v",
            help="Add the raw observations and every reasoning call's statistics.",
        ),
    ] = False,
    quiet: Annotated[
        bool, typer.Option("--quiet", "-q", help="Print the outcome only (text format).")
    ] = False,
    network: Annotated[
        NetworkChoice | None,
        typer.Option(
            "--network",
            help="The simulated network (default: unreliable when the mission has network "
            "statements, else ideal; docs/network.md).",
        ),
    ] = None,
    share_plans: Annotated[
        bool | None,
        typer.Option(
            "--share-plans/--no-share-plans",
            help="Agents tell their plans to the partners in radio contact (default: as the "
            "mission's `share plans` says; docs/agents.md).",
        ),
    ] = None,
    jobs: Annotated[
        int | None,
        typer.Option(
            "--jobs",
            "-j",
            min=1,
            max=512,
            help="Agents that reason at the same time (default: one per core). "
            "It changes how long the run takes, never its report.",
        ),
    ] = None,
) -> None:
    """Simulate a mission: agents observe, explain surprises and replan (docs/agents.md)."""
    try:
        if plan_file is not None and strategy is not None:
            raise CannotRun("uavdsl simulate: give either --plan or --strategy, not both")
        mission = load_mission(mission_file)
        inputs = [*mission.files, *([plan_file] if plan_file is not None else [])]
        if trace is not None:
            check_output(trace, inputs=inputs, extensions=TRACE_EXTENSIONS)
        if plan_file is not None:
            plan = load_plan(plan_file, mission)
        else:
            from uavdsl.solve.planner import NoPlan, plan_mission

            try:
                # The first plan is one reasoning call too: the same limit bounds it.
                strategy_name = (strategy or Strategy.AWARE).value
                plan = plan_mission(mission, strategy_name, time_limit=time_limit).plan
            except NoPlan as exc:
                raise CannotRun(f"{mission_file}: no initial plan: {exc.message}") from None
        from uavdsl.runtime.network import network_for

        radio = network_for(mission, seed, None if network is None else network.value)
        report = simulate(
            mission,
            plan,
            replan=not no_replan,
            seed=seed,
            time_limit=time_limit,
            network=radio,
            conflicts=budget,
            jobs=jobs,
            share_plans=share_plans,
        )
    except CannotRun as exc:
        exit_cannot_run(exc)
    except PlanMismatch as exc:
        exit_cannot_run(_mismatch(plan_file, str(exc)))
    except MissionError as exc:  # the agents' size check (SimulationTooLarge, E601)
        exit_cannot_run(render_diagnostics(exc.diagnostics, exc.sources))
    if trace is not None:
        text = "".join(line + "\n" for line in trace_lines(report))
        try:
            write_output(trace, text, inputs=inputs, extensions=TRACE_EXTENSIONS)
        except CannotRun as exc:
            exit_cannot_run(exc)
    if output is OutputFormat.TEXT:
        typer.echo(format_report_text(report, verbose=verbose, quiet=quiet))
    elif output is OutputFormat.JSON:
        typer.echo(json.dumps(report.to_dict(), indent=2, sort_keys=True))
    else:
        typer.echo(
            yaml.safe_dump(report.to_dict(), sort_keys=True, default_flow_style=None), nl=False
        )
    raise typer.Exit(0 if report.success else 1)
