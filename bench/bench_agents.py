"""Benchmark of the agents on the paper mission (missions/relay_failure.mission).

Measures, in one run: the time of every reasoning call (median and 95th
percentile, overall and for explain + compute_plan), the whole simulation, and
the saving of multi-shot reuse (one ground program per agent, history added as
program parts, modes switched by externals) against re-grounding everything
from scratch at every call. Prints a table and writes bench/results/agents.json.

    python bench/bench_agents.py
"""

from __future__ import annotations

import json
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from uavdsl.checks.api import load_checked  # noqa: E402
from uavdsl.runtime.simulation import simulate  # noqa: E402
from uavdsl.solve.planner import plan_mission  # noqa: E402


def _percentile(values: list[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, round(q * (len(ordered) - 1)))]


def _run(mission, plan, reuse: bool) -> dict[str, object]:
    t0 = time.perf_counter()
    report = simulate(mission, plan, reuse=reuse, time_limit=10.0)
    total = time.perf_counter() - t0
    calls = [c for a in report.agents.values() for c in a.calls]
    replans = [c.seconds for c in calls if c.function in ("explain", "compute_plan")]
    every = [c.seconds for c in calls]
    return {
        "reuse": reuse,
        "simulation_s": round(total, 3),
        "success": report.success,
        "length": report.metrics.length,
        "calls": len(every),
        "all_median_ms": round(1000 * statistics.median(every), 1),
        "all_p95_ms": round(1000 * _percentile(every, 0.95), 1),
        "explain_replan_calls": len(replans),
        "explain_replan_median_ms": round(1000 * statistics.median(replans), 1),
        "explain_replan_p95_ms": round(1000 * _percentile(replans, 0.95), 1),
        "initial_ground_s": round(sum(a.ground_seconds for a in report.agents.values()), 3),
        "timeouts": sum(1 for c in calls if c.status.startswith("timeout")),
    }


def main() -> None:
    mission = load_checked(ROOT / "missions" / "relay_failure.mission")
    plan = plan_mission(mission, "aware").plan
    reuse = _run(mission, plan, True)
    scratch = _run(mission, plan, False)
    ratio = round(float(scratch["simulation_s"]) / float(reuse["simulation_s"]), 2)
    rows = [reuse, scratch]
    keys = [
        "reuse",
        "simulation_s",
        "calls",
        "all_median_ms",
        "all_p95_ms",
        "explain_replan_median_ms",
        "explain_replan_p95_ms",
        "timeouts",
        "success",
    ]
    print(" | ".join(keys))
    for r in rows:
        print(" | ".join(str(r[k]) for k in keys))
    print(f"multi-shot saving (re-grounding time / reuse time): {ratio}x")
    out = ROOT / "bench" / "results" / "agents.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(
        json.dumps({"mission": "relay_failure", "runs": rows, "reuse_speedup": ratio}, indent=2)
        + "\n"
    )


if __name__ == "__main__":
    main()
