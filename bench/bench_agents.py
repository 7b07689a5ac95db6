"""Benchmark of the agents: the paper mission, a family at scale, and the conflict budget.

Measures, in one run: the time of every reasoning call (median and 95th
percentile, overall and for explain + compute_plan), the whole simulation (wall
and CPU seconds: on a shared machine CPU time is the steadier figure), the
largest number of conflicts any call needed, and how many calls the conflict
budget or the wall-clock safety net stopped. Rows:

- ``relay_failure`` with multi-shot reuse (one ground program per agent,
  history added as program parts, modes switched by externals) and re-grounding
  everything from scratch at every call (the saving is printed as a ratio);
- the scale family (``SCALE``): missions shaped like the paper's at 64-144
  locations with 3-4 UAVs (``bench_planner.generated_mission``: relays grown
  from the base, targets spread beyond them), the farther half of the relays
  failing at step 6, the greedy plan of the target tours alone as the mission
  plan (so the bench measures the agents, not the planner, on a workload that
  does not change with the planner). The ratio of each row's time to the
  paper mission's is printed beside it.

``--budgets`` instead simulates every bundled mission and prints, per reasoning
function, the largest number of conflicts a call needed: the measurement behind
``uavdsl.runtime.reasoning.CONFLICT_BUDGET``.

``--functions N`` instead simulates one scale instance of N locations (64, 81,
100, 144) with one thread (``--sharing on``: plans shared; ``--seeds S``: generated
with the first seed given) and prints, per reasoning function, its calls, seconds
(of which grounding, and clasp's preparation of the program before the search),
conflicts and budget hits: where the time goes. It also prints the seconds of the
calls at the run's last step, whose decisions are never flown, and the seconds of
the slowest agent's calls at each step, summed (the least time the calls can take
on any number of threads, since the world waits for every agent's move), with the
three steps at which they took longest.

``--uavs`` instead simulates the family's shape at 49 to 144 locations with 3
and with 4 UAVs (``GRID``): which sizes simulate in under 10 s, and how much of
the cost comes with the fourth UAV rather than with the map. Each size runs
twice, the agents' plans not shared and shared (``share plans``), one after the
other, and the ratio of their CPU times is printed (``--sharing`` runs one).
``--seeds 7,8,9`` generates each size with every seed given (the family, not one
mission of it) and closes with the runs under 10 s per size; ``--sizes`` picks sizes.
``--budget N`` runs every reasoning call within N conflicts instead of the agents'
default (results in ``agent-uavs-budget-N.json``). ``--against FILE`` compares every
run's course (all but its times) with the same run in an earlier ``agent-uavs.json``:
the conflict budgets make it the same on any machine, unless the wall-clock safety net
fired in either run. It also prints the ratio of the CPU times, now against then, over
the runs on the same course (the machine's drift) and over the changed ones, corrected
by it: how a change of course is costed.

    python bench/bench_agents.py [--quick] [--budgets] [--functions N [--sharing on] [--seeds S]]
                                 [--jobs N]
                                 [--uavs [--sharing S] [--seeds 7,8,...] [--sizes L,...]
                                         [--against FILE] [--budget N]]
                                 [--histories [--seeds 7,8,...] [--sizes L,...]]

``--histories`` instead builds, for every size of ``GRID`` (``--seeds``, ``--sizes``
as for ``--uavs``), the first UAV's history program once it holds every step of the
mission plan (flown on a world without events), plans shared and not: its solver
variables and rules, the seconds to ground it and to run one consistency check at
its last step. Those are what every call on a long history pays for.

``--quick`` runs only the first scale instance. ``--jobs`` is how many agents
reason at the same time (default: one per core); the first scale instance also
runs with one, and the ratio of the two wall times is printed. Writes
bench/results/agents.json (or bench/results/agent-budgets.json,
bench/results/agent-functions-N[-shared][-sS].json, bench/results/agent-uavs.json,
bench/results/agent-histories.json). ``--uavs`` with ``--sizes`` or one sharing writes
bench/results/agent-uavs-partial.json instead, so that the family's file is only ever
replaced by a run of the whole family.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import statistics
import sys
import time
from collections import defaultdict
from collections.abc import Collection, Mapping, Sequence
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "bench"))

from bench_planner import Instance, generated_mission  # noqa: E402

from uavdsl.checks.files import load_checked  # noqa: E402
from uavdsl.model import Event, Mission  # noqa: E402
from uavdsl.plan import Plan  # noqa: E402
from uavdsl.runtime.agent import Agent, brief  # noqa: E402
from uavdsl.runtime.reasoning import CONFLICT_BUDGET, MOVES_BUDGET  # noqa: E402
from uavdsl.runtime.report import SimulationReport  # noqa: E402
from uavdsl.runtime.simulation import available_cores, simulate  # noqa: E402
from uavdsl.runtime.truth import GroundTruth  # noqa: E402
from uavdsl.solve.greedy import greedy_plan  # noqa: E402
from uavdsl.solve.planner import plan_mission  # noqa: E402
from uavdsl.world import evaluate  # noqa: E402

SCALE = [
    Instance(3, 7, 8, horizon=30),
    Instance(4, 8, 10, horizon=40),
    Instance(4, 8, 12, horizon=44),
]
"""The scale family: 64, 100 and 144 locations (the issue: 65 locations, 3 UAVs, 7 targets)."""

BY_LOCATIONS = {
    64: SCALE[0],
    81: Instance(4, 8, 9, horizon=36),
    100: SCALE[1],
    144: SCALE[2],
}
"""``--functions``'s instances, by their number of locations (81: between the family's)."""

TARGETS = {3: 7, 4: 8}
"""The family's targets for its 3 and 4 UAVs."""

