"""Planner benchmark: the paper mission, a scaling table, and the baseline encoding side by side.

Run from the repository root::

    python bench/bench_planner.py [--cap SECONDS] [--quick]

Prints a table and writes ``bench/results/planner.json``. Times are wall-clock
seconds on this machine (single solver thread). Each encoding gets ``--cap``
seconds per instance; a capped run reports the best plan so far (or none).
The bench asserts that both encodings find the same optimal metrics on every
instance both solve to optimality.
"""

from __future__ import annotations

import argparse
import json
import random
import sys
import time
from pathlib import Path

from baseline.encoding import compile_baseline

from uavdsl.compile import compile_mission
from uavdsl.model import Mission, neighbour_map
from uavdsl.solve.planner import decode_plan, solve_program

ROOT = Path(__file__).resolve().parent.parent
RESULTS = ROOT / "bench" / "results" / "planner.json"

# (uavs, targets, lattice side): side**2 locations, lattice step 3, radio range 7.
SCALING = [
    (2, 3, 5),
    (2, 3, 8),
    (3, 4, 10),
    (3, 6, 12),
    (4, 8, 15),
    (5, 10, 17),
    (6, 12, 20),
]


def _mission(name, uavs, targets, relays, side, horizon=40, step=3, radio=7) -> Mission:
    points = {(x * step, y * step) for x in range(side) for y in range(side)}
    position = {"hb": (0, 0), **relays, **targets}
    for u in uavs:
        position[u] = (0, 0)
    locations = tuple(sorted(points | set(relays.values()) | set(targets.values())))
    mission = Mission(
        name=name,
        source=f"<{name}>",
        radio_range=radio,
        move_range=step,
        sensing_range=step,
        horizon=horizon,
        base="hb",
        relays=tuple(relays),
        targets=tuple(targets),
        uavs=tuple(uavs),
        position=position,
        locations=locations,
    )
    assert neighbour_map(locations, step)  # the lattice is connected by moves
    return mission


def paper_mission() -> Mission:
    """``missions/relay_failure.mission`` through the front end, else the same layout inline."""
    path = ROOT / "missions" / "relay_failure.mission"
    try:
        from uavdsl.checks.api import load_checked

        return load_checked(path)
    except Exception:  # the front end is another stage; the layout is spec section 7
        relays = {"r1": (0, 6), "r2": (6, 0), "r3": (6, 6), "r4": (3, 12)}
        relays |= {"r5": (9, 12), "r6": (12, 9), "r7": (6, 15)}
        targets = {"t1": (12, 21), "t2": (18, 21), "t3": (21, 15)}
        return _mission("relay_failure", ["u1", "u2"], targets, relays, 8)


def generated_mission(n_uavs: int, n_targets: int, side: int, seed: int = 7) -> Mission:
    """A seeded lattice: relays on a chain from the base, targets in the far half."""
    rng = random.Random(seed * 1000 + n_uavs * 100 + n_targets * 10 + side)
    extent = (side - 1) * 3
    relays = {}
    for i, k in enumerate(range(6, extent // 2 + 1, 6)):
        relays[f"r{2 * i + 1}"] = (k, 0)
        relays[f"r{2 * i + 2}"] = (0, k)
    far = [(x * 3, y * 3) for x in range(side) for y in range(side) if x + y >= side - 1]
    targets = {f"t{i + 1}": p for i, p in enumerate(rng.sample(far, n_targets))}
    uavs = [f"u{i + 1}" for i in range(n_uavs)]
    return _mission(f"gen_{n_uavs}u_{n_targets}t_{side * side}l", uavs, targets, relays, side)


def run(program, mission, cap: float) -> dict:
    best, stats = solve_program(program, time_limit=cap)
    out = {
        "first_plan": stats.first_plan_time,
        "optimum": stats.total_time if stats.optimal else None,
        "optimal": stats.optimal,
        "atoms": stats.atoms,
        "rules": stats.rules,
        "horizon": stats.horizon,
        "total_time": stats.total_time,
    }
    if best.symbols:
        m = decode_plan(mission, program, best.symbols, optimal=stats.optimal).metrics
        out["length"], out["staleness"] = m.length, m.staleness
    else:
        out["length"] = out["staleness"] = None
    return out


def _fmt(x) -> str:
    if x is None:
        return "-"
    return f"{x:.2f}" if isinstance(x, float) else str(x)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cap", type=float, default=30.0, help="seconds per encoding and instance")
    parser.add_argument("--quick", action="store_true", help="only the three smallest instances")
    args = parser.parse_args(argv)

    instances = [("paper", paper_mission())]
    scaling = SCALING[:3] if args.quick else SCALING
    instances += [(f"{u}u/{t}t/{s * s}l", generated_mission(u, t, s)) for u, t, s in scaling]

    rows = []
    for label, mission in instances:
        ours = run(compile_mission(mission, "aware"), mission, args.cap)
        base = run(compile_baseline(mission), mission, args.cap)
        if ours["optimal"] and base["optimal"]:
            assert (ours["length"], ours["staleness"]) == (base["length"], base["staleness"]), (
                label,
                ours,
                base,
            )
        if ours["optimum"] is not None:
            ref = base["optimum"] if base["optimum"] is not None else None
            speedup = None if ref is None else ref / ours["optimum"]
            capped = ref is None
        else:
            speedup, capped = None, False
        row = {
            "instance": label,
            "uavs": len(mission.uavs),
            "targets": len(mission.targets),
            "locations": len(mission.locations),
            "ours": ours,
            "baseline": base,
            "speedup": speedup,
            "baseline_capped": capped,
        }
        rows.append(row)
        _print_row(row, args.cap)
        sys.stdout.flush()

    RESULTS.parent.mkdir(parents=True, exist_ok=True)
    doc = {"cap_seconds": args.cap, "generated": time.strftime("%Y-%m-%d"), "rows": rows}
    RESULTS.write_text(json.dumps(doc, indent=2) + "\n", encoding="utf-8")
    print(f"\nwrote {RESULTS.relative_to(ROOT)}")
    return 0


_HEADER = (
    f"{'instance':<14} {'L*':>3} {'S*':>3} {'atoms':>8} {'rules':>8} {'first':>6} {'opt':>6}"
    f" | {'atoms':>8} {'rules':>8} {'first':>6} {'opt':>6} | {'speed-up':>8}"
)


def _print_row(row: dict, cap: float) -> None:
    if not hasattr(_print_row, "done"):
        print(f"{'':<22}uavdsl encoding{'':<22}| baseline encoding{'':<17}|")
        print(_HEADER)
        _print_row.done = True  # type: ignore[attr-defined]
    o, b = row["ours"], row["baseline"]
    if row["speedup"] is not None:
        speed = f"{row['speedup']:.1f}x"
    elif row["baseline_capped"]:
        speed = f">{cap / o['optimum']:.0f}x"
    else:
        speed = "-"
    print(
        f"{row['instance']:<14} {_fmt(o['length']):>3} {_fmt(o['staleness']):>3}"
        f" {o['atoms']:>8} {o['rules']:>8} {_fmt(o['first_plan']):>6} {_fmt(o['optimum']):>6}"
        f" | {b['atoms']:>8} {b['rules']:>8} {_fmt(b['first_plan']):>6} {_fmt(b['optimum']):>6}"
        f" | {speed:>8}"
    )


if __name__ == "__main__":
    raise SystemExit(main())
