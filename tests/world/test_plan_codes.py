"""The documented plan problems (uavdsl.world.codes) are the checker's; their examples work."""

from __future__ import annotations

import dataclasses
import re

import pytest

from uavdsl.checks.resolve import check
from uavdsl.grammar.loader import load_text
from uavdsl.plan import Metrics, Plan, TargetMetrics
from uavdsl.world.check import PROBLEM_NAMES, check_plan
from uavdsl.world.codes import EXAMPLE_MISSION, PLAN_RULES

GOOD = Plan(
    mission="m",
    strategy="aware",
    optimal=True,
    paths={"u1": ((0, 0), (3, 0), (6, 0), (3, 0))},
    metrics=Metrics(targets={"t1": TargetMetrics(taken=2, received=3)}, length=3),
    objectives=("length", "staleness"),
)


def _plan(example: str) -> Plan:
    """The good plan with the fields of an example (see uavdsl.world.codes) changed."""
    plan = GOOD
    paths = dict(plan.paths)
    for line in example.splitlines():
        key, _, value = line.partition(":")
        value = value.strip()
        if key == "strategy":
            plan = dataclasses.replace(plan, strategy=value)
        elif key == "mission":
            plan = dataclasses.replace(plan, mission=value)
        elif key == "metrics":
            length, staleness = (int(n) for n in re.findall(r"\d+", value))
            taken = plan.metrics.targets["t1"].taken
            target = TargetMetrics(taken=taken, received=taken + staleness)
            plan = dataclasses.replace(plan, metrics=Metrics({"t1": target}, length))
        else:
            points = re.findall(r"\((-?\d+), (-?\d+)\)", value)
            paths[key] = tuple((int(x), int(y)) for x, y in points)
            if not paths[key]:
                del paths[key]
    return dataclasses.replace(plan, paths=paths)


def test_every_problem_code_is_documented_once_with_its_name():
    assert {r.code: r.name for r in PLAN_RULES} == PROBLEM_NAMES
    assert [r.code for r in PLAN_RULES] == sorted(PROBLEM_NAMES)


@pytest.mark.parametrize("rule", PLAN_RULES, ids=lambda r: r.code)
def test_the_bad_example_has_the_problem_and_the_good_one_none(rule):
    mission = check(load_text(EXAMPLE_MISSION, "m.mission")).mission
    assert rule.code in [p.code for p in check_plan(mission, _plan(rule.bad)).problems]
    assert check_plan(mission, _plan(rule.good)).problems == ()
