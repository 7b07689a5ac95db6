"""The paper's example (spec section 7), on the simulation report of missions/relay_failure.mission.

One simulation, shared by the tests (module-scoped fixture). The layout does
not yet reproduce every step of the spec's story (see docs/agents.md, "The
paper's example"); these tests pin the behaviours it does show.
"""

from __future__ import annotations

import pytest

from tests.runtime.conftest import bundled
from uavdsl.runtime.simulation import simulate


@pytest.fixture(scope="module")
def paper():
    mission, plan = bundled("relay_failure")
    return mission, plan, simulate(mission, plan)


def test_u2_explains_the_lost_contact_with_exactly_r5_r6_r7(paper):
    _, _, report = paper
    first = report.agents["u2"].explanations[0]
    assert first.step == 6
    assert set(first.hypotheses) == {"break(r5)", "break(r6)", "break(r7)"}
    assert {"obs(in_contact(u2,r5),false,6)", "obs(in_contact(u2,r7),false,6)"} <= set(
        first.unexpected
    )


def test_u2_replans_right_after_its_explanation(paper):
    _, _, report = paper
    assert report.agents["u2"].plans[0].step == report.agents["u2"].explanations[0].step


def test_the_uavs_meet_unexpectedly_after_the_failure(paper):
    _, _, report = paper
    meetings = [
        e
        for a in report.agents.values()
        for e in a.explanations
        if any(
            o.startswith("obs(in_contact(u2,u1),true") or o.startswith("obs(in_contact(u1,u2),true")
            for o in e.unexpected
        )
    ]
    assert meetings and min(e.step for e in meetings) > 6


def test_the_mission_completes_past_the_failed_relays(paper):
    _, plan, report = paper
    assert report.success
    assert report.metrics.length > plan.metrics.length
    assert {"r5", "r6", "r7"} <= report.steps[-1].down


def test_blind_execution_of_the_same_plan_fails(paper):
    mission, plan, _ = paper
    assert not simulate(mission, plan, replan=False).success
