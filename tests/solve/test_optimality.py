"""The ASP planner is optimal: it matches the exhaustive search on tiny missions.

Every mission, strategy and objective order is compared with
``tests.support.exhaustive.best_metrics``, and every plan is re-checked by the
world model (``uavdsl.world.check_plan``): legal moves, and metrics that the
plain-Python model recomputes exactly under the plan's strategy.
"""

from __future__ import annotations

from dataclasses import replace

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from tests.support.exhaustive import best_metrics
from tests.support.missions import line_mission, tiny_mission
from uavdsl.compile import STRATEGIES
from uavdsl.model import Mission
from uavdsl.plan import Plan
from uavdsl.solve import NoPlan, plan_mission
from uavdsl.world import check_plan

ORDERS = (("length", "staleness"), ("staleness", "length"))


def assert_checked(mission: Mission, plan: Plan) -> None:
    """The world model accepts the plan and recomputes exactly the predicted metrics.

    Only an ``aware`` plan must also succeed in the real world; the others may
    fail there (P202), which is the point of comparing strategies.
    """
    check = check_plan(mission, plan)
    allowed = set() if plan.strategy == "aware" else {"P202"}
    assert [p for p in check.problems if p.code not in allowed] == []
    assert check.predicted == plan.metrics


def _missions() -> dict[str, Mission]:
    return {
        # a relay next to the base, a target at the end of a line: bridge or carry
        "line_relay": line_mission(4, targets={"t1": 4}, relays={"r1": 1}, uavs=("u1", "u2")),
        # one UAV, two targets on both sides of the base
        "two_sides": tiny_mission(
            targets={"t1": (2, 0), "t2": (-2, 0)},
            uavs={"u1": "hb"},
            locations=[(1, 0), (-1, 0)],
            radio_range=1,
            move_range=1,
            horizon=8,
        ),
        # a small 2D grid, a relay, UAVs starting apart
        "grid": tiny_mission(
            targets={"t1": (2, 2), "t2": (0, 2)},
            uavs={"u1": "hb", "u2": (2, 0)},
            relays={"r1": (1, 0)},
            locations=[(x, y) for x in range(3) for y in range(3) if (x, y) != (1, 1)],
            radio_range=1,
            move_range=1,
            horizon=6,
        ),
        # staleness 0 is possible only by waiting for a bridge, which costs length
        "wait_for_bridge": tiny_mission(
            targets={"t1": (3, 0), "t2": (0, 2)},
            uavs={"u1": "hb", "u2": "hb"},
            locations=[(1, 0), (2, 0), (0, 1)],
            radio_range=1,
            move_range=1,
            horizon=7,
        ),
        # a nofly pair and a link change the neighbour graph
        "link_nofly": tiny_mission(
            targets={"t1": (2, 0)},
            uavs={"u1": "hb"},
            locations=[(1, 0), (0, 1), (0, 2)],
            radio_range=1,
            move_range=1,
            links=[((0, 2), (2, 0))],
            nofly=[((1, 0), (2, 0))],
            horizon=6,
        ),
    }


MISSIONS = _missions()


@pytest.mark.parametrize("order", ORDERS, ids=lambda o: o[0] + "_first")
@pytest.mark.parametrize("strategy", STRATEGIES)
@pytest.mark.parametrize("name", sorted(MISSIONS))
def test_planner_matches_exhaustive_optimum(name: str, strategy: str, order: tuple) -> None:
    mission = replace(MISSIONS[name], objectives=order)
    expected = best_metrics(mission, model=strategy, objectives=order)
    assert expected is not None, "the test missions are all solvable"
    result = plan_mission(mission, strategy)
    metrics = result.plan.metrics
    value = (metrics.length, metrics.staleness)
    if order[0] == "staleness":
        value = value[::-1]
    assert value == expected
    assert result.plan.optimal
    assert_checked(mission, result.plan)


def test_objective_order_matters_on_the_bridge_mission() -> None:
    # Guards the test set itself: one mission where the two orders disagree.
    mission = MISSIONS["wait_for_bridge"]
    by_length = best_metrics(mission, model="aware", objectives=ORDERS[0])
    by_staleness = best_metrics(mission, model="aware", objectives=ORDERS[1])
    assert by_length is not None and by_staleness is not None
    assert by_length != by_staleness[::-1]


