"""Explore layouts of the paper's example and report which story behaviours each shows.

The paper's story (docs/agents.md) has five behaviours, in order (the bundled mission's
are tested in ``tests/runtime/test_relay_failure.py``; here they are checked in
the same spirit, compactly, to compare layouts). ``u1`` is the UAV that the plan
sends to the targets (the planner decides which of the two twins that is) and
``u2`` the other:

1. ``bridge`` -- the plan has u1 take two targets at consecutive steps while u2
                 is in radio contact with it, the second out of the base's contact;
2. ``carry``  -- then u2 brings the pictures still pending into the relays' reach
                 while u1 flies to the last target, where u2 bridges it home the
                 step it is taken;
3. ``u2``     -- after r5-r7 fail, u2 notices the lost contact with the base,
                 explains it by exactly break(r5), break(r6), break(r7) and
                 replans, its next move going south;
4. ``u1``     -- later, u1 at the last target explains u2's absence by
                 aborted(u2) alone and replans, its next move going south;
5. ``meet``   -- later still the two are in contact again, unexpectedly for both,
                 and the mission succeeds with r5-r7 down.

A layout is a dict of numbers (``SKETCH``: the paper's sketch; ``PAPER``: the
bundled mission); ``--set`` replaces some of them. The script writes the mission
to a temporary file, plans it (aware), checks the plan behaviours (fast) and,
when they hold, simulates it and checks the rest::

    python bench/tune_relay_failure.py                       # the bundled mission file
    python bench/tune_relay_failure.py --paper --set sensing=3      # one change to it
    python bench/tune_relay_failure.py --paper --optimize length,staleness
    python bench/tune_relay_failure.py --sketch --optimize staleness,length --set fail=auto
    python bench/tune_relay_failure.py --sketch --set lattice=0,0,18,27/9,21,18,30
    python bench/tune_relay_failure.py --search 40 --seed 1 --optimize staleness,length

``fail=auto`` fails r5-r7 at the first step at which the plan has u2 within
range of exactly those three fixed nodes. ``lattice`` is one or more rectangles
``x0,y0,x1,y1`` joined by ``/`` (step 3). It only reads the code under test; it
never edits the bundled mission.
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

from uavdsl.checks.files import load_checked  # noqa: E402
from uavdsl.diagnostics import MissionError  # noqa: E402
from uavdsl.model import Mission, Point, squared_distance  # noqa: E402
from uavdsl.plan import Plan  # noqa: E402
from uavdsl.runtime.report import SimulationReport  # noqa: E402
from uavdsl.runtime.simulation import simulate  # noqa: E402
from uavdsl.solve.planner import NoPlan, plan_mission  # noqa: E402
from uavdsl.world import evaluate  # noqa: E402

FIXED = ("hb", *(f"r{i}" for i in range(1, 8)))
FAILING = ("r5", "r6", "r7")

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
    "lattice": ((0, 0, 21, 21),),
    "sensing": 3,
    "optimize": None,
}
"""The paper's sketch; ``optimize`` None keeps the default objectives."""

PAPER: dict[str, object] = SKETCH | {
    "r4": (9, 9),
    "r5": (12, 11),
    "r6": (17, 14),
    "r7": (7, 14),
    "t1": (12, 25),
    "t2": (12, 28),
    "t3": (18, 25),
    "fail": 15,
    "horizon": 24,
    "lattice": ((0, 0, 12, 18), (15, 9, 18, 18), (9, 21, 18, 27)),
    "sensing": 7,
    "optimize": "staleness, length",
}
"""The layout of missions/relay_failure.mission (its header says why each number)."""


