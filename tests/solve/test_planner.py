"""The planner's contract: determinism, statistics, time limits, no-plan reports, names."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from tests.support.missions import line_mission, tiny_mission
from uavdsl.checks.files import load_checked
from uavdsl.solve import NoPlan, Progress, plan_mission, planner
from uavdsl.solve.budget import Deadline
from uavdsl.world import check_plan

BUNDLED = Path(__file__).resolve().parents[2] / "missions"


def _paper(**overrides):
    """The paper's layout (relays north-east of the base, three targets beyond)."""
    relays = {"r1": (0, 6), "r2": (6, 0), "r3": (6, 6), "r4": (3, 12), "r5": (9, 12)}
    relays |= {"r6": (12, 9), "r7": (6, 15)}
    args = dict(
        targets={"t1": (12, 21), "t2": (18, 21), "t3": (21, 15)},
        relays=relays,
        uavs={"u1": "hb", "u2": "hb"},
        locations=[(x, y) for x in range(0, 22, 3) for y in range(0, 22, 3)],
        radio_range=7,
        move_range=3,
        horizon=40,
        name="relay_failure",
    )
    args.update(overrides)
    return tiny_mission(**args)


def test_same_mission_gives_the_same_plan_byte_for_byte() -> None:
    first = plan_mission(_paper(), "aware").plan
    second = plan_mission(_paper(), "aware").plan
    assert json.dumps(first.to_dict(), sort_keys=True) == json.dumps(
        second.to_dict(), sort_keys=True
    )


class _SlowClock:
    """A clock on which every reading is a second after the previous one."""

    def __init__(self) -> None:
        self.now = 0.0

    def perf_counter(self) -> float:
        self.now += 1.0
        return self.now


def test_a_slow_machine_gets_the_same_plan(monkeypatch: pytest.MonkeyPatch) -> None:
    # Without a time limit, how long grounding takes must not steer anything:
    # the order in which horizons are ground numbers the solver's variables,
    # and a clock-driven switch to one horizon per ground call once gave
    # relay_failure another plan on a loaded machine.
    mission = load_checked(str(BUNDLED / "relay_failure.mission"))
    expected = plan_mission(mission, "aware").plan.to_dict()
    monkeypatch.setattr(planner, "time", _SlowClock())
    assert plan_mission(mission, "aware").plan.to_dict() == expected


def test_paper_mission_plan_is_optimal_and_checks() -> None:
    mission = _paper()
    result = plan_mission(mission, "aware")
    assert result.plan.optimal
    assert check_plan(mission, result.plan).valid
    # Two UAVs, three targets out of the relays' reach: the aware plan needs both.
    assert result.stats.horizon == result.plan.metrics.length
    assert result.stats.atoms > 0 and result.stats.rules > 0
    # Horizons below the compiler's length bound are refuted without a solve call;
    # one call per horizon from the bound, then one for the tie-break.
    assert result.program.length_bound is not None
    assert result.stats.solve_calls == result.stats.horizon + 2 - result.program.length_bound
    assert result.stats.proven == ("length", "staleness")
    assert result.plan.to_dict()["proven"] == ["length", "staleness"]


def test_progress_reports_every_horizon_in_order() -> None:
    reports: list[Progress] = []
    result = plan_mission(line_mission(3, targets={"t1": 3}), "aware", progress=reports.append)
    assert [r.horizon for r in reports] == list(range(result.plan.metrics.length + 1))
    assert [r.status for r in reports[:-1]] == ["unsat"] * (len(reports) - 1)
    assert reports[-1].status == "optimum"


def test_zero_time_limit_reports_that_no_plan_was_found_in_time() -> None:
    with pytest.raises(NoPlan, match="no plan found within the time limit of 0 s") as info:
        plan_mission(_paper(), "aware", time_limit=0.0)
    assert info.value.timed_out
    assert info.value.suggestion == "raise --time-limit"


