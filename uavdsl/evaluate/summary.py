"""The summary of an evaluation: per arm (strategy x replan), and the change against the baselines.

Arms. A strategy flown by replanning agents, or blind (``--no-replan``). The
two baselines are both arms of the ``unaware`` strategy:

- ``unaware (hybrid)``: the unaware plan flown by agents that replan with the
  network-aware model when they observe something unexpected;
- ``unaware (blind)``: the unaware plan flown blind (the paper's "fly back
  home" approach without any reasoning on board).

Counting rule (:data:`COUNTING_RULE`, printed with every summary): a strategy
that finds no mission plan, a run that ends in an error and a run whose worker
died are failed runs; the success rate is over every run. Length and staleness
are over the successful runs only (a failed run has neither). A change against
a baseline is paired: the same mission, seed and network in both arms, over the
pairs in which both runs succeeded; it is the ratio of the arm's mean to the
baseline's mean over those pairs, minus 1, with a 95% percentile bootstrap
interval that resamples missions (:data:`BOOTSTRAP_RESAMPLES` resamples, seeded,
so the same rows give the same interval).
"""

from __future__ import annotations

import random
import statistics
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

__all__ = [
    "COUNTING_RULE",
    "BASELINES",
    "BOOTSTRAP_RESAMPLES",
    "Arm",
    "Change",
    "ArmSummary",
    "Summary",
    "arm_of",
    "summarize",
    "run_notes",
]

COUNTING_RULE = (
    "Counting rule: a missing plan, an error or a dead worker is a failed run; "
    "the success rate is over all runs; length and staleness are over successful runs; "
    "a change against a baseline is paired by mission, seed and network over the pairs "
    "where both runs succeeded (n pairs), as mean(arm)/mean(baseline) - 1, "
    "with a 95% bootstrap interval over missions."
)

BOOTSTRAP_RESAMPLES = 2000
BOOTSTRAP_SEED = 20140701
"""Fixed: the interval is a function of the rows only."""

STRATEGY_ORDER = ("aware", "optimistic", "unaware")


@dataclass(frozen=True, order=True)
class Arm:
    """One arm of the comparison: a strategy, and whether its agents replan."""

    strategy: str
    replan: bool

    @property
    def label(self) -> str:
        if self.strategy == "unaware":
            return "unaware (hybrid)" if self.replan else "unaware (blind)"
        return self.strategy if self.replan else f"{self.strategy} (blind)"

    def sort_key(self) -> tuple[int, str, bool]:
        rank = STRATEGY_ORDER.index(self.strategy) if self.strategy in STRATEGY_ORDER else 9
        return (rank, self.strategy, not self.replan)


BASELINES = {
    "hybrid": Arm("unaware", True),
    "blind": Arm("unaware", False),
}
"""The two named baselines: the unaware plan with aware replanning, and flown blind."""


def arm_of(row: Mapping[str, Any]) -> Arm:
    return Arm(str(row["strategy"]), bool(row["replan"]))


@dataclass(frozen=True)
class Change:
    """Relative change of a metric's mean against a baseline, paired, with its 95% interval."""

    baseline: str
    metric: str
    pairs: int
    change: float | None
    low: float | None
    high: float | None

    def text(self) -> str:
        if self.change is None:
            return f"n/a (n={self.pairs})"
        if self.low is None or self.high is None:
            return f"{self.change:+.1%} (n={self.pairs})"
        return f"{self.change:+.1%} [{self.low:+.1%}, {self.high:+.1%}] (n={self.pairs})"


@dataclass(frozen=True)
class ArmSummary:
    arm: Arm
    runs: int
    successes: int
    no_plan: int
    errors: int
    length_mean: float | None
    length_median: float | None
    staleness_mean: float | None
    staleness_median: float | None
    changes: tuple[Change, ...]

    @property
    def success_rate(self) -> float:
        return self.successes / self.runs if self.runs else 0.0