def mission_text(layout: Mapping[str, object]) -> str:
    """The mission file of ``layout`` (the sketch's statements, numbers from ``layout``)."""

    def at(name: str) -> str:
        x, y = layout[name]  # type: ignore[misc]
        return f"({x}, {y})"

    lines = [
        "mission relay_failure",
        "radio range 7",
        "move range 3",
        f"sensing range {layout['sensing']}",
        f"horizon {layout['horizon']}",
        *([f"optimize {layout['optimize']}"] if layout.get("optimize") else []),
        f"base hb at {at('hb')}",
        *(f"relay r{i} at {at(f'r{i}')}" for i in range(1, 8)),
        *(f"target t{i} at {at(f't{i}')}" for i in range(1, 4)),
        *(
            f"waypoints from ({x0}, {y0}) to ({x1}, {y1}) step 3"
            for x0, y0, x1, y1 in layout["lattice"]  # type: ignore[attr-defined]
        ),
        "uav u1 at hb",
        "uav u2 at hb",
        f"at step {layout['fail']}: fail r5, r6, r7",
    ]
    return "\n".join(lines) + "\n"


def _visits(mission: Mission, path: tuple[Point, ...]) -> dict[str, int]:
    visits: dict[str, int] = {}
    for step, p in enumerate(path):
        for t in mission.targets:
            if mission.position[t] == p:
                visits.setdefault(t, step)
    return visits


def roles(mission: Mission, plan: Plan) -> tuple[str, str] | None:
    """(u1, u2): the UAV whose plan takes every target, and the other; None if neither does."""
    for u in mission.uavs:
        if len(_visits(mission, tuple(plan.paths[u]))) == len(mission.targets):
            return u, next(v for v in mission.uavs if v != u)
    return None


def plan_behaviours(mission: Mission, plan: Plan) -> dict[str, object]:
    """The plan's side of the story: ``bridge`` and ``carry``, with the steps that matter."""
    paths = {u: tuple(plan.paths[u]) for u in mission.uavs}
    ev = evaluate(mission, paths, "aware")
    base = mission.base
    out: dict[str, object] = {"length": plan.metrics.length, "staleness": plan.metrics.staleness}
    found = roles(mission, plan)
    out["roles"] = found
    if found is None:
        return out
    u1, u2 = found

    def group(step: int, node: str) -> frozenset[str]:
        state = ev.states[min(step, len(ev.states) - 1)]
        return next(g for g in state.groups if node in g)

    visits = _visits(mission, paths[u1])
    order = sorted(visits, key=visits.__getitem__)
    first, second, last = order
    out |= {"order": order, "visits": visits}
    out["bridge"] = (
        visits[second] == visits[first] + 1
        and all(u2 in group(visits[t], u1) for t in (first, second))
        and base not in group(visits[second], u1)
    )
    back = next(
        (
            s
            for s in range(visits[second] + 1, visits[last])
            if base in group(s, u2) and base not in group(s, u1)
        ),
        None,
    )
    received = {t: m.received for t, m in plan.metrics.targets.items()}
    pending = [t for t in (first, second) if received[t] != visits[t]]
    out |= {"back_at": back, "meet_at": visits[last]}
    out["carry"] = (
        back is not None
        and bool(pending)
        and all(received[t] == back for t in pending)
        and received[last] == visits[last]
        and {u2, base} <= group(visits[last], u1)
    )
    return out


def _south(path: tuple[Point, ...]) -> bool:
    return len(path) > 1 and path[1][1] < path[0][1]


