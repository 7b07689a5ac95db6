"""Front-end benchmark: load (read + parse + includes), check and lint on generated missions.

Usage::

    python bench/bench_frontend.py            # full table, writes bench/results/frontend.json
    python bench/bench_frontend.py --quick    # the small sizes only, fewer repeats
    python bench/bench_frontend.py --against 9ae4099   # before/after: this tree vs a commit

``--against REV`` extracts ``uavdsl/`` at git revision REV (``git archive``,
read-only) into a temporary directory and runs this same script on both trees
in alternation (``--rounds`` times each, in subprocesses), then prints both
figures side by side: before/after numbers from one run on one machine state.

Columns: ``load`` reads and parses (the lattice is one line), ``check`` resolves
and builds the locations, ``neighbours`` is the neighbour map of
:mod:`uavdsl.model` (computed lazily by the first stage that needs it, here
lint), ``lint`` the warnings given that map.

Missions are generated with 10^3, 10^4 and 10^5 lattice waypoints (one
``waypoints`` line: stresses the checks and lint) and with 10^3 and 10^4
*named* waypoints (one line each: stresses the parser). Each timing is the
median of several runs measured with ``time.perf_counter`` (``--clock cpu``:
``time.process_time``, steadier on a machine shared with other jobs). Goal: 10^4
waypoints loaded and checked in under 1 s.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import platform
import statistics
import subprocess
import sys
import tarfile
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

from uavdsl.checks.lint import lint
from uavdsl.checks.resolve import check
from uavdsl.grammar.loader import load
from uavdsl.model import neighbour_map

RESULTS = Path(__file__).parent / "results" / "frontend.json"
STEP = 3


def _head(name: str, side: int) -> list[str]:
    far = (side - 1) * STEP
    return [
        f"mission {name}",
        "radio range 7",
        "move range 3",
        "horizon 100",
        "base hb at (0, 0)",
        "relay r1 at (0, 6)",
        "relay r2 at (6, 0)",
        f"target t1 at ({far}, {far})",
        f"target t2 at ({far}, 0)",
        "uav u1 at hb",
        "uav u2 at (0, 0)",
    ]


def lattice_mission(n: int) -> str:
    """About ``n`` waypoints from one ``waypoints`` line (a square lattice)."""
    side = math.isqrt(n - 1) + 1
    far = (side - 1) * STEP
    lines = _head(f"lattice_{n}", side) + [f"waypoints from (0, 0) to ({far}, {far}) step {STEP}"]
    return "\n".join(lines) + "\n"


def named_mission(n: int) -> str:
    """About ``n`` named waypoints, one ``waypoint`` statement each, on a square grid."""
    side = math.isqrt(n - 1) + 1
    lines = _head(f"named_{n}", side)
    for i in range(side * side):
        x, y = (i % side) * STEP, (i // side) * STEP
        lines.append(f"waypoint w{i} at ({x}, {y})")
    return "\n".join(lines) + "\n"


CLOCKS: dict[str, Callable[[], float]] = {"wall": time.perf_counter, "cpu": time.process_time}
clock = CLOCKS["wall"]


def _median(fn: Callable[[], object], repeats: int) -> tuple[float, object]:
    times, result = [], None
    for _ in range(repeats):
        result = None  # the previous result is garbage before the next run starts
        start = clock()
        result = fn()
        times.append(clock() - start)
    return statistics.median(times), result


def measure(kind: str, n: int, text: str, repeats: int, directory: Path) -> dict[str, object]:
    path = directory / f"{kind}_{n}.mission"
    path.write_text(text, encoding="utf-8")
    t_load, loaded = _median(lambda: load(path), repeats)
    t_check, result = _median(lambda: check(loaded), repeats)
    assert result.mission is not None, result.diagnostics[:3]
    mission = result.mission
    args = (mission.locations, mission.move_range, mission.links, mission.nofly)
    t_neighbours, _ = _median(lambda: neighbour_map(*args), repeats)
    mission.neighbours  # noqa: B018 - the cached map lint uses, timed separately above
    t_lint, warnings = _median(lambda: lint(mission), repeats)
    return {
        "kind": kind,
        "waypoints": n,
        "locations": len(mission.locations),
        "bytes": len(text.encode("utf-8")),
        "load_s": round(t_load, 4),
        "check_s": round(t_check, 4),
        "load_check_s": round(t_load + t_check, 4),
        "neighbours_s": round(t_neighbours, 4),
        "lint_s": round(t_lint, 4),
        "warnings": len(warnings),
        "repeats": repeats,
    }


def run(quick: bool) -> list[dict[str, object]]:
    sizes = [("lattice", 10**3, 5), ("lattice", 10**4, 5), ("named", 10**3, 5)]
    if not quick:
        sizes += [("lattice", 10**5, 3), ("named", 10**4, 3)]
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for kind, n, repeats in sizes:
            text = lattice_mission(n) if kind == "lattice" else named_mission(n)
            rows.append(measure(kind, n, text, 1 if quick else repeats, Path(tmp)))
    return rows


def table(rows: list[dict[str, object]]) -> str:
    head = (
        "| mission | waypoints | locations | load (s) | check (s) | load+check (s) "
        "| neighbours (s) | lint (s) |"
    )
    lines = [head, "|---|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        lines.append(
            f"| {r['kind']} | {r['waypoints']} | {r['locations']} | {r['load_s']:.3f} "
            f"| {r['check_s']:.3f} | {r['load_check_s']:.3f} | {r['neighbours_s']:.3f} "
            f"| {r['lint_s']:.3f} |"
        )
    return "\n".join(lines)


def _subprocess_rows(tree: Path, quick: bool, out: Path) -> list[dict[str, object]]:
    """This script's rows, measured in a fresh process that imports ``uavdsl`` from ``tree``."""
    clock_name = next(name for name, fn in CLOCKS.items() if fn is clock)
    command = [sys.executable, __file__, "--no-write", "--clock", clock_name]
    command += ["--rows-out", str(out)]
    if quick:
        command.append("--quick")
    env = {**os.environ, "PYTHONPATH": str(tree)}
    subprocess.run(command, check=True, env=env, stdout=subprocess.DEVNULL)
    return json.loads(out.read_text(encoding="utf-8"))