@dataclass(frozen=True)
class Summary:
    arms: tuple[ArmSummary, ...]
    runs: int
    plans: tuple[tuple[str, Change, Change], ...] = ()
    """Per strategy: the change of its plans' predicted length and staleness against the
    unaware plans' (what the planners promise, before the real world has a say)."""
    rule: str = COUNTING_RULE
    not_reproducible: int = 0
    """Runs in which a wall-clock limit fired: they may differ on another machine."""
    budget_stopped: int = 0
    """Runs with reasoning calls that their conflict budget stopped (reproducible, but
    those answers were not proven best)."""


def _mean(values: Sequence[float]) -> float | None:
    return statistics.fmean(values) if values else None


def _median(values: Sequence[float]) -> float | None:
    return float(statistics.median(values)) if values else None


def _ratio(pairs: Sequence[tuple[float, float]]) -> float | None:
    base = sum(b for _, b in pairs)
    if base == 0:
        return None
    return sum(a for a, _ in pairs) / base - 1.0


def _change(
    name: str,
    metric: str,
    arm_rows: Mapping[tuple[str, int, str], Mapping[str, Any]],
    base_rows: Mapping[tuple[str, int, str], Mapping[str, Any]],
) -> Change:
    by_mission: dict[str, list[tuple[float, float]]] = {}
    for key in sorted(arm_rows.keys() & base_rows.keys()):
        a, b = arm_rows[key], base_rows[key]
        if a[metric] is not None and b[metric] is not None and a["status"] == b["status"] == "ok":
            by_mission.setdefault(key[0], []).append((a[metric], b[metric]))
    pairs = [p for ps in by_mission.values() for p in ps]
    estimate = _ratio(pairs)
    if estimate is None or len(by_mission) < 2:
        return Change(name, metric, len(pairs), estimate, None, None)
    rng = random.Random(BOOTSTRAP_SEED)
    # Resampling missions only needs each mission's sums in both arms.
    sums = [
        (sum(a for a, _ in by_mission[m]), sum(b for _, b in by_mission[m]))
        for m in sorted(by_mission)
    ]
    n = len(sums)
    samples = []
    for _ in range(BOOTSTRAP_RESAMPLES):
        total_a = total_b = 0.0
        for _ in range(n):
            a, b = sums[rng.randrange(n)]
            total_a += a
            total_b += b
        if total_b:
            samples.append(total_a / total_b - 1.0)
    samples.sort()
    if not samples:
        return Change(name, metric, len(pairs), estimate, None, None)
    low = samples[int(0.025 * (len(samples) - 1))]
    high = samples[int(round(0.975 * (len(samples) - 1)))]
    return Change(name, metric, len(pairs), estimate, low, high)


def summarize(rows: Iterable[Mapping[str, Any]]) -> Summary:
    """The per-arm summary of ``rows`` (any order), arms in strategy order, replanning first."""
    rows = list(rows)
    by_arm: dict[Arm, dict[tuple[str, int, str], Mapping[str, Any]]] = {}
    for row in rows:
        by_arm.setdefault(arm_of(row), {})[(row["mission"], row["seed"], row["network"])] = row
    out = []
    for arm in sorted(by_arm, key=Arm.sort_key):
        runs = list(by_arm[arm].values())
        ok = [r for r in runs if r["success"]]
        lengths = [r["length"] for r in ok]
        staleness = [r["staleness"] for r in ok]
        changes = []
        for name, base in BASELINES.items():
            if base == arm or base not in by_arm:
                continue
            for metric in ("length", "staleness"):
                changes.append(_change(name, metric, by_arm[arm], by_arm[base]))
        out.append(
            ArmSummary(
                arm=arm,
                runs=len(runs),
                successes=len(ok),
                no_plan=sum(1 for r in runs if r["status"] == "no-plan"),
                errors=sum(1 for r in runs if r["status"] in ("error", "worker-died")),
                length_mean=_mean(lengths),
                length_median=_median(lengths),
                staleness_mean=_mean(staleness),
                staleness_median=_median(staleness),
                changes=tuple(changes),
            )
        )
    return Summary(
        arms=tuple(out),
        runs=len(rows),
        plans=_plan_changes(rows),
        not_reproducible=sum(1 for r in rows if r.get("reproducible") is False),
        # Rows of stores written before the column existed have no budget_hits.
        budget_stopped=sum(1 for r in rows if (r.get("budget_hits") or 0) > 0),
    )