@st.composite
def random_tiny_missions(draw: st.DrawFn, max_targets: int = 2, horizon: int = 5) -> Mission:
    """Tiny random missions on a 3x3 grid: the shapes nobody thought of (also test_bounds)."""
    cells = [(x, y) for x in range(3) for y in range(3) if (x, y) != (0, 0)]
    chosen = draw(st.lists(st.sampled_from(cells), min_size=2, max_size=5, unique=True))
    n_targets = draw(st.integers(1, min(max_targets, len(chosen) - 1)))
    targets = {f"t{i}": p for i, p in enumerate(chosen[:n_targets])}
    rest = chosen[n_targets:]
    relays = {"r1": rest[0]} if draw(st.booleans()) else {}
    n_uavs = draw(st.integers(1, 2))
    starts = [(0, 0), *rest]
    uavs = {f"u{i}": draw(st.sampled_from(starts)) for i in range(n_uavs)}
    return tiny_mission(
        targets=targets,
        uavs=uavs,
        relays=relays,
        locations=chosen,
        radio_range=draw(st.integers(1, 2)),
        move_range=draw(st.integers(1, 2)),
        horizon=horizon,
        objectives=draw(st.sampled_from(ORDERS)),
    )


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(random_tiny_missions(), st.sampled_from(STRATEGIES))
def test_planner_matches_exhaustive_on_random_tiny_missions(
    mission: Mission, strategy: str
) -> None:
    expected = best_metrics(mission, model=strategy)
    if expected is None:
        with pytest.raises(NoPlan, match="no plan reaches the goal within horizon 5"):
            plan_mission(mission, strategy)
        return
    result = plan_mission(mission, strategy)
    metrics = result.plan.metrics
    value = (metrics.length, metrics.staleness)
    assert (value if mission.objectives[0] == "length" else value[::-1]) == expected
    assert result.plan.optimal
    assert_checked(mission, result.plan)


def test_a_better_first_level_is_found_when_the_second_cannot_improve() -> None:
    # Staleness first, one UAV, no sharing (unaware): the shortest plan (3
    # steps) has staleness 3; flying t0 home before fetching t1 takes 4 steps
    # for staleness 2. The driver then asks the solver for "better than 3/3";
    # clasp's branch-and-bound used to read that bound's second level (length
    # at most 2, below the 3 steps every plan has) as unsatisfiable, and 3/3
    # was reported proven (planning.lp, the scored external).
    mission = tiny_mission(
        targets={"t0": (0, 1), "t1": (0, 2)},
        uavs={"u0": (0, 0)},
        relays={},
        locations=[(0, 1), (0, 2), (1, 0)],
        radio_range=1,
        move_range=2,
        horizon=5,
        objectives=("staleness", "length"),
    )
    assert best_metrics(mission, model="unaware") == (2, 4)
    result = plan_mission(mission, "unaware")
    assert (result.plan.metrics.staleness, result.plan.metrics.length) == (2, 4)
    assert result.plan.optimal
    assert_checked(mission, result.plan)


# The anytime path: the proof search gives up at once (no conflicts), so the
# greedy plan and the neighbourhood search run first, under budgets that stop
# them at every stage. Whatever comes back is a real plan, never better than
# the exhaustive optimum, and every level it claims proven is the optimum's.
ANYTIME_BUDGETS = (0, 1, 50, 500, None)


@pytest.mark.parametrize("order", ORDERS, ids=lambda o: o[0] + "_first")
@pytest.mark.parametrize("strategy", STRATEGIES)
@pytest.mark.parametrize("name", sorted(MISSIONS))
def test_anytime_path_never_claims_a_proof_it_does_not_have(
    name: str, strategy: str, order: tuple, monkeypatch: pytest.MonkeyPatch
) -> None:
    from uavdsl.solve import planner

    monkeypatch.setattr(planner, "PROBE_CONFLICTS", 0)
    mission = replace(MISSIONS[name], objectives=order)
    expected = best_metrics(mission, model=strategy, objectives=order)
    assert expected is not None
    for budget in ANYTIME_BUDGETS:
        result = plan_mission(mission, strategy, budget=budget)
        metrics = result.plan.metrics
        value = (metrics.length, metrics.staleness)
        if order[0] == "staleness":
            value = value[::-1]
        assert value >= expected, (budget, value, expected)
        proven = result.plan.proven or ()
        assert proven == tuple(order[: len(proven)])
        assert value[: len(proven)] == expected[: len(proven)], (budget, proven)
        assert result.plan.optimal == (len(proven) == len(order))
        assert_checked(mission, result.plan)
    # With no budget the anytime path still ends in the proven optimum.
    assert result.plan.optimal and value == expected