GRID = [
    Instance(uavs, targets, side, horizon=horizon)
    for uavs, targets in TARGETS.items()
    for side, horizon in ((7, 30), (8, 30), (9, 36), (10, 40), (12, 44))
]
"""``--uavs``: 49, 64, 81, 100 and 144 locations, with 3 UAVs and 7 targets, then 4 UAVs
and 8 targets: the family's instances (``SCALE``, ``BY_LOCATIONS``) and their neighbours."""

FAIL_AT = 6

_REPLANNING = ("explain", "date", "compute_plan")
"""The calls of a diagnosis and its new plan (explain's dating included)."""


def scale_mission(spec: Instance) -> tuple[Mission, Plan]:
    """A generated mission whose farther half of relays fails at step 6, and its greedy plan."""
    static = generated_mission(spec)
    far = static.relays[len(static.relays) // 2 :]
    # The tours-only greedy plan: the family's workload stays what it was when the
    # greedy plan gained its bridge construction (docs/performance.md, "Agents").
    greedy = greedy_plan(static, "aware", bridges=False)
    assert greedy is not None, spec.label
    metrics = evaluate(static, greedy.paths, "aware").metrics
    plan = Plan(static.name, "aware", False, greedy.paths, metrics)
    mission = dataclasses.replace(static, events=(Event(FAIL_AT, "fail", tuple(far)),))
    return mission, plan


def _percentile(values: list[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, round(q * (len(ordered) - 1)))]


def _run(
    label: str, mission: Mission, plan: Plan, reuse: bool = True, jobs: int | None = None
) -> dict[str, object]:
    t0, c0 = time.perf_counter(), time.process_time()
    report = simulate(mission, plan, reuse=reuse, jobs=jobs)
    total, cpu = time.perf_counter() - t0, time.process_time() - c0
    calls = [c for a in report.agents.values() for c in a.calls]
    replans = [c.seconds for c in calls if c.function in _REPLANNING] or [0.0]
    every = [c.seconds for c in calls] or [0.0]
    return {
        "mission": label,
        "locations": len(mission.locations),
        "uavs": len(mission.uavs),
        "reuse": reuse,
        "jobs": min(available_cores() if jobs is None else jobs, len(mission.uavs)),
        "simulation_s": round(total, 3),
        "cpu_s": round(cpu, 3),
        "success": report.success,
        "length": report.metrics.length,
        "calls": len(calls),
        "replans": sum(a.replans for a in report.agents.values()),
        "all_median_ms": round(1000 * statistics.median(every), 1),
        "all_p95_ms": round(1000 * _percentile(every, 0.95), 1),
        "explain_replan_median_ms": round(1000 * statistics.median(replans), 1),
        "explain_replan_p95_ms": round(1000 * _percentile(replans, 0.95), 1),
        "max_conflicts": max((c.conflicts for c in calls), default=0),
        "initial_ground_s": round(sum(a.ground_seconds for a in report.agents.values()), 3),
        "budget_hits": sum(a.budget_hits for a in report.agents.values()),
        "timeouts": sum(a.timeouts for a in report.agents.values()),
        "reproducible": report.reproducible,
    }


KEYS = [
    "mission",
    "locations",
    "uavs",
    "reuse",
    "jobs",
    "simulation_s",
    "cpu_s",
    "calls",
    "replans",
    "all_median_ms",
    "explain_replan_p95_ms",
    "max_conflicts",
    "budget_hits",
    "timeouts",
    "length",
    "success",
]


def budgets() -> None:
    """The largest number of conflicts per reasoning function over the bundled missions."""
    worst: dict[str, tuple[int, str]] = defaultdict(lambda: (0, ""))
    for path in sorted((ROOT / "missions").glob("*.mission")):
        mission = load_checked(path)
        report = simulate(mission, plan_mission(mission, "aware").plan)
        for agent in report.agents.values():
            for c in agent.calls:
                if c.conflicts >= worst[c.function][0]:
                    worst[c.function] = (c.conflicts, path.stem)
    print(
        f"conflict budget per call: {CONFLICT_BUDGET} "
        f"(compute_plan's fewest moves in one call: {MOVES_BUDGET})"
    )
    print("function | max conflicts | mission")
    for function, (n, where) in sorted(worst.items()):
        print(f"{function} | {n} | {where}")
    out = ROOT / "bench" / "results" / "agent-budgets.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    doc = {
        "budget": CONFLICT_BUDGET,
        "moves_budget": MOVES_BUDGET,
        "max_conflicts": {f: w[0] for f, w in sorted(worst.items())},
    }
    out.write_text(json.dumps(doc, indent=2) + "\n")


