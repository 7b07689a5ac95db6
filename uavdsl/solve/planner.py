"""The centralized mission planner: multi-shot clingo, one control, anytime.

:func:`plan_mission` compiles the mission (:mod:`uavdsl.compile`), builds a
greedy plan in plain Python (:mod:`uavdsl.solve.greedy`) and searches with one
clingo control. Every solve call is bounded by a deterministic
:class:`~uavdsl.solve.budget.Budget` of conflicts; a wall-clock
:class:`~uavdsl.solve.budget.Deadline` (``--time-limit``, from the command's
start) is only a safety net, and a plan it stopped is marked not reproducible.

"Optimal" refers to the mission's objectives (length, staleness, in the
file's order). The contact tie-break of ``planning.lp`` is switched off while
they are proven (external ``tie_break_on``) and improved afterwards for at
most :data:`TIE_BREAK_CONFLICTS` conflicts: it can only choose among plans
already proven optimal, so it never turns a proven plan into an unproven one.
:attr:`SolveStats.proven` names the levels that are proven.

Length first (default): horizons below the compiler's proven length bound are
ground without a solve (no plan can exist there). Then for ``t = bound, ...``
the search at ``query(t)`` either refutes ``t`` (the lower bound rises), or
finds a plan of length ``t`` (the minimal length) and optimizes the next
objective there to a proof. When that search meets neither a plan nor a
refutation within :data:`PROBE_CONFLICTS` conflicts, the anytime path starts:
the greedy plan becomes the first plan (assumed into the same control at once,
no second control), and large-neighbourhood search improves it
(:func:`_improve`: all but a window of the plan is fixed by assumptions, the
window -- one UAV, a time slice, a UAV in a time slice -- is re-optimized at
``within(L)``, plans of length at most ``L``), taking turns with the proof
search at ``t``, whose conflict allowance doubles each turn. Only the proof
search raises the lower bound or proves an optimum; the neighbourhood search
only finds better plans.

Staleness first: the program is ground to the mission horizon once and solved
once at ``within(H)`` (the lexicographic optimum over all plans of length at
most ``H``; measured 1.8x faster on the paper mission than solving every
horizon in turn, docs/performance.md), with the same anytime turns.

Deterministic: one solver thread, a fixed configuration, conflict counts
instead of times, outputs sorted; the same mission gives the same plan.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Literal

import clingo

from uavdsl.compile import Program, ProgramTooLarge, compile_mission
from uavdsl.compile.terms import name_term, point_term, symbol_int, symbol_name, symbol_point
from uavdsl.model import Mission, Point
from uavdsl.plan import Metrics, Plan, TargetMetrics
from uavdsl.solve.budget import DEFAULT_BUDGET, Budget, Deadline
from uavdsl.solve.greedy import greedy_plan

__all__ = [
    "SOLVER_OPTIONS",
    "PROBE_CONFLICTS",
    "TIE_BREAK_CONFLICTS",
    "WINDOW_CONFLICTS",
    "Progress",
    "SolveStats",
    "PlanResult",
    "NoPlan",
    "plan_mission",
    "solve_program",
    "decode_plan",
]

_GROUND_CHUNK = 4
"""Horizons ground per call when several are (the deadline is checked in between)."""

_LARGE_CHUNK_ATOMS = 10_000
"""Atoms one ground call may add before the driver grounds one horizon per call.

About 0.2 s of grounding on the shared machine. A count, not a time: the
order in which horizons are ground numbers the solver's variables, which
steers its search, so a switch that depended on the clock (as it once did)
gave a loaded machine other plans, even under the same conflict budget
(relay_failure among them)."""

SOLVER_OPTIONS = ("--opt-mode=opt", "--parallel-mode=1", "--seed=1", "--warn=none")
"""The fixed clingo configuration: same input, same plan."""

PROBE_CONFLICTS = 5000
"""Conflicts a horizon's proof search may spend, before any plan exists, until the anytime path.

A conflict count, not a time, so that the search path (and the plan) does not
depend on the machine's speed. Each later turn of the proof search gets twice
the previous allowance.
"""

WINDOW_CONFLICTS = 500
"""Conflicts one neighbourhood (window) of the large-neighbourhood search may spend.

