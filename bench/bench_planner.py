"""Planner benchmark: the paper mission, a scaling table, and the baseline encoding side by side.

Run from the repository root::

    python bench/bench_planner.py [--cap SECONDS] [--quick] [--only LABEL] [--profile]
                                  [--instances] [--ablation] [--no-baseline] [--no-guide]
                                  [--clingo OPT]

Prints a table and writes ``bench/results/planner.json``. Times are wall-clock
seconds on this machine (single solver thread). Each encoding gets ``--cap``
seconds per instance; a capped run reports the best plan so far (or none).
The bench asserts that both encodings find the same optimal metrics on every
instance both solve to optimality, and that every plan found re-checks in the
plain-Python world model. ``--instances`` only prints the generated instances
(parameters, relay coverage, lower bound) and a picture of each layout;
``--profile`` prints, per instance, where the time goes horizon by horizon;
``--ablation`` switches each optimization off in turn (same run) and writes
``bench/results/planner-ablation.json``; ``--clingo`` passes extra solver
options to our encoding (to compare configurations; nothing is written);
``--no-guide`` runs our encoding without the greedy guide (as
``solve_program`` without ``guide``; nothing is written).
"""

from __future__ import annotations

import argparse
import json
import random
import sys
import tempfile
import time
from dataclasses import asdict, dataclass, replace
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))  # this checkout's uavdsl

from baseline.encoding import compile_baseline  # noqa: E402

from uavdsl.checks.lint import base_contact_locations, earliest_arrival  # noqa: E402
from uavdsl.compile import Program, compile_mission  # noqa: E402
from uavdsl.model import Mission, Point, squared_distance  # noqa: E402
from uavdsl.solve.budget import Deadline  # noqa: E402
from uavdsl.solve.greedy import greedy_plan  # noqa: E402
from uavdsl.solve.planner import Progress, decode_plan, solve_program  # noqa: E402
from uavdsl.world import check_plan  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
RESULTS = ROOT / "bench" / "results" / "planner.json"

# The paper's geometry (docs/agents.md): a lattice of step 3 = move range, so a
# move goes to one of the 4 lattice neighbours; radio range 7, so two UAVs
# link up to 2 lattice steps apart, and relays 2 steps apart form a chain.
STEP = 3
RADIO = 7


@dataclass(frozen=True)
class Instance:
    """The explicit parameters of one generated mission (see :func:`generated_mission`)."""

    uavs: int
    targets: int
    side: int
    """The lattice is ``side`` x ``side`` locations, spacing 3."""
    horizon: int
    """A little above the optimal length (set from measured optima, see docs/performance.md)."""
    coverage: float = 0.5
    """Relays are added until this fraction of the locations is in contact with the base."""
    seed: int = 7

    @property
    def label(self) -> str:
        return f"{self.uavs}u/{self.targets}t/{self.side * self.side}l"


SCALING = [
    Instance(2, 3, 5, horizon=10),
    Instance(2, 3, 8, horizon=16),
    Instance(3, 4, 10, horizon=20),
    Instance(3, 6, 12, horizon=26),
    Instance(4, 8, 15, horizon=28),
    Instance(5, 10, 17, horizon=34),
    Instance(6, 12, 20, horizon=40),
]

# Issue 11's sizes: 3 UAVs and 4 targets from 18x18 to 30x30 (the horizon a
# little above the greedy plan's length, so that it is never the limit).
LARGE = [
    Instance(3, 4, 18, horizon=40),
    Instance(3, 4, 20, horizon=52),
    Instance(3, 4, 25, horizon=54),
    Instance(3, 4, 30, horizon=64),
]

# Relay-to-relay offsets (in lattice steps) that keep a new relay linked to an
# existing fixed node: two steps along an axis (6) or a knight's move (6.7).
_LINK_OFFSETS = [
    (dx, dy)
    for dx in range(-2, 3)
    for dy in range(-2, 3)
    if max(abs(dx), abs(dy)) == 2 and (STEP * dx) ** 2 + (STEP * dy) ** 2 <= RADIO**2
]