def functions(locations: int, shared: bool = False, seed: int | None = None) -> None:
    """Where one scale instance's reasoning goes, per function, with one thread, plans
    shared or not, generated with ``seed`` (``None``: the instance's): calls, seconds,
    and of those the seconds grounding (a new plan's program) and preparing the program
    before the search (clasp's, inside each solve); then the seconds of the calls at the
    last step, where the base gets its last picture and no decision is flown, and the
    slowest agent's calls per step, summed, and the three longest (:func:`slowest_turns`).

    Conflicts and calls are deterministic; compare seconds only between runs made
    side by side.
    """
    own = BY_LOCATIONS[locations]
    spec = own if seed is None else dataclasses.replace(own, seed=seed)
    mission, plan = scale_mission(spec)
    c0 = time.process_time()
    report = simulate(mission, plan, jobs=1, share_plans=shared)
    cpu = time.process_time() - c0
    per: dict[str, dict[str, float]] = defaultdict(
        lambda: {
            "calls": 0,
            "seconds": 0.0,
            "ground_seconds": 0.0,
            "prepare_seconds": 0.0,
            "conflicts": 0,
            "budget_hits": 0,
        }
    )
    calls = [c for a in report.agents.values() for c in a.calls]
    for c in calls:
        row = per[c.function]
        row["calls"] += 1
        row["seconds"] += c.seconds
        row["ground_seconds"] += c.ground_seconds
        row["prepare_seconds"] += c.prepare_seconds
        row["conflicts"] += c.conflicts
        row["budget_hits"] += c.stopped_by == "budget"
    explanations = sum(len(a.explanations) for a in report.agents.values())
    replans = sum(a.replans for a in report.agents.values())
    history = sum(a.ground_seconds for a in report.agents.values())
    end = report.steps[-1].step
    last = sum(c.seconds for c in calls if c.step == end)
    turns = slowest_turns(report)
    critical = sum(seconds for _, seconds in turns.values())
    print(
        f"{spec.label} seed {spec.seed}{' (plans shared)' if shared else ''}: cpu {cpu:.1f} s, "
        f"length {report.metrics.length}, {explanations} explanations, {replans} new plans, "
        f"histories ground in {history:.1f} s"
    )
    print("function | calls | seconds | of which grounding | preparing | conflicts | budget hits")
    for function, row in sorted(per.items()):
        print(
            f"{function} | {row['calls']} | {row['seconds']:.1f} | {row['ground_seconds']:.1f} | "
            f"{row['prepare_seconds']:.1f} | {row['conflicts']} | {row['budget_hits']}"
        )
    total = sum(c.seconds for c in calls)
    print(f"calls at the last step ({end}): {last:.1f} s of {total:.1f} s")
    print(
        f"the slowest agent's calls at each step, summed: {critical:.1f} s of {total:.1f} s "
        "(no number of threads makes the calls take less)"
    )
    longest = sorted(turns.items(), key=lambda t: -t[1][1])[:3]
    print("the longest: " + ", ".join(f"step {s} ({u}, {t:.1f} s)" for s, (u, t) in longest))
    suffix = "" if spec.seed == own.seed else f"-s{spec.seed}"
    name = f"agent-functions-{locations}{'-shared' if shared else ''}{suffix}.json"
    out = ROOT / "bench" / "results" / name
    out.parent.mkdir(parents=True, exist_ok=True)
    doc = {
        "mission": spec.label,
        "seed": spec.seed,
        "share_plans": shared,
        "cpu_s": round(cpu, 3),
        "length": report.metrics.length,
        "explanations": explanations,
        "replans": replans,
        "history_ground_s": round(history, 3),
        "last_step": end,
        "last_step_s": round(last, 3),
        "slowest_agents_s": round(critical, 3),
        "slowest_turns": {str(s): [u, round(t, 3)] for s, (u, t) in turns.items()},
        "functions": {
            f: {k: round(v, 3) if isinstance(v, float) else v for k, v in row.items()}
            for f, row in sorted(per.items())
        },
    }
    out.write_text(json.dumps(doc, indent=2) + "\n")


