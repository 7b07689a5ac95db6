"""``uavdsl generate``, ``uavdsl evaluate`` and ``uavdsl report``: the paper's claim, re-measured.

Exit codes (``docs/evaluation.md``): 0 done; 1 ``evaluate`` finished but some
runs ended in an error or a dead worker (their rows say so); 2 the command
could not run (bad options, a broken mission in the suite, a scheduler that
does not answer, a results file of an unknown format); 130 interrupted (the
finished rows are kept and written; rerun the same command to resume).

Heavy imports (the planner, Dask, matplotlib) happen inside the commands.
"""

from __future__ import annotations

import contextlib
import re
import signal
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Annotated, Any

import typer

from uavdsl.cli import options
from uavdsl.cli.common import exit_cannot_run, render_diagnostics
from uavdsl.cli.root import app

__all__ = ["generate_command", "evaluate_command", "report_command", "parse_range"]

_RANGE = re.compile(r"^\s*(-?\d+)\s*(?:\.\.\s*(-?\d+)\s*)?$")


def parse_range(text: str, option: str) -> tuple[int, int]:
    """``A..B`` (or a single ``A``) as ``(A, B)``; a ``BadParameter`` otherwise."""
    match = _RANGE.match(text)
    if not match:
        raise typer.BadParameter(
            f"expected A..B, for example 1..3, not {text!r}", param_hint=option
        )
    low = int(match.group(1))
    high = int(match.group(2)) if match.group(2) is not None else low
    if low > high:
        raise typer.BadParameter(f"{text!r}: the range is empty (A > B)", param_hint=option)
    return low, high


def _parse_seeds(text: str) -> list[int]:
    """``0..4`` or ``0,3,7`` (or both, comma separated)."""
    seeds: list[int] = []
    for part in text.split(","):
        low, high = parse_range(part, "--seeds")
        if high - low >= 10_000:
            raise typer.BadParameter("at most 10000 seeds", param_hint="--seeds")
        seeds += range(low, high + 1)
    return list(dict.fromkeys(seeds))


def _parse_size(text: str) -> tuple[int, int]:
    match = re.match(r"^\s*(\d+)\s*,\s*(\d+)\s*$", text)
    if not match:
        raise typer.BadParameter(
            f"expected W,H, for example 12,12, not {text!r}", param_hint="--size"
        )
    return int(match.group(1)), int(match.group(2))


@app.command("generate")
def generate_command(
    output: Annotated[
        Path, typer.Option("-o", "--output", metavar="DIR", help="Directory for the missions.")
    ],
    count: Annotated[int, typer.Option("--count", min=1, max=100_000, help="Missions.")] = 20,
    seed: Annotated[int, typer.Option("--seed", help="Seed of the suite.")] = 0,
    size: Annotated[
        str, typer.Option("--size", metavar="W,H", help="Area in grid units.")
    ] = "12,12",
    uavs: Annotated[str, typer.Option("--uavs", metavar="A..B", help="UAVs per mission.")] = "1..2",
    targets: Annotated[
        str, typer.Option("--targets", metavar="A..B", help="Targets per mission.")
    ] = "2..3",
    relays: Annotated[
        str, typer.Option("--relays", metavar="none|sparse|dense", help="Relay density.")
    ] = "sparse",
    failures: Annotated[
        str, typer.Option("--failures", metavar="A..B", help="Scripted failure events.")
    ] = "0..2",
    network: Annotated[
        str,
        typer.Option(
            "--network", metavar="ideal|unreliable", help="Write unreliable-network statements."
        ),
    ] = "ideal",
    beyond: Annotated[
        float,
        typer.Option(
            "--beyond",
            metavar="SHARE",
            help="Share of the targets beyond the reach of the base and relays (0..1).",
        ),
    ] = 0.5,
) -> None:
    """Write a seeded family of missions that validate and lint cleanly (docs/evaluation.md)."""
    from uavdsl.evaluate.generate import FamilyParameters, generate_suite

    try:
        params = FamilyParameters(
            size=_parse_size(size),
            uavs=parse_range(uavs, "--uavs"),
            targets=parse_range(targets, "--targets"),
            relays=relays,
            failures=parse_range(failures, "--failures"),
            network=network,
            beyond=beyond,
        )
    except ValueError as exc:
        raise typer.BadParameter(str(exc)) from None
    try:
        output.mkdir(parents=True, exist_ok=True)
        for mission in generate_suite(params, seed, count):
            path = output / mission.filename
            tmp = path.with_name(f".{mission.filename}.tmp")
            tmp.write_bytes(mission.text.encode("utf-8"))
            tmp.replace(path)
    except OSError as exc:
        exit_cannot_run(f"{output}: cannot write the missions: {exc}")
    typer.echo(f"wrote {count} missions to {output} (seed {seed}; {params.describe()})", err=True)