def generated_mission(spec: Instance) -> Mission:
    """A seeded mission shaped like the paper's, at any size.

    * Locations: a ``side`` x ``side`` lattice of spacing 3 (the move range).
    * Base in the corner (0, 0), every UAV starting at it (as in the paper).
    * Relays: a connected network grown from the base, each new relay linked to
      an existing fixed node and chosen (seeded, among the near-best) to cover
      the most locations not yet in contact, until ``coverage`` of the area is
      in contact with the base -- relays cover part of the area, as in the paper.
    * Targets: spread over the whole area (each the farthest from the targets
      so far among 4 random free locations), so some lie inside the relays'
      coverage and some far outside it.
    """
    rng = random.Random(f"{spec.seed}/{spec.uavs}/{spec.targets}/{spec.side}")
    points = [(x * STEP, y * STEP) for x in range(spec.side) for y in range(spec.side)]
    lattice = set(points)
    base: Point = (0, 0)

    def cover(p: Point) -> set[Point]:
        return {q for q in points if squared_distance(p, q) <= RADIO * RADIO}

    fixed = [base]
    covered = cover(base)
    relays: dict[str, Point] = {}
    while len(covered) < spec.coverage * len(points):
        candidates = sorted(
            {(f[0] + STEP * dx, f[1] + STEP * dy) for f in fixed for dx, dy in _LINK_OFFSETS}
            & lattice - set(fixed)
        )
        gain = {c: len(cover(c) - covered) for c in candidates}
        top = max(gain.values(), default=0)
        if top == 0:
            break
        choice = rng.choice([c for c in candidates if gain[c] >= top - 1])
        relays[f"r{len(relays) + 1}"] = choice
        fixed.append(choice)
        covered |= cover(choice)

    free = [p for p in points if p not in fixed]
    targets: dict[str, Point] = {}
    for i in range(spec.targets):
        sample = rng.sample(free, min(len(free), 4))
        chosen = [base, *targets.values()]
        pick = max(sample, key=lambda c: (min(squared_distance(c, q) for q in chosen), c))
        free.remove(pick)
        targets[f"t{i + 1}"] = pick

    uavs = [f"u{i + 1}" for i in range(spec.uavs)]
    position = {"hb": base, **relays, **targets, **{u: base for u in uavs}}
    return Mission(
        name=f"gen_{spec.uavs}u_{spec.targets}t_{spec.side * spec.side}l",
        source=f"<bench {spec.label}>",
        radio_range=RADIO,
        move_range=STEP,
        sensing_range=STEP,
        horizon=spec.horizon,
        base="hb",
        relays=tuple(relays),
        targets=tuple(targets),
        uavs=tuple(uavs),
        position=position,
        locations=tuple(sorted(points)),
    )


def paper_mission() -> Mission:
    """``missions/relay_failure.mission`` through the front end."""
    from uavdsl.checks.files import load_checked

    return load_checked(ROOT / "missions" / "relay_failure.mission")


def describe(mission: Mission) -> dict:
    """What makes an instance hard: size, relay coverage, the compiler's length bound."""
    covered = base_contact_locations(mission)
    program = compile_mission(mission, "aware")
    return {
        "locations": len(mission.locations),
        "uavs": len(mission.uavs),
        "targets": len(mission.targets),
        "relays": len(mission.relays),
        "covered": round(len(covered) / len(mission.locations), 2),
        "targets_covered": sum(mission.position[t] in covered for t in mission.targets),
        "length_bound": program.length_bound,
        "horizon": mission.horizon,
    }


def picture(mission: Mission) -> str:
    """The layout, north up: B base, R relay, T target, ``:`` in contact with the base."""
    xs = sorted({p[0] for p in mission.locations})
    ys = sorted({p[1] for p in mission.locations})
    covered = base_contact_locations(mission)
    mark = {p: ":" for p in covered}
    mark |= {mission.position[r]: "R" for r in mission.relays}
    mark |= {mission.position[t]: "T" for t in mission.targets}
    mark[mission.position[mission.base]] = "B"
    return "\n".join(" ".join(mark.get((x, y), ".") for x in xs) for y in reversed(ys))


CHECKPOINTS = (10.0, 30.0, 60.0)
"""Seconds at which the best plan and the lower bound so far are reported."""


