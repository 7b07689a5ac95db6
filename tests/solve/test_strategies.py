"""Each strategy's characteristic plan (docs/world-model.md), on a mission crafted for it.

The mission: a line of locations one move apart, the base at x = 0, a target
at x = 4, radio range 2. Executed in the real world, the aware plan works, the
unaware plan works but slowly, the optimistic plan fails.
"""

from __future__ import annotations

from tests.support.missions import line_mission
from uavdsl.model import squared_distance
from uavdsl.solve import plan_mission
from uavdsl.world import evaluate


def _line(uavs: tuple[str, ...] = ("u1", "u2")):
    return line_mission(4, targets={"t1": 4}, uavs=uavs, radio_range=2, horizon=10)


def test_aware_plan_uses_a_uav_as_radio_bridge() -> None:
    mission = _line()
    plan = plan_mission(mission, "aware").plan
    # One UAV photographs t1 at step 4 while the other stands between it and the
    # base, so the picture is at the base at once: shorter than flying it back.
    assert plan.metrics.length == 4
    assert plan.metrics.staleness == 0
    taker = next(u for u in mission.uavs if plan.location(u, 4) == (4, 0))
    bridge = next(u for u in mission.uavs if u != taker)
    assert squared_distance(plan.location(bridge, 4), (0, 0)) <= 4
    assert squared_distance(plan.location(bridge, 4), (4, 0)) <= 4
    assert evaluate(mission, plan.paths, model="aware").metrics == plan.metrics


def test_aware_plan_with_one_uav_carries_the_picture_into_range() -> None:
    plan = plan_mission(_line(("u1",)), "aware").plan
    assert plan.location("u1", plan.metrics.length) == (2, 0)
    assert (plan.metrics.length, plan.metrics.staleness) == (6, 2)


def test_unaware_plan_flies_home() -> None:
    mission = _line()
    plan = plan_mission(mission, "unaware").plan
    # No radio in this model: the picture reaches the base only at its location.
    assert plan.metrics.length == 8
    assert any(plan.location(u, 8) == (0, 0) for u in mission.uavs)
    real = evaluate(mission, plan.paths, model="aware").metrics
    assert real.success and real.length <= plan.metrics.length


def test_optimistic_plan_never_returns() -> None:
    mission = _line(("u1",))
    plan = plan_mission(mission, "optimistic").plan
    # The network is assumed to be everywhere: the plan ends at the target ...
    assert plan.metrics.length == 4
    assert plan.metrics.staleness == 0
    assert plan.paths["u1"][-1] == (4, 0)
    # ... and in the real world the picture never gets home.
    real = evaluate(mission, plan.paths, model="aware").metrics
    assert not real.success
