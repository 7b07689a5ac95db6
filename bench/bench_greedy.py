"""The greedy first plan, with and without its bridge construction, in the same run.

For each of the planner bench's generated instances (``bench_planner``'s
``SCALING`` and ``LARGE``), prints the lower bound on the length, the greedy
plan built from target tours alone and the one that may also park a UAV as a
radio bridge (``uavdsl.solve.greedy``; length/staleness and seconds), and with
``--budget N`` the planner's result under a deterministic budget of ``N``
conflicts (no time limit) starting from each of the two: the same budget
gives the same plan on any machine, so the comparison does not depend on how
busy the machine is. CPU seconds are reported beside it.

    python bench/bench_greedy.py [--only LABEL ...] [--budget CONFLICTS]

Writes ``bench/results/greedy.json`` (or ``--output``).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "bench"))

from bench_planner import LARGE, SCALING, generated_mission  # noqa: E402

from uavdsl.compile.bounds import length_lower_bound  # noqa: E402
from uavdsl.model import Mission  # noqa: E402
from uavdsl.solve import greedy  # noqa: E402
from uavdsl.solve.planner import plan_mission  # noqa: E402

RESULTS = ROOT / "bench" / "results" / "greedy.json"
VARIANTS = ("tours", "bridged")


@contextmanager
def _variant(name: str) -> Iterator[None]:
    """The planner's own greedy plan without bridges (``tours``) or as it is (``bridged``).

    ``plan_mission`` builds its greedy plan itself, so the option is switched
    where it is made.
    """
    original = greedy._bridged
    if name == "tours":
        greedy._bridged = lambda *args, **kwargs: []
    try:
        yield
    finally:
        greedy._bridged = original


def _measure(mission: Mission, variant: str, budget: int | None) -> dict[str, object]:
    t0 = time.perf_counter()
    first = greedy.greedy_plan(mission, "aware", bridges=variant == "bridged")
    row: dict[str, object] = {
        "greedy_seconds": round(time.perf_counter() - t0, 3),
        "greedy": None if first is None else [first.length, first.staleness],
    }
    if budget is not None:
        c0 = time.process_time()
        with _variant(variant):
            result = plan_mission(mission, "aware", budget=budget)
        row["planned"] = [result.plan.metrics.length, result.plan.metrics.staleness]
        row["optimal"] = result.plan.optimal
        row["lower_bound"] = result.stats.length_lower_bound
        row["cpu_seconds"] = round(time.process_time() - c0, 1)
    return row


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--only", action="append", help="only this instance label (repeatable)")
    parser.add_argument("--budget", type=int, help="also plan under this conflict budget")
    parser.add_argument("--output", type=Path, default=RESULTS)
    args = parser.parse_args(argv)
    instances = [s for s in SCALING + LARGE if not args.only or s.label in args.only]
    rows = []
    header = f"{'instance':13} {'LB':>3} | {'tours':>7} {'s':>5} | {'bridged':>7} {'s':>5}"
    if args.budget is not None:
        header += f" | budget {args.budget}: tours (CPU s) -> bridged (CPU s)"
    print(header)
    for spec in instances:
        mission = generated_mission(spec)
        row: dict[str, object] = {
            "instance": spec.label,
            "length_bound": length_lower_bound(mission, "aware"),
        }
        for variant in VARIANTS:
            row[variant] = _measure(mission, variant, args.budget)
        rows.append(row)
        tours, bridged = row["tours"], row["bridged"]
        line = (
            f"{spec.label:13} {row['length_bound']:>3} | {_ls(tours['greedy']):>7} "
            f"{tours['greedy_seconds']:>5} | {_ls(bridged['greedy']):>7} "
            f"{bridged['greedy_seconds']:>5}"
        )
        if args.budget is not None:
            line += (
                f" | {_ls(tours['planned'])} >= {tours['lower_bound']} ({tours['cpu_seconds']})"
                f" -> {_ls(bridged['planned'])} >= {bridged['lower_bound']}"
                f" ({bridged['cpu_seconds']})"
            )
        print(line, flush=True)
    args.output.parent.mkdir(parents=True, exist_ok=True)
    document = {"budget": args.budget, "rows": rows}
    args.output.write_text(json.dumps(document, indent=1) + "\n")
    print(f"wrote {args.output}")
    return 0


def _ls(pair: object) -> str:
    return "-" if pair is None else "/".join(map(str, pair))  # type: ignore[call-overload]


if __name__ == "__main__":
    raise SystemExit(main())
