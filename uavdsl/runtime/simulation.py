"""The simulation loop: the ground truth, one agent per UAV, and the report.

:func:`simulate` runs a mission plan in the real world (docs/world-model.md)
with its events (docs/agents.md). Each step it hands every UAV still under its
controller's command its observation, collects the agents' actions, and
advances the world; it stops when the base has every picture (the metrics
cannot change after it) or at the horizon. A UAV that aborted, was lost or was
diverted has left its controller: its agent no longer runs. A mission that
fails is reported as failed.

The agents of one step reason at the same time, on up to ``jobs`` threads: each
has its own history and its own solver, and clingo releases Python's lock while
it grounds and solves, so on a machine with several cores the step takes about
as long as its slowest agent. Every call is bounded by a count of conflicts,
not by the clock, and the decisions are collected in the mission's UAV order,
so the report is the same, byte for byte, whatever ``jobs`` is.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import ThreadPoolExecutor
from contextlib import contextmanager
from typing import Any, TypeVar

from uavdsl import limits
from uavdsl.compile.size import position_cells
from uavdsl.diagnostics import Diagnostic, MissionError, Span
from uavdsl.model import Mission, Point
from uavdsl.plan import Plan
from uavdsl.runtime.agent import Agent, BlindAgent, Decision, brief
from uavdsl.runtime.network import SimulatedNetwork, network_for
from uavdsl.runtime.observation import Observation
from uavdsl.runtime.reasoning import CONFLICT_BUDGET, SAFETY_NET_SECONDS
from uavdsl.runtime.report import SimulationReport, StepRecord, UavRecord
from uavdsl.runtime.sharing import PlanBoard
from uavdsl.runtime.truth import GroundTruth, WorldState

__all__ = [
    "PlanMismatch",
    "SimulationTooLarge",
    "DEFAULT_TIME_LIMIT",
    "DEFAULT_CONFLICTS",
    "agent_cells",
    "available_cores",
    "check_simulation_size",
    "simulate",
]

DEFAULT_TIME_LIMIT = SAFETY_NET_SECONDS
"""Seconds allowed to each reasoning call of an agent at the default budget: the safety net
behind it (:func:`~uavdsl.runtime.reasoning.safety_net` for another budget)."""

DEFAULT_CONFLICTS = CONFLICT_BUDGET
"""Conflicts allowed to each reasoning call: the deterministic budget."""


class PlanMismatch(ValueError):
    """The plan cannot be run in this mission (another mission's, or a UAV without a path)."""


class SimulationTooLarge(MissionError):
    """The agents of this mission would ground more than ``limits.MAX_AGENT_CELLS`` (E601)."""


def available_cores() -> int:
    """The number of cores this process may use (the default for parallel work)."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # not on Linux
        return max(1, os.cpu_count() or 1)


@contextmanager
def _turns(jobs: int) -> Iterator[ThreadPoolExecutor | None]:
    """A pool of ``jobs`` threads that builds the agents and runs their turns, or ``None``
    to do both one agent after the other."""
    if jobs <= 1:
        yield None
        return
    pool = ThreadPoolExecutor(max_workers=jobs, thread_name_prefix="uavdsl-agent")
    try:
        yield pool
    finally:
        # On an error or an interrupt, do not start the turns still queued.
        pool.shutdown(wait=True, cancel_futures=True)


_T = TypeVar("_T")


def _each(
    pool: ThreadPoolExecutor | None, fn: Callable[..., _T], *args: Iterable[Any]
) -> Iterator[_T]:
    """``fn`` over ``args`` on the pool's threads (results in order), or in turn without one."""
    return pool.map(fn, *args) if pool is not None else map(fn, *args)


def _turn(agent: Agent | BlindAgent, observation: Observation, spent: bool) -> Decision:
    """One agent's turn: its decision, or its lost-link behaviour once the work is spent."""
    if isinstance(agent, Agent) and spent:
        return agent.give_up(observation)
    return agent.decide(observation)


def agent_cells(mission: Mission) -> int:
    """What the agents of ``mission`` may ground together: agents x UAVs x position cells."""
    n = len(mission.uavs)
    return n * n * position_cells(mission)


def check_simulation_size(mission: Mission) -> int:
    """The agents' cells (:func:`agent_cells`); raises :class:`SimulationTooLarge` past the
    limit, located at the last UAV's declaration (or the mission file)."""
    cells = agent_cells(mission)
    if cells <= limits.MAX_AGENT_CELLS:
        return cells
    last = mission.uavs[-1] if mission.uavs else None
    span = mission.spans.get(last) if last is not None else None
    span = span if span is not None else Span.point(mission.source)
    n = len(mission.uavs)
    diagnostic = Diagnostic(
        "E601",
        f"the mission is too large to simulate: its {n} agents would ground {cells:,} "
        f"(agent, UAV, location, step) cells up to horizon {mission.horizon} (limit "
        f"MAX_AGENT_CELLS = {limits.MAX_AGENT_CELLS:,})",
        span,
        help="lower the `horizon`, or use fewer UAVs or locations",
    )
    sources: dict[str, str] = {}
    try:
        with open(span.file, encoding="utf-8") as f:
            sources[span.file] = f.read(limits.MAX_FILE_BYTES)
    except (OSError, UnicodeDecodeError, ValueError):
        pass
    raise SimulationTooLarge([diagnostic], sources)


def _check_plan(mission: Mission, plan: Plan) -> None:
    if plan.mission != mission.name:
        raise PlanMismatch(f"the plan is for mission {plan.mission!r}, not {mission.name!r}")
    missing = [u for u in mission.uavs if not plan.paths.get(u)]
    if missing:
        raise PlanMismatch(f"the plan has no path for {', '.join(missing)}")
    unknown = sorted(set(plan.paths) - set(mission.uavs))
    if unknown:
        raise PlanMismatch(f"the plan moves {', '.join(unknown)}, not UAVs of the mission")
    for u in mission.uavs:
        if plan.paths[u][0] != mission.position[u]:
            raise PlanMismatch(f"the plan starts {u} at {plan.paths[u][0]}, not at its start")


def _status(uav: str, status: str, decisions: dict[str, Decision], done: set[str]) -> str:
    """The reported status: the world's, with ``done`` and ``lost-link`` for active UAVs
    whose agent achieved its goal or follows its lost-link behaviour."""
    if status != "active":
        return status
    if uav in done:
        return "done"
    decision = decisions.get(uav)
    return "lost-link" if decision is not None and decision.lost_link else status


def _record(
    state: WorldState, received: dict[str, int], decisions: dict[str, Decision], done: set[str]
) -> StepRecord:
    uavs = {
        u: UavRecord(s.at, _status(u, s.status, decisions, done), s.radio, s.pictures)
        for u, s in state.uavs.items()
    }
    contact = tuple(sorted((tuple(sorted(g)) for g in state.groups), key=lambda g: g[0]))
    return StepRecord(
        step=state.step,
        uavs=uavs,
        down=state.down,
        blocked=state.blocked,
        links=tuple(sorted(tuple(sorted(p)) for p in state.links)),  # type: ignore[misc]
        contact=contact,
        holdings=state.holdings,
        base_pictures=state.base_pictures,
        received=dict(received),
        events=state.events,
        refused=state.refused,
        agents=decisions,
        network=state.network,
    )


def simulate(
    mission: Mission,
    plan: Plan,
    *,
    replan: bool = True,
    seed: int = 0,
    time_limit: float | None = None,
    network: SimulatedNetwork | None = None,
    reuse: bool = True,
    conflicts: int = DEFAULT_CONFLICTS,
    max_work: int = limits.MAX_REASONING_WORK,
    jobs: int | None = None,
    share_plans: bool | None = None,
) -> SimulationReport:
    """Run ``plan`` in ``mission``'s real world with one agent per UAV.

    ``replan=False`` executes the plan blindly (no agent reasons). ``seed`` seeds
    the network layer and the solver; the same input gives the same report.
    ``conflicts`` bounds every reasoning call deterministically (the solver's
    conflicts); ``time_limit`` (seconds) is the safety net behind it (``None``: the
    budget's, :func:`~uavdsl.runtime.reasoning.safety_net`), and a run in which it
    fired is not reproducible (``SimulationReport.reproducible``);
    ``reuse=False`` re-grounds each call from scratch (for the benchmark). Raises
    :class:`PlanMismatch` for a plan that does not belong to the mission; never
    raises for a failed mission.

    The cost is bounded: a mission whose agents would ground more than
    ``limits.MAX_AGENT_CELLS`` is refused up front (:class:`SimulationTooLarge`, a
    located E601), and once the agents together have spent ``max_work`` (default
    ``limits.MAX_REASONING_WORK``) they stop reasoning and follow the lost-link
    behaviour for the rest of the run.

    ``jobs`` is how many agents reason at the same time (default: the cores this
    process may use, see the module docstring); it changes how long the run takes,
    never its report. Pass 1 where simulations already run in parallel.

    ``share_plans`` overrides the mission's ``share plans`` (``None``: the file's):
    whether the agents tell their plans to the partners in radio contact
    (:mod:`uavdsl.runtime.sharing`).
    """
    if conflicts < 1:
        raise ValueError(f"a reasoning call needs a budget of at least 1 conflict, not {conflicts}")
    _check_plan(mission, plan)
    if replan:
        check_simulation_size(mission)
    world = GroundTruth(mission, network if network is not None else network_for(mission, seed))
    sharing = replan and (mission.share_plans if share_plans is None else share_plans)

    def build(uav: str) -> Agent | BlindAgent:
        briefing = brief(mission, plan, uav)
        if not replan:
            return BlindAgent(briefing)
        return Agent(
            briefing,
            time_limit=time_limit,
            seed=seed,
            reuse=reuse,
            conflicts=conflicts,
            share_plans=sharing,
        )

    board = PlanBoard({u: tuple(plan.paths[u]) for u in mission.uavs}) if sharing else None
    done: set[str] = set()
    steps: list[StepRecord] = []
    work = 0
    threads = min(available_cores() if jobs is None else jobs, len(mission.uavs)) if replan else 1
    with _turns(threads) as pool:
        # Each agent grounds its own program as it is built: on the pool, at the same time.
        built = _each(pool, build, mission.uavs)
        agents: dict[str, Agent | BlindAgent] = dict(zip(mission.uavs, built, strict=True))
        while True:
            state = world.state
            active = [u for u in mission.uavs if state.uavs[u].status == "active"]
            observations = [world.observe(u) for u in active]
            if board is not None:
                observations = [board.deliver(o, active) for o in observations]
            turn_args = (
                [agents[u] for u in active],
                observations,
                [work >= max_work] * len(active),
            )
            turns = _each(pool, _turn, *turn_args)
            decisions: dict[str, Decision] = dict(zip(active, turns, strict=True))
            done.update(u for u, d in decisions.items() if d.done)
            if board is not None:
                board.tell(decisions, {o.uav: o.in_contact for o in observations})
            steps.append(_record(state, world.recorder.received, decisions, done))
            work = sum(a.reasoner.work for a in agents.values() if isinstance(a, Agent))
            if world.recorder.done or state.step >= mission.horizon:
                break
            intents: dict[str, Point] = {u: d.move_to for u, d in decisions.items()}
            world.advance(intents)
    return SimulationReport(
        mission=mission,
        strategy=plan.strategy,
        seed=seed,
        replan=replan,
        plan={u: tuple(plan.paths[u]) for u in mission.uavs},
        predicted=plan.metrics,
        metrics=world.recorder.metrics(),
        steps=tuple(steps),
        agents={u: a.report() for u, a in agents.items()},
        network=world.network.summary(),
        share_plans=sharing,
        budget=conflicts if replan else None,
    )
