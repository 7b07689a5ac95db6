"""Explore layouts of the paper's example and report which story behaviours each shows.

The story of spec section 7 has five behaviours, in order (see
``tests/runtime/test_relay_failure.py``, which tests the bundled mission):

1. ``bridge``   -- the plan has u1 visit two targets while u2 is in radio contact
                   with it, both out of the base's contact;
2. ``carry``    -- then u2 brings those pictures into the relays' reach while u1
                   flies to the last target, where u2 meets it (bridging it home);
3. ``u2``       -- after r5-r7 fail, u2 notices the lost contact with the base,
                   explains it by exactly break(r5), break(r6), break(r7), replans;
4. ``u1``       -- later, u1 at the meeting point explains u2's absence by
                   aborted(u2) alone and replans;
5. ``meet``     -- later still the two meet unexpectedly and the mission succeeds
                   with r5-r7 down.

A layout is the spec's sketch with some of its numbers replaced (``--set``); the
script writes the mission to a temporary file, plans it (aware), checks the
plan behaviours (fast) and, when they hold, simulates it and checks the rest::

    python bench/tune_relay_failure.py                      # the bundled mission
    python bench/tune_relay_failure.py --sketch             # the spec's sketch
    python bench/tune_relay_failure.py --sketch --set t1=12,21 --set fail=9
    python bench/tune_relay_failure.py --search 40 --seed 1 # random layouts near the sketch

It only reads the code under test; it never edits the bundled mission.
"""

from __future__ import annotations

import argparse
import random
import sys
import tempfile
import time
from collections.abc import Mapping
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from uavdsl.checks.api import load_checked  # noqa: E402
from uavdsl.diagnostics import MissionError  # noqa: E402
from uavdsl.model import Mission, Point, squared_distance  # noqa: E402
from uavdsl.plan import Plan  # noqa: E402
from uavdsl.runtime.report import SimulationReport  # noqa: E402
from uavdsl.runtime.simulation import simulate  # noqa: E402
from uavdsl.solve.planner import NoPlan, plan_mission  # noqa: E402
from uavdsl.world import evaluate  # noqa: E402

SKETCH: dict[str, object] = {
    "hb": (0, 0),
    "r1": (0, 6),
    "r2": (6, 0),
    "r3": (6, 6),
    "r4": (3, 12),
    "r5": (9, 12),
    "r6": (12, 9),
    "r7": (6, 15),
    "t1": (12, 21),
    "t2": (18, 21),
    "t3": (21, 15),
    "fail": 6,
    "horizon": 40,
    "size": 21,
    "sensing": 3,
}

FAILING = ("r5", "r6", "r7")


def mission_text(layout: Mapping[str, object]) -> str:
    """The mission file of ``layout`` (the sketch's statements, numbers from ``layout``)."""

    def at(name: str) -> str:
        x, y = layout[name]  # type: ignore[misc]
        return f"({x}, {y})"

    size = layout["size"]
    lines = [
        "mission relay_failure",
        "radio range 7",
        "move range 3",
        f"sensing range {layout['sensing']}",
        f"horizon {layout['horizon']}",
        f"base hb at {at('hb')}",
        *(f"relay r{i} at {at(f'r{i}')}" for i in range(1, 8)),
        *(f"target t{i} at {at(f't{i}')}" for i in range(1, 4)),
        f"waypoints from (0, 0) to ({size}, {size}) step 3",
        "uav u1 at hb",
        "uav u2 at hb",
        f"at step {layout['fail']}: fail r5, r6, r7",
    ]
    return "\n".join(lines) + "\n"


def _first_visits(mission: Mission, path: tuple[Point, ...]) -> dict[str, int]:
    visits: dict[str, int] = {}
    for step, p in enumerate(path):
        for t, q in mission.position.items():
            if t in mission.targets and q == p and t not in visits:
                visits[t] = step
    return visits


def plan_behaviours(mission: Mission, plan: Plan) -> dict[str, object]:
    """The plan's side of the story: ``bridge`` and ``carry``, with the steps that matter."""
    paths = {u: tuple(plan.paths[u]) for u in mission.uavs}
    ev = evaluate(mission, paths, "aware")
    base = mission.base

    def group(step: int, node: str) -> frozenset[str]:
        state = ev.states[min(step, len(ev.states) - 1)]
        return next(g for g in state.groups if node in g)

    out: dict[str, object] = {"length": plan.metrics.length, "staleness": plan.metrics.staleness}
    visits = _first_visits(mission, paths["u1"])
    out["u1_visits"] = visits
    if len(visits) != len(mission.targets):
        return out
    order = sorted(visits, key=visits.__getitem__)
    first, second, last = order
    bridged = all(
        "u2" in group(visits[t], "u1") and base not in group(visits[t], "u1")
        for t in (first, second)
    )
    out["bridge"] = bridged
    taken_last = visits[last]
    back = next(
        (
            s
            for s in range(visits[second] + 1, taken_last + 1)
            if base in group(s, "u2") and base not in group(s, "u1")
        ),
        None,
    )
    received = {t: m.received for t, m in plan.metrics.targets.items()}
    out["back_at"] = back
    out["meet_at"] = taken_last
    out["carry"] = (
        back is not None
        and received[first] == back
        and received[second] == back
        and received[last] == taken_last
        and "u2" in group(taken_last, "u1")
        and base in group(taken_last, "u1")
    )
    out["order"] = order
    return out