def run(
    program: Program,
    mission: Mission,
    cap: float,
    profile: bool = False,
    options=(),
    guided: bool = True,
    report_until: float | None = None,
) -> dict:
    """Solve one encoding of one instance within ``cap`` seconds; check the plan found.

    ``guided``: as ``plan_mission`` does, with the greedy plan as the first plan
    and the start of the neighbourhood search (our encoding only; the greedy
    construction's time counts). No conflict budget: the cap is the limit.
    The timeline of better plans and lower bounds gives the best plan and the
    bound at each of :data:`CHECKPOINTS`.
    """
    reports: list[Progress] = []
    deadline = Deadline(cap)
    first = greedy_plan(mission, "aware") if guided else None
    greedy_at = deadline.elapsed() if first is not None else None
    guide = None if first is None else first.paths
    best, stats = solve_program(
        program,
        deadline=deadline,
        budget=None,
        progress=reports.append,
        options=options,
        guide=guide,
    )
    timeline = []
    if first is not None:
        timeline.append((greedy_at, first.length, first.staleness, program.length_bound))
    for r in reports:
        if r.cost and r.length is not None:
            staleness = r.cost[1] if program.objectives[0] == "length" else r.cost[0]
            timeline.append((r.elapsed, r.length, staleness, r.lower_bound))
    proof = next((r.elapsed for r in reports if r.status == "optimum"), None)
    first_plan = min((t for t in (greedy_at, stats.first_plan_time) if t is not None), default=None)
    out: dict = {
        "first_plan": first_plan,
        "first_model": stats.first_plan_time,
        "optimum": proof if stats.optimal else None,
        "optimal": stats.optimal,
        "atoms": stats.atoms,
        "rules": stats.rules,
        "horizon": stats.horizon,
        "ground_time": round(stats.ground_time, 3),
        "solve_time": round(stats.solve_time, 3),
        "total_time": stats.total_time,
        "conflicts": stats.conflicts,
        "improvements": stats.improvements,
        "lower_bound": stats.length_lower_bound,
    }
    plan = None
    if best.symbols:
        plan = decode_plan(mission, program, best.symbols, optimal=stats.optimal)
        if first is not None and (first.length, first.staleness) < (
            plan.metrics.length,
            plan.metrics.staleness,
        ):
            plan = None  # the greedy plan is better: it is the answer (as plan_mission does)
    if plan is not None:
        check = check_plan(mission, plan)
        assert check.valid, (mission.name, program.modules, check.to_dict())
        out["length"], out["staleness"] = plan.metrics.length, plan.metrics.staleness
    elif first is not None:
        out["length"], out["staleness"] = first.length, first.staleness
    else:
        out["length"] = out["staleness"] = None
    for checkpoint in CHECKPOINTS:
        known = [x for x in timeline if x[0] <= checkpoint]
        if checkpoint > (report_until or cap) + 1e-6 or not known:
            out[f"at_{checkpoint:g}s"] = None
            continue
        length, staleness = min((x[1], x[2]) for x in known)
        lower = max((x[3] for x in known if x[3] is not None), default=None)
        if stats.optimal and proof is not None and proof <= checkpoint:
            lower = length
        out[f"at_{checkpoint:g}s"] = {
            "length": length,
            "staleness": staleness,
            "lower_bound": lower,
            "gap_steps": None if lower is None else length - lower,
            "gap_percent": None if not lower else round(100.0 * (length - lower) / lower, 1),
        }
    if profile:
        out["horizons"] = [
            {"horizon": r.horizon, "status": r.status, "elapsed": round(r.elapsed, 3)}
            for r in reports
        ]
        _print_profile(program, reports)
    return out


def _print_profile(program: Program, reports: list[Progress]) -> None:
    name = "baseline" if program.length_bound is None else "uavdsl"
    previous = 0.0
    slow = []
    for r in reports:
        if r.elapsed - previous >= 0.05 or r.status != "unsat":
            slow.append(f"h{r.horizon} {r.status} {r.elapsed - previous:.2f}s")
        previous = r.elapsed
    print(f"    {name}: " + ", ".join(slow or ["every horizon < 0.05 s"]))