Measured on 3u/4t/400l and 625l (60 s, loaded machine): 2000 gave one
improvement (47 -> 45) in 60 s on 400 locations and none on 625; 500 gave
47 -> 44 -> 42 and 41 -> 39; 200 none (most windows stop before a model).
"""

SEED_FIRST_ATOMS = 50_000
"""Programs this large (symbolic atoms ground below the length bound) start from the greedy plan.

On them a refutation can take long, so the greedy plan is assumed into the
control before the proof search, and every refutation is followed by a turn
of the neighbourhood search (the better plan is there at once). Smaller
programs seed only when the proof search is stuck (measured: 4 UAVs / 225
locations has ~59k atoms, 3 UAVs / 144 locations ~31k; docs/performance.md).
"""

TIE_BREAK_CONFLICTS = 20000
"""Conflicts the tie-break may spend once the objectives are proven (best effort)."""

ProgressStatus = Literal["unsat", "model", "optimum", "timeout", "probed", "improved", "budget"]


@dataclass(frozen=True)
class Progress:
    """One progress report: a horizon was decided, or a better plan was found."""

    horizon: int
    status: ProgressStatus
    elapsed: float
    cost: tuple[int, ...] = ()
    lower_bound: int | None = None
    """The proven lower bound on the length at that moment (``None``: none known)."""
    length: int | None = None
    """The best plan's length at that moment (``None``: no plan yet)."""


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
    """The wall-clock deadline stopped the search: the plan is not reproducible."""
    cost: tuple[int, ...] = ()
    """The best plan's optimization vector, highest priority first (as clingo prints it)."""
    proven: tuple[str, ...] = ()
    """The objectives proven optimal, in priority order (a prefix of the mission's)."""
    tie_break_proven: bool = False
    budget_exhausted: bool = False
    """The deterministic conflict budget stopped the search (reproducible)."""
    conflicts: int = 0
    """Conflicts spent by all solve calls."""
    length_lower_bound: int | None = None
    """The proven lower bound on the mission length when the search ended."""
    improvements: int = 0
    """Better plans found by the neighbourhood search."""

    @property
    def reproducible(self) -> bool:
        return not self.timed_out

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
            "proven": list(self.proven),
            "tie_break_proven": self.tie_break_proven,
            "budget_exhausted": self.budget_exhausted,
            "conflicts": self.conflicts,
            "length_lower_bound": self.length_lower_bound,
            "improvements": self.improvements,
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
    """No plan was found: none exists within the horizon, or the budget or time ran out first.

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
    """The best plan seen so far (written from clingo's on_model callback)."""

    symbols: tuple[clingo.Symbol, ...] = ()
    cost: tuple[int, ...] = ()
    """The objectives' levels of the best plan (without the tie-break)."""
    tie: int | None = None
    """Its tie-break value, when the tie-break was on for the model."""
    horizon: int = -1
    models: int = 0
    first_at: float | None = None
    paths: dict[str, tuple[Point, ...]] = field(default_factory=dict)
    """The best plan's paths (steps ``0..length``), for the neighbourhood search."""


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
    deadline: Deadline | None = None,
    budget: int | None = DEFAULT_BUDGET,
    progress: Callable[[Progress], None] | None = None,
) -> PlanResult:
    """Plan ``mission`` under ``strategy``; raises :class:`NoPlan` when no plan is found.

    ``budget`` (conflicts, ``None`` for none) bounds the search
    deterministically; ``deadline`` (or ``time_limit`` seconds from now) is the
    wall-clock safety net, shared by compiling, the greedy plan, grounding and
    solving. Either way the best plan so far is returned; ``plan.optimal`` and
    ``stats.proven`` say what is proven.
    """
    if deadline is None:
        deadline = Deadline(time_limit)
    clock = Budget(budget)
    try:
        program = compile_mission(mission, strategy)
    except ProgramTooLarge as exc:
        raise NoPlan(exc.message, stats=_NOTHING_SOLVED, suggestion=exc.suggestion) from None
    first = None if deadline.check("compile") else greedy_plan(mission, strategy)
    deadline.check("greedy")
    guide = None if first is None else first.paths
    best, stats = solve_program(
        program, deadline=deadline, budget=clock, progress=progress, guide=guide
    )
    greedy_cost = None
    if first is not None and first.length <= mission.horizon:
        values = {"length": first.length, "staleness": first.staleness}
        greedy_cost = tuple(values[o] for o in program.objectives)
    if best.symbols and (greedy_cost is None or stats.optimal or best.cost <= greedy_cost):
        plan = decode_plan(
            mission, program, best.symbols, optimal=stats.optimal, proven=stats.proven
        )
    elif first is not None and greedy_cost is not None:
        # The search stopped before it had a plan as good as the greedy one (or
        # before the greedy plan was in the solver): the greedy plan is still a
        # plan, measured exactly by the world model.
        plan = _greedy_as_plan(mission, program, first.paths)
    else:
        raise _no_plan(mission, program, stats, deadline, clock)
    if not stats.reproducible:
        plan = _replace_plan(plan, reproducible=False)
    return PlanResult(plan=plan, stats=stats, program=program)


