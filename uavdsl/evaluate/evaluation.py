"""The evaluation driver: the suite, the runs, the store, and the rows back in task order.

The engine is chosen at the edge: :func:`evaluate` receives a function that
runs ``(index, RunSpec)`` tasks and yields ``(index, row)`` as they finish
(:mod:`uavdsl.evaluate.engines`), and never looks at where they ran. Rows are
kept in the results store as they arrive, and returned in task order:
missions in the order found, then strategies in the order given, seeds, and
replanning before blind.
"""

from __future__ import annotations

import os
import re
from collections.abc import Callable, Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from uavdsl.diagnostics import Diagnostic
from uavdsl.evaluate.runs import RunSpec
from uavdsl.evaluate.store import ResultsStore

__all__ = [
    "SuiteError",
    "SuiteMission",
    "Outcome",
    "load_suite",
    "build_runs",
    "evaluate",
]

Engine = Callable[[Sequence[tuple[int, RunSpec]]], Iterator[tuple[int, dict[str, Any]]]]


class SuiteError(Exception):
    """The suite cannot be evaluated: unusable paths, or missions with errors.

    ``problems`` are ``(path, reason)`` pairs; ``diagnostics`` and ``sources`` are
    the front end's, for rendering with carets.
    """

    def __init__(
        self,
        problems: Sequence[tuple[str, str]] = (),
        diagnostics: Sequence[Diagnostic] = (),
        sources: Mapping[str, str] | None = None,
    ) -> None:
        super().__init__("; ".join(f"{p}: {r}" for p, r in problems) or "missions with errors")
        self.problems = tuple(problems)
        self.diagnostics = tuple(diagnostics)
        self.sources = dict(sources or {})


@dataclass(frozen=True)
class SuiteMission:
    """One mission of the suite: its label (the path as found) and its self-contained text."""

    label: str
    text: str


_INCLUDE = re.compile(r'^[ \t]*include[ \t]+"([^"]+)"[ \t]*(#.*)?$', re.MULTILINE)


def _flatten(path: Path, seen: set[str]) -> str:
    """The file's text with its includes expanded in place (once per file), for workers."""
    text = path.read_text(encoding="utf-8-sig")

    def expand(match: re.Match[str]) -> str:
        target = path.parent / match.group(1)
        real = os.path.realpath(target)
        if real in seen:
            return ""
        seen.add(real)
        return _flatten(target, seen).rstrip("\n")

    return _INCLUDE.sub(expand, text)


def load_suite(paths: Iterable[str | os.PathLike[str]]) -> list[SuiteMission]:
    """Every mission under ``paths``, checked; :class:`SuiteError` if any cannot be evaluated.

    All or nothing: a suite with one broken mission is refused before any run
    starts (nothing is lost: the results store is not touched).
    """
    from uavdsl.checks.files import analyze

    report = analyze(list(paths))
    problems = [(p.path, p.reason) for p in report.problems]
    errors = [d for d in report.diagnostics if d.is_error]
    if problems or errors:
        raise SuiteError(problems, errors, report.sources)
    suite = []
    for f in report.files:
        try:
            text = _flatten(Path(f.path), {os.path.realpath(f.path)})
        except (OSError, UnicodeDecodeError) as exc:
            raise SuiteError([(f.path, f"cannot be read: {exc}")]) from None
        suite.append(SuiteMission(label=f.path, text=text))
    if not suite:
        raise SuiteError([(", ".join(map(str, paths)) or ".", "no mission to evaluate")])
    return suite


def build_runs(
    suite: Sequence[SuiteMission],
    *,
    strategies: Sequence[str],
    seeds: Sequence[int],
    replans: Sequence[bool],
    network: str,
    time_limit: float | None,
    reasoning_limit: float | None = None,
    budget: int | None = None,
) -> list[RunSpec]:
    """Every mission x strategy x seed x replan setting, in task order."""
    return [
        RunSpec(
            mission=m.label,
            text=m.text,
            strategy=s,
            seed=seed,
            replan=r,
            network=network,
            time_limit=time_limit,
            reasoning_limit=reasoning_limit,
            budget=budget,
        )
        for m in suite
        for s in strategies
        for seed in seeds
        for r in replans
    ]


@dataclass
class Outcome:
    """What :func:`evaluate` did: the rows in task order, and how many came from the store."""

    rows: list[dict[str, Any]]
    reused: int
    computed: int
    complete: bool
    failures: int = 0
    missing: list[int] = field(default_factory=list)


def evaluate(
    runs: Sequence[RunSpec],
    engine: Engine,
    store: ResultsStore,
    *,
    on_row: Callable[[dict[str, Any]], None] | None = None,
) -> Outcome:
    """Compute the runs the store lacks with ``engine``; every row in task order.

    Each row is added to the store the moment it arrives. If the engine stops
    (Ctrl-C, an engine failure), the exception propagates after the rows that
    did arrive were stored; :func:`collect` gives what there is.
    """
    rows: list[dict[str, Any] | None] = [None] * len(runs)
    todo: list[tuple[int, RunSpec]] = []
    reused = 0
    for i, spec in enumerate(runs):
        kept = store.get(spec.key)
        if kept is not None:
            rows[i] = {**kept, "mission": spec.mission}
            reused += 1
        else:
            todo.append((i, spec))
    computed = 0
    for index, row in engine(todo) if todo else iter(()):
        store.add(runs[index].key, row)
        rows[index] = row
        computed += 1
        if on_row is not None:
            on_row(row)
    done = [r for r in rows if r is not None]
    return Outcome(
        rows=done,
        reused=reused,
        computed=computed,
        complete=len(done) == len(runs),
        failures=sum(1 for r in done if not r["success"]),
        missing=[i for i, r in enumerate(rows) if r is None],
    )


def collect(runs: Sequence[RunSpec], store: ResultsStore) -> list[dict[str, Any]]:
    """The rows of ``runs`` that the store has, in task order (after an interruption)."""
    out = []
    for spec in runs:
        kept = store.get(spec.key)
        if kept is not None:
            out.append({**kept, "mission": spec.mission})
    return out
