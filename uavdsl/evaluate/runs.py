"""One run of an evaluation: its inputs (:class:`RunSpec`), its key, and the row it gives.

:func:`run_task` is the task every engine executes: a pure function of the
mission text and the run's parameters that returns one row (a plain ``dict``),
so that where it runs cannot change what it returns. It never raises for a
problem of the run itself (a mission without a plan, an exception in the
planner): that becomes the row's ``status`` and ``error``.

Row fields (``docs/evaluation.md``, "Rows"), in this order; the last two are
the timing columns, measurements that differ between any two runs and are
left out with ``--no-timing``.
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Mapping
from dataclasses import asdict, dataclass
from typing import Any

from uavdsl import __version__

__all__ = [
    "FIELDS",
    "TIMING_FIELDS",
    "STATUSES",
    "RunSpec",
    "run_key",
    "run_task",
    "failed_row",
]

FIELDS = (
    "mission",
    "strategy",
    "seed",
    "replan",
    "network",
    "status",
    "predicted_length",
    "predicted_staleness",
    "optimal",
    "length",
    "staleness",
    "success",
    "explanations",
    "replans",
    "timeouts",
    "budget_hits",
    "reproducible",
    "scripted_events",
    "error",
    "key",
    "solve_seconds",
    "simulation_seconds",
)
"""Every column of a results table, in order."""

TIMING_FIELDS = ("solve_seconds", "simulation_seconds")
"""Wall-clock measurements: never compared for identity, omitted with ``--no-timing``."""

STATUSES = ("ok", "no-plan", "error", "worker-died")
"""``ok``: simulated; ``no-plan``: the strategy found no mission plan; ``error``: an
exception in the run; ``worker-died``: the process running it went away."""


@dataclass(frozen=True)
class RunSpec:
    """Everything one run depends on; workers need nothing else (no shared file system)."""

    mission: str
    """The mission's label in the results (its path as found)."""
    text: str
    """The mission file's text."""
    strategy: str
    seed: int
    replan: bool
    network: str
    """``ideal``, ``unreliable`` or ``file``."""
    time_limit: float | None
    """Seconds for the mission planner (``None``: no limit)."""
    reasoning_limit: float | None = None
    """Seconds for each reasoning call of an agent (``None``: the simulator's default)."""
    budget: int | None = None
    """Solver conflicts for each reasoning call of an agent (``None``: the simulator's default)."""

    @property
    def key(self) -> str:
        return run_key(self)


def run_key(spec: RunSpec) -> str:
    """The run's identity in the results store: a hash of its inputs and the uavdsl version.

    The label is not part of it: the same text with the same parameters is the same run.
    The default budget is left out, so stores written before ``budget`` existed still resume.
    """
    inputs = asdict(spec)
    del inputs["mission"]
    if inputs["budget"] is None:
        del inputs["budget"]
    inputs["uavdsl"] = __version__
    canonical = json.dumps(inputs, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(canonical.encode("utf-8")).hexdigest()[:20]


def _row(spec: RunSpec, **values: Any) -> dict[str, Any]:
    row: dict[str, Any] = dict.fromkeys(FIELDS)
    row.update(
        mission=spec.mission,
        strategy=spec.strategy,
        seed=spec.seed,
        replan=spec.replan,
        network=spec.network,
        success=False,
        key=spec.key,
    )
    row.update(values)
    return row


def failed_row(spec: RunSpec, status: str, error: str) -> dict[str, Any]:
    """The row of a run that produced no result (``error`` or ``worker-died``)."""
    return _row(spec, status=status, error=error)


def _round(seconds: float) -> float:
    return round(seconds, 4)


_PLANS: dict[tuple[str, str, str, float | None], Any] = {}
"""Mission plans already made in this process: the planner is deterministic, so a run
that needs the same plan as an earlier one (another seed, the other replan setting)
reuses it instead of planning again."""


def run_task(spec: RunSpec) -> dict[str, Any]:
    """Plan and simulate one run; the row (``FIELDS``) as a plain ``dict``."""
    from uavdsl.diagnostics import MissionError
    from uavdsl.evaluate import pipeline

    try:
        mission = pipeline.check_text(spec.text, spec.mission)
    except MissionError as exc:
        first = exc.diagnostics[0] if exc.diagnostics else None
        return failed_row(spec, "error", f"mission does not check: {first}")
    events = len(mission.events)
    try:
        network = pipeline.resolve_network(mission, spec.network)
        digest = hashlib.sha256(spec.text.encode("utf-8")).hexdigest()
        cache_key = (digest, spec.strategy, network, spec.time_limit)
        outcome = _PLANS.get(cache_key)
        if outcome is None:
            outcome = pipeline.plan(mission, spec.strategy, spec.time_limit)
            if len(_PLANS) > 256:
                _PLANS.clear()
            _PLANS[cache_key] = outcome
        if outcome.plan is None:
            return _row(
                spec,
                network=network,
                status="no-plan",
                scripted_events=events,
                timeouts=int(outcome.timed_out),
                budget_hits=0,
                reproducible=not outcome.timed_out,
                error=outcome.reason,
                solve_seconds=_round(outcome.seconds),
            )
        predicted = outcome.plan.metrics
        flight = pipeline.fly(
            mission,
            outcome.plan,
            replan=spec.replan,
            seed=spec.seed,
            network=network,
            reasoning_limit=spec.reasoning_limit,
            budget=spec.budget,
        )
    except Exception as exc:  # a run's failure is its row, never the evaluation's
        return failed_row(spec, "error", f"{type(exc).__name__}: {exc}")
    return _row(
        spec,
        network=network,
        status="ok",
        predicted_length=predicted.length,
        predicted_staleness=predicted.staleness,
        optimal=outcome.optimal,
        length=flight.length,
        staleness=flight.staleness,
        success=flight.length is not None,
        explanations=flight.explanations,
        replans=flight.replans,
        timeouts=flight.timeouts + int(outcome.timed_out),
        budget_hits=flight.budget_hits,
        reproducible=flight.reproducible and not outcome.timed_out,
        scripted_events=events,
        solve_seconds=_round(outcome.seconds),
        simulation_seconds=_round(flight.seconds),
    )


def without_timing(row: Mapping[str, Any]) -> dict[str, Any]:
    """The row without its wall-clock columns (what identity across engines compares)."""
    return {k: v for k, v in row.items() if k not in TIMING_FIELDS}