def _greedy_as_plan(
    mission: Mission, program: Program, paths: Mapping[str, Sequence[Point]]
) -> Plan:
    from uavdsl.world import evaluate

    metrics = evaluate(mission, paths, program.strategy).metrics
    return Plan(
        mission=mission.name,
        strategy=program.strategy,
        optimal=False,
        paths={u: tuple(paths[u]) for u in mission.uavs},
        metrics=metrics,
        objectives=tuple(program.objectives),
        proven=(),
    )


def _replace_plan(plan: Plan, **changes: object) -> Plan:
    from dataclasses import replace

    return replace(plan, **changes)  # type: ignore[arg-type]


class _Search:
    """One planning run on one control: the state every phase shares."""

    def __init__(
        self,
        program: Program,
        deadline: Deadline,
        budget: Budget,
        progress: Callable[[Progress], None] | None,
        options: Sequence[str],
    ) -> None:
        self.program = program
        self.deadline = deadline
        self.budget = budget
        self.progress = progress
        self.ctl = clingo.Control([*SOLVER_OPTIONS, *options])
        self.ctl.add("base", [], program.facts)
        for module in program.modules:
            self.ctl.load(str(module))
        self.best = _Best()
        self.k = len(program.objectives)
        self.tie_break = "tie_break(contact)." in program.facts
        self.ground_time = self.solve_time = 0.0
        self.calls = 0
        self.ground_to = -1
        self.chunk = _GROUND_CHUNK
        self.on: clingo.Symbol | None = None
        self.lower = program.length_bound or 0
        self.improvements = 0
        self.uavs: list[str] = []

    # -- grounding -----------------------------------------------------------

    def ground(self, horizon: int) -> bool:
        """Ground up to ``horizon``, a few horizons per call; False when the deadline came first."""
        g0 = time.perf_counter()
        try:
            if self.ground_to < 0:
                self.ctl.ground([("base", []), ("check", [clingo.Number(0)])])
                self.ground_to = 0
                if self.tie_break:
                    self.ctl.assign_external(clingo.Function("tie_break_on"), False)
            while self.ground_to < horizon:
                if self.deadline.check("ground"):
                    return False
                last = min(self.ground_to + self.chunk, horizon)
                parts = [p for t in range(self.ground_to + 1, last + 1) for p in _step_parts(t)]
                atoms = len(self.ctl.symbolic_atoms)
                self.ctl.ground(parts)
                if len(self.ctl.symbolic_atoms) - atoms > _LARGE_CHUNK_ATOMS:
                    # One ground call cannot be interrupted: on large programs,
                    # one horizon per call, so the deadline is checked often.
                    # (Only the granularity changes, never what is ground.)
                    self.chunk = 1
                self.ground_to = last
            return True
        finally:
            self.ground_time += time.perf_counter() - g0

    def goal(self, name: str, t: int) -> None:
        """Switch the goal external ``name(t)`` on (``query`` or ``within``), the previous off."""
        atom = clingo.Function(name, [clingo.Number(t)])
        if self.on == atom:
            return
        if self.on is not None:
            self.ctl.assign_external(self.on, False)
        self.ctl.assign_external(atom, True)
        self.on = atom

    # -- solving -------------------------------------------------------------

    def solve(
        self,
        phase: str,
        *,
        conflicts: int | None = None,
        bound: Sequence[int] | None = None,
        assumptions: Sequence[tuple[clingo.Symbol, bool]] | Sequence[int] = (),
        tie_break: bool = False,
    ) -> _Outcome:
        """One bounded solve call: at most ``conflicts`` (and the budget, and the deadline)."""
        limit = self.budget.take(conflicts)
        if limit == 0:
            why = "budget" if self.budget.exhausted else "conflicts"
            return _Outcome((), exhausted=False, unsat=False, stop=why, conflicts=0)
        if self.deadline.check(phase):
            return _Outcome((), exhausted=False, unsat=False, stop="time", conflicts=0)
        conf = self.ctl.configuration.solve
        conf.solve_limit = "umax" if limit is None else str(limit)  # type: ignore[union-attr]
        conf.opt_mode = "opt" if not bound else "opt," + ",".join(map(str, bound))  # type: ignore[union-attr]
        if tie_break:
            self.ctl.assign_external(clingo.Function("tie_break_on"), True)
        found: list[tuple[tuple[clingo.Symbol, ...], tuple[int, ...]]] = []
        start = self.deadline.start

        def on_model(model: clingo.Model) -> None:
            found.append((tuple(model.symbols(shown=True)), tuple(model.cost)))
            if self.best.first_at is None:
                self.best.first_at = time.perf_counter() - start

        s0 = time.perf_counter()
        with self.ctl.solve(  # type: ignore[call-overload]
            on_model=on_model, async_=True, assumptions=list(assumptions)
        ) as handle:
            wait = self.deadline.remaining(phase)
            finished = handle.wait() if wait is None else handle.wait(wait)
            if not finished:
                handle.cancel()
            result = handle.get()
        self.solve_time += time.perf_counter() - s0
        self.calls += 1
        if tie_break:
            self.ctl.assign_external(clingo.Function("tie_break_on"), False)
        conf.solve_limit = "umax"  # type: ignore[union-attr]
        conf.opt_mode = "opt"  # type: ignore[union-attr]
        used = self.ctl.statistics["solving"]["solvers"]["conflicts"]
        self.budget.spend(int(used))
        self.best.models += len(found)
        if not finished:
            self.deadline.fired = True
            stop: str | None = "time"
        elif result.exhausted or result.unsatisfiable:
            stop = None
        elif limit is not None and self.budget.exhausted:
            stop = "budget"
        else:
            stop = "conflicts"
        exhausted = finished and bool(result.exhausted)
        return _Outcome(
            tuple(found),
            exhausted=exhausted,
            unsat=exhausted and not found,
            stop=stop,
            conflicts=int(used),
        )

    def take(self, outcome: _Outcome, horizon: int, *, tie: bool = False) -> bool:
        """Keep the outcome's last model when it is better; True when it was."""
        if not outcome.models:
            return False
        symbols, cost = outcome.models[-1]
        objectives = tuple(cost[: self.k])
        better = not self.best.symbols or objectives < self.best.cost
        if tie:
            better = objectives == self.best.cost and (
                self.best.tie is None or cost[self.k] < self.best.tie
            )
        if better:
            self.best.symbols, self.best.cost, self.best.horizon = symbols, objectives, horizon
            self.best.tie = cost[self.k] if tie and len(cost) > self.k else None
            self.best.paths = _paths(symbols)
        return better

    def report(self, horizon: int, status: ProgressStatus) -> None:
        if self.progress is not None:
            cost = self.best.cost if self.best.symbols else ()
            self.progress(
                Progress(
                    horizon,
                    status,
                    self.deadline.elapsed(),
                    tuple(cost),
                    self.lower,
                    _best_length(self),
                )
            )

    def stopped(self) -> bool:
        return self.budget.exhausted or self.deadline.fired