def _extract(revision: str, into: Path) -> None:
    """``uavdsl/`` as of a git revision, unpacked under ``into`` (git state is not touched)."""
    repo = Path(__file__).resolve().parent.parent
    archive = into / "tree.tar"
    with archive.open("wb") as handle:
        subprocess.run(["git", "archive", revision, "uavdsl"], cwd=repo, check=True, stdout=handle)
    with tarfile.open(archive) as tar:
        tar.extractall(into, filter="data")


def compare(revision: str, quick: bool, rounds: int) -> list[dict[str, object]]:
    """Load/check figures of this tree and of ``revision``, measured in alternation.

    Each figure is the median over the rounds of each round's own median.
    """
    repo = Path(__file__).resolve().parent.parent
    keys = ("load_s", "check_s", "load_check_s")
    runs: dict[str, list[list[dict[str, object]]]] = {"before": [], "after": []}
    with tempfile.TemporaryDirectory() as tmp:
        before_tree = Path(tmp) / "before"
        before_tree.mkdir()
        _extract(revision, before_tree)
        for i in range(rounds):
            for label, tree in (("before", before_tree), ("after", repo)):
                out = Path(tmp) / f"{label}_{i}.json"
                runs[label].append(_subprocess_rows(tree, quick, out))
    rows = []
    for index, row in enumerate(runs["after"][0]):
        merged: dict[str, object] = {"kind": row["kind"], "waypoints": row["waypoints"]}
        for label in ("before", "after"):
            for key in keys:
                values = [float(run[index][key]) for run in runs[label]]
                merged[f"{label}_{key}"] = round(statistics.median(values), 4)
        merged["speedup"] = round(
            float(merged["before_load_check_s"]) / max(float(merged["after_load_check_s"]), 1e-9),
            2,
        )
        rows.append(merged)
    return rows


def comparison_table(rows: list[dict[str, object]], revision: str) -> str:
    head = (
        f"| mission | waypoints | load ({revision}) | load (now) | check ({revision}) "
        f"| check (now) | load+check ({revision}) | load+check (now) | speed-up |"
    )
    lines = [head, "|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        lines.append(
            f"| {r['kind']} | {r['waypoints']} "
            f"| {r['before_load_s']:.3f} | {r['after_load_s']:.3f} "
            f"| {r['before_check_s']:.3f} | {r['after_check_s']:.3f} "
            f"| {r['before_load_check_s']:.3f} | {r['after_load_check_s']:.3f} "
            f"| {r['speedup']:.1f}x |"
        )
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="small sizes, one run each")
    parser.add_argument("--no-write", action="store_true", help="do not write the JSON results")
    parser.add_argument(
        "--against", metavar="REV", help="also measure the front end of git revision REV"
    )
    parser.add_argument(
        "--rounds", type=int, default=3, help="with --against: alternating runs of each tree"
    )
    parser.add_argument(
        "--clock", choices=sorted(CLOCKS), default="wall", help="wall (default) or cpu time"
    )
    parser.add_argument("--rows-out", type=Path, help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    global clock
    clock = CLOCKS[args.clock]
    if args.against:
        rows = compare(args.against, args.quick, args.rounds)
        print(comparison_table(rows, args.against))
        return 0
    rows = run(args.quick)
    if args.rows_out:
        args.rows_out.write_text(json.dumps(rows), encoding="utf-8")
    print(table(rows))
    if not args.no_write:
        RESULTS.parent.mkdir(parents=True, exist_ok=True)
        doc = {
            "benchmark": "frontend",
            "python": sys.version.split()[0],
            "machine": platform.machine(),
            "clock": args.clock,
            "rows": rows,
        }
        RESULTS.write_text(json.dumps(doc, indent=2) + "\n", encoding="utf-8")
        print(f"wrote {RESULTS}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
