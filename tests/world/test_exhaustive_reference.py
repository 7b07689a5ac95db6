"""The exhaustive reference planner: hand-checked optima, and no random plan beats it."""

from __future__ import annotations

from dataclasses import replace
from itertools import product
from math import prod

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from tests.support.exhaustive import SearchTooLarge, best_metrics, best_plan
from tests.support.missions import line_mission, tiny_mission
from uavdsl.model import Mission, Point
from uavdsl.plan import Plan
from uavdsl.world.check import check_plan
from uavdsl.world.metrics import evaluate


def test_one_uav_must_fly_back_into_radio_range():
    m = line_mission(4, targets={"t1": 4}, radio_range=1)
    # Out to x=4 (step 4), back to x=1 (step 7), where the base hears it.
    assert best_metrics(m, "aware") == (7, 3)
    assert best_metrics(m, "optimistic") == (4, 0)
    assert best_metrics(m, "unaware") == (8, 4)


def test_a_second_uav_serves_as_a_bridge():
    m = line_mission(4, targets={"t1": 4}, uavs=("u1", "u2"), radio_range=2)
    result = best_plan(m)
    assert result is not None and result.value == (4, 0)
    at_4 = {u: p[4] for u, p in result.paths.items()}
    assert sorted(at_4.values()) == [(2, 0), (4, 0)]


def test_no_plan_when_the_horizon_is_too_short():
    m = line_mission(4, targets={"t1": 4}, radio_range=1, horizon=6)
    assert best_plan(m) is None
    assert best_metrics(m, "optimistic") == (4, 0)


def test_the_objective_order_changes_the_optimum():
    # Delivering t_near on the way costs length; delivering it at the end costs staleness.
    m = tiny_mission(
        targets={"t_near": (2, 0), "t_far": (4, 0)},
        uavs={"u1": "hb"},
        locations=[(x, 0) for x in range(5)],
        move_range=1,
        radio_range=1,
        horizon=10,
    )
    by_length = best_metrics(m, objectives=("length", "staleness"))
    by_staleness = best_metrics(m, objectives=("staleness", "length"))
    # Straight out and back to x=1: t_near taken 2, t_far taken 4, both received at 7.
    assert by_length == (7, (7 - 2) + (7 - 4))
    # Out to t_near and back to x=1 (received at 3), then t_far (taken 6, received 9).
    assert by_staleness == ((3 - 2) + (9 - 6), 9)


def test_the_mission_objectives_are_the_default_order():
    m = line_mission(3, targets={"t1": 3}, radio_range=1, objectives=("staleness", "length"))
    assert best_metrics(m) == best_metrics(m, objectives=("staleness", "length"))
    with pytest.raises(ValueError, match="objectives"):
        best_metrics(m, objectives=("length",))


def test_the_search_refuses_missions_that_are_too_big():
    m = tiny_mission(
        targets={"t1": (4, 4)},
        uavs={"u1": "hb", "u2": "hb", "u3": "hb"},
        locations=[(x, y) for x in range(5) for y in range(5)],
        move_range=2,
        radio_range=1,
        horizon=6,
    )
    with pytest.raises(SearchTooLarge):
        best_plan(m, max_states=500)


@st.composite
def tiny_cases(draw: st.DrawFn) -> tuple[Mission, dict[str, tuple[Point, ...]]]:
    points = sorted(
        draw(st.sets(st.tuples(st.integers(0, 4), st.integers(0, 2)), min_size=2, max_size=6))
    )
    pick = st.sampled_from(points)
    mission = tiny_mission(
        base=points[0],
        targets={f"t{i}": draw(pick) for i in range(draw(st.integers(1, 2)))},
        relays={f"r{i}": draw(pick) for i in range(draw(st.integers(0, 1)))},
        uavs={f"u{i}": draw(pick) for i in range(draw(st.integers(1, 2)))},
        locations=points,
        radio_range=draw(st.integers(1, 3)),
        move_range=draw(st.integers(1, 2)),
        horizon=draw(st.integers(2, 5)),
        objectives=draw(st.sampled_from((("length", "staleness"), ("staleness", "length")))),
    )
    paths = {}
    for u in mission.uavs:
        path = [mission.position[u]]
        for _ in range(mission.horizon):
            path.append(draw(st.sampled_from((path[-1], *mission.neighbours[path[-1]]))))
        paths[u] = tuple(path)
    return mission, paths


@settings(max_examples=40, deadline=None)
@given(tiny_cases(), st.sampled_from(("aware", "optimistic", "unaware")))
def test_no_random_plan_beats_the_exhaustive_optimum(case, model: str):
    mission, paths = case
    optimum = best_plan(mission, model)
    random = evaluate(mission, paths, model).metrics
    if optimum is None:
        assert random.length is None
        return
    # The optimal plan is a legal plan whose claimed metrics the checker confirms.
    plan = Plan(mission.name, model, True, optimum.paths, optimum.metrics, mission.objectives)
    check = check_plan(mission, plan)
    assert [p.code for p in check.problems if p.code != "P202"] == []
    if random.length is not None:
        values = {"length": random.length, "staleness": random.staleness}
        assert optimum.value <= tuple(values[o] for o in mission.objectives)


def _walks(mission: Mission, start: Point, steps: int) -> list[tuple[Point, ...]]:
    walks = [(start,)]
    for _ in range(steps):
        walks = [w + (p,) for w in walks for p in (w[-1], *mission.neighbours[w[-1]])]
    return walks


@settings(max_examples=25, deadline=None)
@given(tiny_cases(), st.sampled_from(("aware", "optimistic", "unaware")))
def test_the_search_agrees_with_trying_every_joint_plan(case, model: str):
    mission, _ = case
    for horizon in range(min(mission.horizon, 3), 0, -1):
        # Keep the brute force to a few thousand joint plans.
        mission = replace(mission, horizon=horizon)
        walks = {u: _walks(mission, mission.position[u], horizon) for u in mission.uavs}
        if prod(len(w) for w in walks.values()) <= 5000:
            break
    values = []
    for joint in product(*walks.values()):
        metrics = evaluate(mission, dict(zip(walks, joint, strict=True)), model).metrics
        if metrics.length is not None:
            found = {"length": metrics.length, "staleness": metrics.staleness}
            values.append(tuple(found[o] for o in mission.objectives))
    assert best_metrics(mission, model) == (min(values) if values else None)