def _without(program: Program, what: str, tmp: Path) -> Program:
    """The full encoding minus one optimization (for ``--ablation``), never changing the optimum.

    ``unique``: planning.lp without the exactly-one-location constraint;
    ``refuted``: without the "earlier horizons were refuted" constraint;
    ``tie-break``: without the contact tie-break; ``bound``: the per-target
    bound of before (``max_t min_u dist(u, t)``) instead of lint's delivery
    bounds and the pigeonhole bound.
    """
    facts, modules = program.facts, program.modules
    bound = program.length_bound
    if what == "unique":
        planning = next(m for m in modules if m.name == "planning.lp")
        text = planning.read_text(encoding="utf-8")
        rule = ":- uav(U), not 1 { h(at(U,L),t) } 1."
        assert rule in text
        tmp.mkdir(parents=True, exist_ok=True)
        copy = tmp / "planning.lp"
        copy.write_text(text.replace(rule, ""), encoding="utf-8")
        modules = tuple(copy if m == planning else m for m in modules)
    elif what == "refuted":
        facts = facts.replace("first_objective(length).", "")
    elif what == "tie-break":
        facts = facts.replace("tie_break(contact).", "")
    elif what == "bound":
        mission = program_mission[program.mission]
        sites = [mission.position[t] for t in mission.targets]
        reach = earliest_arrival(mission, [mission.position[u] for u in mission.uavs])
        bound = max((reach[p] for p in sites), default=0)
        facts = facts.replace(f"length_bound({program.length_bound}).", f"length_bound({bound}).")
    else:
        raise ValueError(what)
    return replace(program, facts=facts, modules=modules, length_bound=bound)


ABLATIONS = ("unique", "refuted", "tie-break", "bound")
program_mission: dict[str, Mission] = {}


def ablation(instances, cap: float) -> list[dict]:
    """Each optimization switched off in turn, same run: what it buys, as time ratios."""
    rows = []
    tmp = Path(tempfile.mkdtemp(prefix="uavdsl-ablation-"))
    print(
        f"{'instance':<12} {'variant':<14} {'L*':>3} {'S*':>3} {'first':>6} {'opt':>6} {'ratio':>6}"
    )
    for label, mission, _ in instances:
        program_mission[mission.name] = mission
        full = compile_mission(mission, "aware")
        results = {"full": run(full, mission, cap)}
        for what in ABLATIONS:
            results[f"-{what}"] = run(_without(full, what, tmp), mission, cap)
        ref = results["full"]["optimum"]
        for variant, r in results.items():
            ratio = None if ref is None or r["optimum"] is None else r["optimum"] / ref
            print(
                f"{label:<12} {variant:<14} {_fmt(r['length']):>3} {_fmt(r['staleness']):>3}"
                f" {_fmt(r['first_plan']):>6} {_fmt(r['optimum']):>6}"
                f" {'-' if ratio is None else f'{ratio:.1f}x':>6}"
            )
            rows.append({"instance": label, "variant": variant, **r, "ratio": ratio})
        sys.stdout.flush()
    return rows


def _fmt(x) -> str:
    if x is None:
        return "-"
    return f"{x:.2f}" if isinstance(x, float) else str(x)


BASELINE_MAX_LOCATIONS = 225
"""The baselines ground a rule per pair of locations and step: beyond this, gigabytes."""

ENCODINGS = ("ours", "neighbour", "naive")
"""Our encoding, the neighbour-restricted baseline (the one to beat), the naive baseline."""


def _instances(args) -> list[tuple[str, Mission, Instance | None]]:
    specs = SCALING[:3] if args.quick else SCALING + LARGE
    instances = [("paper", paper_mission(), None)]
    instances += [(s.label, generated_mission(s), s) for s in specs]
    if args.only:
        instances = [i for i in instances if i[0] in args.only]
    return instances


def _program(encoding: str, mission: Mission) -> Program:
    if encoding == "ours":
        return compile_mission(mission, "aware")
    return compile_baseline(mission, encoding)


