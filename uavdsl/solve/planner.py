"""The centralized mission planner: multi-shot clingo over a growing horizon.

:func:`plan_mission` compiles the mission (:mod:`uavdsl.compile`), grounds
``base`` and ``check(0)``, then for ``t = 1, 2, ...`` grounds ``step(t)`` and
``check(t)``, switches the goal ``query(t)`` on (the previous one is
released) and solves. Nothing already ground is ground again. Horizons below
the compiler's proven length bound are ground in one call and reported
refuted without a solve (no plan can exist there).

Objective orders (spec section 3, Goal and optimality):

* ``length, staleness`` (default): the first satisfiable horizon ``t`` is the
  minimal mission length (a plan reaching the goal earlier would satisfy an
  earlier horizon, since the base never loses a picture); staleness is then
  minimized at ``t`` and the optimum found there is the lexicographic optimum.
* ``staleness, length``: the solve at horizon ``t`` returns the lexicographic
  optimum over all plans of length ``<= t`` (both objectives are sums over the
  steps, so a plan that finished earlier keeps its costs). That optimum can
  only improve as ``t`` grows, so the search stops at the mission horizon, or
  earlier as soon as a plan with staleness 0 is found (no plan can beat 0, and
  every plan of length ``<= t`` was already compared on length).

First plan on hard missions (length first): :func:`plan_mission` builds a
greedy plan in plain Python (:mod:`uavdsl.solve.greedy`, length ``L``). When
the search at a horizon up to ``L`` finds neither a plan nor a refutation
within :data:`PROBE_CONFLICTS` conflicts, a second control searches horizon
``L`` with a ``#heuristic`` that makes its first descent follow the greedy
plan (:func:`_guided_solve`); its best model is the anytime answer, then the
main search goes on where it stopped. Only the main search ever proves
optimality, so the optimum is the same as without the guide (docs/asp.md).

Deterministic: one solver thread, a fixed configuration, outputs sorted; the
same mission gives the same plan (the probe is a conflict count, not a time).
With a time limit the best plan found so far is returned with ``optimal=False``.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Literal

import clingo

from uavdsl.compile import Program, ProgramTooLarge, compile_mission
from uavdsl.compile.terms import name_term, point_term, symbol_int, symbol_name, symbol_point
from uavdsl.model import Mission, Point
from uavdsl.plan import Metrics, Plan, TargetMetrics
from uavdsl.solve.greedy import greedy_plan

__all__ = [
    "SOLVER_OPTIONS",
    "PROBE_CONFLICTS",
    "Progress",
    "SolveStats",
    "PlanResult",
    "NoPlan",
    "plan_mission",
    "solve_program",
    "decode_plan",
]

_GROUND_CHUNK = 8
"""Horizons below the length bound ground per call (the deadline is checked between calls)."""

SOLVER_OPTIONS = ("--opt-mode=opt", "--parallel-mode=1", "--seed=1", "--warn=none")
"""The fixed clingo configuration: same input, same plan."""

PROBE_CONFLICTS = 5000
"""Conflicts a horizon's search may spend, before any plan exists, until the guide is used.

A conflict count, not a time, so that the search path (and the plan) does not
depend on the machine's speed.
"""

GUIDE_OPTIONS = ("--heuristic=Domain",)
"""Extra options of the guided solve: ``#heuristic`` statements only act under Domain."""

GUIDE_SHARE = 0.25
"""The guided solve may use this share of the time left once it has a plan."""

ProgressStatus = Literal["unsat", "model", "optimum", "timeout", "probed"]


@dataclass(frozen=True)
class Progress:
    """One progress report: a horizon was decided, or a better model was found."""

    horizon: int
    status: ProgressStatus
    elapsed: float
    cost: tuple[int, ...] = ()


