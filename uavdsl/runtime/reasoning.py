"""An agent's four reasoning functions as calls on its history program (docs/agents.md).

:class:`Reasoner` grounds, once per agent, the planner's domain modules
(``motion.lp``, ``network.lp``, ``pictures.lp``, ``aware.lp`` from
:mod:`uavdsl.compile`) with the agent's own module ``asp/agent.lp``. The
program holds the history and nothing after it: it grows by one step at each
observation, multi-shot, after the ``hpd/2`` fact of the move the agent
attempted (so its own moves in the history are facts, not choices), then by
the ``observed(s)`` part with the ``obs/3`` facts of step ``s``. Each call only
switches externals (``explaining/1``, ``accepted/2``, ``goal_check/1``,
``locating``, ``heed/1``) and solves:

- :meth:`Reasoner.plan_holds` -- the reality check of every step: is the history
  consistent (a model, with the state at now it gives), and does the current
  plan still reach the goal from that state (``asp/replan.lp`` with the plan's
  moves fixed, which is propagation alone)?
- :meth:`Reasoner.consistent` -- the negation of the paper's ``unexpected``:
  is the history a model of the domain with the accepted explanation and the
  others following the mission plan?
- :meth:`Reasoner.expected` -- what the agent expected to observe at a step
  (the observations of that step set aside), to name the unexpected ones; the
  last model found answers it when it is still one of that history;
- :meth:`Reasoner.explain` -- the minimal set of exogenous actions that makes
  the history consistent again, then (a second call) their dates;
- :meth:`Reasoner.goal_achieved` -- does the base have every picture in every
  model of the history?
- :meth:`Reasoner.compute_plan` -- the agent's own moves from now on: the state
  now is read from one model of the history, and the plan is optimized in a
  small program of its own that starts there (``asp/replan.lp``).

With ``reuse=False`` every call builds and grounds a fresh program with the
whole history instead; the answers are equally good (ties between equally
cheap models may be broken differently, since the solver's learnt state
differs), and ``bench/bench_agents.py`` measures what reuse saves.
"""

from __future__ import annotations

import functools
import time
from collections.abc import Callable, Collection, Mapping, Sequence
from dataclasses import dataclass, replace
from importlib import resources
from pathlib import Path
from typing import Literal

import clingo

from uavdsl.checks.lint import earliest_arrival
from uavdsl.compile import compile_mission, strategy_modules
from uavdsl.compile.terms import name_term, point_term, symbol_int, symbol_name, symbol_point
from uavdsl.limits import MAX_TIME_LIMIT
from uavdsl.model import Mission, Point
from uavdsl.runtime.observation import Fluent, Observation, ObservedLiteral, ToldPlan
from uavdsl.runtime.radio.channel import lossy_spots

__all__ = [
    "AGENT_MODULE",
    "CONFLICT_BUDGET",
    "MOVES_BUDGET",
    "SAFETY_NET_SECONDS",
    "CallStats",
    "Hypothesis",
    "Explanation",
    "PlanOutcome",
    "Reasoner",
    "fluent_symbol",
    "safety_net",
    "term_text",
]

AGENT_MODULE = Path(str(resources.files("uavdsl.runtime") / "asp" / "agent.lp"))
"""The agent's module; it extends the planner's domain modules (it never replaces them)."""
TRANSFER_MODULE = Path(str(resources.files("uavdsl.runtime") / "asp" / "transfer.lp"))
"""Transfers that did not complete on the unreliable network (``docs/network.md``)."""
REPLAN_MODULE = Path(str(resources.files("uavdsl.runtime") / "asp" / "replan.lp"))
"""compute_plan's own program: the agent's moves from the state it believes the world is in."""

_OPTIONS = ("--parallel-mode=1", "--warn=none")

CONFLICT_BUDGET = 20_000
"""Conflicts allowed to each reasoning call (clingo's solve limit): the deterministic bound.

Measured on the bundled missions (``python bench/bench_agents.py --budgets``): no call
needs more than 736 conflicts (relay_failure_geo's compute_plan), so a call that meets
this budget is one the bundled missions never make. On the bench's family of generated
missions (49 to 144 locations, 3 and 4 UAVs) only runs at 144 locations without shared
plans meet it, 7 calls in 60 runs: four plans that are long tours, two diagnoses of
long histories in which several UAVs are explained as unpredictable, and one guided
``locate`` on such a history. A call stopped by it ends the same way on every machine
and under any load: its best answer so far is used, as after a wall-clock timeout, and
the run stays reproducible.

Every call has the same budget, the dating of an explanation included. The dating once
had a tenth of it, since the dates change no event; but its stops were budget hits like
any other, and with the whole budget the bench's six 144-location runs without shared
plans meet their budgets 8 times instead of 11, for the same CPU (docs/performance.md,
"A larger budget")."""

MOVES_BUDGET = 2_000
"""Conflicts allowed to compute_plan's one-call search for the plan with the fewest moves
among every plan as good as the best (``Reasoner._plan``).

The fewest moves are a tie-break that changes no objective, but proving them over
every equally good plan can cost far more than the objectives: on the bench's
144-location mission with 4 UAVs (seed 9), u1's plan when the relays fail had not
proven its fewest moves after 60 000 conflicts, where the objectives alone need
5 574. Beyond this budget the plan is made in two calls, the second comparing only
the plans with the same deliveries as the first's (2 267 conflicts for 13 moves,
the fewest of all: docs/performance.md). The bundled missions never reach it (at
most 736 conflicts, ``python bench/bench_agents.py --budgets``), so their plans are
the one-call ones."""

SAFETY_NET_SECONDS = 30.0
"""The default wall-clock limit per call at the default budget: only a safety net behind
the conflict budget (:func:`safety_net` widens it for a larger budget).

A call that hits it depends on the machine's speed and load, so the simulation
reports the run as not reproducible (``SimulationReport.reproducible``)."""


def safety_net(conflicts: int) -> float:
    """The default wall-clock limit of a call allowed ``conflicts``: ``SAFETY_NET_SECONDS``
    up to the default budget, wider in proportion beyond it (at most a day).

    The net is there for a machine far slower than expected, never to stop first a call
    that its budget lets finish. A fixed net did: with ``--budget 200000`` the longest
    call of the bench's family (50 167 conflicts at 144 locations) took 29.1 s in a slow
    hour, a second short of 30 s, and a net that fires makes the run not reproducible.
    """
    return min(SAFETY_NET_SECONDS * max(1.0, conflicts / CONFLICT_BUDGET), MAX_TIME_LIMIT)