@dataclass(frozen=True)
class _Outcome:
    models: tuple[tuple[tuple[clingo.Symbol, ...], tuple[int, ...]], ...]
    exhausted: bool
    """The search space was exhausted: the last model is optimal (or there is none)."""
    unsat: bool
    stop: str | None
    """Why the call stopped early: ``conflicts`` (its own allowance), ``budget``, ``time``."""
    conflicts: int = 0
    """Conflicts the call spent."""


def solve_program(
    program: Program,
    *,
    time_limit: float | None = None,
    deadline: Deadline | None = None,
    budget: Budget | int | None = DEFAULT_BUDGET,
    progress: Callable[[Progress], None] | None = None,
    options: Sequence[str] = (),
    guide: Mapping[str, Sequence[Point]] | None = None,
) -> tuple[_Best, SolveStats]:
    """Run the search on a compiled program (also used by the benchmark).

    Returns the best model's shown symbols (empty when none) and the
    statistics. ``options`` are extra clingo options after
    :data:`SOLVER_OPTIONS`. ``guide`` is a known plan (paths over steps
    ``0..L``, e.g. :func:`uavdsl.solve.greedy.greedy_plan`): the first plan of
    the anytime path, and the start of its neighbourhood search. It never
    decides optimality (see docs/asp.md).
    """
    if deadline is None:
        deadline = Deadline(time_limit)
    if not isinstance(budget, Budget):
        budget = Budget(budget)
    spent_before = budget.spent
    run = _Search(program, deadline, budget, progress, options)
    bound = min(program.length_bound or 0, program.horizon + 1)
    staleness_first = program.objectives[:1] == ("staleness",)
    proven = _solve_once(run, guide) if staleness_first else _length_first(run, bound, guide)
    tie_proven = False
    if len(proven) == run.k and run.best.symbols and run.tie_break and not run.stopped():
        tie_proven = _tie_break(run)
    optimal = len(proven) == run.k and bool(run.best.symbols)
    lp = run.ctl.statistics["problem"]["lp"] if run.calls else {"atoms": 0, "rules": 0}
    cost = run.best.cost + (() if run.best.tie is None else (run.best.tie,))
    stats = SolveStats(
        horizon=run.ground_to,
        ground_time=run.ground_time,
        solve_time=run.solve_time,
        total_time=deadline.elapsed(),
        first_plan_time=run.best.first_at,
        atoms=int(lp["atoms"]),
        rules=int(lp["rules"]),
        models=run.best.models,
        solve_calls=run.calls,
        optimal=optimal,
        timed_out=deadline.fired,
        cost=tuple(cost),
        proven=proven if run.best.symbols else (),
        tie_break_proven=tie_proven,
        budget_exhausted=budget.exhausted,
        conflicts=budget.spent - spent_before,
        length_lower_bound=run.lower if run.lower <= program.horizon else None,
        improvements=run.improvements,
    )
    return run.best, stats