@dataclass(frozen=True)
class SolveStats:
    """What the solver did. Times are wall-clock seconds since the call started."""

    horizon: int
    """The last horizon ground."""
    ground_time: float
    solve_time: float
    total_time: float
    first_plan_time: float | None
    atoms: int
    rules: int
    models: int
    solve_calls: int
    optimal: bool
    timed_out: bool
    cost: tuple[int, ...] = ()
    """The best plan's optimization vector, highest priority first (as clingo prints it)."""

    def to_dict(self) -> dict[str, object]:
        return {
            "horizon": self.horizon,
            "ground_time": round(self.ground_time, 4),
            "solve_time": round(self.solve_time, 4),
            "total_time": round(self.total_time, 4),
            "first_plan_time": None
            if self.first_plan_time is None
            else round(self.first_plan_time, 4),
            "atoms": self.atoms,
            "rules": self.rules,
            "models": self.models,
            "solve_calls": self.solve_calls,
            "optimal": self.optimal,
            "timed_out": self.timed_out,
            "cost": list(self.cost),
        }


@dataclass(frozen=True)
class PlanResult:
    """A plan and how it was found; ``plan.optimal`` says whether optimality was proven."""

    plan: Plan
    stats: SolveStats
    program: Program = field(repr=False)

    @property
    def optimal(self) -> bool:
        return self.plan.optimal


class NoPlan(Exception):
    """No plan was found: none exists within the horizon, or the time limit ran out first.

    ``causes`` are what the planner could tell about why (unreachable target,
    picture that cannot get back in time); ``suggestion`` is what to change.
    """

    def __init__(
        self,
        message: str,
        *,
        stats: SolveStats,
        causes: Sequence[str] = (),
        suggestion: str | None = None,
    ) -> None:
        super().__init__(message)
        self.message = message
        self.stats = stats
        self.causes = tuple(causes)
        self.suggestion = suggestion

    @property
    def timed_out(self) -> bool:
        return self.stats.timed_out


@dataclass
class _Best:
    """The best model seen so far (written from clingo's on_model callback)."""

    symbols: tuple[clingo.Symbol, ...] = ()
    cost: tuple[int, ...] = ()
    horizon: int = -1
    proven: bool = False
    models: int = 0
    first_at: float | None = None
    guided: bool = False
    """The best model came from the guided solve (never a proven optimum)."""


_NOTHING_SOLVED = SolveStats(
    horizon=0,
    ground_time=0.0,
    solve_time=0.0,
    total_time=0.0,
    first_plan_time=None,
    atoms=0,
    rules=0,
    models=0,
    solve_calls=0,
    optimal=False,
    timed_out=False,
)


def plan_mission(
    mission: Mission,
    strategy: str = "aware",
    *,
    time_limit: float | None = None,
    progress: Callable[[Progress], None] | None = None,
) -> PlanResult:
    """Plan ``mission`` under ``strategy``; raises :class:`NoPlan` when no plan is found.

    ``time_limit`` (seconds, wall clock) bounds the whole call; when it runs out
    the best plan so far is returned with ``optimal=False``.
    """
    try:
        program = compile_mission(mission, strategy)
    except ProgramTooLarge as exc:
        raise NoPlan(exc.message, stats=_NOTHING_SOLVED, suggestion=exc.suggestion) from None
    first = greedy_plan(mission, strategy)
    guide = None if first is None else first.paths
    best, stats = solve_program(program, time_limit=time_limit, progress=progress, guide=guide)
    if not best.symbols:
        raise _no_plan(mission, program, stats, time_limit)
    plan = decode_plan(mission, program, best.symbols, optimal=stats.optimal)
    return PlanResult(plan=plan, stats=stats, program=program)


