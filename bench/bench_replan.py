"""Benchmark of compute_plan's programs at scale: does the first program stop early enough?

Simulates one scale instance (``bench_agents.BY_LOCATIONS``), keeps every program
``compute_plan`` built (the believed state, the steps ground first, the lookahead),
and solves each again in two ways, as ``Reasoner.compute_plan`` does (the first
program; the program ground to the lookahead when no plan within the first
delivers every picture):

- ``stop``: the first program ends at its first model when that model leaves a
  picture undelivered (today's ``compute_plan``, status ``too-short``);
- ``prove``: the first program is optimized to the end before looking further
  (the previous behaviour).

Both must reach the same optimum (the last cost vector); the table gives their
conflicts (deterministic) and CPU seconds, for all programs and for those that
needed the lookahead. Each replay proves the whole cost vector, the fewest moves
included, in one call within ``CONFLICT_BUDGET``: it compares the first program's
stopping rule, not compute_plan's tie-break in two calls (``MOVES_BUDGET``).

    python bench/bench_replan.py [--locations N] [--seed S] [--uavs U] [--sharing on]
                                 [--as-agents] [--strategy S] [--clingo OPTION ...]

``--as-agents`` replays each program as ``compute_plan`` itself solves it instead
(``Reasoner._best_plan``: the tie-break's ``MOVES_BUDGET``, the two calls after it,
``CONFLICT_BUDGET`` for each): which programs meet a budget, with which calls, and
the plan kept then. Writes bench/results/replan-agents-N[...].json.

``--seed`` generates the instance with another seed, ``--uavs 3`` takes the family's
3 UAVs and 7 targets instead of the instance's own, ``--sharing on`` simulates it
with plans shared: the run whose programs are replayed. ``--strategy`` replays
with another optimization strategy than the agents' (``usc,k``), ``--clingo`` adds
solver options (``--clingo=--opt-usc-shrink=rgs``): to compare them on the
programs the agents really build. Writes
bench/results/replan-N[-Uu][-sSEED][-shared].json (only for the agents' own strategy
and options).
"""

from __future__ import annotations

import argparse
import dataclasses
import json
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

from bench_agents import BY_LOCATIONS, TARGETS, scale_mission  # noqa: E402
from bench_planner import Instance  # noqa: E402

from uavdsl.model import Mission  # noqa: E402
from uavdsl.plan import Plan  # noqa: E402
from uavdsl.runtime import reasoning  # noqa: E402
from uavdsl.runtime.reasoning import Reasoner  # noqa: E402
from uavdsl.runtime.simulation import simulate  # noqa: E402


@dataclass(frozen=True)
class Program:
    """One program compute_plan built: its facts, modules, and how far it may look."""

    uav: str
    now: int
    facts: str
    modules: tuple[str, ...]
    first: int
    reach: int
    seed: int


@contextmanager
def _captured(into: list[Program]) -> Iterator[None]:
    """Record every replan instance the agents write while the block runs."""
    original = Reasoner._replan_instance

    def capture(
        self: Reasoner, now: int, model: list[clingo.Symbol], pessimistic: bool = True
    ) -> str:
        facts = original(self, now, model, pessimistic)
        if not pessimistic:
            return facts  # a plan check's program (Reasoner._plan_check), not a new plan's
        into.append(
            Program(
                self.uav,
                now,
                facts,
                tuple(str(m) for m in self._replan_modules),
                self.plan_bound - now,
                min(self.horizon, now + self.lookahead) - now,
                self.seed,
            )
        )
        return facts

    with mock.patch.object(Reasoner, "_replan_instance", capture):
        yield


def _solve(
    ctl: clingo.Control, mission: Mission, stop_short: bool, strategy: str
) -> tuple[tuple[int, ...], bool, int]:
    """Optimize ``ctl``: the last cost, whether that model delivers every picture, conflicts."""
    config = ctl.configuration
    config.solve.opt_mode = "opt"  # type: ignore[union-attr]
    config.solver.opt_strategy = strategy  # type: ignore[union-attr]
    config.solve.models = 0  # type: ignore[union-attr]
    config.solve.solve_limit = f"{reasoning.CONFLICT_BUDGET},umax"  # type: ignore[union-attr]
    last: list[tuple[tuple[int, ...], bool]] = []

    def on_model(model: clingo.Model) -> bool:
        delivers = reasoning._delivers_all(model.symbols(shown=True), mission)
        last.append((tuple(model.cost), delivers))
        return not (stop_short and not delivers)

    ctl.solve(on_model=on_model)
    cost, delivers = last[-1] if last else ((), False)
    return cost, delivers, int(ctl.statistics["solving"]["solvers"]["conflicts"])


