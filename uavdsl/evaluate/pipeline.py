"""The only module of the evaluation that calls the front end, the planner and the simulator.

Everything else in :mod:`uavdsl.evaluate` sees plain data (:class:`PlanOutcome`,
:class:`Flight`), so a change in the planner's or the simulator's API is
adapted here and nowhere else.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

from uavdsl.model import Mission
from uavdsl.plan import Plan

__all__ = [
    "NETWORK_SETTINGS",
    "UnsupportedNetwork",
    "PlanOutcome",
    "Flight",
    "check_text",
    "plan",
    "fly",
    "resolve_network",
    "SIMULATED_NETWORKS",
]

NETWORK_SETTINGS = ("ideal", "unreliable", "file")
"""``--network``: the ideal network, the unreliable one, or whatever the mission file says."""


class UnsupportedNetwork(ValueError):
    """The requested network cannot be simulated by this build of uavdsl."""


@dataclass(frozen=True)
class PlanOutcome:
    """The mission plan of one strategy, or why there is none."""

    plan: Plan | None
    optimal: bool
    timed_out: bool
    seconds: float
    reason: str | None = None


@dataclass(frozen=True)
class Flight:
    """What one simulation run measured (the real world's metrics and the agents' work)."""

    length: int | None
    staleness: int | None
    explanations: int
    replans: int
    timeouts: int
    budget_hits: int
    """Reasoning calls their conflict budget stopped (reproducible, unlike timeouts)."""
    reproducible: bool
    seconds: float


def check_text(text: str, label: str) -> Mission:
    """The checked mission in ``text``; raises :class:`~uavdsl.diagnostics.MissionError`."""
    from uavdsl.checks.resolve import check
    from uavdsl.diagnostics import MissionError
    from uavdsl.grammar.loader import load_text

    loaded = load_text(text, label)
    result = check(loaded)
    if result.mission is None:
        raise MissionError(result.errors, loaded.sources)
    return result.mission


def _mission_network(mission: Mission) -> str:
    """What the mission file asks for: ``unreliable`` once it has network statements."""
    return "unreliable" if mission.network.declared else "ideal"


def resolve_network(mission: Mission, setting: str) -> str:
    """The network a run uses: ``ideal`` or ``unreliable`` (``file`` asks the mission)."""
    return _mission_network(mission) if setting == "file" else setting


def plan(mission: Mission, strategy: str, time_limit: float | None) -> PlanOutcome:
    """Plan ``mission`` under ``strategy`` (never raises for a mission without a plan)."""
    from uavdsl.solve.planner import NoPlan, plan_mission

    start = time.perf_counter()
    try:
        result = plan_mission(mission, strategy, time_limit=time_limit)
    except NoPlan as exc:
        return PlanOutcome(
            plan=None,
            optimal=False,
            timed_out=exc.timed_out,
            seconds=time.perf_counter() - start,
            reason=exc.message,
        )
    return PlanOutcome(
        plan=result.plan,
        optimal=result.optimal,
        timed_out=result.stats.timed_out,
        seconds=time.perf_counter() - start,
    )


SIMULATED_NETWORKS = ("ideal", "unreliable")
"""The networks the simulator offers (:data:`uavdsl.runtime.network.NETWORK_KINDS`)."""


def _network(mission: Mission, network: str, seed: int):
    """The simulated network of one run, seeded by the run's seed.

    ``unreliable`` on a mission without network statements is the unreliable
    layer with its defaults, which behaves exactly like the ideal network.
    """
    from uavdsl.runtime.network import network_for

    if network not in SIMULATED_NETWORKS:
        raise UnsupportedNetwork(f"unknown network {network!r}")
    return network_for(mission, seed, network)


def fly(
    mission: Mission,
    mission_plan: Plan,
    *,
    replan: bool,
    seed: int,
    network: str,
    reasoning_limit: float | None = None,
    budget: int | None = None,
) -> Flight:
    """Simulate ``mission_plan`` in the real world of ``mission`` with one agent per UAV."""
    from uavdsl.runtime.simulation import DEFAULT_CONFLICTS, simulate

    start = time.perf_counter()
    report = simulate(
        mission,
        mission_plan,
        replan=replan,
        seed=seed,
        time_limit=reasoning_limit,
        network=_network(mission, network, seed),
        conflicts=DEFAULT_CONFLICTS if budget is None else budget,
        jobs=1,  # an evaluation already runs one simulation per core
    )
    seconds = time.perf_counter() - start
    agents = report.agents.values()
    return Flight(
        length=report.metrics.length,
        staleness=report.metrics.staleness,
        explanations=sum(len(a.explanations) for a in agents),
        replans=sum(a.replans for a in agents),
        timeouts=sum(a.timeouts for a in agents),
        budget_hits=sum(a.budget_hits for a in agents),
        reproducible=report.reproducible,
        seconds=seconds,
    )
