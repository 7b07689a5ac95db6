"""Benchmark of the agents' diagnoses at scale: how far are the hardest from their budgets?

Simulates one scale instance (``bench_agents.BY_LOCATIONS``) and keeps every
``explain`` and ``date`` call the agents make (explain's two calls: the fewest
events, then their dates), with the history and the externals it was solved
under. Each is then solved again in a fresh program, as ``reuse=False`` would
build it, up to ``--limit`` conflicts (far beyond the agents' budgets), which
tells:

- how many conflicts each call needs to prove its optimum, against the
  budget it has (``CONFLICT_BUDGET``), and so which calls a
  larger budget would finish and at what cost;
- with ``--strategy`` or ``--clingo``, whether another optimization strategy or
  solver option proves them with fewer conflicts (compare its summary with a
  run of the agents' own settings, whose costs per call the JSON file holds).

The conflicts in the run (multi-shot, with the solver's learnt state) and in the
fresh program differ: the fresh figures compare settings, not the run.

    python bench/bench_diagnosis.py [--locations N] [--seed S] [--uavs U] [--sharing on]
                                    [--limit C] [--strategy S] [--clingo OPTION ...]

``--seed``, ``--uavs`` and ``--sharing`` choose the run, as for ``bench/bench_replan.py``. Prints
a table per function and the calls that needed more than their budget; writes
bench/results/diagnosis-N[-Uu][-sSEED][-shared].json (only for the agents' own settings).
"""

from __future__ import annotations

import argparse
import copy
import dataclasses
import sys
import time
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from unittest import mock

import clingo

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "bench"))

from bench_replan import replay_options, replayed_run, write_results  # noqa: E402

from uavdsl.runtime import reasoning  # noqa: E402
from uavdsl.runtime.reasoning import Reasoner  # noqa: E402
from uavdsl.runtime.simulation import simulate  # noqa: E402

FUNCTIONS = ("explain", "date")


@dataclass(frozen=True)
class Call:
    """One diagnosis call as the agent made it: its program, externals and outcome."""

    uav: str
    function: str
    now: int
    conflicts: int
    status: str
    budget: int
    snapshot: Reasoner
    """A copy of the agent's reasoner at the call, without its control: ``_fresh()``
    grounds the same history program again."""
    externals: tuple[tuple[clingo.Symbol, bool], ...]


@contextmanager
def _captured(into: list[Call]) -> Iterator[None]:
    """Record every explain and date call the agents make while the block runs."""
    original = Reasoner._solve

    def capture(self: Reasoner, function: str, now: int, want, optimize, **kwargs):  # type: ignore[no-untyped-def]
        result = original(self, function, now, want, optimize, **kwargs)
        if function in FUNCTIONS:
            snapshot = copy.copy(self)
            snapshot._ctl = None
            snapshot._parts = list(self._parts)
            stats = self.calls[-1]
            into.append(
                Call(
                    self.uav,
                    function,
                    now,
                    stats.conflicts,
                    stats.status,
                    self.conflicts,
                    snapshot,
                    tuple(want.items()),
                )
            )
        return result

    with mock.patch.object(Reasoner, "_solve", capture):
        yield


@dataclass(frozen=True)
class Replayed:
    """A call solved again in a fresh program."""

    conflicts: int
    proved: bool
    """The search was exhausted: ``cost`` is the optimum."""
    cost: list[int] | None
    seconds: float


def replay(call: Call, limit: int, strategy: str, options: tuple[str, ...]) -> Replayed:
    """Solve ``call`` again in a fresh program, optimizing up to ``limit`` conflicts."""
    c0 = time.process_time()
    agents_options = reasoning._OPTIONS
    reasoning._OPTIONS = (*agents_options, *options)  # read by _fresh() for its control
    try:
        ctl = call.snapshot._fresh()
    finally:
        reasoning._OPTIONS = agents_options
    for symbol, value in call.externals:
        ctl.assign_external(symbol, value)
    config = ctl.configuration
    config.solve.opt_mode = "opt"  # type: ignore[union-attr]
    config.solver.opt_strategy = strategy  # type: ignore[union-attr]
    config.solve.models = 0  # type: ignore[union-attr]
    config.solve.solve_limit = f"{limit},umax"  # type: ignore[union-attr]
    costs: list[tuple[int, ...]] = []
    result = ctl.solve(on_model=lambda model: costs.append(tuple(model.cost)))
    return Replayed(
        conflicts=int(ctl.statistics["solving"]["solvers"]["conflicts"]),
        proved=bool(result.exhausted),
        cost=list(costs[-1]) if costs else None,
        seconds=time.process_time() - c0,
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    replay_options(parser, 144)
    parser.add_argument("--limit", type=int, default=200_000, help="conflicts per replay")
    args = parser.parse_args()
    options = tuple(args.clingo)
    spec, mission, plan = replayed_run(args)
    calls: list[Call] = []
    with _captured(calls):
        simulate(mission, plan, jobs=1, share_plans=args.sharing == "on")
    rows = [(c, replay(c, args.limit, args.strategy, options)) for c in calls]
    print(f"{spec.label}: {len(rows)} calls, strategy {args.strategy} {' '.join(options)}")
    print(
        "function | calls | conflicts in the run | stopped by the budget"
        " | fresh: conflicts to the optimum | over the budget | not proved | CPU s with grounding"
    )
    summary = {}
    for function in FUNCTIONS:
        chosen = [(c, r) for c, r in rows if c.function == function]
        entry = {
            "calls": len(chosen),
            "run_conflicts": sum(c.conflicts for c, _ in chosen),
            "run_budget_hits": sum(1 for c, _ in chosen if c.status.startswith("budget")),
            "fresh_conflicts": sum(r.conflicts for _, r in chosen),
            "fresh_over_budget": sum(1 for c, r in chosen if r.conflicts > c.budget),
            "fresh_not_proved": sum(1 for _, r in chosen if not r.proved),
            "fresh_seconds": round(sum(r.seconds for _, r in chosen), 2),
        }
        summary[function] = entry
        print(" | ".join([function, *(str(v) for v in entry.values())]))
    hard = [(c, r) for c, r in rows if r.conflicts > c.budget]
    if hard:
        print("\ncalls over their budget (fresh): uav | function | step | budget | run | fresh")
        for c, r in hard:
            proved = "" if r.proved else " (not proved)"
            print(
                f"{c.uav} | {c.function} | {c.now} | {c.budget} | {c.conflicts} {c.status}"
                f" | {r.conflicts}{proved}"
            )
    if args.strategy != reasoning._OPT_STRATEGY or options:
        return  # the results file holds the agents' own settings only
    doc = {
        "mission": spec.label,
        "limit": args.limit,
        "summary": summary,
        "per_call": [
            {
                "uav": c.uav,
                "function": c.function,
                "step": c.now,
                "budget": c.budget,
                "run": {"conflicts": c.conflicts, "status": c.status},
                "fresh": {**dataclasses.asdict(r), "seconds": round(r.seconds, 3)},
            }
            for c, r in rows
        ],
    }
    write_results("diagnosis", args, doc)


if __name__ == "__main__":
    main()