def replay(
    program: Program,
    mission: Mission,
    stop_short: bool,
    strategy: str = reasoning._OPT_STRATEGY,
    options: tuple[str, ...] = (),
) -> dict[str, object]:
    """Solve ``program`` as compute_plan does, stopping the first program early or not."""
    c0 = time.process_time()
    ctl = clingo.Control([*reasoning._OPTIONS, f"--seed={program.seed}", *options])
    ctl.add("base", [], program.facts)
    for module in program.modules:
        ctl.load(module)
    n = clingo.Number
    ctl.ground([("base", []), ("check", [n(0)]), *reasoning._steps(1, program.first)])
    ctl.assign_external(clingo.Function("last", [n(program.first)]), True)
    further = program.first < program.reach
    cost, delivers, conflicts = _solve(ctl, mission, stop_short and further, strategy)
    looked_further = further and not delivers
    if looked_further:
        ctl.ground(reasoning._steps(program.first + 1, program.reach))
        ctl.assign_external(clingo.Function("last", [n(program.first)]), False)
        ctl.assign_external(clingo.Function("last", [n(program.reach)]), True)
        cost, _, more = _solve(ctl, mission, False, strategy)
        conflicts += more
    return {
        "cost": list(cost),
        "conflicts": conflicts,
        "seconds": time.process_time() - c0,
        "looked_further": looked_further,
    }


def replay_as_agents(program: Program, mission: Mission, plan: Plan) -> dict[str, object]:
    """Solve ``program`` as compute_plan does (``Reasoner._best_plan``): the first program,
    the lookahead, the one call within ``MOVES_BUDGET`` and the two calls after it, each
    within the agents' budgets. Which calls met a budget, and the plan kept."""
    c0 = time.process_time()
    reasoner = Reasoner(mission, program.uav, plan.paths, reuse=False, seed=program.seed)
    reasoner.plan_bound = program.now + program.first
    reasoner.lookahead = program.reach
    result, _ = reasoner._best_plan(program.facts, program.now)
    calls = reasoner.calls
    return {
        "cost": list(result.cost),
        "status": result.status,
        "calls": [c.status for c in calls],
        "conflicts": sum(c.conflicts for c in calls),
        "budget_hits": sum(1 for c in calls if c.stopped_by == "budget"),
        "seconds": time.process_time() - c0,
    }


def _as_agents(spec: Instance, args: argparse.Namespace, mission: Mission, plan: Plan) -> None:
    """``--as-agents``: every program replayed as the agents solve it; table and JSON."""
    rows = [(p, replay_as_agents(p, mission, plan)) for p in _programs(mission, plan, args)]
    print(f"{spec.label} seed {spec.seed}: {len(rows)} programs, replayed as the agents solve them")
    print("uav | now | first | reach | calls | conflicts | budget hits | plan cost | CPU s")
    for p, r in rows:
        calls = " ".join(r["calls"])  # type: ignore[arg-type]
        print(
            f"{p.uav} | {p.now} | {p.first} | {p.reach} | {calls} | {r['conflicts']}"
            f" | {r['budget_hits']} | {r['cost']} | {r['seconds']:.2f}"
        )
    summary = {
        key: sum(r[key] for _, r in rows)  # type: ignore[misc]
        for key in ("conflicts", "budget_hits", "seconds")
    }
    summary["seconds"] = round(summary["seconds"], 2)
    print(" | ".join(f"{k} {v}" for k, v in summary.items()))
    doc = {
        "mission": spec.label,
        "seed": spec.seed,
        "summary": summary,
        "per_program": [
            {"uav": p.uav, "now": p.now, "first": p.first, "reach": p.reach, **r}
            | {"seconds": round(r["seconds"], 3)}  # type: ignore[arg-type]
            for p, r in rows
        ],
    }
    write_results("replan-agents", args, doc)