def _progress(total: int) -> Any:
    from rich.console import Console
    from rich.progress import (
        BarColumn,
        MofNCompleteColumn,
        Progress,
        TextColumn,
        TimeElapsedColumn,
        TimeRemainingColumn,
    )

    console = Console(stderr=True)
    return Progress(
        TextColumn("[bold]runs"),
        BarColumn(),
        MofNCompleteColumn(),
        TextColumn("{task.fields[failures]} failed"),
        TimeElapsedColumn(),
        TextColumn("ETA"),
        TimeRemainingColumn(),
        console=console,
        transient=False,
        disable=not console.is_terminal,
    )


@contextlib.contextmanager
def _sigterm_stops() -> Iterator[None]:
    """SIGTERM (a batch system, ``kill``) stops the evaluation like Ctrl-C: rows are kept."""

    def stop(signum: int, frame: Any) -> None:
        raise KeyboardInterrupt

    try:
        previous = signal.signal(signal.SIGTERM, stop)
    except ValueError:  # not the main thread (an embedding program): leave it alone
        yield
        return
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)


def _write(path: Path, rows: list[dict[str, Any]], timing: bool) -> None:
    from uavdsl.evaluate.tables import TableError, write_rows

    try:
        write_rows(path, rows, timing=timing)
    except TableError as exc:
        exit_cannot_run(str(exc))


