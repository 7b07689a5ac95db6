"""Benchmark of ``uavdsl evaluate``'s engines on one generated suite.

Measures, in one run and on the same runs: runs per second with 1, 2 and all
local worker processes (the speed-up over one worker; goal >= 1.8x with 2
workers on a 2-core machine), and the overhead per run of the Dask path (a
LocalCluster with one single-threaded worker process, already started and
warmed with one run of another mission) against the same runs executed in
this process, one after the other (goal < 50 ms per run). Process start-up is
included in the local figures (a user pays it); the cluster's is not (a
cluster is started once and serves many evaluations). Every measurement uses a fresh results
store, so every run is computed. Prints a table and writes
bench/results/evaluate.json, with the load average next to the figures: on a
shared machine they are noisy.

    python bench/bench_evaluate.py [--missions 6] [--seeds 2]
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from uavdsl.evaluate import runs as run_module  # noqa: E402
from uavdsl.evaluate.engines import default_workers, run_dask, run_inline, run_local  # noqa: E402
from uavdsl.evaluate.evaluation import SuiteMission, build_runs, evaluate  # noqa: E402
from uavdsl.evaluate.generate import FamilyParameters, generate_suite  # noqa: E402
from uavdsl.evaluate.runs import without_timing  # noqa: E402
from uavdsl.evaluate.store import ResultsStore  # noqa: E402

FAMILY = FamilyParameters(size=(9, 9), uavs=(1, 2), targets=(1, 2), failures=(0, 1))


def _runs(missions: int, seeds: int, seed: int = 7):
    suite = [SuiteMission(m.filename, m.text) for m in generate_suite(FAMILY, seed, missions)]
    return build_runs(
        suite,
        strategies=["aware", "optimistic", "unaware"],
        seeds=list(range(seeds)),
        replans=[True],
        network="ideal",
        time_limit=30.0,
    )


TINY = """mission tiny
radio range 6
move range 3
base hb at (0, 0)
target t1 at (3, 0)
uav u1 at hb
"""
"""A mission that plans and simulates in milliseconds: its runs measure the engines' overhead."""


def _tiny_runs(count: int):
    return build_runs(
        [SuiteMission("tiny.mission", TINY)],
        strategies=["aware"],
        seeds=list(range(count)),
        replans=[True],
        network="ideal",
        time_limit=30.0,
    )


def _overhead(client, count: int = 60) -> dict[str, float]:
    """Per-run cost of each engine on runs that do almost nothing (ms), after a warm-up."""
    tiny = _tiny_runs(count)
    _timed(tiny[:1], run_inline)
    inline, _ = _timed(tiny, run_inline)
    local, _ = _timed(tiny, lambda t: run_local(t, 1))
    dask, _ = _timed(tiny, lambda t: run_dask(t, client))
    return {
        "runs": count,
        "inline_ms_per_run": round(1000 * inline / count, 1),
        "local_1_worker_ms_per_run": round(1000 * local / count, 1),
        "dask_ms_per_run": round(1000 * dask / count, 1),
        "dask_overhead_ms_per_run": round(1000 * (dask - inline) / count, 1),
    }


def _burn(n: int) -> float:
    x = 0
    for i in range(n):
        x += i * i
    return float(x)


def machine_parallelism(n: int = 10_000_000) -> float:
    """The speed-up of 2 processes burning CPU over 1: what this machine gives right now.

    A control for the engines' speed-up: on a shared machine whose other jobs
    hold the cores, no engine can get more than this.
    """
    import multiprocessing

    start = time.perf_counter()
    _burn(n)
    one = time.perf_counter() - start
    with multiprocessing.get_context("spawn").Pool(2) as pool:
        pool.map(_burn, [1000, 1000])  # start-up out of the measurement
        start = time.perf_counter()
        pool.map(_burn, [n, n])
        two = time.perf_counter() - start
    return 2 * one / two