def test_time_limit_after_a_plan_returns_it_as_not_optimal(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    # The proof search gives up at once (no conflicts), the greedy plan is the
    # first plan; the clock then jumps past the deadline (no real waiting).
    monkeypatch.setattr(planner, "PROBE_CONFLICTS", 0)
    mission = line_mission(4, targets={"t1": 4}, horizon=12, objectives=("staleness", "length"))
    now = [0.0]

    def jump_past_deadline(report: Progress) -> None:
        if report.cost:
            now[0] = 100.0

    deadline = Deadline(1.0, clock=lambda: now[0])
    result = plan_mission(mission, "aware", deadline=deadline, progress=jump_past_deadline)
    assert not result.plan.optimal
    assert result.stats.timed_out and not result.plan.reproducible
    assert result.plan.to_dict()["reproducible"] is False
    assert check_plan(mission, result.plan).valid


def test_time_limit_during_a_long_solve_is_not_optimal() -> None:
    # Staleness first on the paper mission (unaware) takes far more than 0.3 s.
    # Whatever is found by then is not proven optimal.
    mission = _paper(objectives=("staleness", "length"))
    try:
        result = plan_mission(mission, "unaware", time_limit=0.3)
    except NoPlan as exc:
        assert exc.timed_out
        assert "time limit of 0.3 s" in exc.message
    else:
        assert not result.plan.optimal
        assert result.stats.timed_out


def test_too_short_horizon_names_the_bound_and_suggests_a_horizon() -> None:
    # One UAV, radio range 1: out to x = 4 (step 4) and back into contact at x = 1 (step 7)
    mission = line_mission(4, targets={"t1": 4}, horizon=3)
    with pytest.raises(NoPlan, match="no plan reaches the goal within horizon 3") as info:
        plan_mission(mission, "aware")
    assert not info.value.timed_out
    assert any("at least 7 steps" in c for c in info.value.causes)
    assert info.value.suggestion == "raise the horizon to at least 7"


def test_unreachable_target_is_named_as_the_cause() -> None:
    mission = tiny_mission(
        targets={"t1": (9, 9)}, uavs={"u1": "hb"}, locations=[(1, 0)], move_range=1
    )
    with pytest.raises(NoPlan, match="within horizon 8") as info:
        plan_mission(mission, "aware")
    assert any("t1" in c for c in info.value.causes)


def test_picture_that_cannot_come_back_in_time_is_reported() -> None:
    # One UAV, radio range 1: t1 at x = 4 is taken at step 4 and back in range at 7.
    mission = line_mission(4, targets={"t1": 4}, horizon=6)
    with pytest.raises(NoPlan) as info:
        plan_mission(mission, "aware")
    assert info.value.causes, "lint's W104 (or the compiler's bound) explains the failure"


@pytest.mark.parametrize("strategy", ["aware", "optimistic", "unaware"])
def test_awkward_names_come_back_unchanged(strategy: str) -> None:
    mission = tiny_mission(
        base_name="Base",
        targets={"not": (2, 0), "_t": (0, 2)},
        relays={"R_1": (1, 0)},
        uavs={"U1": "Base", "_u": (0, 1)},
        locations=[(0, 1)],
        radio_range=1,
        move_range=1,
        horizon=8,
    )
    plan = plan_mission(mission, strategy).plan
    assert set(plan.paths) == {"U1", "_u"}
    assert set(plan.metrics.targets) == {"not", "_t"}
    assert plan.paths["U1"][0] == (0, 0) and plan.paths["_u"][0] == (0, 1)
    assert check_plan(mission, plan).predicted == plan.metrics


def test_twins_get_lexicographically_ordered_paths() -> None:
    mission = line_mission(4, targets={"t1": 4}, uavs=("u1", "u2", "u3"), radio_range=1)
    plan = plan_mission(mission, "aware").plan
    assert plan.paths["u1"] <= plan.paths["u2"] <= plan.paths["u3"]
    # Radio range 1: taken at x = 4 at step 4; at step 5 the taker (back at 3)
    # and the two others (at 2 and 1) form a chain to the base.
    assert (plan.metrics.length, plan.metrics.staleness) == (5, 1)


def test_unknown_strategy_is_rejected() -> None:
    with pytest.raises(ValueError, match="unknown strategy 'psychic'"):
        plan_mission(line_mission(2, targets={"t1": 2}), "psychic")