def solve_program(
    program: Program,
    *,
    time_limit: float | None = None,
    progress: Callable[[Progress], None] | None = None,
    options: Sequence[str] = (),
    guide: Mapping[str, Sequence[Point]] | None = None,
) -> tuple[_Best, SolveStats]:
    """Run the incremental search on a compiled program (also used by the benchmark).

    Returns the best model's shown symbols (empty when none) and the statistics.
    ``options`` are extra clingo options after :data:`SOLVER_OPTIONS` (the
    benchmark uses them to compare solver configurations). ``guide`` is a known
    plan (paths over steps ``0..L``, e.g. :func:`uavdsl.solve.greedy.greedy_plan`):
    with length first, when the search at a horizon up to ``L`` finds neither a
    plan nor a refutation within :data:`PROBE_CONFLICTS` conflicts, a guided
    solve at horizon ``L`` (:func:`_guided_solve`) finds a first plan before the
    search goes on. It never decides optimality (see docs/asp.md).
    """
    start = time.perf_counter()
    deadline = None if time_limit is None else start + max(time_limit, 0.0)
    ctl = clingo.Control([*SOLVER_OPTIONS, *options])
    ctl.add("base", [], program.facts)
    for module in program.modules:
        ctl.load(str(module))
    staleness_first = program.objectives[:1] == ("staleness",)
    best = _Best()
    ground_time = solve_time = 0.0
    calls = 0
    optimal = False
    # Horizons below the compiler's proven length bound have no plan: they are
    # ground without a solve (nothing to search), a few horizons per ground call
    # so that the deadline is checked in between (a ground call cannot be
    # interrupted).
    bound = min(program.length_bound or 0, program.horizon + 1)
    g0 = time.perf_counter()
    ctl.ground([("base", []), ("check", [clingo.Number(0)])])
    next_horizon = 1
    while next_horizon < bound and not _past(deadline):
        last = min(next_horizon + _GROUND_CHUNK, bound)
        ctl.ground([part for t in range(next_horizon, last) for part in _step_parts(t)])
        next_horizon = last
    ground_time += time.perf_counter() - g0
    timed_out = next_horizon < bound
    horizon = next_horizon - 1
    for t in range(min(next_horizon, bound)):
        if progress is not None:
            progress(Progress(t, "unsat", time.perf_counter() - start))
    guide_length = _guide_length(guide, program, bound)
    prepared = bound - 1
    t = bound
    while t <= (bound - 1 if timed_out else program.horizon):
        g0 = time.perf_counter()
        if t > prepared:
            prepared = horizon = t
            if t > 0:
                ctl.ground(_step_parts(t))
                ctl.release_external(clingo.Function("query", [clingo.Number(t - 1)]))
            ctl.assign_external(clingo.Function("query", [clingo.Number(t)]), True)
        s0 = time.perf_counter()
        ground_time += s0 - g0
        if _past(deadline):
            timed_out = True
            break
        probe = guide is not None and guide_length is not None and t <= guide_length
        probe = probe and not best.symbols
        status = _solve_horizon(
            ctl, t, best, start, deadline, conflicts=PROBE_CONFLICTS if probe else None
        )
        if status == "model":
            # The probe's conflicts ran out after a plan was found: optimize on
            # (a new solve call; what the probe learnt is kept).
            status = _solve_horizon(ctl, t, best, start, deadline)
        calls += 1
        solve_time += time.perf_counter() - s0
        if status == "probed":
            # Neither a plan nor a refutation came quickly: find a first plan at
            # the guide's length, then search horizon t again (nothing is lost:
            # clingo keeps what it learnt).
            assert guide is not None and guide_length is not None
            g0 = time.perf_counter()
            guided = _guided_solve(program, guide, guide_length, best, start, deadline, options)
            solve_time += time.perf_counter() - g0
            calls += 1
            guide_length = None
            if progress is not None and guided:
                progress(Progress(guided, "model", time.perf_counter() - start, best.cost))
            continue
        if progress is not None:
            progress(Progress(t, status, time.perf_counter() - start, best.cost))
        if status == "timeout":
            timed_out = True
            break
        t += 1
        if status == "unsat":
            continue
        if not staleness_first:
            optimal = True
            break
        if best.cost and best.cost[0] == 0:
            optimal = True
            break
    else:
        # Staleness first: every horizon up to the mission's was solved to optimality.
        optimal = bool(best.symbols) and staleness_first
    lp = ctl.statistics["problem"]["lp"] if calls else {"atoms": 0, "rules": 0}
    stats = SolveStats(
        horizon=horizon,
        ground_time=ground_time,
        solve_time=solve_time,
        total_time=time.perf_counter() - start,
        first_plan_time=best.first_at,
        atoms=int(lp["atoms"]),
        rules=int(lp["rules"]),
        models=best.models,
        solve_calls=calls,
        optimal=optimal and not timed_out,
        timed_out=timed_out,
        cost=tuple(best.cost),
    )
    return best, stats


def _step_parts(t: int) -> list[tuple[str, list[clingo.Symbol]]]:
    """The program parts that add horizon ``t``: the transition and the state laws."""
    return [("step", [clingo.Number(t)]), ("check", [clingo.Number(t)])]


def _past(deadline: float | None) -> bool:
    return deadline is not None and time.perf_counter() >= deadline