def _timed(runs, engine) -> tuple[float, list[dict]]:
    with tempfile.TemporaryDirectory() as tmp:
        store = ResultsStore(Path(tmp) / "runs.jsonl")
        start = time.perf_counter()
        outcome = evaluate(runs, engine, store)
        elapsed = time.perf_counter() - start
        store.close()
    assert outcome.complete
    return elapsed, [without_timing(r) for r in outcome.rows]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--missions", type=int, default=6)
    parser.add_argument("--seeds", type=int, default=2)
    parser.add_argument(
        "--overhead-only", action="store_true", help="Only the per-run overhead on tiny runs."
    )
    args = parser.parse_args()
    if args.overhead_only:
        from distributed import Client, LocalCluster

        with (
            LocalCluster(
                n_workers=1, threads_per_worker=1, processes=True, dashboard_address=None
            ) as cluster,
            Client(cluster) as client,
        ):
            _timed(_tiny_runs(1), lambda t: run_dask(t, client))
            figures = _overhead(client)
        figures["loadavg"] = [round(x, 2) for x in os.getloadavg()]
        print(json.dumps(figures, indent=2, sort_keys=True))
        out = ROOT / "bench" / "results" / "evaluate-overhead.json"
        out.write_text(json.dumps(figures, indent=2, sort_keys=True) + "\n", encoding="utf-8")
        return
    runs = _runs(args.missions, args.seeds)
    cores = default_workers()
    load_before = os.getloadavg()
    results: dict[str, object] = {"runs": len(runs), "cores": cores}
    warmup = _runs(1, 1, seed=99)[:1]  # another mission: no plan of the suite gets cached
    _timed(warmup, run_inline)
    run_module._PLANS.clear()
    inline_seconds, reference = _timed(runs, run_inline)
    results["inline_seconds"] = round(inline_seconds, 3)
    local: dict[int, float] = {}
    for workers in dict.fromkeys([1, 2, cores]):
        seconds, rows = _timed(runs, lambda t, w=workers: run_local(t, w))
        assert rows == reference, "rows differ between worker counts"
        local[workers] = seconds
    table = [("in this process", inline_seconds, local[1] / inline_seconds)]
    table += [("local, 1 worker", local[1], 1.0)]
    table += [(f"local, {w} workers", s, local[1] / s) for w, s in local.items() if w != 1]
    results["local"] = {
        str(w): {"seconds": round(s, 3), "runs_per_second": round(len(runs) / s, 3)}
        for w, s in local.items()
    }
    results["speedup_2_workers"] = round(local[1] / local[2], 3) if 2 in local else None
    try:
        from distributed import Client, LocalCluster
    except ImportError:
        results["dask"] = "distributed is not installed (pip install 'uavdsl[eval]')"
    else:
        with (
            LocalCluster(
                n_workers=1, threads_per_worker=1, processes=True, dashboard_address=None
            ) as cluster,
            Client(cluster) as client,
        ):
            _timed(warmup, lambda t: run_dask(t, client))  # the worker's imports
            dask_seconds, rows = _timed(runs, lambda t: run_dask(t, client))
            results["tiny_runs"] = _overhead(client)
        assert rows == reference, "rows differ between Dask and local processes"
        overhead = (dask_seconds - inline_seconds) / len(runs)
        table.append(("dask, 1 worker", dask_seconds, local[1] / dask_seconds))
        results["dask"] = {
            "seconds": round(dask_seconds, 3),
            "overhead_ms_per_run": round(1000 * overhead, 1),
        }
    results["machine_parallelism_2_processes"] = round(machine_parallelism(), 2)
    results["loadavg_before"] = [round(x, 2) for x in load_before]
    results["loadavg_after"] = [round(x, 2) for x in os.getloadavg()]
    print(f"{len(runs)} runs (plan + simulate, replanning agents), {cores} cores")
    print(f"{'engine':<20} {'seconds':>8} {'runs/s':>8} {'speed-up':>9}")
    for name, seconds, speedup in table:
        print(f"{name:<20} {seconds:>8.2f} {len(runs) / seconds:>8.2f} {speedup:>8.2f}x")
    if isinstance(results.get("dask"), dict):
        print(
            "Dask overhead per run against the same runs in this process: "
            f"{results['dask']['overhead_ms_per_run']} ms"
        )
    print(
        "control: 2 processes burning CPU run "
        f"{results['machine_parallelism_2_processes']}x as fast as 1 on this machine right now"
    )
    print(f"load average before {results['loadavg_before']}, after {results['loadavg_after']}")
    out = ROOT / "bench" / "results" / "evaluate.json"
    out.write_text(json.dumps(results, indent=2, sort_keys=True) + "\n", encoding="utf-8")
    print(f"wrote {out.relative_to(ROOT)}")


if __name__ == "__main__":
    main()