def _length_first(
    run: _Search, bound: int, guide: Mapping[str, Sequence[Point]] | None
) -> tuple[str, ...]:
    """Horizons upwards from the bound; the anytime path when a horizon's search is stuck."""
    program = run.program
    if not run.ground(max(bound - 1, 0)):
        return ()
    for t in range(bound):
        run.report(t, "unsat")
    guide_length = _guide_length(guide, program, bound)
    large = len(run.ctl.symbolic_atoms) >= SEED_FIRST_ATOMS
    if large and guide is not None and guide_length is not None:
        _seed(run, guide, guide_length)
        guide_length = None
    allowance = PROBE_CONFLICTS
    t = bound
    while t <= program.horizon:
        if not run.ground(t):
            return ()
        run.goal("query", t)
        best_len = _best_length(run)
        probing = guide_length is not None and not run.best.symbols
        if best_len is not None and best_len < t:
            break  # cannot happen: a shorter plan would have satisfied an earlier horizon
        limit = allowance if (probing or run.improvements or best_len is not None) else None
        # At the best plan's own length only better staleness is of interest.
        at_best = best_len == t
        outcome = run.solve("search", conflicts=limit, bound=run.best.cost if at_best else None)
        found = run.take(outcome, t)
        if outcome.unsat and not at_best:
            run.lower = t + 1
            run.report(t, "unsat")
            t += 1
            if large and run.best.symbols and _best_length(run) != run.lower:
                _improve(run, max(outcome.conflicts, WINDOW_CONFLICTS))
            continue
        if outcome.exhausted:
            # Either the last model is the optimum at t, or (bounded by the best
            # plan's cost) nothing at t beats the best plan: proven either way.
            run.lower = t
            run.report(t, "optimum")
            return tuple(program.objectives)
        if found and run.best.symbols and _best_length(run) == t:
            run.lower = t
        if outcome.stop in ("budget", "time"):
            run.report(t, "timeout" if outcome.stop == "time" else "budget")
            return ("length",) if _best_length(run) == run.lower else ()
        if found:
            run.report(t, "model")
        # Stuck at t (no refutation, no proof): the anytime turn, then t again
        # with twice the allowance (clingo keeps what it learnt).
        if not run.best.symbols and guide_length is not None:
            _seed(run, guide, guide_length)
            guide_length = None
        if run.best.symbols:
            _improve(run, allowance)
        elif not run.best.symbols:
            run.report(t, "probed")
        allowance = max(2 * allowance, 64)
    return ()


