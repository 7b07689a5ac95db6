"""The paper's example (docs/agents.md), on the simulation report of missions/relay_failure.mission.

One simulation, shared by the tests (module-scoped fixture). Each of the five
behaviours of the paper's story has its test, named after it and numbered in the
story's order; ``test_the_story_happens_in_the_papers_order`` checks that their
steps increase. The two UAVs are identical twins for the planner, which decides
which of them flies to the targets; the tests call that one ``u1`` after the
spec and find it in the plan, so that they test the story, not the naming.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import pytest

from tests.runtime.conftest import bundled
from uavdsl.model import Mission, Point, squared_distance
from uavdsl.runtime.report import SimulationReport
from uavdsl.runtime.simulation import simulate
from uavdsl.world import evaluate

FAILED = frozenset({"r5", "r6", "r7"})


@dataclass(frozen=True)
class Story:
    """The simulation and the steps of the plan's phases that the behaviours refer to."""

    mission: Mission
    report: SimulationReport
    u1: str
    """The UAV that the plan sends to the targets."""
    u2: str
    """The other one, its bridge."""
    visits: dict[str, int]
    """Target -> the step at which u1's plan first takes it."""
    back: int
    """The step at which the plan has u2 back in the relays' reach with the pictures."""
    groups: tuple[tuple[frozenset[str], ...], ...]
    """The plan's contact groups per step (ideal network, as the planner predicts)."""

    def planned_group(self, step: int, node: str) -> frozenset[str]:
        return next(g for g in self.groups[min(step, len(self.groups) - 1)] if node in g)

    def real_group(self, step: int, node: str) -> frozenset[str]:
        return next(frozenset(g) for g in self.report.steps[step].contact if node in g)

    def planned_at(self, uav: str, step: int) -> Point:
        path = self.report.plan[uav]
        return path[min(step, len(path) - 1)]


def _visits(mission: Mission, path: tuple[Point, ...]) -> dict[str, int]:
    out: dict[str, int] = {}
    for step, p in enumerate(path):
        for t in mission.targets:
            if mission.position[t] == p:
                out.setdefault(t, step)
    return out


@pytest.fixture(scope="module")
def story() -> Story:
    mission, plan = bundled("relay_failure")
    report = simulate(mission, plan)
    paths = {u: tuple(plan.paths[u]) for u in mission.uavs}
    u1 = next(u for u in mission.uavs if len(_visits(mission, paths[u])) == len(mission.targets))
    u2 = next(u for u in mission.uavs if u != u1)
    visits = _visits(mission, paths[u1])
    groups = tuple(tuple(s.groups) for s in evaluate(mission, paths, "aware").states)
    base = mission.base
    second = sorted(visits.values())[1]
    back = next(
        s for s in range(second, len(groups)) if any(base in g and u2 in g for g in groups[s])
    )
    return Story(mission, report, u1, u2, visits, back, groups)


def _fail_step(mission: Mission) -> int:
    return next(e.step for e in mission.events if e.kind == "fail")


def _in_range(mission: Mission, at: Point) -> set[str]:
    """The fixed radio nodes (base, relays) within radio range of ``at``."""
    r2 = mission.radio_range**2
    fixed = (mission.base, *mission.relays)
    return {n for n in fixed if squared_distance(at, mission.position[n]) <= r2}


def _heads_south(path: tuple[Point, ...]) -> bool:
    return len(path) > 1 and path[1][1] < path[0][1]


def _meeting(story: Story) -> int:
    """The first step after u1's explanation at which u1 and u2 are in contact again."""
    after = story.report.agents[story.u1].explanations[0].step
    return next(
        s
        for s in range(after + 1, len(story.report.steps))
        if story.u2 in story.real_group(s, story.u1)
    )


def test_1_the_plan_has_u1_visit_two_targets_with_u2_in_radio_contact_as_a_bridge(story):
    m, u1, u2, base = story.mission, story.u1, story.u2, story.mission.base
    assert sorted(story.visits, key=story.visits.__getitem__) == ["t1", "t2", "t3"]
    assert not _visits(m, story.report.plan[u2])  # u2 photographs nothing
    t1, t2 = story.visits["t1"], story.visits["t2"]
    assert t2 == t1 + 1
    # At t1, u1 is out of range of every fixed node: u2 bridges it to the base,
    # which receives the picture at once.
    assert not _in_range(m, m.position["t1"])
    assert {u1, u2, base} <= story.planned_group(t1, u1)
    assert story.report.predicted.targets["t1"].received == t1
    # At t2 both are out of the base's contact, u2 in radio contact with u1.
    assert u2 in story.planned_group(t2, u1) and base not in story.planned_group(t2, u1)