def _south(path: tuple[Point, ...]) -> bool:
    return len(path) > 1 and path[1][1] < path[0][1]


def story_behaviours(report: SimulationReport) -> dict[str, object]:
    """The simulation's side of the story: ``u2``, ``u1`` and ``meet``."""
    out: dict[str, object] = {}
    a1, a2 = report.agents["u1"], report.agents["u2"]
    e2 = a2.explanations[0] if a2.explanations else None
    out["u2_first"] = None if e2 is None else (e2.step, e2.hypotheses)
    u2_ok = (
        e2 is not None
        and set(e2.hypotheses) == {f"break({r})" for r in FAILING}
        and f"obs(in_contact(u2,{report.mission.base}),false,{e2.step})" in e2.unexpected
        and any(p.step == e2.step and _south(p.path) for p in a2.plans)
    )
    out["u2"] = u2_ok
    e1 = a1.explanations[0] if a1.explanations else None
    out["u1_first"] = None if e1 is None else (e1.step, e1.hypotheses)
    u1_ok = (
        e1 is not None
        and e2 is not None
        and e1.step > e2.step
        and e1.hypotheses == ("aborted(u2)",)
        and any(p.step == e1.step and _south(p.path) for p in a1.plans)
    )
    out["u1"] = u1_ok
    met = {"obs(in_contact(u1,u2),true,", "obs(in_contact(u2,u1),true,"}
    meetings = [
        e.step
        for a in (a1, a2)
        for e in a.explanations
        if any(o.startswith(m) for o in e.unexpected for m in met)
    ]
    out["meetings"] = meetings
    out["meet"] = (
        u1_ok
        and any(m > e1.step for m in meetings)  # type: ignore[union-attr]
        and report.success
        and set(FAILING) <= report.steps[-1].down
    )
    out["length"] = report.metrics.length
    return out


def _load(layout: Mapping[str, object]) -> Mission | None:
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "relay_failure.mission"
        path.write_text(mission_text(layout))
        try:
            return load_checked(path)
        except MissionError:
            return None


def _fail_steps(mission: Mission, plan: Plan, found: Mapping[str, object]) -> list[int]:
    """Steps at which u2, in the plan, is in range of r5, r6, r7 and of no other fixed node."""
    fixed = (mission.base, *mission.relays)
    r2 = mission.radio_range**2
    back, meet = found["back_at"], found["meet_at"]
    out = []
    for s in range(back, meet + 1):  # type: ignore[call-overload]
        p = plan.paths["u2"][min(s, len(plan.paths["u2"]) - 1)]
        near = {n for n in fixed if squared_distance(p, mission.position[n]) <= r2}
        if near == set(FAILING):
            out.append(s)
    return out


def run(layout: Mapping[str, object], *, simulate_too: bool = True) -> dict[str, object]:
    """Plan (and simulate) ``layout``; every behaviour's verdict and the steps behind it.

    With ``fail`` set to ``"auto"`` the failure step is the first at which u2, in
    the plan, is within range of r5, r6 and r7 and of no other fixed radio node.
    """
    auto = layout.get("fail") == "auto"
    mission = _load(dict(layout) | ({"fail": 1} if auto else {}))
    if mission is None:
        return {"error": "invalid layout"}
    t0 = time.perf_counter()
    try:
        plan = plan_mission(mission, "aware", time_limit=30).plan
    except NoPlan:
        return {"error": "no plan"}
    out = plan_behaviours(mission, plan)
    out["plan_s"] = round(time.perf_counter() - t0, 2)
    if not (out.get("bridge") and out.get("carry")):
        return out
    if auto:
        steps = _fail_steps(mission, plan, out)
        if not steps:
            return out | {"error": "u2 never in range of exactly r5-r7"}
        out["fail"] = steps[0]
        mission = _load(dict(layout) | {"fail": steps[0]})
        assert mission is not None
    if simulate_too:
        t0 = time.perf_counter()
        out |= story_behaviours(simulate(mission, plan))
        out["simulate_s"] = round(time.perf_counter() - t0, 2)
    return out