def _shortest_first(run: _Search, guide: Mapping[str, Sequence[Point]] | None) -> bool:
    """Staleness first, step one: the shortest plans, best staleness among them.

    Horizons from the bound upwards until one is satisfiable (each within
    :data:`PROBE_CONFLICTS` when a greedy plan exists); its optimum is the
    global one when its staleness is 0 (nothing beats 0, and no shorter plan
    exists). Returns True then. Otherwise its plan is the first bound of the
    single solve at the horizon.
    """
    program = run.program
    t = min(program.length_bound or 0, program.horizon + 1)
    if not run.ground(max(t - 1, 0)):
        return False
    while t <= program.horizon:
        if not run.ground(t):
            return False
        run.goal("query", t)
        outcome = run.solve("search", conflicts=PROBE_CONFLICTS if guide is not None else None)
        run.take(outcome, t)
        if outcome.unsat:
            run.lower = t + 1
            run.report(t, "unsat")
            t += 1
            continue
        if outcome.models:
            run.lower = t
            run.report(t, "model")
        return outcome.exhausted and bool(run.best.symbols) and run.best.cost[0] == 0
    return False


def _solve_once(run: _Search, guide: Mapping[str, Sequence[Point]] | None) -> tuple[str, ...]:
    """Staleness first: the shortest plans, then ground to the horizon and solve once there.

    Measured (docs/performance.md): solving every horizon in turn loses to one
    solve at ``within(H)`` when the optimum has staleness above 0 (paper
    mission 1.4x, 2u/3t/64l 1.5x), and wins by far when the shortest plans
    reach staleness 0 (3u/4t/100l 3.3x: nothing after the first satisfiable
    horizon is needed). So the first satisfiable horizon is solved first
    (:func:`_shortest_first`), and only if its staleness is not 0 the rest in
    one solve, bounded by its plan.
    """
    program = run.program
    horizon = program.horizon
    if _shortest_first(run, guide):
        run.report(run.best.horizon, "optimum")
        return tuple(program.objectives)
    if not run.ground(horizon):
        return ()
    run.goal("within", horizon)
    if guide is not None and not run.best.symbols:
        # Everything is ground already: the greedy plan is the first plan, and
        # its cost the first bound of the search.
        length = max((len(p) for p in guide.values()), default=0) - 1
        if length <= horizon:
            _seed(run, guide, length, goal=("within", horizon))
    allowance = PROBE_CONFLICTS
    while True:
        limit = allowance if (guide is not None or run.best.symbols) else None
        if run.best.symbols and _better_than(run.best.cost) is None:
            return tuple(program.objectives)  # every objective is 0: nothing can be better
        outcome = run.solve(
            "search",
            conflicts=limit,
            bound=_better_than(run.best.cost) if run.best.symbols else None,
        )
        if run.take(outcome, horizon):
            run.report(_best_length(run) or horizon, "model")
        if outcome.exhausted:
            run.report(horizon, "optimum" if run.best.symbols else "unsat")
            return tuple(program.objectives) if run.best.symbols else ()
        if outcome.stop in ("budget", "time"):
            run.report(horizon, "timeout" if outcome.stop == "time" else "budget")
            return ("staleness",) if run.best.symbols and run.best.cost[0] == 0 else ()
        if run.best.symbols:
            _improve(run, allowance)
            run.goal("within", horizon)
        allowance = max(2 * allowance, 64)