def worker(request: dict) -> dict:
    """One encoding on one instance in this process: the figures plus the peak memory (MB)."""
    import resource

    if request["instance"] == "paper":
        mission = paper_mission()
    else:
        mission = generated_mission(Instance(**request["parameters"]))
    before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    cpu0 = time.process_time()
    t0 = time.perf_counter()
    program = _program(request["encoding"], mission)
    compile_time = time.perf_counter() - t0
    out = run(
        program,
        mission,
        request["cap"] - compile_time,
        guided=request["encoding"] == "ours" and request["guided"],
        options=request["options"],
        report_until=request["cap"],
    )
    out["compile_time"] = round(compile_time, 3)
    out["cpu_time"] = round(time.process_time() - cpu0, 3)
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    out["peak_mb"] = round(peak / 1024, 1)
    out["start_mb"] = round(before / 1024, 1)
    return out


def _in_subprocess(label: str, spec: Instance | None, encoding: str, args) -> dict | None:
    """:func:`worker` in a fresh interpreter, so that peak memory is this run's alone."""
    import subprocess

    request = {
        "instance": label,
        "parameters": None if spec is None else asdict(spec),
        "encoding": encoding,
        "cap": args.cap,
        "guided": not args.no_guide,
        "options": args.clingo,
    }
    try:
        done = subprocess.run(
            [sys.executable, __file__, "--worker", json.dumps(request)],
            capture_output=True,
            text=True,
            timeout=args.cap * 2 + 120,
            check=False,
        )
    except subprocess.TimeoutExpired:
        return {"error": "timeout"}
    lines = [x for x in done.stdout.splitlines() if x.startswith("{")]
    if done.returncode != 0 or not lines:
        return {"error": (done.stderr or done.stdout).strip().splitlines()[-1:]}
    return json.loads(lines[-1])


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cap", type=float, default=60.0, help="seconds per encoding and instance")
    parser.add_argument("--quick", action="store_true", help="only the four smallest instances")
    parser.add_argument("--only", action="append", help="only this instance label (repeatable)")
    parser.add_argument("--no-baseline", action="store_true", help="skip both baseline encodings")
    parser.add_argument("--no-naive", action="store_true", help="skip the naive baseline")
    parser.add_argument("--profile", action="store_true", help="time per horizon (in-process)")
    parser.add_argument(
        "--no-guide", action="store_true", help="our encoding without the greedy plan"
    )
    parser.add_argument("--instances", action="store_true", help="describe the instances only")
    parser.add_argument(
        "--ablation", action="store_true", help="switch each optimization off in turn"
    )
    parser.add_argument(
        "--clingo", action="append", default=[], help="extra clingo option for our encoding"
    )
    parser.add_argument("--worker", help=argparse.SUPPRESS)
    parser.add_argument(
        "--output", type=Path, default=RESULTS, help="where to write the JSON results"
    )
    args = parser.parse_args(argv)

    if args.worker:
        print(json.dumps(worker(json.loads(args.worker))))
        return 0

    instances = _instances(args)
    if args.ablation:
        rows = ablation(instances, args.cap)
        out = RESULTS.with_name("planner-ablation.json")
        out.write_text(json.dumps({"cap_seconds": args.cap, "rows": rows}, indent=2) + "\n")
        print(f"\nwrote {out.relative_to(ROOT)}")
        return 0

    if args.instances:
        for label, mission, _ in instances:
            first = greedy_plan(mission, "aware")
            greedy = None if first is None else (first.length, first.staleness)
            print(f"{label}: {describe(mission)} greedy (length, staleness): {greedy}")
            print(picture(mission), end="\n\n")
        return 0

    encodings = [e for e in ENCODINGS if not (args.no_baseline and e != "ours")]
    if args.no_naive and "naive" in encodings:
        encodings.remove("naive")
    rows = []
    for label, mission, spec in instances:
        results = {
            e: _in_subprocess(label, spec, e, args)
            if e == "ours" or len(mission.locations) <= BASELINE_MAX_LOCATIONS
            else None
            for e in encodings
        }
        ours = results["ours"]
        for name in ("neighbour", "naive"):
            other = results.get(name)
            if ours and other and ours.get("optimal") and other.get("optimal"):
                same = (ours["length"], ours["staleness"]) == (other["length"], other["staleness"])
                assert same, (label, name, ours, other)
        row = {
            "instance": label,
            "parameters": None if spec is None else asdict(spec),
            **describe(mission),
            **results,
        }
        for name in ("neighbour", "naive"):
            row |= _speedups(ours, results.get(name), args.cap, name)
        rows.append(row)
        _print_row(row)
        sys.stdout.flush()

    if (args.only or args.clingo or args.no_guide) and args.output == RESULTS:
        return 0  # partial runs never overwrite the committed results
    args.output.parent.mkdir(parents=True, exist_ok=True)
    doc = {
        "cap_seconds": args.cap,
        "checkpoints": list(CHECKPOINTS),
        "generated": time.strftime("%Y-%m-%d"),
        "rows": rows,
    }
    args.output.write_text(json.dumps(doc, indent=2) + "\n", encoding="utf-8")
    print(f"\nwrote {args.output}")
    return 0