def slowest_turns(report: SimulationReport) -> dict[int, tuple[str, float]]:
    """Per step with calls, the agent whose calls took longest, and their seconds.

    The agents of a step reason side by side, but the world advances only once every
    one of them has chosen its move: however many threads there are, a run's calls
    take at least these seconds, summed (on the machine that measured them).
    """
    per_step: dict[int, dict[str, float]] = defaultdict(lambda: defaultdict(float))
    for uav, agent in report.agents.items():
        for c in agent.calls:
            per_step[c.step][uav] += c.seconds
    return {
        step: max(agents.items(), key=lambda a: (a[1], a[0]))
        for step, agents in sorted(per_step.items())
    }


_PARTNER = ("aborted(", "unpredictable(")


def announceable(report: SimulationReport) -> tuple[int, int]:
    """Diagnoses that name a partner anew (an ``aborted`` or ``unpredictable`` event the
    agent's previous explanation did not have), and how many of them a plan announcement
    could have spared: every partner so named had made its last new plan before the
    diagnosis (a plan made at the diagnosis' own step has not been flown yet) at a step
    at which the diagnosing agent was in contact with it.

    An estimate, on a run without plan sharing, of what sharing would save; the
    ``--uavs`` rows with plans shared measure it.
    """
    groups = {r.step: [set(g) for g in r.contact] for r in report.steps}
    plans = {u: [p.step for p in a.plans] for u, a in report.agents.items()}
    anew = spared = 0
    for uav, agent in report.agents.items():
        before: set[str] = set()
        for e in agent.explanations:
            named = {h for h in e.hypotheses if h.startswith(_PARTNER)}
            new, before = named - before, named
            if not new:
                continue
            anew += 1
            partners = {h[h.index("(") + 1 : -1] for h in new}
            spared += all(_heard(uav, p, e.step, plans[p], groups) for p in partners)
    return anew, spared


def _heard(
    uav: str, partner: str, step: int, plans: list[int], groups: dict[int, list[set[str]]]
) -> bool:
    """Whether ``partner``'s last new plan before ``step`` was made in contact with ``uav``."""
    made = [s for s in plans if s < step]
    return bool(made) and any({uav, partner} <= g for g in groups.get(made[-1], []))


def _family(seeds: Sequence[int], sizes: Collection[str] | None) -> list[Instance]:
    """Every size of ``GRID`` (or those labelled in ``sizes``), generated with each of
    ``seeds``: size by size, the seeds in the order given."""
    return [
        dataclasses.replace(spec, seed=seed)
        for spec in GRID
        if sizes is None or spec.label in sizes
        for seed in seeds
    ]


