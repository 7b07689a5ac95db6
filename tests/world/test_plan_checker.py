"""The independent plan checker: one test per problem code, and the verdict's metrics."""

from __future__ import annotations

from dataclasses import replace

from tests.support.missions import line_mission, tiny_mission
from uavdsl.model import Point
from uavdsl.plan import Metrics, Plan, TargetMetrics
from uavdsl.world.check import PROBLEM_NAMES, check_plan
from uavdsl.world.metrics import evaluate


def walk(*xs: int) -> tuple[Point, ...]:
    return tuple((x, 0) for x in xs)


MISSION = line_mission(4, targets={"t1": 4}, relays={"r1": 2}, radio_range=2, horizon=6)
GOOD = {"u1": walk(0, 1, 2, 3, 4)}


def plan_for(paths, strategy="aware", mission=MISSION, metrics=None, name=None) -> Plan:
    """A plan whose claimed metrics are what ``evaluate`` says, unless given."""
    if metrics is None:
        known = {u: p for u, p in paths.items() if u in mission.uavs and p}
        metrics = evaluate(mission, known, strategy).metrics
    return Plan(
        mission=name or mission.name,
        strategy=strategy,
        optimal=True,
        paths=paths,
        metrics=metrics,
    )


def codes(check) -> list[str]:
    return [p.code for p in check.problems]


def test_a_correct_plan_is_valid():
    check = check_plan(MISSION, plan_for(GOOD))
    assert check.valid and codes(check) == []
    assert check.real.length == 4
    assert check.predicted == check.real == check.claimed


def test_p101_wrong_start():
    check = check_plan(MISSION, plan_for({"u1": walk(1, 2, 3, 4)}))
    assert codes(check) == ["P101"]
    problem = check.problems[0]
    assert problem.name == "wrong-start" and problem.uav == "u1" and problem.step == 0
    assert "(1, 0)" in problem.message and "hb (0, 0)" in problem.message


def test_p102_illegal_move_between_non_neighbours():
    check = check_plan(MISSION, plan_for({"u1": walk(0, 1, 3, 4)}))
    assert codes(check) == ["P102"]
    p = check.problems[0]
    assert (p.uav, p.step) == ("u1", 1)
    assert "from (1, 0) to (3, 0)" in p.message and "move range 1" in p.message


def test_p102_illegal_move_across_a_nofly_pair_and_link_allows_a_far_move():
    m = tiny_mission(
        targets={"t1": (2, 0)},
        uavs={"u1": "hb"},
        locations=[(1, 0), (9, 0)],
        move_range=1,
        radio_range=1,
        nofly=[((0, 0), (1, 0))],
        links=[((0, 0), (9, 0))],
    )
    check = check_plan(m, plan_for({"u1": ((0, 0), (1, 0))}, mission=m))
    assert codes(check) == ["P102"]
    assert "nofly" in check.problems[0].message
    linked = check_plan(m, plan_for({"u1": ((0, 0), (9, 0), (0, 0))}, mission=m))
    assert "P102" not in codes(linked)


def test_p103_unknown_uav():
    check = check_plan(MISSION, plan_for({**GOOD, "ghost": walk(0)}))
    assert codes(check) == ["P103"]
    assert "ghost" in check.problems[0].message


def test_p104_missing_uav():
    m = line_mission(4, targets={"t1": 2}, uavs=("u1", "u2"), radio_range=2)
    check = check_plan(m, plan_for({"u1": walk(0, 1, 2)}, mission=m))
    assert codes(check) == ["P104"]
    assert check.problems[0].uav == "u2"
    # The metrics are still computed, with u2 standing at its start.
    assert check.real.length == 2


def test_p105_beyond_horizon():
    check = check_plan(MISSION, plan_for({"u1": walk(0, 1, 2, 3, 4, 4, 4, 4, 4)}))
    assert codes(check) == ["P105"]
    assert "step 8" in check.problems[0].message and "horizon 6" in check.problems[0].message


def test_p106_not_a_location():
    check = check_plan(MISSION, plan_for({"u1": ((0, 0), (0, 1), (0, 0))}))
    assert codes(check) == ["P106"]
    assert check.problems[0].step == 1


def test_p107_unknown_strategy():
    plan = plan_for(GOOD, metrics=evaluate(MISSION, GOOD).metrics)
    check = check_plan(MISSION, replace(plan, strategy="psychic"))
    assert codes(check) == ["P107"]
    assert check.predicted is None


def test_p108_wrong_mission():
    check = check_plan(MISSION, plan_for(GOOD, name="another"))
    assert codes(check) == ["P108"]


def test_p201_metrics_mismatch_names_what_differs():
    lie = Metrics(targets={"t1": TargetMetrics(taken=4, received=5)}, length=5)
    check = check_plan(MISSION, plan_for(GOOD, metrics=lie))
    assert codes(check) == ["P201"]
    message = check.problems[0].message
    assert "length 5 vs 4" in message and "t1 received 5 vs 4" in message


def test_p201_compares_with_the_plans_own_strategy():
    # Under `unaware` the base gets t1 only when u1 is home again.
    paths = {"u1": walk(0, 1, 2, 3, 4, 3, 2, 1, 0)}
    m = replace(MISSION, horizon=8)
    check = check_plan(m, plan_for(paths, strategy="unaware", mission=m))
    assert check.valid
    assert check.predicted is not None and check.predicted.length == 8
    assert check.real.length == 4
    honest_about_reality = plan_for(paths, strategy="unaware", mission=m, metrics=check.real)
    assert codes(check_plan(m, honest_about_reality)) == ["P201"]


def test_p202_goal_not_reached_in_the_real_world():
    # Optimistic: the base has t1 at once; in reality radio range 1 and no way home.
    m = line_mission(4, targets={"t1": 4}, radio_range=1, horizon=4)
    check = check_plan(m, plan_for(GOOD, strategy="optimistic", mission=m))
    assert codes(check) == ["P202"]
    assert check.predicted is not None and check.predicted.length == 4
    assert check.real.length is None
    assert "t1" in check.problems[0].message


def test_semantic_problems_are_not_reported_for_a_broken_plan():
    lie = Metrics(targets={}, length=1)
    check = check_plan(MISSION, plan_for({"u1": walk(0, 2)}, metrics=lie))
    assert codes(check) == ["P102"]


def test_every_problem_code_has_a_name_and_the_report_serialises():
    assert set(PROBLEM_NAMES) == {f"P10{i}" for i in range(1, 9)} | {"P201", "P202"}
    check = check_plan(MISSION, plan_for({"u1": walk(1, 2)}))
    doc = check.to_dict()
    assert doc["valid"] is False
    assert doc["problems"][0] == {
        "code": "P101",
        "name": "wrong-start",
        "message": check.problems[0].message,
        "uav": "u1",
        "step": 0,
    }
    assert set(doc["metrics"]) == {"claimed", "predicted", "real"}


def test_a_plan_read_from_its_document_checks_the_same():
    plan = plan_for(GOOD)
    again = Plan.from_dict(plan.to_dict())
    assert check_plan(MISSION, again) == check_plan(MISSION, plan)


def test_a_long_wrong_path_is_reported_in_a_few_lines():
    far = ((0, 0), *((9, y) for y in range(6)))
    check = check_plan(MISSION, plan_for({"u1": far}))
    p106 = [p for p in check.problems if p.code == "P106"]
    assert len(p106) == 5 + 1
    assert p106[-1].message == "... and 1 more not-a-location problem in u1's path"
    assert p106[-1].step is None