def _speedups(ours: dict | None, base: dict | None, cap: float, name: str) -> dict:
    """Baseline time / our time, for the first plan and for the proven optimum.

    When the baseline hit the cap and we did not, the ratio is a lower bound
    (``cap / ours``), flagged ``*_at_least``; when we hit the cap, there is none.
    """
    out: dict = {}
    for key in ("first_plan", "optimum"):
        mine = None if not ours or "error" in ours else ours.get(key)
        theirs = None if not base or "error" in base else base.get(key)
        field = f"speedup_{name}_{key}"
        if mine is None or base is None:
            out[field], out[f"{field}_at_least"] = None, False
        elif theirs is None:
            out[field], out[f"{field}_at_least"] = cap / max(mine, 1e-3), True
        else:
            out[field], out[f"{field}_at_least"] = theirs / max(mine, 1e-3), False
    return out


def _ratio(row: dict, field: str) -> str:
    value = row.get(field)
    if value is None:
        return "-"
    return f"{'>' if row[f'{field}_at_least'] else ''}{value:.0f}x"


def _at(result: dict | None, checkpoint: float) -> str:
    point = None if not result else result.get(f"at_{checkpoint:g}s")
    if not point:
        return "-"
    gap = "" if point["gap_percent"] is None else f" {point['gap_percent']:.0f}%"
    return f"{point['length']}/{point['staleness']} >={_fmt(point['lower_bound'])}{gap}"


_HEADER = (
    f"{'instance':<12} {'H':>3} {'LB':>3} {'L*':>3} {'S*':>3} {'first':>6} {'proof':>6}"
    f" {'@10s':>14} {'@30s':>14} {'@60s':>14} {'MB':>6} | {'nb first':>8} {'nb proof':>8}"
    f" {'nb MB':>6} | {'nv proof':>8} | {'x nb':>6} {'x nv':>6}"
)


def _print_row(row: dict) -> None:
    if not hasattr(_print_row, "done"):
        print(
            "ours: L*/S* best plan, first plan / proof (s), best plan >= lower bound at 10/30/60 s;"
        )
        print("nb: neighbour-restricted baseline, nv: naive baseline; x: proof-time ratio")
        print(_HEADER)
        _print_row.done = True  # type: ignore[attr-defined]
    o = row.get("ours") or {}
    nb = row.get("neighbour") or {}
    nv = row.get("naive") or {}
    print(
        f"{row['instance']:<12} {row['horizon']:>3} {_fmt(row['length_bound']):>3}"
        f" {_fmt(o.get('length')):>3} {_fmt(o.get('staleness')):>3}"
        f" {_fmt(o.get('first_plan')):>6} {_fmt(o.get('optimum')):>6}"
        f" {_at(o, 10):>14} {_at(o, 30):>14} {_at(o, 60):>14} {_fmt(o.get('peak_mb')):>6}"
        f" | {_fmt(nb.get('first_plan')):>8} {_fmt(nb.get('optimum')):>8}"
        f" {_fmt(nb.get('peak_mb')):>6} | {_fmt(nv.get('optimum')):>8}"
        f" | {_ratio(row, 'speedup_neighbour_optimum'):>6}"
        f" {_ratio(row, 'speedup_naive_optimum'):>6}"
    )


if __name__ == "__main__":
    raise SystemExit(main())