def _plan_changes(rows: Sequence[Mapping[str, Any]]) -> tuple[tuple[str, Change, Change], ...]:
    """Predicted metrics of each strategy's plan against the unaware plan, one pair per mission."""
    plans: dict[str, dict[tuple[str, int, str], Mapping[str, Any]]] = {}
    for row in rows:
        if row["status"] == "ok":
            key = (row["mission"], 0, row["network"])
            plans.setdefault(str(row["strategy"]), {}).setdefault(key, row)
    if "unaware" not in plans:
        return ()
    return tuple(
        (
            strategy,
            _change("unaware plan", "predicted_length", plans[strategy], plans["unaware"]),
            _change("unaware plan", "predicted_staleness", plans[strategy], plans["unaware"]),
        )
        for strategy in sorted(plans, key=lambda s: Arm(s, True).sort_key())
        if strategy != "unaware"
    )


def _num(value: float | None) -> str:
    return "-" if value is None else f"{value:.2f}"


def summary_table(summary: Summary) -> list[list[str]]:
    """The summary as rows of cells (header first): the CLI prints it, the report draws it."""
    header = [
        "arm",
        "runs",
        "success",
        "no plan",
        "length mean",
        "length median",
        "staleness mean",
        "staleness median",
    ]
    table = [header]
    for a in summary.arms:
        table.append(
            [
                a.arm.label,
                str(a.runs),
                f"{a.success_rate:.1%}",
                str(a.no_plan),
                _num(a.length_mean),
                _num(a.length_median),
                _num(a.staleness_mean),
                _num(a.staleness_median),
            ]
        )
    return table


def changes_table(summary: Summary) -> list[list[str]]:
    """Changes against both baselines (header first)."""
    table = [
        [
            "arm",
            "length vs unaware (hybrid)",
            "staleness vs unaware (hybrid)",
            "length vs unaware (blind)",
            "staleness vs unaware (blind)",
        ]
    ]
    for a in summary.arms:
        cells = {(c.baseline, c.metric): c.text() for c in a.changes}
        table.append(
            [a.arm.label]
            + [
                cells.get((b, m), "baseline" if BASELINES[b] == a.arm else "-")
                for b in ("hybrid", "blind")
                for m in ("length", "staleness")
            ]
        )
    return table


def format_table(table: Sequence[Sequence[str]]) -> str:
    widths = [max(len(r[i]) for r in table) for i in range(len(table[0]))]
    lines = ["  ".join(c.ljust(w) for c, w in zip(r, widths, strict=True)).rstrip() for r in table]
    lines.insert(1, "  ".join("-" * w for w in widths))
    return "\n".join(lines)


def plans_table(summary: Summary) -> list[list[str]]:
    """The plans' predicted metrics against the unaware plans' (header first)."""
    table = [["plan", "predicted length vs unaware plan", "predicted staleness vs unaware plan"]]
    table += [[s, length.text(), staleness.text()] for s, length, staleness in summary.plans]
    return table


def run_notes(summary: Summary) -> list[str]:
    """How many runs depend on the machine or hold unproven answers (none: an empty list)."""
    notes = []
    if summary.not_reproducible:
        notes.append(f"{summary.not_reproducible} not reproducible (a wall-clock limit fired)")
    if summary.budget_stopped:
        notes.append(
            f"{summary.budget_stopped} with reasoning calls stopped by their conflict budget"
            " (--budget)"
        )
    return notes


def format_summary(summary: Summary) -> str:
    """The text printed by ``uavdsl evaluate`` after the runs."""
    lines = [
        "; ".join([f"{summary.runs} runs", *run_notes(summary)]),
        format_table(summary_table(summary)),
        "",
        "change of the mean against the baselines, 95% CI, n = pairs where both succeeded:",
        format_table(changes_table(summary)),
    ]
    if summary.plans:
        lines += [
            "",
            "what the plans predict (one pair per mission), against the unaware plan:",
            format_table(plans_table(summary)),
        ]
    return "\n".join([*lines, "", summary.rule])