def test_2_then_u2_carries_the_pictures_back_while_u1_flies_to_t3_where_u2_meets_it(story):
    m, u1, u2, base = story.mission, story.u1, story.u2, story.mission.base
    predicted = story.report.predicted.targets
    t2, t3, back = story.visits["t2"], story.visits["t3"], story.back
    assert t2 < back < t3
    # u2 brings t2's picture into the relays' reach; u1 is then on its way, alone.
    assert predicted["t2"].received == back
    assert all(base not in story.planned_group(s, u1) for s in range(t2, t3))
    assert all(u2 not in story.planned_group(s, u1) for s in range(back, t3))
    # At t3 u2 meets u1: within radio range of t3 and of a relay, it bridges the
    # last picture home the step it is taken.
    meet = story.planned_at(u2, t3)
    assert squared_distance(meet, m.position["t3"]) <= m.radio_range**2
    assert _in_range(m, meet) and not _in_range(m, m.position["t3"])
    assert {u1, u2, base} <= story.planned_group(t3, u1)
    assert predicted["t3"].received == t3
    assert story.report.predicted.length == t3


def test_3_after_r5_r7_fail_u2_explains_it_by_exactly_r5_r6_r7_and_replans_south(story):
    m, u2, report = story.mission, story.u2, story.report
    first = report.agents[u2].explanations[0]
    assert first.step == story.back == _fail_step(m)
    assert set(first.hypotheses) == {f"break({r})" for r in FAILED}
    assert f"obs(in_contact({u2},{m.base}),false,{first.step})" in first.unexpected
    # Where u2 notices, the relays within its range are exactly the three.
    at = report.steps[first.step].uavs[u2].at
    assert at == story.planned_at(u2, first.step)
    assert _in_range(m, at) == FAILED
    plan = report.agents[u2].plans[0]
    assert plan.step == first.step and plan.reaches_goal
    assert _heads_south(plan.path)
    # South first: the base receives t2 one step later, through the relays still up.
    assert report.metrics.targets["t2"].received == first.step + 1


def test_4_u1_at_the_meeting_point_finds_u2_missing_explains_aborted_u2_and_flies_south(story):
    m, u1, u2, report = story.mission, story.u1, story.u2, story.report
    t3 = story.visits["t3"]
    first = report.agents[u1].explanations[0]
    # u1's first surprise is at t3, at the step of the planned meeting: it never
    # saw the relays fail itself.
    assert first.step == t3 > report.agents[u2].explanations[0].step
    assert report.steps[t3].uavs[u1].at == m.position["t3"]
    meet = story.planned_at(u2, t3)
    assert f"obs(at({u2},({meet[0]},{meet[1]})),false,{t3})" in first.unexpected
    assert f"obs(in_contact({u1},{u2}),false,{t3})" in first.unexpected
    assert first.hypotheses == (f"aborted({u2})",)
    plan = report.agents[u1].plans[0]
    assert plan.step == t3 and _heads_south(plan.path)


def test_5_they_meet_unexpectedly_share_the_last_picture_and_succeed_past_the_failed_relays(story):
    u1, u2, report = story.u1, story.u2, story.report
    meeting = _meeting(story)
    # Unexpected to both: each finds the other where it did not expect it.
    for me, other in ((u1, u2), (u2, u1)):
        e = next(e for e in report.agents[me].explanations if e.step == meeting)
        assert any(o.startswith(f"obs(at({other},") for o in e.unexpected)
    # They share the last picture there, and the base receives it afterwards.
    assert "t3" not in report.steps[meeting - 1].uavs[u2].pictures
    assert "t3" in report.steps[meeting].uavs[u2].pictures
    assert report.success
    assert report.steps[-1].down >= FAILED
    assert report.metrics.targets["t3"].received > meeting
    assert report.metrics.length > report.predicted.length


def test_the_story_happens_in_the_papers_order(story):
    report, visits = story.report, story.visits
    u2_explains = report.agents[story.u2].explanations[0].step
    u1_explains = report.agents[story.u1].explanations[0].step
    steps = [
        visits["t1"],
        visits["t2"],
        story.back,
        u2_explains,
        u1_explains,
        _meeting(story),
        report.metrics.length,
    ]
    assert steps == sorted(steps) and story.back == u2_explains
    assert len(set(steps)) == len(steps) - 1


def test_blind_execution_of_the_same_plan_fails():
    mission, plan = bundled("relay_failure")
    assert not simulate(mission, plan, replan=False).success


def test_the_committed_replay_is_the_one_the_simulation_renders_today(story):
    # docs/replay/relay_failure.html is what the README links to: regenerate it with
    # `uavdsl render missions/relay_failure.mission --simulate -o docs/replay/relay_failure.html`
    # whenever the planner or the agents change what happens.
    from uavdsl.api import render_replay

    committed = Path(__file__).resolve().parents[2] / "docs" / "replay" / "relay_failure.html"
    assert render_replay(story.report) == committed.read_text("utf-8")