def uav_grid(
    jobs: int | None,
    sharing: tuple[bool, ...],
    seeds: Sequence[int] = (GRID[0].seed,),
    sizes: Collection[str] | None = None,
    against: Path | None = None,
    budget: int = CONFLICT_BUDGET,
) -> None:
    """The goal's map: every size of ``GRID`` (or those labelled in ``sizes``), generated
    with each of ``seeds``, on ``jobs`` threads (None: one per core), with the agents'
    plans shared or not (``sharing``), one after the other per mission, every reasoning
    call within ``budget`` conflicts.

    One seed measures one mission per size, and a run's course turns on every plan
    (a different plan, as good, meets different surprises): several seeds measure
    the family, and the closing table counts, per size, the runs under 10 s."""
    rows = []
    print(
        "mission | seed | plans shared | wall s | CPU s | calls | budget hits | explanations"
        " | naming a partner anew | of which announceable | new plans | length | under 10 s"
        " | CPU vs not shared"
    )
    for spec in _family(seeds, sizes):
        mission, plan = scale_mission(spec)
        alone: float | None = None
        for shared in sharing:
            t0, c0 = time.perf_counter(), time.process_time()
            report = simulate(mission, plan, jobs=jobs, share_plans=shared, conflicts=budget)
            wall, cpu = time.perf_counter() - t0, time.process_time() - c0
            calls = [c for a in report.agents.values() for c in a.calls]
            anew, spared = announceable(report)
            row = {
                "mission": spec.label,
                "seed": spec.seed,
                "locations": len(mission.locations),
                "uavs": len(mission.uavs),
                "share_plans": shared,
                "wall_s": round(wall, 3),
                "cpu_s": round(cpu, 3),
                "calls": len(calls),
                "budget_hits": sum(a.budget_hits for a in report.agents.values()),
                "max_conflicts": max((c.conflicts for c in calls), default=0),
                "longest_call_s": round(max((c.seconds for c in calls), default=0.0), 3),
                "explanations": sum(len(a.explanations) for a in report.agents.values()),
                "naming_a_partner_anew": anew,
                "announceable": spared,
                "replans": sum(a.replans for a in report.agents.values()),
                "length": report.metrics.length,
                "success": report.success,
                "reproducible": report.reproducible,
            }
            rows.append(row)
            alone = cpu if not shared else alone
            ratio = f"{cpu / alone:.2f}" if shared and alone else "-"
            print(
                f"{row['mission']} | {spec.seed} | {'yes' if shared else 'no'} | {wall:.1f} | "
                f"{cpu:.1f} | "
                f"{row['calls']} | {row['budget_hits']} | {row['explanations']} | {anew} | "
                f"{spared} | {row['replans']} | {row['length']} | {wall < 10} | {ratio}",
                flush=True,
            )
    if len(seeds) > 1:
        _family_table(rows)
    if against is not None:
        earlier = json.loads(against.read_text())["runs"]
        same, differ = compare_courses(earlier, rows)
        print(f"\nagainst {against}: {same} runs on the same course, {len(differ)} not")
        for line in differ:
            print(f"  {line}")
        drift, changed = cpu_against(earlier, rows)
        if drift is not None:
            print(f"CPU now / then: {drift:.2f} on the same courses (the machine's drift)")
        if changed is not None:
            corrected = f", {changed / drift:.2f} corrected for the drift" if drift else ""
            print(f"CPU now / then: {changed:.2f} on the changed courses{corrected}")
    # Only a run of every size, plans shared and not, at the default budget, replaces the
    # family's file; another budget has a file of its own.
    whole = sizes is None and len(sharing) == 2
    name = "agent-uavs" if budget == CONFLICT_BUDGET else f"agent-uavs-budget-{budget}"
    out = ROOT / "bench" / "results" / (f"{name}.json" if whole else f"{name}-partial.json")
    out.parent.mkdir(parents=True, exist_ok=True)
    doc = {"jobs": jobs, "seeds": list(seeds), "budget": budget, "runs": rows}
    out.write_text(json.dumps(doc, indent=2) + "\n")