def replay_options(parser: argparse.ArgumentParser, locations: int) -> None:
    """The options of a bench that replays the agents' programs: which run, which settings."""
    parser.add_argument("--locations", type=int, default=locations, choices=sorted(BY_LOCATIONS))
    parser.add_argument("--seed", type=int, default=BY_LOCATIONS[locations].seed)
    parser.add_argument(
        "--uavs",
        type=int,
        choices=sorted(TARGETS),
        help="3 or 4 UAVs (the family's 7 or 8 targets)",
    )
    parser.add_argument("--sharing", choices=("off", "on"), default="off", help="plans shared")
    parser.add_argument("--strategy", default=reasoning._OPT_STRATEGY)
    parser.add_argument("--clingo", action="append", default=[], metavar="OPTION")


def replayed_run(args: argparse.Namespace) -> tuple[Instance, Mission, Plan]:
    """The scale instance the options name (``--locations``, ``--seed``) and its plan."""
    spec = dataclasses.replace(BY_LOCATIONS[args.locations], seed=args.seed)
    if args.uavs is not None:
        spec = dataclasses.replace(spec, uavs=args.uavs, targets=TARGETS[args.uavs])
    return (spec, *scale_mission(spec))


def write_results(prefix: str, args: argparse.Namespace, doc: object) -> Path:
    """Write ``doc`` to bench/results/PREFIX-N[-Uu][-sSEED][-shared].json, the run the
    options name (``-Uu`` when ``--uavs`` differs from the instance's own)."""
    default = BY_LOCATIONS[args.locations]
    uavs = "" if args.uavs in (None, default.uavs) else f"-{args.uavs}u"
    seed = "" if args.seed == default.seed else f"-s{args.seed}"
    shared = "-shared" if args.sharing == "on" else ""
    out = ROOT / "bench" / "results" / f"{prefix}-{args.locations}{uavs}{seed}{shared}.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(doc, indent=2) + "\n")
    return out


def _programs(mission: Mission, plan: Plan, args: argparse.Namespace) -> list[Program]:
    """Every program compute_plan built in the run the options name."""
    programs: list[Program] = []
    with _captured(programs):
        simulate(mission, plan, jobs=1, share_plans=args.sharing == "on")
    return programs


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    replay_options(parser, 100)
    parser.add_argument(
        "--as-agents",
        action="store_true",
        help="replay each program as compute_plan solves it, budgets and two calls included",
    )
    args = parser.parse_args()
    options = tuple(args.clingo)
    spec, mission, plan = replayed_run(args)
    if args.as_agents:
        _as_agents(spec, args, mission, plan)
        return
    programs = _programs(mission, plan, args)
    variant = args.strategy != reasoning._OPT_STRATEGY or bool(options)
    other = "variant" if variant else "prove"
    rows = [
        (
            p,
            replay(p, mission, True),
            replay(p, mission, True, args.strategy, options)
            if variant
            else replay(p, mission, False),
        )
        for p in programs
    ]
    same = all(a["cost"] == b["cost"] for _, a, b in rows)
    # The programs that needed the lookahead (the same either way: the first
    # program's pictures delivered are proven before any model).
    further = [r for r in rows if r[1]["looked_further"]]
    print(f"{spec.label}: {len(rows)} programs, {len(further)} looked further")
    print(f"the same optimum both ways: {same}")
    print("programs | mode | conflicts | CPU seconds")
    summary = {}
    for label, selection in (("all", rows), ("looked further", further)):
        for mode, name in ((1, "stop"), (2, other)):
            conflicts = sum(r[mode]["conflicts"] for r in selection)
            seconds = sum(r[mode]["seconds"] for r in selection)
            summary[f"{label}/{name}"] = {"conflicts": conflicts, "seconds": round(seconds, 3)}
            print(f"{label} | {name} | {conflicts} | {seconds:.2f}")
    if variant:
        return  # the results file holds the agents' own settings only
    per_program = [
        {"uav": p.uav, "now": p.now, "first": p.first, "reach": p.reach, "stop": a, "prove": b}
        for p, a, b in rows
    ]
    for entry in per_program:
        for mode in ("stop", "prove"):
            entry[mode]["seconds"] = round(entry[mode]["seconds"], 3)
    doc = {
        "mission": spec.label,
        "programs": len(rows),
        "looked_further": len(further),
        "same_optimum": same,
        "summary": summary,
        "per_program": per_program,
    }
    write_results("replan", args, doc)


if __name__ == "__main__":
    main()