@app.command("evaluate")
def evaluate_command(
    paths: Annotated[
        list[Path],
        typer.Argument(metavar="PATH...", help="Mission files or directories of them."),
    ],
    output: Annotated[
        Path,
        typer.Option("-o", "--output", metavar="RESULTS", help="Results: .csv, .jsonl, .parquet."),
    ],
    strategies: Annotated[
        str, typer.Option("--strategies", help="Comma-separated strategies.")
    ] = "aware,optimistic,unaware",
    seeds: Annotated[str, typer.Option("--seeds", metavar="A..B", help="Seeds.")] = "0..4",
    replan: Annotated[
        str, typer.Option("--replan", metavar="both|on|off", help="Replanning agents, blind, both.")
    ] = "both",
    network: Annotated[
        str, typer.Option("--network", metavar="ideal|unreliable|file", help="Simulated network.")
    ] = "ideal",
    workers: Annotated[
        int | None,
        typer.Option("--workers", min=1, max=512, help="Local worker processes (default: cores)."),
    ] = None,
    scheduler: Annotated[
        str | None,
        typer.Option("--scheduler", metavar="ADDRESS", help="Dask scheduler, tcp://HOST:PORT."),
    ] = None,
    connect_timeout: Annotated[
        float, typer.Option("--connect-timeout", min=0.1, help="Seconds to reach the scheduler.")
    ] = 10.0,
    time_limit: Annotated[
        float,
        typer.Option(
            "--time-limit", callback=options.time_limit, help="Seconds for each mission plan."
        ),
    ] = 30.0,
    reasoning_limit: Annotated[
        float | None,
        typer.Option(
            "--reasoning-limit",
            callback=options.time_limit,
            help="Seconds for each agent reasoning call (default: the simulator's).",
        ),
    ] = None,
    budget: Annotated[
        int | None,
        typer.Option(
            "--budget",
            callback=options.budget,
            metavar="CONFLICTS",
            help="Solver conflicts for each agent reasoning call (default: the simulator's).",
        ),
    ] = None,
    store: Annotated[
        Path | None,
        typer.Option(
            "--store", metavar="FILE", help="Results store (default: RESULTS stem + .runs.jsonl)."
        ),
    ] = None,
    timing: Annotated[
        bool,
        typer.Option(
            "--timing/--no-timing",
            help="Write the solve/simulation seconds (omit them for byte-identical results).",
        ),
    ] = True,
) -> None:
    """Plan and simulate every mission x strategy x seed x replan setting; one row per run."""
    from uavdsl.evaluate import engines
    from uavdsl.evaluate.evaluation import SuiteError, build_runs, collect, evaluate, load_suite
    from uavdsl.evaluate.pipeline import NETWORK_SETTINGS
    from uavdsl.evaluate.store import ResultsStore, StoreError, default_store_path
    from uavdsl.evaluate.summary import format_summary, summarize
    from uavdsl.evaluate.tables import TableError, table_format

    known = ("aware", "optimistic", "unaware")
    chosen = [s.strip() for s in strategies.split(",") if s.strip()]
    bad = [s for s in chosen if s not in known]
    if bad or not chosen:
        raise typer.BadParameter(
            f"unknown strategy {', '.join(bad) or '(none)'}; choose from {', '.join(known)}",
            param_hint="--strategies",
        )
    replans = {"both": [True, False], "on": [True], "off": [False]}.get(replan)
    if replans is None:
        raise typer.BadParameter("choose both, on or off", param_hint="--replan")
    if network not in NETWORK_SETTINGS:
        raise typer.BadParameter(f"choose {', '.join(NETWORK_SETTINGS)}", param_hint="--network")
    from uavdsl.evaluate.pipeline import SIMULATED_NETWORKS

    if network != "file" and network not in SIMULATED_NETWORKS:
        exit_cannot_run(
            f"uavdsl: error: --network {network}: this build simulates only "
            f"{', '.join(SIMULATED_NETWORKS)}; no run started"
        )
    if workers is not None and scheduler is not None:
        raise typer.BadParameter("give --workers or --scheduler, not both", param_hint="--workers")
    seed_list = _parse_seeds(seeds)
    try:
        table_format(output)
    except TableError as exc:
        exit_cannot_run(str(exc))
    try:
        suite = load_suite(paths)
    except SuiteError as exc:
        lines = [f"uavdsl: error: {p}: {r}" for p, r in exc.problems]
        if exc.diagnostics:
            lines.append(render_diagnostics(exc.diagnostics, exc.sources))
        lines.append("uavdsl: the suite has missions that cannot be evaluated; no run started")
        exit_cannot_run("\n".join(lines))
    runs = build_runs(
        suite,
        strategies=chosen,
        seeds=seed_list,
        replans=replans,
        network=network,
        time_limit=time_limit,
        reasoning_limit=reasoning_limit,
        budget=budget,
    )
    store_path = store if store is not None else default_store_path(output)
    try:
        results = ResultsStore(store_path)
    except StoreError as exc:
        exit_cannot_run(str(exc))

    if scheduler is not None:

        def engine(tasks):
            return engines.run_dask(tasks, scheduler, connect_timeout)

    else:
        count = workers or engines.default_workers()

        def engine(tasks):
            return engines.run_local(tasks, count)

    todo = sum(1 for r in runs if r.key not in results)
    progress = _progress(todo)
    failures = 0
    try:
        with _sigterm_stops(), progress:
            bar = progress.add_task("runs", total=todo, failures=0)

            def on_row(row: dict[str, Any]) -> None:
                nonlocal failures
                failures += not row["success"]
                progress.update(bar, advance=1, failures=failures)

            outcome = evaluate(runs, engine, results, on_row=on_row)
    except KeyboardInterrupt:
        rows = collect(runs, results)
        results.close()
        _write(output, rows, timing)
        typer.echo(
            f"interrupted: {len(rows)} of {len(runs)} runs finished and kept in {store_path} "
            f"(written to {output}); rerun the same command to compute the rest",
            err=True,
        )
        raise typer.Exit(130) from None
    except engines.EngineError as exc:
        results.close()
        rows = collect(runs, results)
        if rows:
            _write(output, rows, timing)
        exit_cannot_run(f"uavdsl: error: {exc}\n{len(rows)} finished runs are kept in {store_path}")
    except StoreError as exc:
        exit_cannot_run(str(exc))
    results.close()
    _write(output, outcome.rows, timing)
    typer.echo(
        f"{len(outcome.rows)} runs ({outcome.reused} from {store_path}, {outcome.computed} "
        f"computed) written to {output}",
        err=True,
    )
    typer.echo(format_summary(summarize(outcome.rows)))
    broken = sum(1 for r in outcome.rows if r["status"] in ("error", "worker-died"))
    if broken:
        typer.echo(f"{broken} runs ended in an error or a dead worker (see their rows)", err=True)
    raise typer.Exit(1 if broken else 0)


@app.command("report")
def report_command(
    results: Annotated[
        Path, typer.Argument(metavar="RESULTS", help="Results of `uavdsl evaluate`.")
    ],
    output: Annotated[
        Path, typer.Option("-o", "--output", metavar="REPORT", help="report.html or report.md.")
    ],
) -> None:
    """Draw the summary as tables and plots next to the paper's claim (HTML or Markdown)."""
    from uavdsl.evaluate.tables import TableError, read_rows

    suffix = output.suffix.lower()
    if suffix not in (".html", ".md"):
        exit_cannot_run(f"{output}: the report is .html or .md, not {suffix or '(no extension)'}")
    try:
        rows = read_rows(results)
    except TableError as exc:
        exit_cannot_run(str(exc))
    if not rows:
        exit_cannot_run(f"{results}: no rows to report")
    from uavdsl.evaluate.report import ReportError, write_report

    try:
        written = write_report(rows, output, source=str(results))
    except ReportError as exc:
        exit_cannot_run(str(exc))
    for path in written:
        typer.echo(f"wrote {path}", err=True)
    sys.stdout.flush()