def _guide_length(
    guide: Mapping[str, Sequence[Point]] | None, program: Program, bound: int
) -> int | None:
    """The guide's length when it can help: length first, within ``bound..horizon``."""
    if guide is None or program.objectives[:1] != ("length",):
        return None
    length = max((len(p) for p in guide.values()), default=0) - 1
    return length if bound <= length <= program.horizon else None


def _guided_solve(
    program: Program,
    guide: Mapping[str, Sequence[Point]],
    length: int,
    best: _Best,
    start: float,
    deadline: float | None,
    options: Sequence[str],
) -> int | None:
    """Search horizon ``length`` in a separate control whose first descent follows ``guide``.

    The same program, ground to ``length`` at once, plus ``guide_at/3`` facts and
    a ``#heuristic`` sign preference for them (heuristics change the order of
    the search, never the answer sets). Runs until its first model, then on for
    :data:`GUIDE_SHARE` of the time left (or to its optimum). Its best model
    becomes the anytime answer; it is never reported optimal. Returns the
    horizon when a model was found.
    """
    own = [o for o in options if not o.startswith("--heuristic")]  # the guide needs Domain
    ctl = clingo.Control([*SOLVER_OPTIONS, *own, *GUIDE_OPTIONS])
    facts = [program.facts]
    for uav, path in sorted(guide.items()):
        u = name_term(uav)
        facts += [f"guide_at({u},{point_term(p)},{s})." for s, p in enumerate(path)]
    ctl.add("base", [], "\n".join(facts) + "\n")
    for module in program.modules:
        ctl.load(str(module))
    ctl.add("check", ["t"], "#heuristic h(at(U,L),t) : guide_at(U,L,t). [1,true]")
    parts = [("base", []), ("check", [clingo.Number(0)])]
    parts += [part for t in range(1, length + 1) for part in _step_parts(t)]
    ctl.ground(parts)
    ctl.assign_external(clingo.Function("query", [clingo.Number(length)]), True)
    found: list[tuple[tuple[clingo.Symbol, ...], tuple[int, ...]]] = []

    def on_model(model: clingo.Model) -> None:
        found.append((tuple(model.symbols(shown=True)), tuple(model.cost)))
        if best.first_at is None:
            best.first_at = time.perf_counter() - start

    with ctl.solve(on_model=on_model, async_=True) as handle:  # type: ignore[call-overload]
        while not handle.wait(0.05):
            if _past(deadline):
                break
            if found:
                if deadline is not None:
                    # The first plan is in: improve it for a share of the time left.
                    handle.wait(GUIDE_SHARE * max(deadline - time.perf_counter(), 0.0))
                break
        handle.cancel()
        handle.get()
    best.models += len(found)
    if not found:
        return None
    # Without a deadline only the first model counts (how many more arrive
    # before the cancel depends on timing; the main search decides the answer).
    symbols, cost = found[-1] if deadline is not None else found[0]
    if not best.symbols or cost < best.cost:
        best.symbols, best.cost, best.horizon, best.guided = symbols, cost, length, True
    return length


def _solve_horizon(
    ctl: clingo.Control,
    t: int,
    best: _Best,
    start: float,
    deadline: float | None,
    *,
    conflicts: int | None = None,
) -> ProgressStatus:
    """Optimize at horizon ``t``; the last model clingo reports is the optimum.

    With ``conflicts`` the search stops after that many conflicts: ``probed``
    when no plan was found by then, ``model`` when one was but not proven
    optimal (the same configuration otherwise, so the search path is the same
    as without the limit up to that point).
    """
    found: list[tuple[tuple[clingo.Symbol, ...], tuple[int, ...]]] = []
    solve = ctl.configuration.solve
    if conflicts is not None:
        solve.solve_limit = str(conflicts)  # type: ignore[union-attr]

    def on_model(model: clingo.Model) -> None:
        found.append((tuple(model.symbols(shown=True)), tuple(model.cost)))
        if best.first_at is None:
            best.first_at = time.perf_counter() - start

    with ctl.solve(on_model=on_model, async_=True) as handle:  # type: ignore[call-overload]
        if deadline is None:
            handle.wait()
            finished = True
        else:
            finished = handle.wait(max(deadline - time.perf_counter(), 0.0))
            if not finished:
                handle.cancel()
        result = handle.get()
    if conflicts is not None:
        solve.solve_limit = "umax"  # type: ignore[union-attr]
    best.models += len(found)
    if found:
        symbols, cost = found[-1]
        # A later horizon only replaces the best when strictly better (staleness
        # first); with length first the first satisfiable horizon ends the search,
        # and its proven optimum is the answer even when a guided solve
        # (_guided_solve) or the probe at this horizon met a plan as good.
        again = best.guided or best.horizon == t
        proven = finished and result.exhausted and again and cost == best.cost
        if not best.symbols or cost < best.cost or proven:
            best.symbols, best.cost, best.horizon, best.guided = symbols, cost, t, False
    if not finished:
        return "timeout"
    if result.unsatisfiable:
        return "unsat"
    if conflicts is not None and not result.exhausted:
        # The conflict limit stopped the search (with models found, clingo
        # still says SAT): nothing is proven.
        return "model" if found else "probed"
    return "optimum"


