"""Benchmark of the unreliable network (docs/network.md).

Three questions, one run; prints a table and writes bench/results/network.json.

1. The priority layer: ``network priority mission`` against ``fifo`` on the
   congested missions (net_traffic_*, and net_relay_chain with a background
   flow added), with a 5%-to-30% loss so that seeds matter, over ``--seeds``
   seeds: total staleness and mission length (a failed run counts as the
   horizon + 1), mean, median and a 95% confidence interval of the mean
   (normal approximation), and the same for the paired difference fifo - mission.
   Blind execution by default (the effect of the network alone); ``--agents``
   runs the replanning agents instead (slower).
2. The cost of a simulation: the paper mission (relay_failure) with loss 5% to
   40%, bandwidth 2 and pictures of 2 messages, replanning agents, against the
   same run on the ideal network (a ratio measured in the same run).
3. The network step alone: median time (wall clock, and CPU time of the
   process, which a loaded machine disturbs less) of ``UnreliableNetwork.exchange`` for
   10 radio nodes and for 100 radio nodes with 20 background flows (bandwidth
   2, loss 5% to 40%, random UAV positions every step).

    python bench/bench_network.py [--seeds 20] [--agents]
"""

from __future__ import annotations

import argparse
import json
import random
import statistics
import sys
import time
from dataclasses import replace
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from uavdsl.checks.files import load_checked  # noqa: E402
from uavdsl.checks.resolve import check_statements  # noqa: E402
from uavdsl.grammar.parser import parse  # noqa: E402
from uavdsl.model import Flow  # noqa: E402
from uavdsl.runtime.network import IdealNetwork, UnreliableNetwork  # noqa: E402
from uavdsl.runtime.simulation import simulate  # noqa: E402
from uavdsl.solve.planner import plan_mission  # noqa: E402
from uavdsl.world.pictures import no_pictures  # noqa: E402

Z95 = statistics.NormalDist().inv_cdf(0.975)


def _stats(values: list[float]) -> dict[str, float]:
    mean = statistics.fmean(values)
    sd = statistics.stdev(values) if len(values) > 1 else 0.0
    half = Z95 * sd / len(values) ** 0.5
    return {
        "mean": round(mean, 2),
        "median": statistics.median(values),
        "ci95": [round(mean - half, 2), round(mean + half, 2)],
    }


def _length(report, horizon: int) -> int:
    """The mission length; a failed run is censored at the horizon + 1."""
    return report.metrics.length if report.success else horizon + 1


def _staleness(report, horizon: int) -> int:
    """Total staleness; a picture never received is censored as received at the horizon + 1."""
    total = 0
    for t in report.metrics.targets.values():
        if t.taken is not None:
            total += (t.received if t.received is not None else horizon + 1) - t.taken
    return total


def _congested() -> list[tuple[str, object, object]]:
    """(label, mission with loss 5%-30%, plan) for each congested mission."""
    out = []
    for name in ("net_traffic_mission", "net_relay_chain"):
        m = load_checked(ROOT / "missions" / f"{name}.mission")
        net = replace(m.network, loss_near=5.0, loss_far=30.0)
        if name == "net_relay_chain":
            net = replace(net, flows=(Flow("r2", "hb", 1),))
        m = replace(m, network=net)
        out.append((name.replace("_mission", ""), m, plan_mission(m, "aware").plan))
    return out


def priority(seeds: int, agents: bool) -> list[dict[str, object]]:
    rows = []
    for label, m, plan in _congested():
        per: dict[str, dict[str, list[float]]] = {}
        for discipline in ("mission", "fifo"):
            variant = replace(m, network=replace(m.network, priority=discipline))
            lengths, staleness, failed = [], [], 0
            for seed in range(seeds):
                r = simulate(variant, plan, replan=agents, seed=seed)
                failed += not r.success
                lengths.append(_length(r, m.horizon))
                staleness.append(_staleness(r, m.horizon))
            per[discipline] = {"length": lengths, "staleness": staleness}
            per[discipline]["failed"] = failed
        row: dict[str, object] = {
            "mission": label,
            "seeds": seeds,
            "agents": agents,
            "failed_mission": per["mission"]["failed"],
            "failed_fifo": per["fifo"]["failed"],
        }
        for metric in ("staleness", "length"):
            for discipline in ("mission", "fifo"):
                row[f"{metric}_{discipline}"] = _stats(per[discipline][metric])
            diff = [f - g for f, g in zip(per["fifo"][metric], per["mission"][metric], strict=True)]
            row[f"{metric}_fifo_minus_mission"] = _stats(diff)
        rows.append(row)
    return rows