def _tie_break(run: _Search) -> bool:
    """Best effort on the tie-break among plans proven optimal; True when that is proven too."""
    outcome = run.solve(
        "tie-break", conflicts=TIE_BREAK_CONFLICTS, bound=run.best.cost, tie_break=True
    )
    run.take(outcome, run.best.horizon, tie=True)
    return outcome.exhausted


def _seed(
    run: _Search,
    guide: Mapping[str, Sequence[Point]],
    length: int,
    goal: tuple[str, int] | None = None,
) -> None:
    """The greedy plan as the first model: every position assumed, so no search is needed."""
    if not run.ground(max(length, run.ground_to)):
        return
    run.goal(*(goal or ("within", length)))
    fixed = _fix(run, {u: tuple(p) for u, p in guide.items()}, length, free=lambda u, s: False)
    outcome = run.solve("seed", conflicts=WINDOW_CONFLICTS, assumptions=fixed)
    if run.take(outcome, length):
        run.report(_best_length(run) or length, "improved")


def _improve(run: _Search, allowance: int) -> None:
    """Large-neighbourhood search: re-optimize windows of the best plan for ``allowance`` conflicts.

    Each window frees part of the plan (one UAV's path; a time slice of every
    path; one UAV in a time slice) and fixes the rest by assumptions; the
    solve asks for a plan strictly better than the best (``opt`` bound), at
    ``within(L)`` (plans of length at most ``L``, the best plan's length, or
    the horizon with staleness first). The windows come in a fixed order, so
    the search is deterministic.
    """
    spent0 = run.budget.spent
    staleness_first = run.program.objectives[:1] == ("staleness",)
    while not run.stopped():  # at least one window per turn, then while allowance remains
        length = _best_length(run)
        if length is None:
            return
        horizon = run.program.horizon if staleness_first else length
        target = _better_than(run.best.cost)
        if target is None:
            return  # nothing can beat cost 0
        run.goal("within", horizon)
        improved = False
        for free in _windows(_busiest_first(run.best.paths), length, run.improvements):
            fixed = _fix(run, run.best.paths, length, free)
            outcome = run.solve(
                "improve", conflicts=WINDOW_CONFLICTS, bound=target, assumptions=fixed
            )
            if run.take(outcome, horizon):
                run.improvements += 1
                run.report(_best_length(run) or horizon, "improved")
                improved = True
                break
            if run.budget.spent - spent0 >= allowance or run.stopped():
                return
        if not improved:
            return  # a local optimum for these windows: back to the proof search


def _busiest_first(paths: Mapping[str, Sequence[Point]]) -> list[str]:
    """The UAVs, the one that moves last first (freeing it is what can shorten the plan)."""

    def last_move(uav: str) -> int:
        path = paths[uav]
        return max((s for s in range(1, len(path)) if path[s] != path[s - 1]), default=0)

    return sorted(paths, key=lambda u: (-last_move(u), u))