def decode_plan(
    mission: Mission,
    program: Program,
    symbols: Sequence[clingo.Symbol],
    *,
    optimal: bool,
) -> Plan:
    """Read the plan and the predicted metrics from an answer set's shown symbols.

    Paths end at the predicted mission length: later moves cannot change any
    metric (every picture is already at the base).
    """
    at: dict[str, dict[int, Point]] = {u: {} for u in mission.uavs}
    taken: dict[str, int] = {}
    received: dict[str, int] = {}
    for sym in symbols:
        if sym.match("h", 2) and sym.arguments[0].match("at", 2):
            fluent, step = sym.arguments
            uav = symbol_name(fluent.arguments[0])
            at[uav][symbol_int(step)] = symbol_point(fluent.arguments[1])
        elif sym.match("taken", 2):
            taken[symbol_name(sym.arguments[0])] = symbol_int(sym.arguments[1])
        elif sym.match("received", 2):
            received[symbol_name(sym.arguments[0])] = symbol_int(sym.arguments[1])
    targets = {t: TargetMetrics(taken.get(t), received.get(t)) for t in mission.targets}
    length = max(received.values(), default=0) if len(received) == len(targets) else None
    end = length if length is not None else max((max(s) for s in at.values() if s), default=0)
    paths = {u: tuple(at[u][s] for s in range(end + 1)) for u in mission.uavs}
    return Plan(
        mission=mission.name,
        strategy=program.strategy,
        optimal=optimal,
        paths=paths,
        metrics=Metrics(targets=targets, length=length),
        objectives=tuple(program.objectives),
    )


def _no_plan(
    mission: Mission, program: Program, stats: SolveStats, time_limit: float | None
) -> NoPlan:
    """Explain a failed search: what the front end's lint and the compiler's bound can tell."""
    if stats.timed_out:
        return NoPlan(
            f"no plan found within the time limit of {time_limit:g} s "
            f"(searched horizons 0..{stats.horizon})",
            stats=stats,
            suggestion="raise --time-limit",
        )
    causes = list(_lint_causes(mission))
    bound = program.length_bound
    suggestion = "raise the horizon, add relays or waypoints, or use more UAVs"
    unreachable = any(c.startswith("W101") for c in causes) or (bound is None and not causes)
    if bound is None and not causes:
        causes.append("a target cannot be reached by any UAV through neighbour pairs")
    elif bound is not None and bound > mission.horizon:
        causes.append(f"under strategy {program.strategy}, every plan needs at least {bound} steps")
        suggestion = f"raise the horizon to at least {bound}"
    if unreachable:
        # No horizon helps a target that no chain of neighbour pairs leads to.
        suggestion = (
            "connect the target: add waypoints within the move range of it, "
            "or a `link` to it, or raise the move range"
        )
    return NoPlan(
        f"no plan reaches the goal within horizon {mission.horizon}",
        stats=stats,
        causes=causes,
        suggestion=suggestion,
    )


def _lint_causes(mission: Mission) -> list[str]:
    """W101 (unreachable target) and W104 (undeliverable picture) from the front end's lint."""
    try:
        from uavdsl.checks.lint import lint
    except ImportError:
        return []
    try:
        diagnostics = lint(mission)
    except Exception:  # a lint failure must not hide the planner's own answer
        return []
    return [f"{d.code} {d.message}" for d in diagnostics if d.code in ("W101", "W104")]
