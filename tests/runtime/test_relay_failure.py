"""The paper's example (spec section 7), on the simulation report of missions/relay_failure.mission.

One simulation, shared by the tests (module-scoped fixture). The layout does
not reproduce the plan phases of the spec's story (u2 bridging u1 at two
targets, then carrying their pictures back) nor u1's explanation by
``aborted(u2)`` at a meeting point; docs/agents.md ("The paper's example") says
why. These tests pin, in the story's order, the behaviours it does show: the
failure of r5-r7, u2's explanation by exactly those three and its new plan,
the unexpected meeting, and the mission completed past the failed relays.
"""

from __future__ import annotations

import pytest

from tests.runtime.conftest import bundled
from uavdsl.runtime.simulation import simulate

FAILED = {"r5", "r6", "r7"}


@pytest.fixture(scope="module")
def paper():
    mission, plan = bundled("relay_failure")
    return mission, plan, simulate(mission, plan)


def _fail_step(mission) -> int:
    return next(e.step for e in mission.events if e.kind == "fail")


def _meetings(report) -> list[int]:
    met = ("obs(in_contact(u1,u2),true,", "obs(in_contact(u2,u1),true,")
    return sorted(
        e.step
        for a in report.agents.values()
        for e in a.explanations
        if any(o.startswith(met) for o in e.unexpected)
    )


def test_u2_explains_the_lost_contact_with_exactly_r5_r6_r7(paper):
    mission, _, report = paper
    first = report.agents["u2"].explanations[0]
    assert first.step >= _fail_step(mission)
    assert set(first.hypotheses) == {f"break({r})" for r in FAILED}
    assert {f"obs(in_contact(u2,{r}),false,{first.step})" for r in FAILED} <= set(first.unexpected)


def test_u2_replans_right_after_its_explanation(paper):
    _, _, report = paper
    u2 = report.agents["u2"]
    assert u2.plans[0].step == u2.explanations[0].step
    assert u2.plans[0].reaches_goal


def test_the_uavs_meet_unexpectedly_after_u2s_explanation(paper):
    _, _, report = paper
    meetings = _meetings(report)
    assert meetings and meetings[0] > report.agents["u2"].explanations[0].step
    # Where they meet, they are really in one contact group.
    step = report.steps[meetings[0]]
    assert any({"u1", "u2"} <= set(g) for g in step.contact)


def test_they_share_the_pictures_and_complete_the_mission_past_the_failed_relays(paper):
    _, plan, report = paper
    assert report.success
    assert report.steps[-1].down >= FAILED
    assert report.metrics.length > plan.metrics.length
    targets = set(report.mission.targets)
    # At one of their unexpected meetings they share everything they hold: from
    # then on both hold every picture, and the base receives them afterwards.
    shared = [
        s
        for s in _meetings(report)
        if report.steps[s].uavs["u1"].pictures == report.steps[s].uavs["u2"].pictures == targets
    ]
    assert shared
    assert all(m.received > shared[0] for m in report.metrics.targets.values())


def test_the_story_happens_in_the_spec_s_order(paper):
    mission, _, report = paper
    fail, explained = _fail_step(mission), report.agents["u2"].explanations[0].step
    meeting, done = _meetings(report)[0], report.metrics.length
    assert fail <= explained < meeting < done


def test_blind_execution_of_the_same_plan_fails(paper):
    mission, plan, _ = paper
    assert not simulate(mission, plan, replan=False).success