def dwell_plan(mission, plan):
    """The aware plan with the stays a capacity-aware plan would add at each delivery.

    A model where a picture of k messages over bandwidth b needs ceil(k/b)
    steps of contact keeps the team where it is, after each step at which the
    aware plan delivers n pictures, for ceil(n k / b) - 1 more steps. This is an
    upper bound on what such a model could change in the plan's timing (it
    waits exactly as long as the capacity demands, nothing more).
    """
    net = mission.network
    band = net.bandwidth or 10**9
    deliveries: dict[int, int] = {}
    for t in plan.metrics.targets.values():
        if t.received is not None:
            deliveries[t.received] = deliveries.get(t.received, 0) + 1
    steps = plan.steps
    paths = {}
    for u, path in plan.paths.items():
        full = [path[min(i, len(path) - 1)] for i in range(steps + 1)]
        out = []
        for i, p in enumerate(full):
            out.append(p)
            n = deliveries.get(i, 0)
            out.extend([p] * max(0, -(-n * net.picture_size // band) - 1))
        paths[u] = tuple(out)
    return replace(plan, strategy="aware+dwell", optimal=False, paths=paths)


def capacity_question(seeds: int) -> list[dict[str, object]]:
    """Item 4: would planning with link capacity give better real metrics? (blind execution)"""
    rows = []
    # Where the UAV's own link is the bottleneck: the lossy-link mission with
    # pictures of 3 messages over a link that carries 1 per step.
    lossy = load_checked(ROOT / "missions" / "net_lossy_link.mission")
    lossy = replace(lossy, network=replace(lossy.network, bandwidth=1, picture_size=3))
    cases = [*_congested(), ("net_lossy_link b1 k3", lossy, plan_mission(lossy, "aware").plan)]
    for label, m, plan in cases:
        dwell = dwell_plan(m, plan)
        row: dict[str, object] = {"mission": label, "seeds": seeds}
        for name, p in (("aware", plan), ("dwell", dwell)):
            runs = [simulate(m, p, replan=False, seed=s) for s in range(seeds)]
            row[f"length_{name}"] = _stats([_length(r, m.horizon) for r in runs])
            row[f"staleness_{name}"] = _stats([_staleness(r, m.horizon) for r in runs])
            row[f"plan_steps_{name}"] = p.steps
        rows.append(row)
    return rows


def paper_cost() -> dict[str, object]:
    m = load_checked(ROOT / "missions" / "relay_failure.mission")
    plan = plan_mission(m, "aware").plan
    lossy = replace(
        m,
        network=replace(
            m.network, bandwidth=2, picture_size=2, loss_near=5.0, loss_far=40.0, declared=True
        ),
    )
    t0, c0 = time.perf_counter(), time.process_time()
    ideal = simulate(m, plan, network=IdealNetwork(m))
    t1, c1 = time.perf_counter(), time.process_time()
    unreliable = simulate(lossy, plan, seed=0)
    t2, c2 = time.perf_counter(), time.process_time()
    return {
        "ideal_s": round(t1 - t0, 2),
        "unreliable_s": round(t2 - t1, 2),
        "ratio": round((t2 - t1) / (t1 - t0), 2),
        "ideal_cpu_s": round(c1 - c0, 2),
        "unreliable_cpu_s": round(c2 - c1, 2),
        "ideal_length": ideal.metrics.length,
        "unreliable_length": unreliable.metrics.length,
        "unreliable_success": unreliable.success,
    }


def _synthetic(nodes: int, flows: int) -> object:
    """A square field of relays, the base in a corner, a few UAVs, ``flows`` flows."""
    uavs = max(1, nodes // 10)
    relays = nodes - 1 - uavs
    side = int(relays**0.5) + 1
    lines = ["mission bench", "radio range 7", "move range 3", "base hb at (0, 0)"]
    names = []
    for i in range(relays):
        x, y = (i % side) * 6 + 6, (i // side) * 6
        names.append(f"r{i}")
        lines.append(f"relay r{i} at ({x}, {y})")
    lines.append(f"waypoints from (0, 0) to ({side * 6 + 6}, {side * 6}) step 3")
    lines.append("target t1 at (3, 3)")
    lines += [f"uav u{i} at hb" for i in range(uavs)]
    lines += ["network bandwidth 2", "network loss 5% to 40%", "picture size 3"]
    rng = random.Random(7)
    for _ in range(flows):
        a, b = rng.sample(["hb", *names], 2)
        lines.append(f"traffic {a} -> {b} rate 1")
    text = "\n".join(lines) + "\n"
    result = check_statements("bench.mission", parse(text, "bench.mission").statements)
    assert result.mission is not None, result.errors
    return result.mission


def step_cost(nodes: int, flows: int, steps: int = 200) -> dict[str, object]:
    m = _synthetic(nodes, flows)
    net = UnreliableNetwork(m, seed=0)
    rng = random.Random(1)
    holdings = dict(no_pictures(m))
    up = frozenset(m.radio_nodes)
    times, cpu = [], []
    for s in range(steps):
        where = {u: rng.choice(m.locations) for u in m.uavs}
        if s % 10 == 0:
            holdings[m.uavs[0]] = holdings[m.uavs[0]] | {"t1"}
        t0, c0 = time.perf_counter(), time.process_time()
        ex = net.exchange(s, where, up, holdings)
        cpu.append(time.process_time() - c0)
        times.append(time.perf_counter() - t0)
        holdings = dict(ex.holdings)
    return {
        "radio_nodes": len(m.radio_nodes),
        "flows": flows,
        "steps": steps,
        "median_ms": round(1000 * statistics.median(times), 3),
        "p95_ms": round(1000 * sorted(times)[int(0.95 * (len(times) - 1))], 3),
        "cpu_median_ms": round(1000 * statistics.median(cpu), 3),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=20)
    parser.add_argument("--agents", action="store_true", help="replanning agents (slower)")
    args = parser.parse_args()
    steps = [step_cost(10, 2), step_cost(100, 20)]
    print("network step alone")
    print(f"{'nodes':>6} {'flows':>6} {'median ms':>10} {'p95 ms':>8} {'CPU median ms':>14}")
    for r in steps:
        print(
            f"{r['radio_nodes']:>6} {r['flows']:>6} {r['median_ms']:>10} {r['p95_ms']:>8} "
            f"{r['cpu_median_ms']:>14}"
        )
    rows = priority(args.seeds, args.agents)
    who = "replanning agents" if args.agents else "blind execution"
    print(f"\npriority mission vs fifo, loss 5%-30%, {args.seeds} seeds, {who}")
    print("(a failed run counts as length horizon + 1, its missing pictures as received then)")
    print(f"{'mission':<18} {'metric':<10} {'discipline':<18} {'mean':>7} {'median':>7}  95% CI")
    for row in rows:
        for metric in ("staleness", "length"):
            for d in ("mission", "fifo", "fifo_minus_mission"):
                s = row[f"{metric}_{d}"]
                lo, hi = s["ci95"]
                print(
                    f"{row['mission']:<18} {metric:<10} {d:<18} {s['mean']:>7} "
                    f"{s['median']:>7}  [{lo}, {hi}]"
                )
        print(
            f"{row['mission']:<18} failed runs: mission {row['failed_mission']}, "
            f"fifo {row['failed_fifo']} of {row['seeds']}"
        )
    capacity = capacity_question(args.seeds)
    print(
        f"\nplanning with link capacity (item 4): aware plan vs aware + dwell, {args.seeds} seeds"
    )
    print(f"{'mission':<18} {'plan':<7} {'steps':>5} {'length mean':>12} {'staleness mean':>15}")
    for row in capacity:
        for name in ("aware", "dwell"):
            print(
                f"{row['mission']:<18} {name:<7} {row[f'plan_steps_{name}']:>5} "
                f"{row[f'length_{name}']['mean']:>12} {row[f'staleness_{name}']['mean']:>15}"
            )
    paper = paper_cost()
    print("\npaper mission (relay_failure), replanning agents")
    print(
        f"ideal {paper['ideal_s']} s, unreliable (loss 5%-40%, bandwidth 2, size 2) "
        f"{paper['unreliable_s']} s, ratio {paper['ratio']}; CPU {paper['ideal_cpu_s']} s / "
        f"{paper['unreliable_cpu_s']} s; lengths "
        f"{paper['ideal_length']} / {paper['unreliable_length']}"
    )
    out = ROOT / "bench" / "results" / "network.json"
    out.write_text(
        json.dumps(
            {"step": steps, "priority": rows, "capacity": capacity, "paper": paper},
            indent=2,
            sort_keys=True,
        )
        + "\n",
        encoding="utf-8",
    )
    print(f"\nwrote {out.relative_to(ROOT)}")


if __name__ == "__main__":
    main()