def histories(seeds: Sequence[int], sizes: Collection[str] | None) -> None:
    """The first UAV's history program for every size of ``GRID`` (or those in ``sizes``),
    generated with each of ``seeds``, plans shared and not, once it holds every step of
    the mission plan: the UAVs fly the mission plan on a world without events, and the
    agent observes and records each step, as the simulation's agent does. Printed: the
    program's size, the seconds to ground it (step by step), and those of one
    consistency check at its last step (clasp prepares the whole program there)."""
    rows = []
    print("mission | seed | plans shared | steps | solver variables | rules | ground s | check s")
    for spec in _family(seeds, sizes):
        mission, plan = scale_mission(spec)
        quiet = dataclasses.replace(mission, events=())
        me = mission.uavs[0]
        paths = {u: plan.paths.get(u, (mission.position[u],)) for u in mission.uavs}
        last = max(len(p) for p in paths.values()) - 1
        for shared in (False, True):
            reasoner = Agent(brief(mission, plan, me), share_plans=shared).reasoner
            world = GroundTruth(quiet)
            for step in range(last):
                seen = world.observe(me)
                reasoner.observe(seen)
                nxt = {u: p[min(step + 1, len(p) - 1)] for u, p in paths.items()}
                reasoner.record(step, nxt[me] if nxt[me] != seen.at else None)
                world.advance(nxt)
            reasoner.observe(world.observe(me))
            t0 = time.perf_counter()
            reasoner.consistent(last)
            check = time.perf_counter() - t0
            variables, rules = reasoner.history_size()
            row = {
                "mission": spec.label,
                "seed": spec.seed,
                "share_plans": shared,
                "steps": last,
                "variables": variables,
                "rules": rules,
                "ground_s": round(reasoner.ground_seconds, 3),
                "check_s": round(check, 3),
            }
            rows.append(row)
            print(
                f"{spec.label} | {spec.seed} | {'yes' if shared else 'no'} | {last} | "
                f"{variables} | {rules} | {row['ground_s']:.2f} | {check:.2f}",
                flush=True,
            )
    out = ROOT / "bench" / "results" / "agent-histories.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps({"seeds": list(seeds), "histories": rows}, indent=2) + "\n")


_TIMES = ("wall_s", "cpu_s", "longest_call_s")
"""The fields of a ``--uavs`` run that depend on the machine; every other field is its course."""


_Pair = tuple[Mapping[str, Any], Mapping[str, Any], list[str]]
"""A run of an earlier file, the same run now, and the fields of its course that changed."""


def _paired(earlier: Sequence[Mapping[str, Any]], rows: Sequence[Mapping[str, Any]]) -> list[_Pair]:
    """Each of ``rows`` with the same run in ``earlier`` (same mission, seed and sharing;
    runs missing from ``earlier`` are left out) and the fields of its course that changed
    (a field that ``earlier`` did not record yet is not compared)."""
    by_run = {(r["mission"], r["seed"], r["share_plans"]): r for r in earlier}
    pairs = []
    for row in rows:
        old = by_run.get((row["mission"], row["seed"], row["share_plans"]))
        if old is not None:
            changed = [k for k in row if k not in _TIMES and k in old and old[k] != row[k]]
            pairs.append((old, row, changed))
    return pairs


def compare_courses(
    earlier: Sequence[Mapping[str, Any]], rows: Sequence[Mapping[str, Any]]
) -> tuple[int, list[str]]:
    """How many of ``rows`` ran the same course as the same run in ``earlier`` (runs
    missing from ``earlier`` are not counted), and a line per run that did not, with
    the fields that changed (earlier -> now)."""
    same, differ = 0, []
    for old, row, changed in _paired(earlier, rows):
        if not changed:
            same += 1
            continue
        what = ", ".join(f"{k} {old.get(k)} -> {row[k]}" for k in changed)
        shared = "shared" if row["share_plans"] else "not shared"
        differ.append(f"{row['mission']} seed {row['seed']} {shared}: {what}")
    return same, differ


def cpu_against(
    earlier: Sequence[Mapping[str, Any]], rows: Sequence[Mapping[str, Any]]
) -> tuple[float | None, float | None]:
    """The CPU time of ``rows`` against ``earlier``'s, as two ratios (now / earlier):
    over the runs on the same course, and over the runs whose course changed (``None``
    where there is no such run).

    The first is the machine's drift between the two runs, since those runs made the
    same calls; divide the second by it to compare the changed runs. Measured this
    way, two variants that looked 15% faster on the family were not
    (docs/performance.md)."""
    pairs = _paired(earlier, rows)

    def ratio(chosen: list[_Pair]) -> float | None:
        then = sum(float(old["cpu_s"]) for old, _, _ in chosen)
        return sum(float(row["cpu_s"]) for _, row, _ in chosen) / then if then else None

    return ratio([p for p in pairs if not p[2]]), ratio([p for p in pairs if p[2]])