def story_behaviours(report: SimulationReport, u1: str, u2: str) -> dict[str, object]:
    """The simulation's side of the story: ``u2``, ``u1`` and ``meet``."""
    out: dict[str, object] = {}
    a1, a2 = report.agents[u1], report.agents[u2]
    e2 = a2.explanations[0] if a2.explanations else None
    out["u2_first"] = None if e2 is None else (e2.step, e2.hypotheses)
    u2_ok = (
        e2 is not None
        and set(e2.hypotheses) == {f"break({r})" for r in FAILING}
        and f"obs(in_contact({u2},{report.mission.base}),false,{e2.step})" in e2.unexpected
        and any(p.step == e2.step and _south(p.path) for p in a2.plans)
    )
    out["u2"] = u2_ok
    e1 = a1.explanations[0] if a1.explanations else None
    out["u1_first"] = None if e1 is None else (e1.step, e1.hypotheses)
    u1_ok = (
        u2_ok
        and e1 is not None
        and e1.step > e2.step  # type: ignore[union-attr]
        and e1.hypotheses == (f"aborted({u2})",)
        and any(p.step == e1.step and _south(p.path) for p in a1.plans)
    )
    out["u1"] = u1_ok

    def surprised(me: str, other: str, step: int) -> bool:
        return any(
            e.step == step and any(o.startswith(f"obs(at({other},") for o in e.unexpected)
            for e in report.agents[me].explanations
        )

    meetings = [
        r.step
        for r in report.steps
        if any({u1, u2} <= set(g) for g in r.contact)
        and surprised(u1, u2, r.step)
        and surprised(u2, u1, r.step)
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


def _fail_steps(mission: Mission, plan: Plan, u2: str, found: Mapping[str, object]) -> list[int]:
    """Steps at which u2, in the plan, is in range of r5, r6, r7 and of no other fixed node."""
    fixed = (mission.base, *mission.relays)
    r2 = mission.radio_range**2
    out = []
    for s in range(found["back_at"], found["meet_at"] + 1):  # type: ignore[call-overload]
        p = plan.paths[u2][min(s, len(plan.paths[u2]) - 1)]
        near = {n for n in fixed if squared_distance(p, mission.position[n]) <= r2}
        if near == set(FAILING):
            out.append(s)
    return out


def _timed_plan(mission: Mission) -> tuple[Plan, float]:
    t0 = time.perf_counter()
    plan = plan_mission(mission, "aware", time_limit=120).plan
    return plan, round(time.perf_counter() - t0, 2)


def _simulate(mission: Mission, plan: Plan, u1: str, u2: str) -> dict[str, object]:
    t0 = time.perf_counter()
    out = story_behaviours(simulate(mission, plan), u1, u2)
    return out | {"simulate_s": round(time.perf_counter() - t0, 2)}


def run(layout: Mapping[str, object], *, simulate_too: bool = True) -> dict[str, object]:
    """Plan (and simulate) ``layout``; every behaviour's verdict and the steps behind it."""
    auto = layout.get("fail") == "auto"
    mission = _load(dict(layout) | ({"fail": 1} if auto else {}))
    if mission is None:
        return {"error": "invalid layout"}
    try:
        plan, seconds = _timed_plan(mission)
    except NoPlan:
        return {"error": "no plan"}
    out = plan_behaviours(mission, plan) | {"plan_s": seconds}
    if not (out.get("bridge") and out.get("carry")):
        return out
    u1, u2 = out["roles"]  # type: ignore[misc]
    if auto:
        steps = _fail_steps(mission, plan, u2, out)
        if not steps:
            return out | {"error": "u2 never in range of exactly r5-r7"}
        out["fail"] = steps[0]
        mission = _load(dict(layout) | {"fail": steps[0]})
        assert mission is not None
    return out | (_simulate(mission, plan, u1, u2) if simulate_too else {})


def run_mission(mission: Mission) -> dict[str, object]:
    """Plan and simulate a mission as it is (the bundled one)."""
    plan, seconds = _timed_plan(mission)
    out = plan_behaviours(mission, plan) | {"plan_s": seconds}
    if out["roles"] is None:
        return out
    return out | _simulate(mission, plan, *out["roles"])  # type: ignore[misc]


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
        if value == "auto" or key == "optimize":
            out[key] = value.replace(",", ", ")
        elif key == "lattice":
            out[key] = tuple(tuple(int(v) for v in r.split(",")) for r in value.split("/"))
        else:
            nums = tuple(int(v) for v in value.split(","))
            out[key] = nums if len(nums) == 2 else nums[0]
    return out


def _covered(p: Point, nodes: Mapping[str, Point]) -> set[str]:
    return {n for n, q in nodes.items() if squared_distance(p, q) <= 49}


def _grid(layout: Mapping[str, object]) -> list[Point]:
    return sorted(
        {
            (x, y)
            for x0, y0, x1, y1 in layout["lattice"]  # type: ignore[attr-defined]
            for x in range(x0, x1 + 1, 3)
            for y in range(y0, y1 + 1, 3)
        }
    )


def _plausible(layout: Mapping[str, object]) -> bool:
    """Geometric preconditions of the story, checked before planning (radio range 7).

    The relays form one network with the base; some location is in range of
    exactly r5, r6, r7 among the fixed nodes; t2 is beyond one bridge of the
    network's coverage, t3 within one bridge of it but not of what remains once
    r5-r7 fail; no target is covered directly.
    """
    grid = _grid(layout)
    fixed: dict[str, Point] = {n: layout[n] for n in FIXED}  # type: ignore[misc]
    reached, todo = {"hb"}, ["hb"]
    while todo:
        n = todo.pop()
        for m, q in fixed.items():
            if m not in reached and squared_distance(fixed[n], q) <= 49:
                reached.add(m)
                todo.append(m)
    if len(reached) != len(fixed) or not any(_covered(p, fixed) == set(FAILING) for p in grid):
        return False
    south = {n: q for n, q in fixed.items() if n not in FAILING}
    cover = [p for p in grid if _covered(p, fixed)]
    rest = [p for p in grid if _covered(p, south)]

    def one_bridge(t: Point, area: list[Point]) -> bool:
        return any(squared_distance(t, p) <= 49 for p in area)

    t1, t2, t3 = (layout[t] for t in ("t1", "t2", "t3"))
    if any(_covered(t, fixed) for t in (t1, t2, t3)):  # type: ignore[arg-type]
        return False
    return (
        not one_bridge(t2, cover)  # type: ignore[arg-type]
        and one_bridge(t3, cover)  # type: ignore[arg-type]
        and not one_bridge(t3, rest)  # type: ignore[arg-type]
    )


def _random_layout(rng: random.Random, optimize: str | None) -> dict[str, object]:
    """Relays r4-r7 and the targets placed at random until the layout is plausible."""
    while True:
        size = rng.choice((21, 24))
        layout = dict(SKETCH) | {"lattice": ((0, 0, size, size),), "optimize": optimize}
        grid = _grid(layout)
        for r in ("r4", *FAILING):
            layout[r] = rng.choice([p for p in grid if 6 <= p[0] + p[1] <= size])
        layout["t1"], layout["t2"], layout["t3"] = rng.sample(grid, 3)
        layout |= {"fail": "auto", "horizon": 30, "sensing": rng.choice((3, 7))}
        if _plausible(layout):
            return layout


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    start = parser.add_mutually_exclusive_group()
    start.add_argument("--sketch", action="store_true", help="start from the paper's sketch")
    start.add_argument("--paper", action="store_true", help="start from the bundled layout")
    parser.add_argument("--set", action="append", default=[], help="name=x,y or name=n")
    parser.add_argument("--optimize", help="objectives line, e.g. staleness,length")
    parser.add_argument("--search", type=int, default=0, help="try N random layouts")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    optimize = args.optimize.replace(",", ", ") if args.optimize else None
    if args.search:
        rng = random.Random(args.seed)
        for _ in range(args.search):
            layout = _random_layout(rng, optimize)
            result = run(layout)
            if score(result) >= 2:
                print(score(result), layout, result, flush=True)
        return
    if args.sketch or args.paper or args.set or optimize:
        layout = dict(SKETCH if args.sketch else PAPER) | _parse_set(args.set)
        if optimize:
            layout["optimize"] = optimize
        print(mission_text(layout))
        result = run(layout)
    else:
        result = run_mission(load_checked(ROOT / "missions" / "relay_failure.mission"))
    for key, value in result.items():
        print(f"{key}: {value}")
    print(f"story behaviours shown, in order: {score(result)} of {len(BEHAVIOURS)}")


if __name__ == "__main__":
    main()
