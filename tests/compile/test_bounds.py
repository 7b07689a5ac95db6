"""The compiler's length lower bounds: never above the exhaustive optimum, and doing real work."""

from __future__ import annotations

from dataclasses import replace

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from tests.solve.test_optimality import random_tiny_missions
from tests.support.exhaustive import best_metrics
from tests.support.missions import line_mission, tiny_mission
from uavdsl.compile import STRATEGIES
from uavdsl.compile.bounds import length_lower_bound
from uavdsl.model import Mission
from uavdsl.solve import plan_mission


def _optimal_length(mission: Mission, strategy: str) -> int | None:
    best = best_metrics(mission, model=strategy, objectives=("length", "staleness"))
    return None if best is None else best[0]


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(random_tiny_missions(max_targets=3, horizon=7), st.sampled_from(STRATEGIES))
def test_bound_never_exceeds_the_exhaustive_optimum(mission: Mission, strategy: str) -> None:
    bound = length_lower_bound(mission, strategy)
    optimum = _optimal_length(mission, strategy)
    if bound is None:
        assert optimum is None, "the bound claims no plan exists, but one does"
    elif optimum is not None:
        assert bound <= optimum


def _both_sides(uavs: tuple[str, ...]) -> Mission:
    """Targets on both sides of the base (and a third beyond one of them)."""
    return tiny_mission(
        targets={"t1": (-2, 0), "t2": (2, 0), "t3": (3, 0)},
        uavs={u: "hb" for u in uavs},
        locations=[(x, 0) for x in range(-2, 4)],
        radio_range=1,
        move_range=1,
        horizon=12,
    )


@pytest.mark.parametrize(
    ("strategy", "uavs", "expected"),
    [
        # one UAV: the pigeonhole pair t1, t3 costs 2 + 5 ...
        ("optimistic", ("u1",), 7),
        # ... then back into contact (x = 1): + 2
        ("aware", ("u1",), 9),
        # ... or flown home: + 3
        ("unaware", ("u1",), 10),
        # two UAVs, three targets: two of them share a UAV, cheapest t2 + t3 = 3
        ("optimistic", ("u1", "u2"), 3),
        ("unaware", ("u1", "u2"), 6),
    ],
)
def test_pigeonhole_bound_is_exact_on_a_line(strategy: str, uavs: tuple, expected: int) -> None:
    mission = _both_sides(uavs)
    # Per target alone the bound is 3 (6 flown home); with one UAV the pair binds.
    assert length_lower_bound(mission, strategy) == expected
    assert _optimal_length(mission, strategy) == expected


def test_single_uav_must_fly_back_into_contact() -> None:
    # lint's delivery bound, reused: out to x = 4 (step 4), back to x = 1 (step 7)
    mission = line_mission(4, targets={"t1": 4}, horizon=9)
    assert length_lower_bound(mission, "aware") == 7
    assert plan_mission(mission, "aware").plan.metrics.length == 7


def test_undeliverable_picture_means_no_bound() -> None:
    # radio range 1 and the base's only neighbour removed: nothing reaches the base
    mission = replace(line_mission(3, targets={"t1": 3}), nofly=frozenset({((0, 0), (1, 0))}))
    assert length_lower_bound(mission, "aware") is None
    assert length_lower_bound(mission, "optimistic") is None  # t1 cannot even be reached