def _family_table(rows: Sequence[Mapping[str, Any]]) -> None:
    """Per size and sharing, over the seeds: runs under 10 s, median and largest wall time,
    budget hits."""
    print("\nmission | plans shared | runs under 10 s | median wall s | max wall s | budget hits")
    groups: dict[tuple[str, bool], list[Mapping[str, Any]]] = defaultdict(list)
    for row in rows:
        groups[(row["mission"], row["share_plans"])].append(row)
    for (label, shared), runs in groups.items():
        walls = [float(r["wall_s"]) for r in runs]
        under = sum(w < 10 for w in walls)
        hits = sum(int(r["budget_hits"]) for r in runs)
        print(
            f"{label} | {'yes' if shared else 'no'} | {under} of {len(runs)} | "
            f"{statistics.median(walls):.1f} | {max(walls):.1f} | {hits}"
        )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="only the first scale instance")
    parser.add_argument("--budgets", action="store_true", help="conflicts per call, bundled")
    parser.add_argument(
        "--jobs", type=int, default=None, help="agents reasoning at once (default: cores)"
    )
    parser.add_argument(
        "--functions",
        type=int,
        choices=sorted(BY_LOCATIONS),
        help="one scale instance (by locations), one thread: calls per reasoning function",
    )
    parser.add_argument(
        "--uavs", action="store_true", help="49-144 locations with 3 and 4 UAVs: the goal's map"
    )
    parser.add_argument(
        "--histories",
        action="store_true",
        help="every size's first history program: its size, grounding and first solve",
    )
    parser.add_argument(
        "--sharing",
        choices=("off", "on", "both"),
        default="both",
        help="with --uavs: plans not shared, shared, or both (default); --functions: on or not",
    )
    parser.add_argument(
        "--seeds",
        default=str(GRID[0].seed),
        help="with --uavs, --histories: the missions' seeds, comma-separated (default: 7); "
        "with --functions: the first",
    )
    parser.add_argument(
        "--sizes",
        default=None,
        help="with --uavs, --histories: only these missions, comma-separated (e.g. 4u/8t/81l)",
    )
    parser.add_argument(
        "--against",
        type=Path,
        default=None,
        help="with --uavs: an earlier agent-uavs.json whose runs' courses to compare",
    )
    parser.add_argument(
        "--budget",
        type=int,
        default=CONFLICT_BUDGET,
        help=f"with --uavs: conflicts per reasoning call (default {CONFLICT_BUDGET})",
    )
    args = parser.parse_args()
    seeds = [int(s) for s in args.seeds.split(",")]
    sizes = None if args.sizes is None else set(args.sizes.split(","))
    if args.histories:
        histories(seeds, sizes)
        return
    if args.uavs:
        sharing = {"off": (False,), "on": (True,), "both": (False, True)}[args.sharing]
        uav_grid(args.jobs, sharing, seeds, sizes, args.against, args.budget)
        return
    if args.budgets:
        budgets()
        return
    if args.functions is not None:
        functions(args.functions, shared=args.sharing == "on", seed=seeds[0])
        return
    mission = load_checked(ROOT / "missions" / "relay_failure.mission")
    plan = plan_mission(mission, "aware").plan
    reuse = _run("relay_failure", mission, plan, True, args.jobs)
    scratch = _run("relay_failure", mission, plan, False, args.jobs)
    rows = [reuse, scratch]
    first = SCALE[0]
    together = _run(first.label, *scale_mission(first), jobs=args.jobs)
    # The same mission with the agents taking turns: what the threads save.
    alone = _run(first.label, *scale_mission(first), jobs=1)
    rows += [together, alone]
    for spec in [] if args.quick else SCALE[1:]:
        rows.append(_run(spec.label, *scale_mission(spec), jobs=args.jobs))
    print(" | ".join(KEYS) + " | cpu vs paper")
    for r in rows:
        ratio = round(float(r["cpu_s"]) / float(reuse["cpu_s"]), 2)
        print(" | ".join(str(r[k]) for k in KEYS) + f" | {ratio}x")
    saving = round(float(scratch["cpu_s"]) / float(reuse["cpu_s"]), 2)
    print(f"multi-shot saving (re-grounding CPU time / reuse CPU time): {saving}x")
    threads = round(float(alone["simulation_s"]) / float(together["simulation_s"]), 2)
    print(f"{together['mission']}: wall time with 1 thread / with {together['jobs']}: {threads}x")
    out = ROOT / "bench" / "results" / "agents.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    doc = {
        "runs": rows,
        "reuse_speedup": saving,
        "thread_speedup": threads,
        "conflict_budget": CONFLICT_BUDGET,
    }
    out.write_text(json.dumps(doc, indent=2) + "\n")


if __name__ == "__main__":
    main()