def run_mission(mission: Mission) -> dict[str, object]:
    """Plan and simulate a mission as it is (the bundled one)."""
    plan = plan_mission(mission, "aware", time_limit=30).plan
    out = plan_behaviours(mission, plan)
    return out | story_behaviours(simulate(mission, plan))


BEHAVIOURS = ("bridge", "carry", "u2", "u1", "meet")


def score(result: Mapping[str, object]) -> int:
    """How many behaviours hold, counted in the story's order (a later one needs the earlier)."""
    n = 0
    for b in BEHAVIOURS:
        if not result.get(b):
            break
        n += 1
    return n


def _parse_set(items: list[str]) -> dict[str, object]:
    out: dict[str, object] = {}
    for item in items:
        key, _, value = item.partition("=")
        if value == "auto":
            out[key] = value
            continue
        nums = tuple(int(v) for v in value.split(","))
        out[key] = nums if len(nums) == 2 else nums[0]
    return out


def _covered(p: Point, nodes: Mapping[str, Point]) -> set[str]:
    return {n for n, q in nodes.items() if squared_distance(p, q) <= 49}


def _plausible(layout: Mapping[str, object]) -> bool:
    """Geometric preconditions of the story, checked before planning (radio range 7).

    The relays form one network with the base; some location is in range of
    exactly r5, r6, r7 among the fixed nodes; t1 and t2 are beyond one bridge of
    the network's coverage, t3 within one bridge of it but not of what remains
    once r5-r7 fail.
    """
    size = int(layout["size"])  # type: ignore[call-overload]
    grid = [(x, y) for x in range(0, size + 1, 3) for y in range(0, size + 1, 3)]
    fixed = {n: layout[n] for n in ("hb", *(f"r{i}" for i in range(1, 8)))}
    reached, todo = {"hb"}, ["hb"]
    while todo:
        n = todo.pop()
        for m, q in fixed.items():
            if m not in reached and squared_distance(fixed[n], q) <= 49:  # type: ignore[arg-type]
                reached.add(m)
                todo.append(m)
    if len(reached) != len(fixed):
        return False
    if not any(_covered(p, fixed) == set(FAILING) for p in grid):  # type: ignore[arg-type]
        return False
    south = {n: q for n, q in fixed.items() if n not in FAILING}
    cover = [p for p in grid if _covered(p, fixed)]  # type: ignore[arg-type]
    rest = [p for p in grid if _covered(p, south)]  # type: ignore[arg-type]

    def one_bridge(t: Point, area: list[Point]) -> bool:
        return any(squared_distance(t, p) <= 49 for p in area)

    t1, t2, t3 = (layout[t] for t in ("t1", "t2", "t3"))
    if any(_covered(t, fixed) for t in (t1, t2, t3)):  # type: ignore[arg-type]
        return False
    return (
        not one_bridge(t1, cover)  # type: ignore[arg-type]
        and not one_bridge(t2, cover)  # type: ignore[arg-type]
        and one_bridge(t3, cover)  # type: ignore[arg-type]
        and not one_bridge(t3, rest)  # type: ignore[arg-type]
    )


def _random_layout(rng: random.Random) -> dict[str, object]:
    """Relays r4-r7 and the targets placed at random until the layout is plausible."""
    while True:
        layout = dict(SKETCH)
        size = rng.choice((21, 24))
        grid = [(x, y) for x in range(0, size + 1, 3) for y in range(0, size + 1, 3)]
        layout["size"] = size
        for r in ("r4", *FAILING):
            layout[r] = rng.choice([p for p in grid if 6 <= p[0] + p[1] <= size])
        layout["t1"], layout["t2"], layout["t3"] = rng.sample(grid, 3)
        layout["fail"] = "auto"
        layout["horizon"] = 30
        if _plausible(layout):
            return layout


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sketch", action="store_true", help="start from the spec's sketch")
    parser.add_argument("--set", action="append", default=[], help="name=x,y or name=n")
    parser.add_argument("--search", type=int, default=0, help="try N random layouts")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    if args.search:
        rng = random.Random(args.seed)
        for _ in range(args.search):
            layout = _random_layout(rng)
            result = run(layout)
            if score(result) >= 2:
                print(score(result), layout, result, flush=True)
        return
    if args.sketch or args.set:
        layout = dict(SKETCH) | _parse_set(args.set)
        print(mission_text(layout))
        result = run(layout)
    else:
        result = run_mission(load_checked(ROOT / "missions" / "relay_failure.mission"))
    for key, value in result.items():
        print(f"{key}: {value}")
    print(f"story behaviours shown, in order: {score(result)} of {len(BEHAVIOURS)}")


if __name__ == "__main__":
    main()