_OPT_STRATEGY = "usc,k"
"""Core-guided optimization: bounds of lexicographic objectives are proved from unsat cores,
which measured several times faster than branch-and-bound on the paper mission."""

Status = Literal[
    "sat",
    "unsat",
    "optimum",
    "too-short",
    "tie-break",
    "budget",
    "budget-model",
    "timeout",
    "timeout-model",
]
"""How a call ended. ``too-short``: compute_plan's first program stopped at its first
model, which leaves a picture undelivered within the steps ground (the plan is then
looked for further ahead). ``tie-break``: ``MOVES_BUDGET`` stopped compute_plan's search
for the fewest moves over every equally good plan (the plan is then made in two calls,
see ``Reasoner._plan``)."""


@dataclass(frozen=True)
class CallStats:
    """One reasoning call: which function, at which step, how long, and how it ended."""

    function: str
    step: int
    seconds: float
    status: str
    ground_seconds: float = 0.0
    conflicts: int = 0
    """Conflicts the solver met in this call (deterministic: the budget counts them)."""
    prepare_seconds: float = 0.0
    """Of ``seconds``, those clasp spent preparing the program before any search: they
    grow with the program, and with what was ground since its last call."""

    @property
    def stopped_by(self) -> str | None:
        """``"budget"`` (the conflict budget, reproducible), ``"wall-clock"`` (the safety
        net, not reproducible) or ``None`` when the call ran to its end."""
        if self.status.startswith("budget"):
            return "budget"
        if self.status.startswith("timeout"):
            return "wall-clock"
        return None


@dataclass(frozen=True)
class Hypothesis:
    """An exogenous action in an explanation: ``action`` as the paper writes it, at ``step``.

    ``step`` is the step of the occurrence ``o(action, step)``; its effect holds from
    ``step + 1`` on.
    """

    action: str
    step: int

    @property
    def occurrence(self) -> str:
        return f"o({self.action},{self.step})"


@dataclass(frozen=True)
class Explanation:
    """The result of ``explain``: the hypothesized exogenous actions, sorted by step then name."""

    hypotheses: tuple[Hypothesis, ...]
    cost: int
    optimal: bool
    unfinished: bool = False
    """In the model found, the base lacks a picture at the step explained."""


@dataclass(frozen=True)
class PlanOutcome:
    """The result of ``compute_plan``: the agent's path from ``step`` on, and what it predicts.

    ``received`` are the steps at which the agent expects the base to receive each
    picture (absent: not by the horizon); ``reaches_goal`` is true when all are.
    """

    step: int
    path: tuple[Point, ...]
    received: Mapping[str, int]
    reaches_goal: bool
    optimal: bool


def term_text(sym: clingo.Symbol) -> str:
    """A term in the paper's notation, mission names unquoted: ``break(r5)``, ``at(u1,(3,6))``."""
    if sym.type is clingo.SymbolType.String:
        return sym.string
    if sym.type is clingo.SymbolType.Number:
        return str(sym.number)
    if sym.type is clingo.SymbolType.Function:
        inner = ",".join(term_text(a) for a in sym.arguments)
        if sym.name == "":
            return f"({inner})"
        return f"{sym.name}({inner})" if sym.arguments else sym.name
    return str(sym)


def fluent_symbol(fluent: Fluent) -> clingo.Symbol:
    """The ASP term of an observed fluent (names, locations through :mod:`uavdsl.compile.terms`)."""
    args = [point_term(a) if isinstance(a, tuple) else name_term(a) for a in fluent[1:]]
    return clingo.Function(str(fluent[0]), args)


def _fact(name: str, *args: clingo.Symbol) -> str:
    return f"{clingo.Function(name, list(args))}."


def _num(n: int) -> clingo.Symbol:
    return clingo.Number(n)


_TRUE, _FALSE = clingo.Function("true"), clingo.Function("false")

_PLAN_MARGIN = 6
"""Steps a new plan's first program looks beyond the furthest step the agent needs (its
current plan's end, now + 1): room for a plan a little longer than the current one."""


def _lossy(mission: Mission) -> bool:
    """Whether transfers may not complete on the mission's network (``transfer.lp``)."""
    return mission.network.declared and not mission.network.ideal


def _steps(first: int, last: int) -> list[tuple[str, Sequence[clingo.Symbol]]]:
    parts: list[tuple[str, Sequence[clingo.Symbol]]] = []
    for t in range(first, last + 1):
        parts += [("step", [_num(t)]), ("check", [_num(t)])]
    return parts


_LOCATING = clingo.Function("locating")
_FEWEST_MOVES = clingo.Function("fewest_moves")


@functools.cache
def _default_heuristic() -> str:
    """clingo's default decision heuristic, restored after a locating call."""
    probe = clingo.Control(list(_OPTIONS))  # held: its configuration dies with it
    return str(probe.configuration.solver.heuristic)  # type: ignore[union-attr]


def lookahead(mission: Mission) -> int:
    """Steps a new plan may look ahead: a round trip to the location farthest from the base.

    A plan that reaches the goal needs no more (every picture can be flown home within
    it); when none does within it, the best-effort plan delivers as many pictures as it
    can by then and the next replanning looks further. This bounds what an agent grounds
    by the map, not by the horizon (a mission of horizon 1000 on a small map grounds
    its history, not 1000 steps of future at every replanning).
    """
    home = mission.position[mission.base]
    farthest = max(earliest_arrival(mission, [home]).values(), default=0)
    return 2 * farthest + _PLAN_MARGIN


@dataclass(frozen=True)
class _Result:
    status: Status
    symbols: tuple[clingo.Symbol, ...]
    cost: tuple[int, ...]

    @property
    def has_model(self) -> bool:
        return self.status in ("sat", "optimum", "too-short", "budget-model", "timeout-model")

    @property
    def stopped(self) -> bool:
        """Stopped by the conflict budget or the wall-clock net before any answer."""
        return self.status in ("budget", "timeout")


def _from_now(symbols: Sequence[clingo.Symbol], now: int) -> frozenset[clingo.Symbol]:
    """replan.lp's ``h(F,S)`` and ``unfinished(S)`` at the history's steps (S + ``now``)."""
    out = set()
    for sym in symbols:
        if sym.match("h", 2) or sym.match("unfinished", 1):
            *args, step = sym.arguments
            out.add(clingo.Function(sym.name, [*args, _num(now + symbol_int(step))]))
    return frozenset(out)


_EXOGENOUS = ("break", "repair", "aborted", "unpredictable", "block", "lost_transfer")
"""The exogenous actions of a diagnosis (agent.lp, transfer.lp)."""
_DATED = ("break", "repair", "aborted", "unpredictable")
"""Those whose dates explain's second call chooses (agent.lp's ``dated/1``)."""
_DATING = clingo.Function("dating")