def _windows(uavs: Sequence[str], length: int, salt: int) -> Iterator[Callable[[str, int], bool]]:
    """The neighbourhoods, in a fixed order: which (UAV, step) a window leaves free."""
    n = len(uavs)
    slice_len = max(3, length // 3)
    # Time slices from the end of the plan backwards (the end decides the length).
    starts = list(range(1, max(length - slice_len + 2, 2), max(slice_len // 2, 1)))[::-1]
    windows: list[Callable[[str, int], bool]] = []
    for i in range(n):
        windows.append(lambda u, s, i=i: u == uavs[i])
    for a in starts:
        windows.append(lambda u, s, a=a: a <= s < a + slice_len)
    if n > 1:
        for i in range(n):
            j = (i + 1) % n
            windows.append(lambda u, s, i=i, j=j: u in (uavs[i], uavs[j]))
    for a in starts:
        for i in range(n):
            windows.append(lambda u, s, a=a, i=i: u == uavs[i] or a <= s < a + slice_len)
    # Start where the last improvement left off, so that every window gets its turn.
    k = salt % len(windows)
    yield from windows[k:] + windows[:k]


def _fix(
    run: _Search,
    paths: Mapping[str, Sequence[Point]],
    length: int,
    free: Callable[[str, int], bool],
) -> list[int]:
    """Assumption literals: every (UAV, step) not ``free`` is at its place in ``paths``."""
    atoms = run.ctl.symbolic_atoms
    literals: list[int] = []
    for uav, path in sorted(paths.items()):
        u = name_term(uav)
        for s in range(1, length + 1):
            if free(uav, s):
                continue
            p = path[min(s, len(path) - 1)]
            atom = clingo.Function(
                "h",
                [clingo.Function("at", [u, point_term(p)]), clingo.Number(s)],
            )
            found = atoms[atom]
            if found is not None:
                literals.append(found.literal)
    return literals


def _better_than(cost: Sequence[int]) -> list[int] | None:
    """An ``opt`` bound admitting only costs lexicographically below ``cost`` (None: none is)."""
    for i in range(len(cost) - 1, -1, -1):
        if cost[i] > 0:
            return [*cost[:i], cost[i] - 1]
    return None


def _best_length(run: _Search) -> int | None:
    if not run.best.paths:
        return None
    return max(len(p) for p in run.best.paths.values()) - 1


def _paths(symbols: Sequence[clingo.Symbol]) -> dict[str, tuple[Point, ...]]:
    """The UAVs' paths up to the plan's length (when every picture has arrived)."""
    at: dict[str, dict[int, Point]] = {}
    received: list[int] = []
    targets = 0
    for sym in symbols:
        if sym.match("h", 2) and sym.arguments[0].match("at", 2):
            fluent, step = sym.arguments
            at.setdefault(symbol_name(fluent.arguments[0]), {})[symbol_int(step)] = symbol_point(
                fluent.arguments[1]
            )
        elif sym.match("received", 2):
            received.append(symbol_int(sym.arguments[1]))
            targets += 1
    end = max(received, default=0)
    return {u: tuple(steps[s] for s in range(end + 1) if s in steps) for u, steps in at.items()}


def _step_parts(t: int) -> list[tuple[str, list[clingo.Symbol]]]:
    """The program parts that add horizon ``t``: the transition and the state laws."""
    return [("step", [clingo.Number(t)]), ("check", [clingo.Number(t)])]


def _guide_length(
    guide: Mapping[str, Sequence[Point]] | None, program: Program, bound: int
) -> int | None:
    """The guide's length when it can help: within ``bound..horizon``."""
    if guide is None:
        return None
    length = max((len(p) for p in guide.values()), default=0) - 1
    return length if bound <= length <= program.horizon else None


def decode_plan(
    mission: Mission,
    program: Program,
    symbols: Sequence[clingo.Symbol],
    *,
    optimal: bool,
    proven: Sequence[str] = (),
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
        proven=tuple(proven),
    )


def _no_plan(
    mission: Mission, program: Program, stats: SolveStats, deadline: Deadline, budget: Budget
) -> NoPlan:
    """Explain a failed search: what the front end's lint and the compiler's bound can tell."""
    if stats.timed_out:
        return NoPlan(
            f"no plan found within the time limit of {deadline.seconds:g} s "
            f"(searched horizons 0..{stats.horizon}; not reproducible)",
            stats=stats,
            suggestion="raise --time-limit",
        )
    if stats.budget_exhausted:
        return NoPlan(
            f"no plan found within the budget of {budget.total} conflicts "
            f"(searched horizons 0..{stats.horizon})",
            stats=stats,
            suggestion="raise --budget",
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
