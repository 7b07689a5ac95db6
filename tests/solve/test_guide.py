"""The greedy first plan and the guided solve: legal plans, never a different optimum.

``uavdsl.solve.greedy.greedy_plan`` builds a plan without a solver; the
planner uses it (length first) when a horizon's search finds neither a plan
nor a refutation within ``PROBE_CONFLICTS`` conflicts. Here the probe is
forced (0 conflicts) so the guided path runs on tiny missions, whose optimum
the exhaustive search knows.
"""

from __future__ import annotations

from dataclasses import replace

import pytest

from tests.solve.test_optimality import MISSIONS, assert_checked
from tests.support.exhaustive import best_metrics
from uavdsl.compile import STRATEGIES
from uavdsl.plan import Plan
from uavdsl.solve import greedy, plan_mission, planner
from uavdsl.solve.greedy import greedy_plan
from uavdsl.world import check_plan, evaluate

LENGTH_FIRST = ("length", "staleness")


@pytest.mark.parametrize("strategy", STRATEGIES)
@pytest.mark.parametrize("name", sorted(MISSIONS))
def test_greedy_plan_is_legal_and_measured_exactly(name: str, strategy: str) -> None:
    mission = MISSIONS[name]
    first = greedy_plan(mission, strategy)
    assert first is not None, "every test mission has a plan"
    metrics = evaluate(mission, first.paths, strategy).metrics
    assert (metrics.length, metrics.staleness) == (first.length, first.staleness)
    plan = Plan(
        mission=mission.name,
        strategy=strategy,
        optimal=False,
        paths=dict(first.paths),
        metrics=metrics,
        objectives=mission.objectives,
    )
    assert_checked(mission, plan)
    # It is a plan, so never better than the optimum.
    best = best_metrics(mission, model=strategy, objectives=LENGTH_FIRST)
    assert best is not None and (first.length, first.staleness) >= best


def test_greedy_plan_without_targets_is_none() -> None:
    mission = replace(MISSIONS["grid"], targets=())
    assert greedy_plan(mission) is None


@pytest.fixture
def forced_probe(monkeypatch: pytest.MonkeyPatch) -> list[int]:
    """Every probe gives up at once; records the lengths of the greedy plans seeded."""
    calls: list[int] = []
    seed = planner._seed

    def spy(*args, **kwargs):  # type: ignore[no-untyped-def]
        found = seed(*args, **kwargs)
        calls.append(args[2])
        return found

    monkeypatch.setattr(planner, "PROBE_CONFLICTS", 0)
    monkeypatch.setattr(planner, "_seed", spy)
    return calls


@pytest.mark.parametrize("strategy", STRATEGIES)
@pytest.mark.parametrize("name", sorted(MISSIONS))
def test_guided_search_keeps_the_exhaustive_optimum(
    name: str, strategy: str, forced_probe: list[int]
) -> None:
    mission = replace(MISSIONS[name], objectives=LENGTH_FIRST)
    expected = best_metrics(mission, model=strategy, objectives=LENGTH_FIRST)
    result = plan_mission(mission, strategy)
    assert (result.plan.metrics.length, result.plan.metrics.staleness) == expected
    assert result.plan.optimal
    assert_checked(mission, result.plan)


def test_a_bridge_shortens_the_greedy_plan() -> None:
    # line_relay (aware): the tours alone take 6 steps; with one UAV parked at
    # the edge of the relays' range as a bridge, the greedy plan is the optimum.
    mission = replace(MISSIONS["line_relay"], objectives=LENGTH_FIRST)
    tours = greedy_plan(mission, "aware", bridges=False)
    assert tours is not None and tours.length == 6
    bridged = greedy_plan(mission, "aware")
    assert bridged is not None and bridged.length == 5
    assert (bridged.length, bridged.staleness) == best_metrics(
        mission, model="aware", objectives=LENGTH_FIRST
    )
    assert evaluate(mission, bridged.paths, "aware").metrics.length == 5


@pytest.fixture
def tours_only(monkeypatch: pytest.MonkeyPatch) -> None:
    """The greedy plan without bridges: a first plan above the optimum, to guide from."""
    monkeypatch.setattr(greedy, "_bridged", lambda *args, **kwargs: [])


@pytest.mark.usefixtures("tours_only")
def test_the_guided_path_runs_and_stays_deterministic(forced_probe: list[int]) -> None:
    # line_relay (aware): the bound is 4, the greedy tour takes 6 steps, the
    # optimum 5. The probe gives up at horizon 4, the guided solve finds a plan
    # at 6, then the search goes on and proves the shorter optimum at 5.
    mission = replace(MISSIONS["line_relay"], objectives=LENGTH_FIRST)
    assert greedy_plan(mission, "aware").length == 6  # type: ignore[union-attr]
    first = plan_mission(mission, "aware")
    assert forced_probe == [6]
    assert first.plan.metrics.length == 5 and first.plan.optimal
    second = plan_mission(mission, "aware")
    assert first.plan.to_dict() == second.plan.to_dict()
    assert check_plan(mission, first.plan).valid


@pytest.mark.usefixtures("tours_only")
def test_guided_path_under_a_time_limit_still_proves_the_optimum(forced_probe: list[int]) -> None:
    # Same mission with a generous time limit: the guided solve takes the
    # deadline branch (improve for a share of the time left, or finish first).
    mission = replace(MISSIONS["line_relay"], objectives=LENGTH_FIRST)
    result = plan_mission(mission, "aware", time_limit=60.0)
    assert forced_probe == [6]
    assert result.plan.optimal and not result.stats.timed_out
    assert (result.plan.metrics.length, result.plan.metrics.staleness) == (5, 1)