def _occurred(symbols: Sequence[clingo.Symbol]) -> list[tuple[clingo.Symbol, int]]:
    """The exogenous occurrences ``o(A,S)`` of a model, sorted by step then name."""
    found = [
        (sym.arguments[0], symbol_int(sym.arguments[1]))
        for sym in symbols
        if sym.match("o", 2) and sym.arguments[0].name in _EXOGENOUS
    ]
    return sorted(found, key=lambda o: (o[1], term_text(o[0])))


def _delivers_all(symbols: Sequence[clingo.Symbol], mission: Mission) -> bool:
    """Whether a model of replan.lp has every picture at the base by its last step."""
    return sum(1 for s in symbols if s.match("received", 2)) == len(mission.targets)


class Reasoner:
    """One agent's program and history; see the module docstring.

    ``mission`` is the static description the agent may know (no events);
    ``mission_plan`` the path of every UAV in the mission plan.
    """

    def __init__(
        self,
        mission: Mission,
        uav: str,
        mission_plan: Mapping[str, Sequence[Point]],
        *,
        time_limit: float | None = None,
        seed: int = 0,
        reuse: bool = True,
        furthest: int | None = None,
        conflicts: int = CONFLICT_BUDGET,
        share_plans: bool = False,
    ) -> None:
        self.mission = mission
        self.uav = uav
        self.share_plans = share_plans
        """Partners tell this agent their plans (:meth:`hear`; agent.lp's ``sharing``)."""
        self.time_limit = safety_net(conflicts) if time_limit is None else time_limit
        """Seconds allowed to each call: the safety net (``None``: :func:`safety_net`)."""
        self.conflicts = conflicts
        self.seed = seed
        self.reuse = reuse
        self.horizon = mission.horizon
        needed = self.horizon if furthest is None else furthest
        self.bound = 0
        """The history program's last step ground so far: the last step observed."""
        self.plan_bound = max(1, min(needed + _PLAN_MARGIN, self.horizon))
        """The last step a new plan's first program holds: ``furthest`` (the furthest
        step the agent expects to need, e.g. the mission plan's length) plus a margin;
        :meth:`ensure` extends it."""
        self.lookahead = lookahead(mission)
        """How far beyond ``now`` a plan may look: never further than the horizon."""
        self.calls: list[CallStats] = []
        self.work = 0
        """The size of every program solved so far, summed (steps x UAVs x locations)."""
        self._cell = len(mission.uavs) * len(mission.locations)
        self._static = compile_mission(mission, "aware", starts=False).facts
        """The mission's facts without the UAVs' starts: both programs write their own."""
        self._lossy_facts = (
            ["lossy_network.", *(_fact("lossy_spot", point_term(p)) for p in lossy_spots(mission))]
            if _lossy(mission)
            else []
        )
        """replan.lp's view of an unreliable network, computed once per agent."""
        self._base = self._instance(mission, uav, mission_plan)
        self._modules = (*strategy_modules("aware", planner=False), AGENT_MODULE, TRANSFER_MODULE)
        self._replan_modules = (*strategy_modules("aware", planner=False), REPLAN_MODULE)
        self._mission_plan = {v: tuple(p) for v, p in mission_plan.items()}
        self._parts: list[tuple[str, str, str, int]] = []
        """History parts in order: (name, facts, rule part or "" for none, step); a part
        named "" grounds the domain's ``step`` and ``check`` of its step."""
        self._observed: set[int] = set()
        self._ignored: set[int] = set()
        self._accepted: tuple[tuple[clingo.Symbol, int], ...] = ()
        self._applied: dict[clingo.Symbol, bool] = {}
        self._symbols: dict[Hypothesis, tuple[clingo.Symbol, int]] = {}
        self._counter_step = -1
        self._counter_model = False
        self._located: tuple[tuple[int, int, bool, bool], _Result] | None = None
        """((version, step, custody, guided), model) of the last locating call: the calls
        at the same step, version and mode share it (:meth:`consistent` reads the
        reality check's)."""
        self._told: dict[str, list[ToldPlan]] = {}
        """The plans heard from each partner, in the order it made them (the order they are
        heard in). Each holds until the next one starts."""
        self._literals: dict[int, tuple[ObservedLiteral, ...]] = {}
        self._tried: dict[int, Point] = {}
        self._witness: tuple[int, int, frozenset[clingo.Symbol]] | None = None
        """The last model found by :meth:`plan_holds` or by :meth:`compute_plan`'s plan
        (version, the last step it covers, its shown atoms)."""
        self._version = 0
        """Bumped whenever the program or its externals change other than by new history
        (steps, observations, moves: a model of the history before them that predicted
        them is a model of the history after them)."""
        self.witnessed = 0
        """Reality checks answered by the last model, without a solver call."""
        self._base_seen = -1
        """The last step at which the agent observed the base's pictures (in contact with it)."""
        self._ctl: clingo.Control | None = None
        self._ctl_solved = False
        """Whether the history control has been solved: clingo's statistics read before its
        first solve stay those of no solve after it, conflicts included."""
        self.ground_seconds = 0.0
        if reuse:
            t0 = time.perf_counter()
            self._ctl = self._fresh()
            self.ground_seconds = time.perf_counter() - t0

    # -- program construction -------------------------------------------------

    def _instance(self, mission: Mission, uav: str, plan: Mapping[str, Sequence[Point]]) -> str:
        lines = [
            self._static,
            *(_fact("start", name_term(v), point_term(mission.position[v])) for v in mission.uavs),
            "% the agent's view",
            _fact("me", name_term(uav)),
        ]
        lines.append(_fact("horizon", _num(mission.horizon)))
        if self.share_plans:
            lines.append("sharing.")
        if _lossy(mission):
            lines.append("lossy_network.")  # transfer.lp: transfers may not complete
        for v in mission.uavs:
            if v == uav:
                continue
            lines.append(_fact("other", name_term(v)))
            path = list(plan.get(v, (mission.position[v],)))
            for s in range(min(len(path) - 1, mission.horizon)):
                if path[s + 1] != path[s]:
                    lines.append(
                        _fact("mission_move", name_term(v), point_term(path[s + 1]), _num(s))
                    )
        return "\n".join(lines) + "\n"

    def _fresh(self) -> clingo.Control:
        """A control with the domain at step 0 and the whole history so far, in its order."""
        ctl = clingo.Control([*_OPTIONS, f"--seed={self.seed}"])
        ctl.add("base", [], self._base)
        for module in self._modules:
            ctl.load(str(module))
        ctl.ground([("base", []), ("check", [_num(0)])])
        for name, facts, rules, step in self._parts:
            self._add_part(ctl, name, facts, rules, step)
        return ctl

    def ensure(self, step: int) -> None:
        """Make ``step`` the furthest step a plan needs so far: a new plan's first program
        looks at least ``_PLAN_MARGIN`` beyond it, never past the horizon."""
        if step > self.plan_bound:
            self.plan_bound = min(self.horizon, step + _PLAN_MARGIN)

    def _ground_to(self, step: int) -> None:
        """Ground the history's domain up to ``step``, one step at a time, multi-shot.

        Each step is ground after the agent's move before it (``record``), so that
        move is a fact of the step, and no step after the last observed is ground:
        nothing ground before is ground again, and no call pays for a future.
        """
        for t in range(self.bound + 1, min(step, self.horizon) + 1):
            self._extend("", "", "", t)
            self.bound = t

    def history_size(self) -> tuple[int, int]:
        """The history program's solver variables and rules, read from clingo's statistics
        of the last solve call: what every call on it pays for (``bench/bench_agents.py
        --histories``). ``(0, 0)`` without reuse (every call grounds its own program) and
        before the first call: reading the statistics earlier would leave those of the
        first call unread (``_ctl_solved``)."""
        if self._ctl is None or not self._ctl_solved:
            return 0, 0
        problem = self._ctl.statistics["problem"]
        return int(problem["generator"]["vars"]), int(problem["lp"]["rules"])

    @staticmethod
    def _add_part(ctl: clingo.Control, name: str, facts: str, rules: str, step: int) -> None:
        if not name:
            ctl.ground(_steps(step, step))
            return
        ctl.add(name, [], facts)
        ctl.ground([(name, []), *([(rules, [_num(step)])] if rules else [])])

    def _extend(self, name: str, facts: str, rules: str, step: int) -> None:
        self._parts.append((name, facts, rules, step))
        if self._ctl is not None:
            t0 = time.perf_counter()
            self._add_part(self._ctl, name, facts, rules, step)
            self.ground_seconds += time.perf_counter() - t0

    # -- the history ----------------------------------------------------------

    def observe(self, observation: Observation) -> tuple[ObservedLiteral, ...]:
        """Add ``obs(F, V, s)`` for everything observed at step ``s``; returns the literals."""
        m = self.mission
        literals = observation.fluents(m.radio_nodes, m.uavs, m.targets, m.base)
        s = observation.step
        self.ensure(s + 1)
        self._ground_to(s)
        facts = [
            _fact("obs", fluent_symbol(f), _TRUE if v else _FALSE, _num(s)) for f, v in literals
        ]
        self._extend(f"obs_{s}", "\n".join(facts) + "\n", "observed", s)
        self._observed.add(s)
        if observation.base_pictures is not None:
            self._base_seen = s  # transfer.lp: custody of pictures after this step
        self._literals[s] = literals
        return literals

    def record(self, step: int, move_to: Point | None) -> None:
        """Add ``hpd(move(U, L), step)`` for the move attempted during ``step`` (none: a stay).

        The fact is ground before ``step + 1`` is: agent.lp's step then derives the move
        from it (or a stay, when a block explains it)."""
        if move_to is None:
            return
        self._tried[step] = move_to
        act = clingo.Function("move", [name_term(self.uav), point_term(move_to)])
        self._extend(f"hpd_{step}", _fact("hpd", act, _num(step)) + "\n", "", step)

    def hear(self, told: ToldPlan) -> None:
        """Expect ``told.uav`` to follow the plan it told (plan sharing) from its step on.

        The plan replaces what the agent expected of that partner from then on
        (the mission plan, or an earlier told plan): agent.lp's ``told/2``,
        ``told_from/2`` and ``told_move/3``, set by :meth:`_externals`. Where the
        partner was when it made the plan is known too, and becomes a constraint of
        the history, like an observation: if the agent believed it elsewhere, the
        history asks for an explanation of how it got there.
        """
        if not self.share_plans:
            raise ValueError(f"agent {self.uav} heard a plan, but plans are not shared")
        if told.step > self.bound:
            raise ValueError(f"agent {self.uav} heard a plan of step {told.step} before it")
        self._told.setdefault(told.uav, []).append(told)
        self._version += 1
        where = clingo.Function("at", [name_term(told.uav), point_term(told.path[0])])
        fact = f":- not {clingo.Function('h', [where, _num(told.step)])}.\n"
        self._extend(f"told_{told.uav}_{told.step}", fact, "", told.step)

    def ignore(self, step: int) -> None:
        """Set the observations of ``step`` aside for good (they could not be explained)."""
        self._ignored.add(step)
        self._version += 1

    @property
    def accepted(self) -> tuple[Hypothesis, ...]:
        return tuple(Hypothesis(term_text(e), s) for e, s in self._accepted)

    @property
    def blocked_pairs(self) -> frozenset[tuple[Point, Point]]:
        """The neighbour pairs the accepted explanation says are blocked (smaller point first)."""
        pairs = set()
        for e, _ in self._accepted:
            if e.match("block", 2):
                a, b = (symbol_point(x) for x in e.arguments)
                pairs.add((a, b) if a <= b else (b, a))
        return frozenset(pairs)

    def accept(self, explanation: Explanation, now: int) -> None:
        """Make ``explanation`` (found by :meth:`explain` at ``now``) part of the history.

        The model that explain found is one of the history with this explanation
        up to ``now`` (its exogenous actions are the explanation's, and the frozen
        moves from ``now`` on change nothing at ``now``): when the base lacks a
        picture at ``now`` in it, that settles ``goal_achieved(now)`` without a call.
        On the unreliable network goal_achieved also assumes custody (transfer.lp),
        which explain does not, so there the call is made.
        """
        self._counter_step = -1
        self._version += 1
        self._accepted = tuple(self._symbols[h] for h in explanation.hypotheses)
        if explanation.unfinished and not _lossy(self.mission):
            self._counter_step, self._counter_model = now, True

    # -- calls ------------------------------------------------------------------

    def _externals(
        self,
        now: int,
        *,
        explaining: bool = False,
        goal: bool = False,
        locating: bool = False,
        heed_now: bool = True,
        custody: bool = True,
    ) -> dict[clingo.Symbol, bool]:
        want: dict[clingo.Symbol, bool] = {}
        if explaining:
            for s in range(-1, now):
                want[clingo.Function("explaining", [_num(s)])] = True
            # agent.lp counts each node's first break and repair at the last step explained
            want[clingo.Function("last_explained", [_num(now - 1)])] = True
        else:
            for e, s in self._accepted:
                want[clingo.Function("accepted", [e, _num(s)])] = True
        if goal:
            want[clingo.Function("goal_check", [_num(now)])] = True
        if locating:
            want[_LOCATING] = True
            want[clingo.Function("now", [_num(now)])] = True
        if (locating or goal) and custody and _lossy(self.mission):
            # transfer.lp: the agent keeps custody of its pictures until it sees the base
            for s in range(self._base_seen + 1, self.bound + 1):
                want[clingo.Function("custody", [_num(s)])] = True
        # agent.lp's told/2, told_from/2, told_move/3: each plan a partner told holds
        # from its step until the next one it told.
        for v, plans in self._told.items():
            name = name_term(v)
            ends = [p.step for p in plans[1:]] + [self.bound]
            for plan, end in zip(plans, ends, strict=True):
                want[clingo.Function("told_from", [name, _num(plan.step)])] = True
                for s in range(plan.step, min(end, self.bound)):
                    want[clingo.Function("told", [name, _num(s)])] = True
                    if plan.at(s + 1) != plan.at(s):
                        move = [name, point_term(plan.at(s + 1)), _num(s)]
                        want[clingo.Function("told_move", move)] = True
        for s in self._observed - self._ignored:
            if heed_now or s != now:
                want[clingo.Function("heed", [_num(s)])] = True
        return want

    def _solve(
        self,
        function: str,
        now: int,
        want: dict[clingo.Symbol, bool],
        optimize: bool,
        guided: bool = False,
    ) -> _Result:
        """Switch the externals to ``want`` and solve within the function's conflict budget.

        The wall-clock limit (``time_limit``) is only the safety net behind the budget.
        ``guided``: with agent.lp's domain heuristic (compute_plan's locating call).
        """
        t0 = time.perf_counter()
        self.work += (self.bound + 1) * self._cell
        ground = 0.0
        if self._ctl is not None:
            ctl = self._ctl
            for sym in [s for s, v in self._applied.items() if v and s not in want]:
                ctl.assign_external(sym, False)
            for sym in want:
                if not self._applied.get(sym):
                    ctl.assign_external(sym, True)
            self._applied = dict(want)
        else:
            ctl = self._fresh()
            for sym in want:
                ctl.assign_external(sym, True)
            ground = time.perf_counter() - t0
        heuristic = "Domain" if guided else _default_heuristic()
        ctl.configuration.solver.heuristic = heuristic  # type: ignore[union-attr]
        result = self._run(ctl, function, now, optimize, t0, ground)
        self._ctl_solved = self._ctl is not None
        return result

    def _run(
        self,
        ctl: clingo.Control,
        function: str,
        now: int,
        optimize: bool,
        t0: float,
        ground: float,
        assumptions: Sequence[tuple[clingo.Symbol, bool]] = (),
        record: bool = True,
        stop_at: Callable[[Sequence[clingo.Symbol]], bool] | None = None,
        tie_break: bool = False,
    ) -> _Result:
        """Solve ``ctl`` as it is, within the conflict budget and the safety net; record it.

        ``stop_at``: the search ends at the first model (its shown atoms) that it
        accepts, with status ``too-short``: that model is not proven optimal.
        ``tie_break``: the budget is ``MOVES_BUDGET`` instead, and a search it stops
        ends with status ``tie-break`` (compute_plan then plans in two calls).
        """
        config = ctl.configuration
        config.solve.opt_mode = "opt" if optimize else "ignore"  # type: ignore[union-attr]
        config.solver.opt_strategy = _OPT_STRATEGY  # type: ignore[union-attr]
        ctl.configuration.solve.models = 0 if optimize else 1  # type: ignore[union-attr]
        budget = min(self.conflicts, MOVES_BUDGET) if tie_break else self.conflicts
        config.solve.solve_limit = f"{budget},umax"  # type: ignore[union-attr]
        found: list[tuple[tuple[clingo.Symbol, ...], tuple[int, ...]]] = []
        stopped_early = False

        def on_model(model: clingo.Model) -> bool:
            nonlocal stopped_early
            symbols = tuple(model.symbols(shown=True))
            found.append((symbols, tuple(model.cost)))
            stopped_early = stop_at is not None and stop_at(symbols)
            return not stopped_early

        limit = self.time_limit
        prepared = time.perf_counter()
        with ctl.solve(  # type: ignore[call-overload]
            on_model=on_model, async_=True, assumptions=list(assumptions)
        ) as handle:
            # The solve call returns once clasp has prepared the program and the
            # search has started on its own thread.
            prepare = time.perf_counter() - prepared
            finished = handle.wait(limit)
            if not finished:
                handle.cancel()
            result = handle.get()
        conflicts = int(ctl.statistics["solving"]["solvers"]["conflicts"])
        if not finished:
            status: Status = "timeout-model" if found else "timeout"
        elif stopped_early:
            status = "too-short"
        elif tie_break and (result.unknown or not result.exhausted):
            status = "tie-break"
        elif result.unknown or (optimize and not result.exhausted):
            # An optimization that the budget stopped after a model is satisfiable,
            # not unknown: only an exhausted search proves that model optimal.
            status = "budget-model" if found else "budget"
        elif result.unsatisfiable:
            status = "unsat"
        else:
            status = "optimum" if optimize else "sat"
        symbols, cost = found[-1] if found else ((), ())
        if record:
            self.calls.append(
                CallStats(
                    function, now, time.perf_counter() - t0, status, ground, conflicts, prepare
                )
            )
        return _Result(status, symbols, cost)

    @property
    def stop_reason(self) -> str:
        """How the last call was stopped, in words (for the agents' notes)."""
        return self.stop_words(self.calls[-1] if self.calls else None)

    def stop_words(self, call: CallStats | None) -> str:
        """How ``call`` was stopped, in words."""
        stopped = call.stopped_by if call is not None else None
        if stopped == "budget" and call is not None:
            return f"hit its conflict budget ({self.conflicts})"
        if stopped == "wall-clock":
            return f"hit the wall-clock safety net of {self.time_limit:g} s"
        return "ended"

    def consistent(self, now: int) -> bool | None:
        """Whether the history is explained by the accepted explanation; ``None`` on timeout.

        When :meth:`plan_holds` just checked the history at ``now`` (and found it
        consistent or not), the answer is known without a call.
        """
        if self._located is not None and self._located[0][:2] == (self._version, now):
            return self._located[1].has_model
        r = self._solve("unexpected", now, self._externals(now), optimize=False)
        if r.stopped:
            return None
        if r.has_model:
            self._remember_goal(now, r.symbols)
        return r.has_model

    def plan_holds(self, now: int, path: Mapping[int, Point], goal_step: int | None) -> bool | None:
        """Whether the history has a model from whose state at ``now`` the agent can fly
        ``path`` (step -> location) and, when ``goal_step`` is given, the base then has
        every picture by that step.

        ``True`` implies :meth:`consistent`; ``False`` means that the history is
        inconsistent or that the current plan no longer works from the state the
        agent believes the world is in (``None`` when a budget stopped a call). This
        is the agent's check at every ordinary step, in two calls: a model of the
        history up to now, which shows the state at now, then the plan ahead of
        now on replan.lp from that state, with every move fixed
        (:meth:`_plan_check`). The first also settles ``goal_achieved`` when it
        finds a picture missing at ``now``. Most steps need neither: the model of
        the last check or plan answers them (:meth:`_witnesses`).

        The first call does not use compute_plan's domain heuristic (the others
        move only where the observations force them to): on a history with
        several UAVs explained as unpredictable, that heuristic once needed the
        whole conflict budget to find a model that the default one finds at
        once (docs/performance.md). compute_plan locates again, with it.
        """
        self.ensure(max(path, default=now))
        if goal_step is not None:
            self.ensure(goal_step)
        if self._witnesses(now, path, goal_step):
            self.witnessed += 1
            return True
        located = self._locate(now, "unexpected", custody=False, guided=False)
        if located.stopped:
            return None
        if not located.has_model:
            return False
        return self._plan_check(now, located.symbols, path, goal_step)

    def _locate(
        self, now: int, function: str, custody: bool = True, guided: bool = True
    ) -> _Result:
        """A model of the history showing the state at ``now``: once per step, version
        and mode.

        ``guided``: with agent.lp's domain heuristic, the others moved only where
        the observations force them to (compute_plan's locating call).
        ``custody``: on the unreliable network, the agent keeps custody of its
        pictures (transfer.lp), as compute_plan assumes; the reality check does not,
        and judges what it observes by the paper's domain.
        """
        custody = custody and _lossy(self.mission)
        key = (self._version, now, custody, guided)
        if self._located is not None and self._located[0] == key:
            return self._located[1]
        want = self._externals(now, locating=True, custody=custody)
        r = self._solve(function, now, want, optimize=False, guided=guided)
        if not r.stopped:
            self._located = (key, r)
        if r.has_model:
            self._remember_goal(now, r.symbols)
        return r

    def _plan_check(
        self,
        now: int,
        located: Sequence[clingo.Symbol],
        path: Mapping[int, Point],
        goal_step: int | None,
    ) -> bool | None:
        """Whether ``path`` (and ``goal_step``) works from the state at ``now`` of the
        located model: replan.lp with the plan's moves as facts (``checking``).

        Every UAV then stands at one location at each step, so the program is small
        and its solve propagation alone. On the unreliable network the check is not
        pessimistic about long links (a new plan is): it judges the plan by the
        paper's domain, as the history does. Its model, continued from ``now``,
        becomes the witness of the next reality checks, as a new plan's model does.
        """
        t0 = time.perf_counter()
        end = max(now + 1, max(path, default=now), goal_step if goal_step is not None else now)
        end = min(end, self.horizon)
        lines = [self._replan_instance(now, located, pessimistic=False), "checking.\n"]
        if goal_step is not None and goal_step >= now:
            lines.append(_fact("goal_by", _num(goal_step - now)) + "\n")
        me = name_term(self.uav)
        where = self._observed_at(now)
        for s in range(now, end):
            nxt = path.get(s + 1, where)
            if nxt != where:
                lines.append(_fact("planned_move", me, point_term(nxt), _num(s - now)) + "\n")
            where = nxt
        ctl = self._replan_control("".join(lines), end - now)
        r = self._run(ctl, "plan_check", now, False, t0, time.perf_counter() - t0)
        if r.stopped:
            return None
        if r.has_model:
            self._witness = (self._version, end, _from_now(r.symbols, now))
        return r.has_model

    def _witnesses(self, now: int, path: Mapping[int, Point], goal_step: int | None) -> bool:
        """Whether the last model of a reality check or a new plan still answers this one.

        It does when nothing but history was added since (same program, same
        externals), the agent flew the plan that model assumed (so its own
        executed move is the model's), the plan and goal asked now are the ones it
        assumed, and it predicted every literal observed at ``now``: the history up
        to now then has a model (the old one, whose steps up to now are the
        observed ones), and the plan works from its state. Most steps of a mission
        go as planned, so this saves the solver calls of most reality checks.

        The model is replan.lp's (of the last new plan or plan check), continued
        from the located model of the history at the step it started from: a
        model of the history program up to any of its steps (same domain, the
        others as the mission plan or the explanation says). On the unreliable
        network a new plan's model is not (replan.lp is more pessimistic than the
        history there), so only a plan check's is kept.
        """
        shown = self._witness_upto(now)
        if shown is None or now not in self._literals or self._witness is None:
            return False
        extent = self._witness[1]
        me = name_term(self.uav)
        for s, p in path.items():
            if s <= now:
                continue
            at = clingo.Function("h", [clingo.Function("at", [me, point_term(p)]), _num(s)])
            if s > extent or at not in shown:
                return False
        if goal_step is not None and now <= goal_step:
            unfinished = clingo.Function("unfinished", [_num(goal_step)])
            if goal_step > extent or unfinished in shown:
                return False
        step = _num(now)
        for fluent, value in self._literals[now]:
            if (clingo.Function("h", [fluent_symbol(fluent), step]) in shown) != value:
                return False
        self._remember_goal(now, shown)
        return True

    def _observed_at(self, step: int) -> Point:
        """Where the agent observed itself at ``step`` (every observation says)."""
        return next(
            f[2] for f, v in self._literals[step] if v and f[0] == "at" and f[1] == self.uav
        )

    def _witness_upto(self, now: int) -> frozenset[clingo.Symbol] | None:
        """The last model's shown atoms when it is a model of the history up to ``now``
        with the observations of ``now`` set aside, else ``None``.

        It is when nothing but history was added since it was found (same version),
        it covers every step ground, and its own move during ``now - 1`` is the one
        the agent attempted (the history's ``hpd``): from where the agent was
        observed at ``now - 1`` to the location it tried, or nowhere.
        """
        if self._witness is None:
            return None
        version, extent, shown = self._witness
        if version != self._version or extent < self.bound or now - 1 not in self._literals:
            return None
        was = self._observed_at(now - 1)
        went = self._tried.get(now - 1, was)
        me = name_term(self.uav)
        for where, step in ((was, now - 1), (went, now)):
            at = clingo.Function("at", [me, point_term(where)])
            if clingo.Function("h", [at, _num(step)]) not in shown:
                return None
        return shown

    def expected(
        self, now: int, literals: Sequence[ObservedLiteral]
    ) -> tuple[ObservedLiteral, ...]:
        """The observed literals of ``now`` that differ from what the agent expected at ``now``.

        The last model, when it is one of the history up to ``now`` without the
        observations of ``now`` (:meth:`_witness_upto`), is what the agent expected:
        after a failed reality check it usually is, and it saves the call.
        """
        step = _num(now)
        shown = self._witness_upto(now)
        if shown is None:
            r = self._solve("expect", now, self._externals(now, heed_now=False), optimize=False)
            if not r.has_model:
                return ()
            shown = frozenset(r.symbols)
        return tuple(
            (f, v)
            for f, v in literals
            if (clingo.Function("h", [fluent_symbol(f), step]) in shown) != v
        )

    def explain(self, now: int) -> Explanation | None:
        """The cheapest exogenous actions before ``now`` that make the history consistent.

        Two calls: ``explain`` finds the fewest events (agent.lp's priority 9, then
        8); ``date``, with only those events allowed, dates them as late as the
        observations allow (priority 7), so that the explanation does not depend
        on which of the equally cheap models the first call met.
        """
        want = self._externals(now, explaining=True)
        r = self._solve("explain", now, want, optimize=True)
        if not r.has_model:
            return None
        events = {a for a, _ in _occurred(r.symbols) if a.name in _DATED}
        if events:
            for event in events:
                want[clingo.Function("pinned", [event])] = True
            want[_DATING] = True
            dated = self._solve("date", now, want, optimize=True)
            if dated.has_model and dated.cost[:-1] == r.cost[:-1]:
                # The events are the first call's (its status says whether they are
                # the fewest); a dating stopped by its budget is told by its call.
                r = _Result(r.status, dated.symbols, dated.cost)
        occurred = _occurred(r.symbols)
        hypotheses = tuple(Hypothesis(term_text(a), s) for a, s in occurred)
        self._symbols.update(zip(hypotheses, occurred, strict=True))
        cost = r.cost[0] if r.cost else 0
        unfinished = clingo.Function("unfinished", [_num(now)]) in r.symbols
        return Explanation(hypotheses, cost, r.status == "optimum", unfinished)

    def _remember_goal(self, now: int, shown: Collection[clingo.Symbol]) -> None:
        """Keep whether a model of the history up to ``now`` lacks a picture at the base
        then: such a model settles :meth:`goal_achieved` at ``now`` without a call."""
        self._counter_step = now
        self._counter_model = clingo.Function("unfinished", [_num(now)]) in shown

    def goal_achieved(self, now: int) -> bool:
        """True when the base has every picture at ``now`` in every model of the history.

        When the last consistency check at ``now`` already found a model in which
        a picture is missing, that model answers the question without a call.
        """
        if self._counter_step == now and self._counter_model:
            return False
        r = self._solve("goal_achieved", now, self._externals(now, goal=True), optimize=False)
        return r.status == "unsat"

    def compute_plan(self, now: int) -> PlanOutcome | None:
        """The agent's own path from ``now`` on; ``None`` when no plan was found in time.

        Two calls. ``locate`` finds a model of the history (with the accepted
        explanation) in which the UAVs that moved unpredictably move only where
        the observations force them to (agent.lp's domain heuristic), and reads
        the state at ``now`` from it (when that search meets its budget before any
        model, a second ``locate`` takes any model, with the default heuristic).
        ``compute_plan`` then optimizes, in a program of its own (``asp/replan.lp``)
        that starts from that state, the objectives of the agent's plan; core-guided
        optimization proves their bounds quickly. The others follow the plan they
        told or the mission plan, stay where they are when they aborted or moved
        unpredictably since. When no plan reaches the goal within the steps ground
        so far, it grounds up to the lookahead and plans again; when none does by
        then, the plan delivers as many pictures as it can. When the tie-break, the
        fewest moves, takes too long to prove in the same call, the plan is made
        again in two (:meth:`_plan`).
        """
        located = self._locate(now, "locate")
        if located.stopped:
            # The domain heuristic can lead the search astray on a history with several
            # UAVs explained as unpredictable (the reality check does without it, see
            # plan_holds): a model the default heuristic finds still gives a state to
            # plan from, where none would send the UAV on its lost-link behaviour.
            located = self._locate(now, "locate", guided=False)
        if not located.has_model:
            return None
        r, steps = self._best_plan(self._replan_instance(now, located.symbols), now)
        if not r.has_model:
            return None
        at: dict[int, Point] = {}
        received = {
            symbol_name(sym.arguments[0]): symbol_int(sym.arguments[1])
            for sym in located.symbols
            if sym.match("received", 2) and symbol_int(sym.arguments[1]) <= now
        }
        me = name_term(self.uav)
        for sym in r.symbols:
            fluent = sym.arguments[0] if sym.match("h", 2) else None
            if fluent is not None and fluent.match("at", 2) and fluent.arguments[0] == me:
                at[now + symbol_int(sym.arguments[1])] = symbol_point(fluent.arguments[1])
            elif sym.match("received", 2) and symbol_int(sym.arguments[1]) > 0:
                received[symbol_name(sym.arguments[0])] = now + symbol_int(sym.arguments[1])
        if not _lossy(self.mission):
            self._witness = (self._version, now + steps, _from_now(r.symbols, now))
        path = tuple(at[s] for s in range(now, now + steps + 1))
        # Trailing stays carry no information: the UAV stays where its path ends.
        end = len(path)
        while end > 1 and path[end - 1] == path[end - 2]:
            end -= 1
        return PlanOutcome(
            step=now,
            path=path[:end],
            received=dict(sorted(received.items())),
            reaches_goal=len(received) == len(self.mission.targets),
            optimal=r.status == "optimum",
        )

    def _replan_control(self, facts: str, steps: int) -> clingo.Control:
        """replan.lp on ``facts``, ground for ``steps`` steps from now (its step 0)."""
        ctl = clingo.Control([*_OPTIONS, f"--seed={self.seed}"])
        ctl.add("base", [], facts)
        for module in self._replan_modules:
            ctl.load(str(module))
        ctl.ground([("base", []), ("check", [_num(0)]), *_steps(1, steps)])
        self.work += (steps + 1) * self._cell
        return ctl

    def _best_plan(self, instance: str, now: int) -> tuple[_Result, int]:
        """The best plan of replan.lp on ``instance``, and the steps ahead it covers: in one
        call, or in two when ``MOVES_BUDGET`` stops the one (:meth:`_plan`)."""
        r, steps = self._plan(instance, now, two_calls=False)
        if r.status == "tie-break":
            r, steps = self._plan(instance, now, two_calls=True)
        return r, steps

    def _plan(self, instance: str, now: int, two_calls: bool) -> tuple[_Result, int]:
        """The best plan of replan.lp on ``instance``, and the steps ahead it covers.

        The plan's objectives are the mission's, then the fewest moves of the agent's
        own. With ``two_calls`` off, one call proves them all, within ``MOVES_BUDGET``
        (status ``tie-break`` when the fewest moves were not proven within it, not a
        budget hit: compute_plan then plans again with ``two_calls``). With it on
        (replan.lp's ``two_calls``), the objectives alone, then the fewest moves
        among the plans that deliver each picture at the same steps as the one found
        (:meth:`_same_deliveries`): the full conflict budget for each call.
        """
        t0 = time.perf_counter()
        first = self.plan_bound - now
        ctl = self._replan_control(instance + ("two_calls.\n" if two_calls else ""), first)
        last = clingo.Function("last", [_num(first)])
        ctl.assign_external(last, True)
        reach = min(self.horizon, now + self.lookahead)
        further = now + first < reach
        # When the program can still be ground further, a first model that leaves a
        # picture undelivered ends this call: core-guided optimization settles the
        # highest priority (pictures at the base by the last step) before it reports
        # a model, so no plan within these steps delivers them all, and proving the
        # rest of that model's objectives would be mostly wasted (on 100 locations
        # 2.8x fewer conflicts for the plans that look further; on 144, 13% more,
        # where the cheap proof left lemmas the program ground further reused:
        # docs/performance.md). Were a plan within these steps to deliver all, the
        # program ground further would still hold it and prefer it: the plan is
        # the same optimum either way.
        stop_at = self._short_of_goal if further else None
        r = self._optimize(ctl, now, t0, time.perf_counter() - t0, two_calls, stop_at)
        steps = first
        if r.status == "tie-break":
            return r, steps
        if further and not (r.has_model and _delivers_all(r.symbols, self.mission)):
            # No plan reaches the goal within the steps ground so far: ground this
            # program up to the lookahead and plan again. The history program is not
            # extended with it: plan_holds grounds it as far as the plan adopted needs.
            t0 = time.perf_counter()
            ctl.ground(_steps(first + 1, reach - now))
            ctl.assign_external(last, False)
            ctl.assign_external(clingo.Function("last", [_num(reach - now)]), True)
            self.work += (reach - now + 1) * self._cell
            further_ahead = self._optimize(ctl, now, t0, time.perf_counter() - t0, two_calls)
            # When the budget stops that search before any plan, the plan found within
            # the steps ground first is still a plan (not proven optimal): better than
            # none, which would send the UAV on its lost-link behaviour.
            empty = not further_ahead.has_model and further_ahead.status != "tie-break"
            if not (empty and r.has_model):
                r, steps = further_ahead, reach - now
        return r, steps

    def _optimize(
        self,
        ctl: clingo.Control,
        now: int,
        t0: float,
        ground: float,
        two_calls: bool,
        stop_at: Callable[[Sequence[clingo.Symbol]], bool] | None = None,
    ) -> _Result:
        """One solve of :meth:`_plan`: one call, or with ``two_calls`` two."""
        if not two_calls:
            return self._run(
                ctl, "compute_plan", now, True, t0, ground, stop_at=stop_at, tie_break=True
            )
        best = self._run(ctl, "compute_plan", now, True, t0, ground, stop_at=stop_at)
        return self._same_deliveries(ctl, now, best) if best.status == "optimum" else best

    def _same_deliveries(self, ctl: clingo.Control, now: int, best: _Result) -> _Result:
        """The fewest moves among the plans that deliver every picture at the steps
        ``best`` does (each of its ``received(T,S)`` assumed), or ``best`` when the budget
        stops the search before such a plan is as good as it.

        Every such plan is as good as ``best`` in the mission's objectives, so the one
        returned keeps ``best``'s status.
        """
        ctl.assign_external(_FEWEST_MOVES, True)
        deliveries = [(sym, True) for sym in best.symbols if sym.match("received", 2)]
        r = self._run(
            ctl, "compute_plan", now, True, time.perf_counter(), 0.0, assumptions=deliveries
        )
        ctl.assign_external(_FEWEST_MOVES, False)
        if r.status != "optimum" and r.cost[:-1] != best.cost[:-1]:
            return best
        return replace(r, status=best.status)

    def _short_of_goal(self, symbols: Sequence[clingo.Symbol]) -> bool:
        """compute_plan's ``stop_at``: a model of replan.lp that leaves a picture out."""
        return not _delivers_all(symbols, self.mission)

    def _replan_instance(
        self, now: int, model: Sequence[clingo.Symbol], pessimistic: bool = True
    ) -> str:
        """The facts of ``replan.lp``: the static mission and the state at ``now`` in ``model``.

        The others' moves ahead are the rest of the plan each told (plan sharing) or
        of the mission plan, except for a UAV that the accepted explanation says
        aborted or moves unpredictably since: it stays. ``pessimistic``: on the
        unreliable network, long links are expected to lose the agent's pictures
        (``lossy_spot``, transfer.lp); a new plan is made so, and checked without.
        """
        stays = set()
        for e, s in self._accepted:
            if e.match("aborted", 1) or e.match("unpredictable", 1):
                v = symbol_name(e.arguments[0])
                if v not in self._told or s >= self._told[v][-1].step:
                    stays.add(v)
        lines = [self._static, _fact("me", name_term(self.uav))]
        step = _num(now)
        for sym in model:
            if sym.match("h", 2) and sym.arguments[1] == step and sym.arguments[0].match("at", 2):
                lines.append(_fact("start", *sym.arguments[0].arguments))
            elif sym.match("believed", 1):
                lines.append(f"{sym}.")
        for v, mission_path in self._mission_plan.items():
            if v == self.uav or v in stays:
                continue
            plan = self._told[v][-1] if v in self._told else ToldPlan(v, 0, mission_path)
            for s in range(max(now, plan.step), min(plan.step + len(plan.path) - 1, self.horizon)):
                if plan.at(s + 1) != plan.at(s):
                    move = (name_term(v), point_term(plan.at(s + 1)), _num(s - now))
                    lines.append(_fact("planned_move", *move))
        for a, b in sorted(self.blocked_pairs):
            lines.append(_fact("blocked", point_term(a), point_term(b)))
            lines.append(_fact("blocked", point_term(b), point_term(a)))
        if pessimistic:
            lines.extend(self._lossy_facts)
        return "\n".join(lines) + "\n"
